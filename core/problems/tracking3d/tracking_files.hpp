#pragma once
// Result files of the 3D tracking simulation: the motion and ground reactions as OpenSim
// files, the calibrated contact spheres, the tracked curves against the data with R² and
// RMSE (docs/formulation.md §4.2), and the plots.

#include <string>
#include <vector>

#include "core/common/statistics.hpp"
#include "core/ocp/ocp.hpp"
#include "core/problems/tracking3d/tracking3d_problem.hpp"
#include "core/report/curves.hpp"

namespace gaitopt {

/// The solution evaluated at the mesh points (physical units).
struct TrackingSolution {
  std::vector<double> time;                     ///< N + 1 mesh times, trial clock [s]
  std::vector<std::vector<double>> states;      ///< N + 1 mesh states
  std::vector<std::vector<double>> controls;    ///< per mesh point (the last: the last interval's)
  std::vector<double> parameters;               ///< physical
  std::vector<TrackingMeshOutputs<double>> mesh;  ///< N + 1
  std::vector<SphereGeometry<double>> spheres;  ///< calibrated, per model contact sphere
  std::vector<SphereGeometry<double>> generic;  ///< as given
};

TrackingSolution evaluate_tracking_solution(const Tracking3dProblem& problem, int intervals,
                                            const std::vector<double>& x_scaled);

/// The 36 curves of the paper's Fig 5 (bottom): 12 joint angles [deg], the same 12 joint
/// torques [N·m], 6 GRF [%BW] (measured vertical forces clipped at ≥ 0) and 6 GRM [N·m], the
/// simulated mesh point k against tracking sample k. Coordinates the model lacks are left out.
std::vector<GaitCurve> tracking_curves(const Tracking3dProblem& problem, const TrackingSolution& s);

/// The right leg's activations at the mesh points beside the mean EMG envelope of the same
/// muscle where `emg_file` has it (over a gait cycle from right heel strike, as subject1's
/// EMG_mean_std.csv), placed on the trial's clock by its measured heel strikes (stride time
/// from two right heel strikes, or twice a left-to-right one) and scaled to the simulated
/// peak. Empty, with a note, when the file or the gait events are missing.
std::vector<GaitCurve> activation_curves(const Tracking3dProblem& problem, const TrackingSolution& s,
                                         const std::string& emg_file, std::vector<std::string>& notes);

/// Mean and sample standard deviation (n − 1) of the curves' R².
MeanSd r2_mean_sd(const std::vector<GaitCurve>& curves);

/// The coordinates (per DOF) at the N + 1 mesh points, for write_coordinates_mot.
std::vector<std::vector<double>> mesh_coordinates(const Tracking3dProblem& problem,
                                                  const TrackingSolution& s);
/// Each foot's load (right, left) at the mesh points, for write_ground_reactions_mot.
std::vector<std::vector<FootLoad>> mesh_foot_loads(const TrackingSolution& s);
/// contact_spheres.csv: sphere, body, x, y, z, radius (m, body frame) and the generic values.
void write_contact_spheres(const std::string& path, const Tracking3dProblem& problem,
                           const TrackingSolution& s);
/// tracking.csv: per sample the time and, per curve, tracked and simulated values.
void write_tracking_csv(const std::string& path, const std::vector<GaitCurve>& curves,
                        const std::vector<double>& time);
/// plots/feet.{png,svg}: each foot from below with its generic (dashed) and calibrated (solid)
/// spheres. Returns the files written (none, with a note, when gnuplot is missing).
std::vector<std::string> write_foot_plot(const std::string& dir, const Tracking3dProblem& problem,
                                         const TrackingSolution& s, std::vector<std::string>& notes);

/// Times at which the simulated vertical GRF of a foot crosses 20 N upwards (heel strike) and
/// downwards (toe off), for the plots' vertical lines.
std::vector<double> contact_events(const TrackingSolution& s, int side);

}  // namespace gaitopt
