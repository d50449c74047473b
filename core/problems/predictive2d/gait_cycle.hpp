#pragma once
// Post-processing of a 2D predictive solution: everything a gait analysis reports at the mesh
// points of the half cycle, and the full gait cycle from right heel strike rebuilt from it by
// the left–right symmetry (FORMULATION §4.1).

#include <array>
#include <string>
#include <vector>

#include "core/ocp/ocp.hpp"
#include "core/problems/predictive2d/predictive2d_problem.hpp"

namespace gaitopt {

/// Per row (time sample): kinematics, kinetics and muscle quantities, physical units.
struct GaitSamples {
  std::vector<double> time;
  std::vector<std::vector<double>> q, qdot, qddot;  ///< per DOF (rad, m)
  std::vector<std::vector<double>> torque;          ///< generalized force per DOF (N·m, N)
  std::vector<std::array<double, 4>> grf;           ///< [Fx_r, Fy_r, Fx_l, Fy_l] N, ground on foot
  std::vector<std::array<double, 2>> cop;           ///< centre of pressure x [m], right / left
  std::vector<std::array<double, 2>> free_moment;   ///< z moment about the COP [N·m], r / l
  std::vector<std::vector<double>> activation, excitation, tendon_force;  ///< per muscle
  std::vector<std::vector<double>> actuator_activation, actuator_excitation;
  std::vector<double> metabolic_rate;  ///< Σ over muscles [W] (empty without metabolic data)
  std::size_t size() const { return time.size(); }
};

/// Evaluates the model at the mesh points k = 0..N−1 of `mesh` (extract_radau_trajectory with
/// mesh_points_only: N + 1 points).
GaitSamples evaluate_mesh_points(const Predictive2dProblem& problem, const Trajectory& mesh);

/// Vertical GRF threshold for contact events [N] (FORMULATION §4.1).
inline constexpr double kContactThreshold = 20.0;

struct GaitCycle {
  GaitSamples samples;          ///< 2N rows, 0 … 100 % from right heel strike
  std::vector<double> percent;  ///< 100·i/(2N)
  bool heel_strike_found = false;
  bool from_left = false;       ///< no right heel strike: found on the left, then swapped
  int heel_strike_index = 0;    ///< mesh index of the half cycle where the cycle starts
  double stride_length = 0;     ///< m
  double stride_time = 0;       ///< s
  double cadence = 0;           ///< steps/min
  double stance_fraction = 0;   ///< right foot, share of the cycle with Fy > threshold
  double speed = 0;             ///< m/s
  double cost_of_transport = -1;  ///< J/(kg·m) from the metabolic model; < 0 when unavailable
  double body_mass = 0;         ///< kg
};

/// The full cycle from the half cycle `half` (N rows) whose final forward position is
/// `distance` and duration `duration`.
GaitCycle reconstruct_gait_cycle(const Predictive2dProblem& problem, const GaitSamples& half,
                                 double distance, double duration);

}  // namespace gaitopt
