#pragma once
// 3D muscle-driven tracking simulation of walking with calibration of the foot-contact model:
// the seed paper's third example (docs/formulation.md §3). Over a fixed window of a measured trial,
// the model follows the measured joint angles, joint torques and ground reactions with the
// least muscle effort; the positions (x, z) and radii of the foot's contact spheres can be
// static parameters that the optimizer calibrates.
//
// States x = [a (n_m), F̃_T (n_m), (q_k, q̇_k) interleaved per DOF, a_act (n_act)];
// controls u = [ȧ (n_m), dF̃_T/dt (n_m), q̈ (n_dof), e_act (n_act)], piecewise constant;
// parameters p = the free contact-sphere coordinates (x and z of every right-foot sphere in
// turn) then radii, shared by both feet through the z mirror.
// Path constraints at the mesh point that starts each interval, one per DOF in DOF order —
//   floating base:  (τ̂_k − τ_k)/s_T = 0 (the measured inverse dynamics, not zero: §3.8),
//   actuated DOF:   τ_k/F_opt − a_act = 0 (ideal torque actuators of the arms, §3.5),
//   muscle DOF:     τ_k − Σ_m r_mk F_T,m − T_passive,k = 0 (§3.3, §3.4) —
// then the Hill equilibria and the two activation-rate inequalities per muscle. No boundary
// constraints. Objective §3.9: per interval h·[w_q mean((q − q̂)/s_q)² + w_GRF mean(ΔGRF/s)² +
// w_GRM mean(ΔGRM/s)² + w_T mean((τ − τ̂)/s_T)² + w_u (mean ũ_q̈² + mean ũ_ȧ² + mean ũ_dF̃²)] at
// the mesh point plus Σ_j B_j h w_a mean(a_j²) at the collocation points.

#include <map>
#include <string>
#include <vector>

#include "core/io/model_file.hpp"
#include "core/muscle/degroote2016.hpp"
#include "core/ocp/ocp.hpp"
#include "core/problems/musculoskeletal/feet.hpp"
#include "core/problems/musculoskeletal/muscle_driven_layout.hpp"
#include "core/problems/musculoskeletal/musculoskeletal_dynamics.hpp"
#include "core/problems/tracking3d/tracked_trial.hpp"

namespace gaitopt {

struct Tracking3dWeights {
  double coordinates = 10.0;   ///< w_q: tracked joint angles and pelvis positions
  double grf = 1.0;            ///< w_GRF: ground reaction forces
  double grm = 1.0;            ///< w_GRM: ground reaction moments about the ground origin
  double torques = 10.0;       ///< w_T: generalized forces of every DOF but the floating base
  double activations = 1.0;    ///< w_a: muscle activations squared
  double controls = 0.001;     ///< w_u: scaled q̈, ȧ and dF̃_T/dt squared
};

/// Which sphere coordinates are calibrated (static parameters) and within which bounds.
struct ContactCalibration {
  bool x = true, z = true, radius = true;
  double location_deviation = 0.025;  ///< x, z within the generic value ± this [m]
  double radius_lower = 0.016, radius_upper = 0.048;  ///< [m]
  bool any() const { return x || z || radius; }
};

struct Tracking3dOptions {
  std::vector<FootSphere> spheres;
  /// Where the spheres come from, for the report: "model" (the model file's own), a named set
  /// ("paper_subject1") or "spec" (listed in the spec).
  std::string sphere_set = "spec";
  SmoothContactParameters contact;  ///< force-law constants of every sphere
  ContactCalibration calibration;
  Tracking3dWeights weights;
  Vec3<double> gravity{0, -9.81, 0};  ///< the seed paper's (docs/formulation.md §0.2)
  /// Passive joint torques by coordinate name (§3.4); coordinates not listed have none.
  std::map<std::string, PassiveJointTorque> passive_torques;
  bool paper_passive_torques = false;  ///< the seed paper's, by name (the spec gave none)
  /// Coordinates not tracked in the cost (the paper: pelvis_ty).
  std::vector<std::string> untracked_coordinates{"pelvis_ty"};
  double actuator_optimal_force = 150.0;   ///< N·m per unit activation (§3.5)
  double actuator_time_constant = 0.035;   ///< s
  double torque_scale = 150.0;             ///< s_T of the torque terms and pelvis constraints
  MuscleVariableScaling muscle_variables;  ///< F̃_T, ȧ, dF̃_T/dt bounds and scales
};

/// The seed paper's passive joint torques of the 3D model (docs/formulation.md §3.4) for its hips,
/// knees, ankles, subtalar joints (both sides) and lumbar joint.
std::map<std::string, PassiveJointTorque> paper_passive_torques_3d();

/// The seed paper's six right-foot spheres with their generic locations and radii (§3.2).
std::vector<FootSphere> paper_foot_spheres();

/// Which contact spheres ran, in words: "the model's own (…)", "the seed paper's …" or "as
/// listed in the spec".
std::string sphere_set_text(const Tracking3dOptions& options);

/// What a mesh point produces besides the constraints (for the objective and the report).
template <class S>
struct TrackingMeshOutputs {
  std::vector<S> generalized_forces;  ///< τ per DOF (inverse dynamics with contact)
  S grf[6], grm[6];  ///< right x y z, left x y z (sum_foot_loads); moments about the origin
  std::vector<ContactForce<S>> contacts;  ///< per model contact sphere
  std::vector<S> muscle_torques, passive_torques;  ///< per DOF
  std::vector<HillState<S>> hill;
};

class Tracking3dProblem : public MuscleDrivenLayout {
 public:
  enum class DofRole { kFloatingBase, kActuated, kMuscle };

  /// `model` without contact spheres (they come from options.spheres); `trial.coordinates`
  /// must be the model's DOFs in order (see dof_names).
  Tracking3dProblem(const ModelFile& model, std::vector<MuscleSurrogate> surrogates,
                    TrackedTrial trial, Tracking3dOptions options);
  Tracking3dProblem(const Tracking3dProblem&) = delete;  // dyn_ refers to model_

  /// Names and rotational flags of a model's DOFs, the order trial data must follow.
  static std::vector<std::string> dof_names(const ModelFile& model);
  static std::vector<bool> dof_rotational(const ModelFile& model);

  std::string name() const { return "tracking3d"; }
  const OcpDescription& description() const { return description_; }
  const Tracking3dOptions& options() const { return options_; }
  const MusculoskeletalDynamics& dynamics_model() const { return dyn_; }
  const TrackedTrial& trial() const { return trial_; }
  /// The model with both feet's contact spheres, as solved (contact spheres s1_r … s6_l).
  const ModelFile& model() const { return model_; }
  /// The right foot then the left, and the spheres under each.
  const Feet& feet() const { return feet_; }

  int n_dof() const { return n_dof_; }
  int n_muscle() const { return n_muscle_; }
  int n_actuator() const { return static_cast<int>(actuator_dof_.size()); }
  DofRole dof_role(int k) const { return role_[k]; }
  int actuator_dof(int j) const { return actuator_dof_[j]; }
  bool tracked(int k) const { return tracked_[k]; }
  /// Model contact sphere i is on the right foot (else the left).
  bool sphere_is_right(int i) const { return sphere_side_[i] == 0; }
  /// The right-foot sphere (options.spheres index) that model contact sphere i mirrors.
  int sphere_source(int i) const { return sphere_source_[i]; }
  /// The parameters' generic values (the spheres as given), physical units.
  const std::vector<double>& generic_parameters() const { return generic_parameters_; }

  // State and control indices: MuscleDrivenLayout's x_activation … u_excitation.

  /// Centre and radius of every model contact sphere for physical parameters p.
  template <class S>
  std::vector<SphereGeometry<S>> sphere_geometry(const S* p) const;

  /// Everything the mesh point (x, u, p) produces; `path` (dim n_path) receives the path
  /// constraints when not null, with `data` the interval's tracked values.
  template <class S>
  TrackingMeshOutputs<S> evaluate_mesh(const S* x, const S* u, const S* p, const S* data,
                                       S* path) const;

  template <class S>
  void dynamics(const S* x, const S* u, const S*, const S*, S* xdot) const;
  template <class S>
  S lagrange(const S* x, const S*, const S*, const S*) const;
  template <class S>
  S path_and_mesh_lagrange(const S* x, const S* u, const S* p, const S* data, S* c) const;
  template <class S>
  void path(const S* x, const S* u, const S* p, const S* data, S* c) const {
    path_and_mesh_lagrange(x, u, p, data, c);
  }
  template <class S>
  void boundary(const S*, const S*, const S*, const S&, S*) const {}
  /// Sample k of the trial: [q̂ (n_dof), τ̂ (n_dof), GRF̂ (6), GRM̂ (6)].
  std::vector<double> interval_data(int k, double) const;

  /// Offsets into interval_data.
  int data_q(int k) const { return k; }
  int data_force(int k) const { return n_dof_ + k; }
  int data_grf(int i) const { return 2 * n_dof_ + i; }
  int data_grm(int i) const { return 2 * n_dof_ + 6 + i; }

 private:
  void assign_dof_roles();
  void describe_contact_parameters();
  void describe_variables_and_constraints();

  Tracking3dOptions options_;
  ModelFile model_;
  Feet feet_;
  MusculoskeletalDynamics dyn_;
  TrackedTrial trial_;
  int n_dof_, n_muscle_;
  std::vector<DofRole> role_;
  std::vector<int> actuator_dof_, actuator_of_dof_;
  std::vector<bool> tracked_;
  std::vector<PassiveJointTorque> passive_;  ///< per DOF (zero torque when none)
  std::vector<bool> has_passive_;
  int n_tracked_q_ = 0, n_tracked_torque_ = 0;
  // Model contact sphere i: side (0 right, 1 left), the FootSphere it comes from, and the
  // parameter index of its x, z and radius (−1 = fixed).
  std::vector<int> sphere_side_, sphere_source_, param_x_, param_z_, param_radius_;
  std::vector<double> generic_parameters_;
  OcpDescription description_;
};

template <class S>
std::vector<SphereGeometry<S>> Tracking3dProblem::sphere_geometry(const S* p) const {
  std::vector<SphereGeometry<S>> g;
  g.reserve(model_.contacts.size());
  for (std::size_t i = 0; i < model_.contacts.size(); ++i) {
    const ContactSphere& c = model_.contacts[i];
    const double mirror = sphere_side_[i] == 0 ? 1.0 : -1.0;
    SphereGeometry<S> s{{S(c.center.x), S(c.center.y), S(c.center.z)}, S(c.radius)};
    if (param_x_[i] >= 0) s.center.x = p[param_x_[i]];
    if (param_z_[i] >= 0) s.center.z = S(mirror) * p[param_z_[i]];
    if (param_radius_[i] >= 0) s.radius = p[param_radius_[i]];
    g.push_back(s);
  }
  return g;
}

template <class S>
TrackingMeshOutputs<S> Tracking3dProblem::evaluate_mesh(const S* x, const S* u, const S* p,
                                                        const S* data, S* c) const {
  std::vector<S> q(n_dof_), qd(n_dof_), qdd(n_dof_), residual(n_dof_), hill(n_muscle_);
  for (int k = 0; k < n_dof_; ++k) {
    q[k] = x[x_q(k)];
    qd[k] = x[x_qdot(k)];
    qdd[k] = u[u_qddot(k)];
  }
  const std::vector<SphereGeometry<S>> spheres = sphere_geometry(p);
  MusculoskeletalDetails<S> details;
  dyn_.evaluate(q.data(), qd.data(), qdd.data(), x + x_activation(0), x + x_tendon_force(0),
                u + u_tendon_force_rate(0), residual.data(), hill.data(), &details,
                spheres.data());
  TrackingMeshOutputs<S> out;
  out.generalized_forces = std::move(details.generalized_forces);
  out.muscle_torques = std::move(details.muscle_torques);
  out.contacts = std::move(details.contacts);
  out.hill = std::move(details.hill);
  for (int i = 0; i < 6; ++i) out.grf[i] = out.grm[i] = S(0.0);  // also without spheres
  sum_foot_loads(feet_, out.contacts, out.grf, out.grm);
  out.passive_torques.assign(n_dof_, S(0.0));
  for (int k = 0; k < n_dof_; ++k) {
    if (has_passive_[k]) out.passive_torques[k] = passive_[k](q[k], qd[k]);
  }
  if (c == nullptr) return out;
  const S s_T(options_.torque_scale);
  for (int k = 0; k < n_dof_; ++k) {
    switch (role_[k]) {
      case DofRole::kFloatingBase:
        c[k] = (data[data_force(k)] - out.generalized_forces[k]) / s_T;
        break;
      case DofRole::kActuated:
        c[k] = out.generalized_forces[k] / S(options_.actuator_optimal_force) -
               x[x_actuator(actuator_of_dof_[k])];
        break;
      case DofRole::kMuscle:
        c[k] = residual[k] - out.passive_torques[k];
        break;
    }
  }
  S* hill_out = c + n_dof_;
  S* lower = hill_out + n_muscle_;
  S* upper = lower + n_muscle_;
  for (int m = 0; m < n_muscle_; ++m) {
    hill_out[m] = hill[m];
    options_.muscle_variables.activation.bounds_residuals(x[x_activation(m)], u[u_activation_rate(m)], lower[m], upper[m]);
  }
  return out;
}

template <class S>
void Tracking3dProblem::dynamics(const S* x, const S* u, const S*, const S*, S* xdot) const {
  muscle_driven_dynamics(x, u, options_.actuator_time_constant, xdot);
}

template <class S>
S Tracking3dProblem::lagrange(const S* x, const S*, const S*, const S*) const {
  S sum(0.0);
  for (int m = 0; m < n_muscle_; ++m) sum += x[x_activation(m)] * x[x_activation(m)];
  return S(options_.weights.activations / n_muscle_) * sum;
}

template <class S>
S Tracking3dProblem::path_and_mesh_lagrange(const S* x, const S* u, const S* p, const S* data,
                                            S* c) const {
  const TrackingMeshOutputs<S> out = evaluate_mesh(x, u, p, data, c);
  const Tracking3dWeights& w = options_.weights;
  auto squared = [](const S& v) { return v * v; };
  S coordinates(0.0), torques(0.0), grf(0.0), grm(0.0);
  for (int k = 0; k < n_dof_; ++k) {
    if (tracked_[k]) {
      coordinates += squared((x[x_q(k)] - data[data_q(k)]) / S(description_.x_scale[x_q(k)]));
    }
    if (role_[k] != DofRole::kFloatingBase) {
      torques += squared((out.generalized_forces[k] - data[data_force(k)]) / S(options_.torque_scale));
    }
  }
  for (int i = 0; i < 6; ++i) {
    grf += squared((out.grf[i] - data[data_grf(i)]) / S(trial_.grf_scale[i]));
    grm += squared((out.grm[i] - data[data_grm(i)]) / S(trial_.grm_scale[i]));
  }
  S qdd(0.0), da(0.0), dft(0.0);
  for (int k = 0; k < n_dof_; ++k) qdd += squared(u[u_qddot(k)] / S(description_.u_scale[u_qddot(k)]));
  for (int m = 0; m < n_muscle_; ++m) {
    da += squared(u[u_activation_rate(m)] / S(description_.u_scale[u_activation_rate(m)]));
    dft += squared(u[u_tendon_force_rate(m)] / S(description_.u_scale[u_tendon_force_rate(m)]));
  }
  S cost = S(w.grf / 6.0) * grf + S(w.grm / 6.0) * grm +
           S(w.controls / n_dof_) * qdd + S(w.controls / n_muscle_) * (da + dft);
  if (n_tracked_q_ > 0) cost += S(w.coordinates / n_tracked_q_) * coordinates;
  if (n_tracked_torque_ > 0) cost += S(w.torques / n_tracked_torque_) * torques;
  return cost;
}

}  // namespace gaitopt
