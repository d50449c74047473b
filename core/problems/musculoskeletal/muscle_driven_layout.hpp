#pragma once
// The state and control layout that the muscle-driven problems share (predictive2d,
// tracking3d), with its dynamics:
//   x = [a (n_m), F̃_T (n_m), (q_k, q̇_k) interleaved per DOF, a_act (n_act)],
//   u = [ȧ (n_m), dF̃_T/dt (n_m), q̈ (n_dof), e_act (n_act)];
//   ȧ and dF̃_T/dt are controls (implicit activation and contraction dynamics,
//   docs/formulation.md §2.5–2.6), q̈ too (implicit skeleton dynamics), and the ideal torque actuators follow
//   ȧ_act = (e_act − a_act)/τ (§2.4, §3.5).
// With SlackControls::kPerPoint (the 3D predictive problem, §6.1) dF̃_T/dt and q̈ take a value
// at each collocation point and come last, u = [ȧ (n_m), e_act (n_act), dF̃_T/dt (n_m),
// q̈ (n_dof)], the last n_m + n_dof being OcpDescription::nu_point.

#include <string>
#include <vector>

#include "core/muscle/degroote2016.hpp"
#include "core/muscle/geometry_path.hpp"
#include "core/ocp/ocp.hpp"

namespace gaitopt {

/// Bounds and scales of the muscle states and controls (the seed paper's, §2.9 and §3.7).
struct MuscleVariableScaling {
  double tendon_force_max = 5.0;         ///< F̃_T ∈ [0, max], also its scale
  double tendon_force_rate_max = 100.0;  ///< dF̃_T/dt ∈ ±max [1/s], also its scale
  double activation_rate_scale = 100.0;  ///< ȧ scale [1/s]
  ActivationDynamics activation;         ///< ȧ ∈ [−1/τ_d, 1/τ_a]
};

/// A starting point of a muscle-driven problem, row by row: row k for mesh point k and the
/// collocation points of interval k (physical units).
struct MuscleDrivenRows {
  std::vector<std::vector<double>> q, qdot, qddot;  ///< rows × DOFs
  /// rows × muscles: a, F̃_T, ȧ [1/s], dF̃_T/dt [1/s]
  std::vector<std::vector<double>> activation, tendon_force, activation_rate, tendon_force_rate;
  double actuator_activation = 0.1, actuator_excitation = 0.1;  ///< every torque actuator

  /// Every muscle of every row at a = F̃_T = `value` and ȧ = dF̃_T/dt = `rate`.
  void set_muscles(int muscles, double value, double rate);
};

/// Whether dF̃_T/dt and q̈ are constant over an interval or take a value per collocation point.
enum class SlackControls { kPerInterval, kPerPoint };

class MuscleDrivenLayout {
 public:
  explicit MuscleDrivenLayout(int n_muscle = 0, int n_dof = 0, int n_actuator = 0,
                              SlackControls slack = SlackControls::kPerInterval)
      : muscles_(n_muscle), dofs_(n_dof), actuators_(n_actuator),
        per_point_(slack == SlackControls::kPerPoint) {}

  int nx() const { return 2 * muscles_ + 2 * dofs_ + actuators_; }
  int nu() const { return 2 * muscles_ + dofs_ + actuators_; }
  /// Controls with a value per collocation point (OcpDescription::nu_point).
  int nu_point() const { return per_point_ ? muscles_ + dofs_ : 0; }
  int x_activation(int m) const { return m; }
  int x_tendon_force(int m) const { return muscles_ + m; }
  int x_q(int k) const { return 2 * muscles_ + 2 * k; }
  int x_qdot(int k) const { return 2 * muscles_ + 2 * k + 1; }
  int x_actuator(int j) const { return 2 * muscles_ + 2 * dofs_ + j; }
  int u_activation_rate(int m) const { return m; }
  int u_tendon_force_rate(int m) const { return (per_point_ ? actuators_ : 0) + muscles_ + m; }
  int u_qddot(int k) const { return (per_point_ ? actuators_ : 0) + 2 * muscles_ + k; }
  int u_excitation(int j) const { return per_point_ ? muscles_ + j : 2 * muscles_ + dofs_ + j; }

  /// The state of row r (nx values; the layout's states, nothing else).
  std::vector<double> guess_state(const MuscleDrivenRows& rows, int r) const;
  /// The starting point of every row: states at the 4 points of each interval, controls per
  /// interval. The final mesh state (periodic, or the last row's) is the caller's to append.
  OcpGuess guess_intervals(const MuscleDrivenRows& rows) const;

  /// ẋ at a collocation point; `actuator_time_constant` is τ of the torque actuators [s].
  template <class S>
  void muscle_driven_dynamics(const S* x, const S* u, double actuator_time_constant,
                              S* xdot) const {
    for (int m = 0; m < muscles_; ++m) {
      xdot[x_activation(m)] = u[u_activation_rate(m)];
      xdot[x_tendon_force(m)] = u[u_tendon_force_rate(m)];
    }
    for (int k = 0; k < dofs_; ++k) {
      xdot[x_q(k)] = x[x_qdot(k)];
      xdot[x_qdot(k)] = u[u_qddot(k)];
    }
    for (int j = 0; j < actuators_; ++j) {
      xdot[x_actuator(j)] = (u[u_excitation(j)] - x[x_actuator(j)]) / S(actuator_time_constant);
    }
  }

  /// Sizes d's states and controls (nx, nu, nu_point; unit scales, zero bounds, no names) and describes
  /// the muscles': a ∈ [0, 1]; F̃_T and the rates as `s` says; names a_, Ft_, adot_, Ftdot_
  /// followed by the muscle's. The coordinates and actuators are the problem's to describe.
  void describe_muscles(OcpDescription& d, const std::vector<Muscle>& muscles,
                        const MuscleVariableScaling& s) const;

  /// Path bounds of the activation-rate inequalities ȧ + a/τ_d ≥ 0 (rows first, first + 1, …,
  /// one per muscle) and ȧ + a/τ_a ≤ 1/τ_a (the next n_m rows), as
  /// ActivationDynamics::bounds_residuals computes them; d.path_bounds must be sized.
  void set_activation_rate_bounds(OcpDescription& d, int first, const ActivationDynamics& a) const;

  /// Names of the path constraints of both muscle-driven problems, in their order: one
  /// generalized-force balance per degree of freedom, then per muscle its Hill equilibrium
  /// and its two activation-rate bounds.
  void name_path_constraints(OcpDescription& d, const std::vector<std::string>& dof_names,
                             const std::vector<Muscle>& muscles) const;

  /// One state or control: bounds and scale (physical units), name and unit for reports.
  static void set_state(OcpDescription& d, int i, double lower, double upper, double scale,
                        std::string name, std::string unit);
  static void set_control(OcpDescription& d, int i, double lower, double upper, double scale,
                          std::string name, std::string unit);

 private:
  int muscles_, dofs_, actuators_;
  bool per_point_;
};

}  // namespace gaitopt
