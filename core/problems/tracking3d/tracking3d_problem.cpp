#include "core/problems/tracking3d/tracking3d_problem.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"

namespace gaitopt {
namespace {

/// The model with the spheres of both feet (the right foot's as given, then their mirror
/// images) and the problem's gravity.
ModelFile with_foot_spheres(ModelFile m, const Tracking3dOptions& o) {
  m.model.gravity = o.gravity;
  return with_mirrored_foot_spheres(std::move(m), o.spheres, o.contact, "tracking3d");
}

}  // namespace

std::map<std::string, PassiveJointTorque> paper_passive_torques_3d() {
  // docs/formulation.md §3.4 (PassiveMomentsData.m): k1, k2 paired with θ_up, k3, k4 with θ_low.
  const PassiveJointTorque hip_flexion{-2.44, 5.05, 1.51, -21.88, -0.6981, 1.81};
  const PassiveJointTorque hip_adduction{-0.03, 14.94, 0.03, -14.94, -0.5, 0.5};
  const PassiveJointTorque hip_rotation{-0.03, 14.94, 0.03, -14.94, -0.92, 0.92};
  const PassiveJointTorque knee{-6.09, 33.94, 11.03, -11.33, -2.4, 0.13};
  const PassiveJointTorque ankle{-2.03, 38.11, 0.18, -12.12, -0.74, 0.52};
  const PassiveJointTorque subtalar{-60.21, 16.32, 60.21, -16.32, -0.65, 0.65};
  std::map<std::string, PassiveJointTorque> t;
  for (const char* side : {"_l", "_r"}) {
    t[std::string("hip_flexion") + side] = hip_flexion;
    t[std::string("hip_adduction") + side] = hip_adduction;
    t[std::string("hip_rotation") + side] = hip_rotation;
    t[std::string("knee_angle") + side] = knee;
    t[std::string("ankle_angle") + side] = ankle;
    t[std::string("subtalar_angle") + side] = subtalar;
  }
  t["lumbar_extension"] = {-0.35, 30.72, 0.25, -20.36, -0.5235987755982988, 0.17};
  t["lumbar_bending"] = {-0.25, 20.36, 0.25, -20.36, -0.3490658503988659, 0.3490658503988659};
  t["lumbar_rotation"] = {-0.25, 20.36, 0.25, -20.36, -0.3490658503988659, 0.3490658503988659};
  return t;
}

std::vector<FootSphere> paper_foot_spheres() {
  // docs/formulation.md §3.2 (TrackSim_3D.m, getBounds_3D.m): right foot, generic radius 0.032 m.
  return {{"s1", "calcn_r", {0.00190115788407966, -0.021859, -0.00382630379623308}, 0.032},
          {"s2", "calcn_r", {0.148386399942063, -0.021859, -0.028713422052654}, 0.032},
          {"s3", "calcn_r", {0.133001170607051, -0.021859, 0.0516362473449566}, 0.032},
          {"s4", "toes_r", {0.06, -0.0214476, -0.0187603084619177}, 0.032},
          {"s5", "calcn_r", {0.0662346661991635, -0.021859, 0.0263641606741698}, 0.032},
          {"s6", "toes_r", {0.045, -0.0214476, 0.0618569567549652}, 0.032}};
}

std::string sphere_set_text(const Tracking3dOptions& o) {
  const std::size_t n = o.spheres.size();
  if (o.sphere_set == "model") {
    return fmt::format("contact spheres: the model's own ({} per foot, from its model file)", n);
  }
  if (o.sphere_set == "paper_subject1") {
    return fmt::format("contact spheres: the seed paper's {} per foot for its subject1 "
                       "(model.contact.spheres: paper_subject1)", n);
  }
  return fmt::format("contact spheres: the {} per foot listed in the spec", n);
}

std::vector<std::string> Tracking3dProblem::dof_names(const ModelFile& model) {
  std::vector<std::string> names;
  for (int c : model.model.dofs()) names.push_back(model.model.coordinates[c].name);
  return names;
}

std::vector<bool> Tracking3dProblem::dof_rotational(const ModelFile& model) {
  std::vector<bool> r;
  for (int c : model.model.dofs()) r.push_back(model.model.coordinates[c].rotational);
  return r;
}

Tracking3dProblem::Tracking3dProblem(const ModelFile& model,
                                     std::vector<MuscleSurrogate> surrogates, TrackedTrial trial,
                                     Tracking3dOptions options)
    : options_(std::move(options)), model_(with_foot_spheres(model, options_)), feet_(feet_of(model_)),
      dyn_("tracking3d", model_, std::move(surrogates), options_.contact.paper_friction_min),
      trial_(std::move(trial)), n_dof_(dyn_.n_dof()), n_muscle_(dyn_.n_muscle()) {
  if (trial_.coordinates != dof_names(model_)) {
    throw Error("tracking3d: the trial's coordinates are not the model's degrees of freedom in "
                "model order (internal: process the trial with Tracking3dProblem::dof_names)");
  }
  assign_dof_roles();
  static_cast<MuscleDrivenLayout&>(*this) = MuscleDrivenLayout(n_muscle_, n_dof_, n_actuator());
  describe_contact_parameters();
  describe_variables_and_constraints();
}

// The joint on ground is the floating base; a DOF no muscle spans gets an ideal torque
// actuator (the arms, §3.5); every other DOF is muscle-driven. Also which DOFs have passive
// torques and which coordinates are tracked (every name the options give must be a DOF).
void Tracking3dProblem::assign_dof_roles() {
  const MultibodyModel& mb = model_.model;
  const std::vector<int>& dofs = dyn_.dofs();
  std::vector<bool> floating(n_dof_, false), spanned(n_dof_, false);
  for (const Joint& j : mb.joints) {
    if (j.parent >= 0) continue;
    for (const TransformAxis& a : j.axes) {
      if (a.function.coordinate >= 0 && dyn_.dof_of(a.function.coordinate) >= 0) {
        floating[dyn_.dof_of(a.function.coordinate)] = true;
      }
    }
  }
  for (const MuscleSurrogate& s : dyn_.surrogates()) {
    for (int c : s.coordinates) spanned[dyn_.dof_of(c)] = true;
  }
  actuator_of_dof_.assign(n_dof_, -1);
  passive_.resize(n_dof_);
  has_passive_.assign(n_dof_, false);
  tracked_.assign(n_dof_, true);
  for (int k = 0; k < n_dof_; ++k) {
    const std::string& name = mb.coordinates[dofs[k]].name;
    if (floating[k]) {
      role_.push_back(DofRole::kFloatingBase);
    } else if (!spanned[k]) {
      role_.push_back(DofRole::kActuated);
      actuator_of_dof_[k] = static_cast<int>(actuator_dof_.size());
      actuator_dof_.push_back(k);
    } else {
      role_.push_back(DofRole::kMuscle);
    }
    const auto passive = options_.passive_torques.find(name);
    if (passive != options_.passive_torques.end()) {
      passive_[k] = passive->second;
      has_passive_[k] = true;
    }
    const auto& untracked = options_.untracked_coordinates;
    tracked_[k] = std::find(untracked.begin(), untracked.end(), name) == untracked.end();
    n_tracked_q_ += tracked_[k];
    n_tracked_torque_ += role_[k] != DofRole::kFloatingBase;
  }
  const std::vector<std::string> names = dof_names(model_);
  auto is_dof = [&](const std::string& name) {
    return std::find(names.begin(), names.end(), name) != names.end();
  };
  for (const auto& [name, torque] : options_.passive_torques) {
    if (!is_dof(name)) {
      throw Error(fmt::format("tracking3d: a passive torque is given for '{}', which is not a "
                              "degree of freedom of the model", name));
    }
  }
  for (const std::string& name : options_.untracked_coordinates) {
    if (!is_dof(name)) {
      throw Error(fmt::format("tracking3d: untracked coordinate '{}' is not a degree of freedom "
                              "of the model", name));
    }
  }
}

// The static parameters: x and z of every sphere in turn, then the radii (docs/formulation.md
// §3.2 order), each scaled to [−0.5, 0.5] over its bounds; both feet share them.
void Tracking3dProblem::describe_contact_parameters() {
  OcpDescription& d = description_;
  const ContactCalibration& cal = options_.calibration;
  const int n_spheres = static_cast<int>(options_.spheres.size());
  std::vector<int> px(n_spheres, -1), pz(n_spheres, -1), pr(n_spheres, -1);
  auto add_parameter = [&](const std::string& name, double generic, double lo, double hi) {
    generic_parameters_.push_back(generic);
    d.parameter_names.push_back(name);
    d.parameter_units.push_back("m");
    d.p_bounds.lower.push_back(lo);
    d.p_bounds.upper.push_back(hi);
    // Scaled to [−0.5, 0.5] over the bounds, as the paper (p̃ = p·v + r, §3.2).
    d.p_scale.push_back(hi - lo);
    d.p_offset.push_back(0.5 * (lo + hi));
    return static_cast<int>(d.parameter_names.size()) - 1;
  };
  for (int s = 0; s < n_spheres; ++s) {
    const FootSphere& f = options_.spheres[s];
    const double dev = cal.location_deviation;
    if (cal.x) px[s] = add_parameter(f.name + "_x", f.location.x, f.location.x - dev, f.location.x + dev);
    if (cal.z) pz[s] = add_parameter(f.name + "_z", f.location.z, f.location.z - dev, f.location.z + dev);
  }
  for (int s = 0; s < n_spheres && cal.radius; ++s) {
    pr[s] = add_parameter(options_.spheres[s].name + "_radius", options_.spheres[s].radius, cal.radius_lower,
                          cal.radius_upper);
  }
  for (int side = 0; side < 2; ++side) {
    for (int s = 0; s < n_spheres; ++s) {
      sphere_side_.push_back(side);
      sphere_source_.push_back(s);
      param_x_.push_back(px[s]);
      param_z_.push_back(pz[s]);
      param_radius_.push_back(pr[s]);
    }
  }
  d.n_parameters = static_cast<int>(d.parameter_names.size());
}

// States, controls and path constraints: the muscles' (MuscleDrivenLayout), each DOF's q, q̇
// and q̈ with the trial's bounds and scales, the arm actuators'; the DOF balances and the muscle
// rows of the path.
void Tracking3dProblem::describe_variables_and_constraints() {
  const MultibodyModel& mb = model_.model;
  const std::vector<int>& dofs = dyn_.dofs();
  OcpDescription& d = description_;
  d.n_path = n_dof_ + 3 * n_muscle_;
  d.n_boundary = 0;
  d.n_data = 2 * n_dof_ + 12;
  d.duration = trial_.window_end - trial_.window_start;
  d.free_final_time = false;
  d.continuity_in_scaled_units = true;

  describe_muscles(d, model_.muscles, options_.muscle_variables);
  const auto set_x = &MuscleDrivenLayout::set_state;
  const auto set_u = &MuscleDrivenLayout::set_control;
  for (int k = 0; k < n_dof_; ++k) {
    const Coordinate& c = mb.coordinates[dofs[k]];
    const TrackedCoordinateBounds& b = trial_.bounds[k];
    const std::string unit = c.rotational ? "rad" : "m";
    set_x(d, x_q(k), b.q_lower, b.q_upper, b.q_scale, c.name, unit);
    set_x(d, x_qdot(k), b.qdot_lower, b.qdot_upper, b.qdot_scale, c.name + "_speed", unit + "/s");
    set_u(d, u_qddot(k), b.qddot_lower, b.qddot_upper, b.qddot_scale, c.name + "_acceleration",
          unit + "/s^2");
  }
  for (int j = 0; j < n_actuator(); ++j) {
    const std::string& name = mb.coordinates[dofs[actuator_dof_[j]]].name;
    set_x(d, x_actuator(j), -1, 1, 1, "a_" + name + "_actuator", "-");
    set_u(d, u_excitation(j), -1, 1, 1, "e_" + name + "_actuator", "-");
  }
  name_path_constraints(d, dof_names(model_), model_.muscles);
  d.path_bounds.lower.assign(d.n_path, 0.0);
  d.path_bounds.upper.assign(d.n_path, 0.0);
  set_activation_rate_bounds(d, n_dof_ + n_muscle_, options_.muscle_variables.activation);
}

std::vector<double> Tracking3dProblem::interval_data(int k, double) const {
  GAITOPT_ASSERT(k >= 0 && k < static_cast<int>(trial_.time.size()),
                 "interval {} has no tracking sample ({} samples)", k, trial_.time.size());
  std::vector<double> data(description_.n_data);
  for (int i = 0; i < n_dof_; ++i) {
    data[data_q(i)] = trial_.q[k][i];
    data[data_force(i)] = trial_.generalized_force[k][i];
  }
  for (int i = 0; i < 6; ++i) {
    data[data_grf(i)] = trial_.grf[k][i];
    data[data_grm(i)] = trial_.grm[k][i];
  }
  return data;
}

}  // namespace gaitopt
