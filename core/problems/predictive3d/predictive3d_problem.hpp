#pragma once
// 3D muscle-driven predictive simulation of walking: PredSim's reference problem
// (docs/formulation.md §6) for any 3D model with the same kinds of parts. Half a gait cycle with
// left–right symmetry, a prescribed average speed, free duration; muscles with tendon-force
// states and implicit activation dynamics; ideal torque actuators where the model has
// coordinate actuators (the arms); passive coordinates (mtp) with a spring, damping and limit
// torques; a floating base whose generalized forces must vanish; foot–ground contact spheres;
// minimum distances between body origins; objective effort per distance travelled.
//
// States x = [a (n_m), F̃_T (n_m), (q_k, q̇_k) interleaved per DOF, a_act (n_act)];
// controls u = [ȧ (n_m), e_act (n_act) | dF̃_T/dt (n_m), q̈ (n_dof)], the part after "|" one
// value per collocation point (SlackControls::kPerPoint, §6.1). Everything is evaluated at the
// three collocation points of each interval (point_path_and_lagrange), in this order: the
// generalized-force balance of every DOF (unscaled, §6.11 item 6), the Hill equilibria, the
// deactivation and activation bounds on ȧ (§6.7), the squared x–z distances between body
// origins (§6.11). Boundary: the symmetry map in scaled units (§6.12), then the average speed.

#include <map>
#include <string>
#include <vector>

#include "core/dynamics/inverse_dynamics.hpp"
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

/// Box bounds of one coordinate's position, speed and acceleration (rad or m); each scale is
/// the larger magnitude of its two bounds (§6.10).
struct CoordinateLimits {
  double q_lower = 0, q_upper = 0, qdot_lower = 0, qdot_upper = 0, qddot_lower = 0, qddot_upper = 0;
};

/// A minimum (and maximum) distance between two bodies' origins in the ground's x–z plane,
/// imposed as min² ≤ Δx² + Δz² ≤ max² at every collocation point (§6.11).
struct BodyDistance {
  std::string body_a, body_b;
  double min = 0, max = 2;
};

/// The objective's weights (§6.13); each term is a mean over its group.
struct Predictive3dWeights {
  double metabolic = 500;          ///< Ė_m² [W²] per kg of body mass
  double activation = 2000;        ///< a²
  double acceleration = 50000;     ///< (q̈/s_q̈)² of the DOFs without a torque actuator
  double limit_torque = 1000;      ///< τ_lim² [N·m]², coordinates with limit torques
  double slack = 0.001;            ///< (ȧ/100)², (dF̃_T/dt/100)², (q̈/s_q̈)² of the actuated DOFs
  double actuator_excitation = 1e6;  ///< e_act²
};

/// The passive torque of a coordinate besides its limit torques: τ = −stiffness·q − damping·q̇.
struct SpringDamper {
  double stiffness = 0;  ///< N·m/rad
  double damping = 0;    ///< N·m·s/rad
};

struct Predictive3dOptions {
  double speed = 1.33;  ///< prescribed average forward speed [m/s]
  std::string forward_coordinate = "pelvis_tx";
  bool start_at_origin = true;  ///< the forward coordinate is 0 at t = 0 (PredSim: fixed)
  double duration_guess = 0.65;  ///< half gait cycle [s]
  double duration_lower = 0.1, duration_upper = 1.0;
  /// Per DOF by coordinate name: every DOF must have limits.
  std::map<std::string, CoordinateLimits> limits;
  /// Limit torques τ_lim(q) (PassiveJointTorque with damping 0) by coordinate name.
  std::map<std::string, PassiveJointTorque> limit_torques;
  /// Spring and damping by coordinate name; DOFs not listed get `default_damping`.
  std::map<std::string, SpringDamper> spring_dampers;
  double default_damping = 0.1;
  /// Coordinates whose muscle moments are left out of their force balance (PredSim's
  /// '2022paper' mtp: the toe muscles' lengths depend on mtp, their moments there are dropped).
  std::vector<std::string> muscle_moments_dropped;
  /// Coordinates that change sign in the left–right mirror (empty: derived from the model).
  std::vector<std::string> mirror_negated;
  std::vector<BodyDistance> distances;
  double activation_lower = 0.05;
  MuscleVariableScaling muscle_variables;
  /// The physical upper bound of F̃_T (its scale stays muscle_variables.tendon_force_max):
  /// PredSim's reference problem bounds the scaled variable by 5, i.e. F̃_T ≤ 25 (§6.10).
  double tendon_force_upper = 5.0;
  std::vector<MetabolicMuscle> metabolics;  ///< per muscle, model order
  Predictive3dWeights weights;
  double actuator_time_constant = 0.035;  ///< s
};

/// What one collocation point yields besides the constraints (objective terms, report).
template <class S>
struct Predictive3dPoint {
  S metabolic, activation, acceleration, limit_torque, slack, actuator_excitation;  ///< weighted
  S total() const {
    return metabolic + activation + acceleration + limit_torque + slack + actuator_excitation;
  }
  std::vector<MetabolicRate<S>> rates;  ///< per muscle
  MusculoskeletalDetails<S> details;
};

/// The reference pelvis height of a model: its first body's origin above the origin of the body
/// of the first contact sphere under the right foot, + 0.025 m, in the default pose (PredSim's
/// IG_pelvis_y, §6.10: 0.939777 m for Falisse_et_al_2022).
double reference_pelvis_height(const ModelFile& model);

class Predictive3dProblem : public MuscleDrivenLayout {
 public:
  enum class DofRole { kFloatingBase, kActuated, kMuscle };

  Predictive3dProblem(const ModelFile& model, std::vector<MuscleSurrogate> surrogates,
                      Predictive3dOptions options);
  Predictive3dProblem(const Predictive3dProblem&) = delete;  // dyn_ refers to the model

  std::string name() const { return "predictive3d"; }
  const OcpDescription& description() const { return description_; }
  const Predictive3dOptions& options() const { return options_; }
  const MusculoskeletalDynamics& dynamics_model() const { return dyn_; }
  const Feet& feet() const { return feet_; }

  int n_dof() const { return n_dof_; }
  int n_muscle() const { return n_muscle_; }
  int n_actuator() const { return static_cast<int>(actuator_dof_.size()); }
  DofRole dof_role(int k) const { return role_[k]; }
  int forward_dof() const { return forward_dof_; }
  int mirror_dof(int k) const { return symmetry_.dof_twin[k]; }
  int mirror_muscle(int m) const { return symmetry_.muscle_twin[m]; }
  int mirror_actuator(int j) const { return symmetry_.actuator_twin[j]; }
  double mirror_sign(int k) const { return symmetry_.dof_sign[k]; }
  const BilateralSymmetry& symmetry() const { return symmetry_; }
  double muscle_mass(int m) const { return muscle_mass_[m]; }
  int n_limit_torques() const { return n_limit_; }

  template <class S>
  void dynamics(const S* x, const S* u, const S*, const S*, S* xdot) const {
    muscle_driven_dynamics(x, u, options_.actuator_time_constant, xdot);
  }
  template <class S>
  void path(const S*, const S*, const S*, const S*, S*) const {}
  template <class S>
  S lagrange(const S*, const S*, const S*, const S*) const {
    return S(0.0);  // every term is point_path_and_lagrange's
  }
  template <class S>
  S point_path_and_lagrange(const S* x, const S* u, const S*, const S*, S* c) const {
    return evaluate_point(x, u, c).total();
  }
  template <class S>
  S objective_factor(const S* x0, const S* xN, const S*, const S&) const {
    return S(1.0) / (xN[0] - x0[0]);  // per distance travelled
  }
  template <class S>
  void boundary(const S* x0, const S* xN, const S*, const S& T, S* c) const;
  std::vector<double> interval_data(int, double) const { return {}; }

  /// Everything a collocation point (x, u) yields; `c` (dim n_point_path) receives its
  /// constraints when not null.
  template <class S>
  Predictive3dPoint<S> evaluate_point(const S* x, const S* u, S* c) const;

 private:
  void assign_roles(const ModelFile& model);
  void derive_symmetry(const ModelFile& model);
  void describe(const ModelFile& model);

  Predictive3dOptions options_;
  MusculoskeletalDynamics dyn_;
  Feet feet_;
  int n_dof_, n_muscle_;
  int forward_dof_ = -1;
  std::vector<DofRole> role_;
  std::vector<int> actuator_dof_, actuator_of_dof_;
  std::vector<double> actuator_gain_;
  std::vector<PassiveJointTorque> limit_;  ///< per DOF
  std::vector<bool> has_limit_, drops_muscle_moments_;
  std::vector<SpringDamper> spring_;       ///< per DOF
  std::vector<double> muscle_mass_;
  std::vector<std::pair<int, int>> distance_bodies_;
  BilateralSymmetry symmetry_;
  int n_limit_ = 0, n_unactuated_ = 0;
  double body_mass_ = 0;
  OcpDescription description_;
};

template <class S>
Predictive3dPoint<S> Predictive3dProblem::evaluate_point(const S* x, const S* u, S* c) const {
  const int nd = n_dof_, nm = n_muscle_;
  std::vector<S> q(nd), qd(nd), qdd(nd), residual(nd), hill(nm);
  for (int k = 0; k < nd; ++k) {
    q[k] = x[x_q(k)];
    qd[k] = x[x_qdot(k)];
    qdd[k] = u[u_qddot(k)];
  }
  Predictive3dPoint<S> out;
  MusculoskeletalDetails<S>& details = out.details;
  dyn_.evaluate(q.data(), qd.data(), qdd.data(), x + x_activation(0), x + x_tendon_force(0),
                u + u_tendon_force_rate(0), residual.data(), hill.data(), &details);
  auto squared = [](const S& v) { return v * v; };
  const OcpDescription& d = description_;

  // Objective terms (§6.13), each the mean over its group.
  S energy(0.0), activation(0.0), rates(0.0), tendon_rates(0.0), excitation(0.0);
  out.rates.resize(nm);
  for (int m = 0; m < nm; ++m) {
    const S& a = x[x_activation(m)];
    out.rates[m] = muscle_energy_rate(dyn_.model().muscles[m].parameters, details.hill[m], a,
                                      muscle_mass_[m], options_.metabolics[m].slow_twitch_fraction);
    energy += squared(out.rates[m].total);
    activation += squared(a);
    rates += squared(u[u_activation_rate(m)] / S(d.u_scale[u_activation_rate(m)]));
    tendon_rates += squared(u[u_tendon_force_rate(m)] / S(d.u_scale[u_tendon_force_rate(m)]));
  }
  S acceleration(0.0), actuated_acceleration(0.0), limit_torque(0.0);
  std::vector<S> limit(nd, S(0.0));
  for (int k = 0; k < nd; ++k) {
    const S scaled = u[u_qddot(k)] / S(d.u_scale[u_qddot(k)]);
    if (role_[k] == DofRole::kActuated) {
      actuated_acceleration += squared(scaled);
    } else {
      acceleration += squared(scaled);
    }
    if (has_limit_[k]) {
      limit[k] = limit_[k](q[k], S(0.0));
      limit_torque += squared(limit[k]);
    }
  }
  for (int j = 0; j < n_actuator(); ++j) excitation += squared(u[u_excitation(j)]);
  const Predictive3dWeights& w = options_.weights;
  out.metabolic = S(w.metabolic / body_mass_ / nm) * energy;
  out.activation = S(w.activation / nm) * activation;
  out.acceleration = n_unactuated_ > 0 ? S(w.acceleration / n_unactuated_) * acceleration : S(0.0);
  out.limit_torque = n_limit_ > 0 ? S(w.limit_torque / n_limit_) * limit_torque : S(0.0);
  out.slack = S(w.slack / nm) * (rates + tendon_rates);
  if (n_actuator() > 0) {
    out.slack += S(w.slack / n_actuator()) * actuated_acceleration;
    out.actuator_excitation = S(w.actuator_excitation / n_actuator()) * excitation;
  } else {
    out.actuator_excitation = S(0.0);
  }
  if (c == nullptr) return out;

  // Constraints: force balances, Hill equilibria, ȧ bounds, distances.
  for (int k = 0; k < nd; ++k) {
    S balance = residual[k];
    if (drops_muscle_moments_[k]) balance += details.muscle_torques[k];
    if (role_[k] != DofRole::kFloatingBase) {
      balance -= limit[k] - S(spring_[k].stiffness) * q[k] - S(spring_[k].damping) * qd[k];
    }
    if (role_[k] == DofRole::kActuated) {
      balance -= S(actuator_gain_[actuator_of_dof_[k]]) * x[x_actuator(actuator_of_dof_[k])];
    }
    c[k] = balance;
  }
  S* hill_out = c + nd;
  S* lower = hill_out + nm;
  S* upper = lower + nm;
  for (int m = 0; m < nm; ++m) {
    hill_out[m] = hill[m];
    options_.muscle_variables.activation.bounds_residuals(x[x_activation(m)], u[u_activation_rate(m)],
                                                          lower[m], upper[m]);
  }
  S* distance = upper + nm;
  if (!distance_bodies_.empty()) {
    const MultibodyModel& mb = dyn_.model().model;
    std::vector<S> coords(mb.coordinates.size());
    for (std::size_t i = 0; i < coords.size(); ++i) coords[i] = S(mb.coordinates[i].default_value);
    for (int k = 0; k < nd; ++k) coords[dyn_.dofs()[k]] = q[k];
    std::vector<Mat3<S>> R;
    std::vector<Vec3<S>> p;
    body_poses(mb, coords, R, p);
    for (std::size_t i = 0; i < distance_bodies_.size(); ++i) {
      const Vec3<S>& a = p[distance_bodies_[i].first];
      const Vec3<S>& b = p[distance_bodies_[i].second];
      distance[i] = squared(a.x - b.x) + squared(a.z - b.z);
    }
  }
  return out;
}

template <class S>
void Predictive3dProblem::boundary(const S* x0, const S* xN, const S*, const S& T, S* c) const {
  int i = 0;
  const OcpDescription& d = description_;
  // end = sign·start of the twin, in scaled units (twins share their scales).
  auto mirrored = [&](int end_index, int start_index, double sign) {
    c[i++] = xN[end_index] / S(d.x_scale[end_index]) - S(sign) * x0[start_index] / S(d.x_scale[start_index]);
  };
  for (int k = 0; k < n_dof_; ++k) {
    if (k != forward_dof_) mirrored(x_q(k), x_q(mirror_dof(k)), mirror_sign(k));
  }
  for (int k = 0; k < n_dof_; ++k) mirrored(x_qdot(k), x_qdot(mirror_dof(k)), mirror_sign(k));
  for (int m = 0; m < n_muscle_; ++m) mirrored(x_activation(m), x_activation(mirror_muscle(m)), 1.0);
  for (int m = 0; m < n_muscle_; ++m) mirrored(x_tendon_force(m), x_tendon_force(mirror_muscle(m)), 1.0);
  for (int j = 0; j < n_actuator(); ++j) mirrored(x_actuator(j), x_actuator(mirror_actuator(j)), 1.0);
  c[i++] = (xN[x_q(forward_dof_)] - x0[x_q(forward_dof_)]) / T - S(options_.speed);
}

}  // namespace gaitopt
