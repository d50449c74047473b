#pragma once
// Result files of a walking simulation: the full gait cycle as CSV and OpenSim motion /
// ground-reaction files, the comparison with measured gait (R², RMSE), and plots drawn by
// gnuplot against the measured mean ± 2 SD.

#include <string>
#include <vector>

#include "core/problems/predictive2d/gait_cycle.hpp"

namespace gaitopt {

/// One simulated curve over the gait cycle and, when available, its measured counterpart
/// (mean ± SD over trials on the same percent grid).
struct GaitCurve {
  std::string id;      ///< file-safe name, e.g. angle_knee_angle_r
  std::string title;   ///< for plots, e.g. "knee angle"
  std::string unit;    ///< e.g. "deg"
  std::string group;   ///< plot sheet: "kinematics" or "activations"
  std::vector<double> simulated;  ///< on the measured grid (or the cycle's own when none)
  std::vector<double> percent;
  std::vector<double> mean, sd;   ///< measured; empty when not available
  std::string measured_label;     ///< e.g. "EMG Soleus (scaled to the simulated peak)"
  double r2 = 0, rmse = 0;        ///< FORMULATION §4.2: R² = max(0, 1 − SS_res/SS_tot)
  bool has_measurement() const { return !mean.empty(); }
};

/// The right leg's hip, knee and ankle angles (deg) and torques (N·m/kg), the right foot's
/// GRFs (%BW), and the right leg's activations, compared with the measured means in
/// `experimental_dir` (Qs, Torques, GRFs, EMG _mean_std.csv over 100 % of the cycle from right
/// heel strike). A missing directory or file leaves the curves without measurements and adds
/// a note.
std::vector<GaitCurve> gait_curves(const Predictive2dProblem& problem, const GaitCycle& cycle,
                                   const std::string& experimental_dir,
                                   std::vector<std::string>& notes);

/// gait_cycle.csv: percent, time, coordinates (deg, m), speeds, generalized forces (per kg),
/// GRFs (%BW), activations, excitations, tendon forces (N), actuator signals.
void write_gait_cycle_csv(const std::string& path, const Predictive2dProblem& problem,
                          const GaitCycle& cycle);
/// motion.mot: every model coordinate over the cycle (rotations in degrees, inDegrees=yes).
void write_motion_mot(const std::string& path, const Predictive2dProblem& problem,
                      const GaitCycle& cycle);
/// grf.mot: OpenSim external loads (ground_force_{r,l}_v*, _p*, ground_torque_{r,l}_*).
void write_grf_mot(const std::string& path, const GaitCycle& cycle);

/// Writes plots/<sheet>.{png,svg} with gnuplot (and the data and script it used). Returns the
/// files written; when gnuplot is missing or fails, a note says so and only the data and the
/// script are written.
std::vector<std::string> write_gait_plots(const std::string& dir,
                                          const std::vector<GaitCurve>& curves,
                                          std::vector<std::string>& notes);

/// The R² / RMSE table (Markdown).
std::string gait_curves_table(const std::vector<GaitCurve>& curves);

}  // namespace gaitopt
