#pragma once
// 2D muscle-driven predictive simulation of walking: the seed paper's second example
// (docs/formulation.md §2). Half a gait cycle with left–right symmetry, a prescribed average speed,
// free duration; muscles with tendon-force states and implicit activation dynamics; an ideal
// torque actuator at the trunk; objective effort per distance travelled.
//
// States x = [a (n_m), F̃_T (n_m), (q_k, q̇_k) interleaved per DOF, a_act (n_act)];
// controls u = [ȧ (n_m), dF̃_T/dt (n_m), q̈ (n_dof), e_act (n_act)], piecewise constant.
// At the mesh point that starts each interval (path constraints): the generalized-force
// residuals (inverse dynamics with contact − muscle torques − actuator torque; unscaled, or
// divided by the actuator gain where an actuator acts), the Hill equilibria, and the two
// activation-rate inequalities per muscle. Boundary: periodicity with the legs swapped
// (forward position excluded) in scaled units, and the average speed.

#include <map>
#include <string>
#include <vector>

#include "core/io/model_file.hpp"
#include "core/muscle/bhargava2004.hpp"
#include "core/muscle/degroote2016.hpp"
#include "core/ocp/ocp.hpp"
#include "core/problems/musculoskeletal/feet.hpp"
#include "core/problems/musculoskeletal/gait_cycle.hpp"
#include "core/problems/musculoskeletal/metabolics.hpp"
#include "core/problems/musculoskeletal/muscle_driven_layout.hpp"
#include "core/problems/musculoskeletal/musculoskeletal_dynamics.hpp"

namespace gaitopt {

/// Box bounds and scales of one coordinate (physical units: rad or m).
struct CoordinateBounds {
  double q_lower = 0, q_upper = 0, q_scale = 1;
  double qdot_lower = 0, qdot_upper = 0, qdot_scale = 1;
  double qddot_max = 0;  ///< |q̈| bound, also q̈'s scale
};

/// The seed paper's bounds and scales for the 2D model's coordinates (docs/formulation.md §2.9), by
/// coordinate name; throws gaitopt::Error naming the coordinate when it is not one of them.
CoordinateBounds paper_coordinate_bounds_2d(const std::string& coordinate);

struct Predictive2dWeights {
  double activation = 1.0;    ///< Σ a³ (at collocation points)
  double actuator = 1.0;      ///< Σ e_act²
  double acceleration = 1.0;  ///< Σ (q̈/s_q̈)²
  double controls = 0.001;    ///< Σ (ȧ/100)² + Σ (dF̃_T/dt/100)²
  double metabolic = 0.0;     ///< Σ Ė_m [W] (docs/formulation.md §2.8: 1e-4 when on)
};

struct Predictive2dOptions {
  double speed = 1.33;                     ///< prescribed average forward speed [m/s]
  std::string forward_coordinate = "pelvis_tx";
  /// model.roles: coordinate name → the 2D gait name whose bounds and role it takes (pelvis_tilt,
  /// pelvis_tx, pelvis_ty, hip_flexion_r/_l, knee_angle_r/_l, ankle_angle_r/_l, lumbar…), for a
  /// model whose coordinates are named otherwise; a name not listed is its own role.
  std::map<std::string, std::string> roles;
  const std::string& role_of(const std::string& coordinate) const {
    const auto it = roles.find(coordinate);
    return it == roles.end() ? coordinate : it->second;
  }
  double duration_guess = 0.6;             ///< half gait cycle [s]
  double duration_lower = 0.1, duration_upper = 1.0;
  bool paper_friction_min = false;         ///< the paper's plain min() in contact friction
  Predictive2dWeights weights;
  double actuator_time_constant = 0.035;   ///< s (docs/formulation.md §2.4)
  MuscleVariableScaling muscle_variables;  ///< F̃_T, ȧ, dF̃_T/dt bounds and scales
  /// Per muscle (model order) when weights.metabolic > 0.
  std::vector<MetabolicMuscle> metabolics;
};

class Predictive2dProblem : public MuscleDrivenLayout {
 public:
  /// `model` must have a coordinate named options.forward_coordinate; every coordinate whose
  /// name ends in _l must have an _r twin (and the muscles likewise).
  Predictive2dProblem(const ModelFile& model, std::vector<MuscleSurrogate> surrogates,
                      Predictive2dOptions options);

  std::string name() const { return "predictive2d"; }
  const OcpDescription& description() const { return description_; }
  const Predictive2dOptions& options() const { return options_; }
  const MusculoskeletalDynamics& dynamics_model() const { return dyn_; }

  int n_dof() const { return n_dof_; }
  int n_muscle() const { return n_muscle_; }
  int n_actuator() const { return static_cast<int>(actuator_dof_.size()); }
  // State and control indices: MuscleDrivenLayout's x_activation … u_excitation.
  /// The twin on the other side (itself for pelvis, trunk, …).
  int mirror_dof(int k) const { return mirror_dof_[k]; }
  int mirror_muscle(int m) const { return mirror_muscle_[m]; }
  int forward_dof() const { return forward_dof_; }
  /// The feet the model's contact spheres are under (right, left).
  const Feet& feet() const { return feet_; }
  /// The half cycle's left–right map, for the gait cycle (planar: no lateral mirror).
  BilateralSymmetry symmetry() const;
  int actuator_dof(int j) const { return actuator_dof_[j]; }
  double actuator_gain(int j) const { return actuator_gain_[j]; }
  double muscle_mass(int m) const { return muscle_mass_[m]; }

  template <class S>
  void dynamics(const S* x, const S* u, const S*, const S*, S* xdot) const;
  template <class S>
  void path(const S* x, const S* u, const S*, const S*, S* c) const;
  template <class S>
  S lagrange(const S* x, const S* u, const S*, const S*) const;
  template <class S>
  S mesh_lagrange(const S* x, const S* u, const S*, const S*) const;
  template <class S>
  S objective_factor(const S* x0, const S* xN, const S*, const S&) const {
    return S(1.0) / (xN[0] - x0[0]);  // per distance travelled
  }
  template <class S>
  void boundary(const S* x0, const S* xN, const S*, const S& T, S* c) const;
  std::vector<double> interval_data(int, double) const { return {}; }

  /// Metabolic rates of every muscle at a mesh point (post-processing and the objective).
  template <class S>
  void metabolic_rates(const S* x, const S* u, MetabolicRate<S>* rates) const;

 private:
  template <class S>
  void muscle_inputs(const S* x, const S* u, S* q, S* qd, S* qdd) const;

  Predictive2dOptions options_;
  MusculoskeletalDynamics dyn_;
  int n_dof_, n_muscle_;
  std::vector<int> mirror_dof_, mirror_muscle_, actuator_dof_;
  std::vector<double> actuator_gain_, muscle_mass_;
  int forward_dof_ = -1;
  Feet feet_;
  OcpDescription description_;
};

template <class S>
void Predictive2dProblem::muscle_inputs(const S* x, const S* u, S* q, S* qd, S* qdd) const {
  for (int k = 0; k < n_dof_; ++k) {
    q[k] = x[x_q(k)];
    qd[k] = x[x_qdot(k)];
    qdd[k] = u[u_qddot(k)];
  }
}

template <class S>
void Predictive2dProblem::dynamics(const S* x, const S* u, const S*, const S*, S* xdot) const {
  muscle_driven_dynamics(x, u, options_.actuator_time_constant, xdot);
}

template <class S>
void Predictive2dProblem::path(const S* x, const S* u, const S*, const S*, S* c) const {
  std::vector<S> q(n_dof_), qd(n_dof_), qdd(n_dof_);
  muscle_inputs(x, u, q.data(), qd.data(), qdd.data());
  S* residual = c;
  S* hill = c + n_dof_;
  dyn_.evaluate(q.data(), qd.data(), qdd.data(), x + x_activation(0), x + x_tendon_force(0),
                u + u_tendon_force_rate(0), residual, hill);
  for (int j = 0; j < n_actuator(); ++j) {
    const int k = actuator_dof_[j];
    residual[k] = residual[k] / S(actuator_gain_[j]) - x[x_actuator(j)];
  }
  S* lower = hill + n_muscle_;
  S* upper = lower + n_muscle_;
  for (int m = 0; m < n_muscle_; ++m) {
    options_.muscle_variables.activation.bounds_residuals(x[x_activation(m)], u[u_activation_rate(m)], lower[m], upper[m]);
  }
}

template <class S>
S Predictive2dProblem::lagrange(const S* x, const S* u, const S*, const S*) const {
  const Predictive2dWeights& w = options_.weights;
  S effort(0.0), actuator(0.0), acceleration(0.0), rates(0.0);
  for (int m = 0; m < n_muscle_; ++m) {
    const S& a = x[x_activation(m)];
    effort += a * a * a;
    const S da = u[u_activation_rate(m)] / S(description_.u_scale[u_activation_rate(m)]);
    const S dft = u[u_tendon_force_rate(m)] / S(description_.u_scale[u_tendon_force_rate(m)]);
    rates += da * da + dft * dft;
  }
  for (int j = 0; j < n_actuator(); ++j) actuator += u[u_excitation(j)] * u[u_excitation(j)];
  for (int k = 0; k < n_dof_; ++k) {
    const S qdd = u[u_qddot(k)] / S(description_.u_scale[u_qddot(k)]);
    acceleration += qdd * qdd;
  }
  return S(w.activation) * effort + S(w.actuator) * actuator + S(w.acceleration) * acceleration +
         S(w.controls) * rates;
}

template <class S>
void Predictive2dProblem::metabolic_rates(const S* x, const S* u, MetabolicRate<S>* rates) const {
  std::vector<S> q(n_dof_), qd(n_dof_), qdd(n_dof_), residual(n_dof_), hill(n_muscle_);
  muscle_inputs(x, u, q.data(), qd.data(), qdd.data());
  MusculoskeletalDetails<S> details;
  dyn_.evaluate(q.data(), qd.data(), qdd.data(), x + x_activation(0), x + x_tendon_force(0),
                u + u_tendon_force_rate(0), residual.data(), hill.data(), &details);
  for (int m = 0; m < n_muscle_; ++m) {
    rates[m] = muscle_energy_rate(dyn_.model().muscles[m].parameters, details.hill[m],
                                  x[x_activation(m)], muscle_mass_[m],
                                  options_.metabolics[m].slow_twitch_fraction);
  }
}

template <class S>
S Predictive2dProblem::mesh_lagrange(const S* x, const S* u, const S*, const S*) const {
  if (options_.weights.metabolic == 0.0) return S(0.0);
  std::vector<MetabolicRate<S>> rates(n_muscle_);
  metabolic_rates(x, u, rates.data());
  S total(0.0);
  for (const auto& r : rates) total += r.total;
  return S(options_.weights.metabolic) * total;
}

template <class S>
void Predictive2dProblem::boundary(const S* x0, const S* xN, const S*, const S& T, S* c) const {
  int i = 0;
  auto periodic = [&](int end_index, int start_index) {
    c[i++] = xN[end_index] / S(description_.x_scale[end_index]) - x0[start_index] / S(description_.x_scale[start_index]);
  };
  for (int k = 0; k < n_dof_; ++k) {
    if (k != forward_dof_) periodic(x_q(k), x_q(mirror_dof_[k]));
    periodic(x_qdot(k), x_qdot(mirror_dof_[k]));
  }
  for (int m = 0; m < n_muscle_; ++m) periodic(x_activation(m), x_activation(mirror_muscle_[m]));
  for (int m = 0; m < n_muscle_; ++m) periodic(x_tendon_force(m), x_tendon_force(mirror_muscle_[m]));
  for (int j = 0; j < n_actuator(); ++j) periodic(x_actuator(j), x_actuator(j));
  c[i++] = (xN[x_q(forward_dof_)] - x0[x_q(forward_dof_)]) / T - S(options_.speed);
}

}  // namespace gaitopt
