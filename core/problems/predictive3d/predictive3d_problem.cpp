#include "core/problems/predictive3d/predictive3d_problem.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"

namespace gaitopt {
namespace {

constexpr double kInf = 1e20;  // beyond IPOPT's nlp_upper_bound_inf: no bound

bool listed(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

/// Whether mirroring the model through its sagittal (x–y) plane changes the sign of a
/// coordinate without a side: rotations about an axis in that plane and translations out of
/// it do (a 3D pelvis's list and rotation, its lateral position, the trunk's bending and
/// rotation); rotations about z and translations in the plane do not. `axis` is the unit axis
/// the coordinate moves along in its joint's frame.
bool mirror_flips(const Vec3<double>& axis, bool rotational) {
  const double along_z = std::abs(axis.z);
  return rotational ? along_z < 0.5 : along_z > 0.5;
}

}  // namespace

double reference_pelvis_height(const ModelFile& model) {
  const MultibodyModel& mb = model.model;
  std::vector<double> c(mb.coordinates.size());
  for (std::size_t i = 0; i < c.size(); ++i) c[i] = mb.coordinates[i].default_value;
  std::vector<Mat3<double>> R;
  std::vector<Vec3<double>> p;
  body_poses(mb, c, R, p);
  const Feet feet = feet_of(model);
  for (std::size_t i = 0; i < model.contacts.size(); ++i) {
    if (feet.foot_of_sphere[i] == 0 && !mb.joints.empty()) {
      return p[mb.joints.front().child].y - p[model.contacts[i].body].y + 0.025;
    }
  }
  throw Error(fmt::format("predictive3d: model '{}' has no contact sphere under a right foot (a "
                          "body named …_r), so no reference pelvis height", mb.name));
}

Predictive3dProblem::Predictive3dProblem(const ModelFile& model,
                                         std::vector<MuscleSurrogate> surrogates,
                                         Predictive3dOptions options)
    : options_(std::move(options)),
      dyn_("predictive3d", model, std::move(surrogates)),
      n_dof_(dyn_.n_dof()), n_muscle_(dyn_.n_muscle()) {
  feet_ = feet_of(model);
  body_mass_ = model.model.total_mass();
  assign_roles(model);
  derive_symmetry(model);
  if (static_cast<int>(options_.metabolics.size()) != n_muscle_) {
    throw Error(fmt::format("predictive3d: metabolic data for {} muscles, the model has {}",
                            options_.metabolics.size(), n_muscle_));
  }
  for (int m = 0; m < n_muscle_; ++m) {
    const MuscleParameters& p = model.muscles[m].parameters;
    muscle_mass_.push_back(gaitopt::muscle_mass(p.max_isometric_force, p.optimal_fiber_length,
                                                options_.metabolics[m].specific_tension_mpa));
  }
  for (const BodyDistance& b : options_.distances) {
    const int a = model.model.body_index(b.body_a), c = model.model.body_index(b.body_b);
    if (a < 0 || c < 0) {
      throw Error(fmt::format("predictive3d: distance constraint between '{}' and '{}': the model "
                              "has no body '{}'", b.body_a, b.body_b, a < 0 ? b.body_a : b.body_b));
    }
    distance_bodies_.emplace_back(a, c);
  }
  static_cast<MuscleDrivenLayout&>(*this) =
      MuscleDrivenLayout(n_muscle_, n_dof_, n_actuator(), SlackControls::kPerPoint);
  describe(model);
}

void Predictive3dProblem::assign_roles(const ModelFile& model) {
  const auto& coords = model.model.coordinates;
  const std::vector<int>& dofs = dyn_.dofs();
  const std::vector<bool> base = model.model.floating_base_coordinates();
  role_.assign(n_dof_, DofRole::kMuscle);
  actuator_of_dof_.assign(n_dof_, -1);
  for (int k = 0; k < n_dof_; ++k) {
    if (base[dofs[k]]) role_[k] = DofRole::kFloatingBase;
    if (coords[dofs[k]].name == options_.forward_coordinate) forward_dof_ = k;
  }
  if (forward_dof_ < 0) {
    throw Error(fmt::format("predictive3d: the model has no unlocked coordinate '{}' (the forward "
                            "position whose rate is the walking speed)", options_.forward_coordinate));
  }
  for (const CoordinateActuatorSpec& act : model.actuators) {
    const int k = dyn_.dof_of(act.coordinate);
    if (k < 0) throw Error(fmt::format("predictive3d: actuator '{}' acts on a locked coordinate", act.name));
    if (role_[k] != DofRole::kMuscle || actuator_of_dof_[k] >= 0) {
      throw Error(fmt::format("predictive3d: actuator '{}' acts on '{}', which is {}", act.name,
                              coords[dofs[k]].name,
                              role_[k] == DofRole::kFloatingBase ? "part of the floating base"
                                                                 : "actuated twice"));
    }
    role_[k] = DofRole::kActuated;
    actuator_of_dof_[k] = static_cast<int>(actuator_dof_.size());
    actuator_dof_.push_back(k);
    // Torque = optimal force · activation, activation in the control range (§6.7: 150·a).
    actuator_gain_.push_back(act.optimal_force * std::max(std::abs(act.min_control), std::abs(act.max_control)));
  }
  limit_.assign(n_dof_, PassiveJointTorque{});
  has_limit_.assign(n_dof_, false);
  drops_muscle_moments_.assign(n_dof_, false);
  spring_.assign(n_dof_, SpringDamper{0, options_.default_damping});
  auto dof_named = [&](const std::string& name, const char* what) {
    for (int k = 0; k < n_dof_; ++k) {
      if (coords[dofs[k]].name == name) return k;
    }
    throw Error(fmt::format("predictive3d: {} for '{}', which is no unlocked coordinate of the model",
                            what, name));
  };
  for (const auto& [name, torque] : options_.limit_torques) {
    const int k = dof_named(name, "limit torques");
    limit_[k] = torque;
    limit_[k].damping = 0;  // damping is the spring-damper's
    has_limit_[k] = true;
    ++n_limit_;
  }
  for (const auto& [name, s] : options_.spring_dampers) spring_[dof_named(name, "spring and damping")] = s;
  for (const std::string& name : options_.muscle_moments_dropped) {
    drops_muscle_moments_[dof_named(name, "dropped muscle moments")] = true;
  }
  for (int k = 0; k < n_dof_; ++k) {
    if (role_[k] == DofRole::kFloatingBase) {
      has_limit_[k] = false;
      spring_[k] = SpringDamper{};
    }
    if (role_[k] != DofRole::kActuated) ++n_unactuated_;
  }
}

void Predictive3dProblem::derive_symmetry(const ModelFile& model) {
  const auto& coords = model.model.coordinates;
  const std::vector<int>& dofs = dyn_.dofs();
  std::vector<std::string> dof_names, muscle_names, actuator_names;
  for (int c : dofs) dof_names.push_back(coords[c].name);
  for (const Muscle& m : model.muscles) muscle_names.push_back(m.name);
  for (const CoordinateActuatorSpec& a : model.actuators) actuator_names.push_back(a.name);
  symmetry_.dof_twin = twin_indices(dof_names, "coordinate", "predictive3d");
  symmetry_.muscle_twin = twin_indices(muscle_names, "muscle", "predictive3d");
  symmetry_.actuator_twin = twin_indices(actuator_names, "actuator", "predictive3d");
  for (int f = 0; f < feet_.size(); ++f) symmetry_.foot_twin.push_back(feet_.twin(f));
  symmetry_.forward_dof = forward_dof_;
  symmetry_.sagittal_mirror = true;
  symmetry_.dof_sign.assign(n_dof_, 1.0);
  for (const std::string& name : options_.mirror_negated) {
    const auto it = std::find(dof_names.begin(), dof_names.end(), name);
    if (it == dof_names.end()) {
      throw Error(fmt::format("predictive3d: mirror_negated names '{}', which is no unlocked "
                              "coordinate of the model", name));
    }
  }
  for (int k = 0; k < n_dof_; ++k) {
    if (symmetry_.dof_twin[k] != k) continue;  // a side's coordinate maps onto its twin
    if (!options_.mirror_negated.empty()) {
      if (listed(options_.mirror_negated, dof_names[k])) symmetry_.dof_sign[k] = -1.0;
      continue;
    }
    // Derived: the axis the coordinate moves along in its joint.
    for (const Joint& j : model.model.joints) {
      for (int a = 0; a < 6; ++a) {
        if (j.axes[a].function.coordinate == dofs[k] && mirror_flips(j.axes[a].axis, a < 3)) {
          symmetry_.dof_sign[k] = -1.0;
        }
      }
    }
  }
}

void Predictive3dProblem::describe(const ModelFile& model) {
  const auto& coords = model.model.coordinates;
  const std::vector<int>& dofs = dyn_.dofs();
  OcpDescription& d = description_;
  d.n_path = 0;
  d.n_point_path = n_dof_ + 3 * n_muscle_ + static_cast<int>(distance_bodies_.size());
  d.n_boundary = (2 * n_dof_ - 1) + 2 * n_muscle_ + n_actuator() + 1;
  d.duration = options_.duration_guess;
  d.free_final_time = true;
  d.final_time_lower = options_.duration_lower;
  d.final_time_upper = options_.duration_upper;
  d.final_time_scale = 1.0;
  d.continuity_in_scaled_units = true;
  d.objective_endpoint_states = {x_q(forward_dof_)};

  describe_muscles(d, model.muscles, options_.muscle_variables);
  const auto set_x = &MuscleDrivenLayout::set_state;
  const auto set_u = &MuscleDrivenLayout::set_control;
  for (int m = 0; m < n_muscle_; ++m) {
    d.x_bounds.lower[x_activation(m)] = options_.activation_lower;
    d.x_bounds.upper[x_tendon_force(m)] = options_.tendon_force_upper;
  }
  auto scale_of = [](double lo, double hi) { return std::max({std::abs(lo), std::abs(hi), 1e-12}); };
  std::vector<std::string> dof_names;
  for (int k = 0; k < n_dof_; ++k) {
    const Coordinate& c = coords[dofs[k]];
    dof_names.push_back(c.name);
    const auto it = options_.limits.find(c.name);
    if (it == options_.limits.end()) {
      throw Error(fmt::format("predictive3d: no bounds for coordinate '{}' (ocp.coordinate_bounds "
                              "must list every unlocked coordinate)", c.name));
    }
    const CoordinateLimits& b = it->second;
    const std::string unit = c.rotational ? "rad" : "m";
    set_x(d, x_q(k), b.q_lower, b.q_upper, scale_of(b.q_lower, b.q_upper), c.name, unit);
    set_x(d, x_qdot(k), b.qdot_lower, b.qdot_upper, scale_of(b.qdot_lower, b.qdot_upper),
          c.name + "_speed", unit + "/s");
    set_u(d, u_qddot(k), b.qddot_lower, b.qddot_upper, scale_of(b.qddot_lower, b.qddot_upper),
          c.name + "_acceleration", unit + "/s^2");
  }
  for (int j = 0; j < n_actuator(); ++j) {
    const std::string& name = model.actuators[j].name;
    set_x(d, x_actuator(j), -1, 1, 1, "a_" + name, "-");
    set_u(d, u_excitation(j), -1, 1, 1, "e_" + name, "-");
  }
  d.x0_bounds = d.x_bounds;
  if (options_.start_at_origin) {
    d.x0_bounds.lower[x_q(forward_dof_)] = d.x0_bounds.upper[x_q(forward_dof_)] = 0.0;
  }

  // Collocation-point constraints: balances and Hill equilibria = 0, the ȧ bounds, distances.
  d.point_path_bounds.lower.assign(d.n_point_path, 0.0);
  d.point_path_bounds.upper.assign(d.n_point_path, 0.0);
  const ActivationDynamics& act = options_.muscle_variables.activation;
  for (int m = 0; m < n_muscle_; ++m) {
    d.point_path_bounds.upper[n_dof_ + n_muscle_ + m] = kInf;
    d.point_path_bounds.lower[n_dof_ + 2 * n_muscle_ + m] = -kInf;
    d.point_path_bounds.upper[n_dof_ + 2 * n_muscle_ + m] = 1 / act.activation_time;
  }
  for (std::size_t i = 0; i < options_.distances.size(); ++i) {
    const BodyDistance& b = options_.distances[i];
    d.point_path_bounds.lower[n_dof_ + 3 * n_muscle_ + i] = b.min * b.min;
    d.point_path_bounds.upper[n_dof_ + 3 * n_muscle_ + i] = b.max * b.max;
  }
  for (const std::string& dof : dof_names) d.point_path_names.push_back("force_balance " + dof);
  for (const Muscle& m : model.muscles) d.point_path_names.push_back("hill_equilibrium " + m.name);
  for (const Muscle& m : model.muscles) d.point_path_names.push_back("deactivation_rate_bound " + m.name);
  for (const Muscle& m : model.muscles) d.point_path_names.push_back("activation_rate_bound " + m.name);
  for (const BodyDistance& b : options_.distances) {
    d.point_path_names.push_back("distance " + b.body_a + "–" + b.body_b);
  }

  for (int k = 0; k < n_dof_; ++k) {
    if (k != forward_dof_) d.boundary_names.push_back("symmetry " + dof_names[k]);
  }
  for (int k = 0; k < n_dof_; ++k) d.boundary_names.push_back("symmetry " + dof_names[k] + "_speed");
  for (const Muscle& m : model.muscles) d.boundary_names.push_back("symmetry a_" + m.name);
  for (const Muscle& m : model.muscles) d.boundary_names.push_back("symmetry Ft_" + m.name);
  for (const CoordinateActuatorSpec& a : model.actuators) d.boundary_names.push_back("symmetry a_" + a.name);
  d.boundary_names.push_back("average speed");
  d.boundary_bounds.lower.assign(d.n_boundary, 0.0);
  d.boundary_bounds.upper.assign(d.n_boundary, 0.0);
}

}  // namespace gaitopt
