#include "core/problems/predictive2d/predictive2d_problem.hpp"

#include <cmath>

#include "core/common/error.hpp"

namespace gaitopt {
namespace {

constexpr double kDeg = M_PI / 180.0;

bool starts_with(const std::string& s, const std::string& head) { return s.rfind(head, 0) == 0; }

}  // namespace

CoordinateBounds paper_coordinate_bounds_2d(const std::string& name) {
  // docs/formulation.md §2.9 (getBounds_2D.m): bounds, scales = the bound magnitudes.
  auto rotation = [](double lo_deg, double hi_deg, double scale_deg, double qdot, double qddot) {
    return CoordinateBounds{lo_deg * kDeg, hi_deg * kDeg, scale_deg * kDeg, -qdot, qdot, qdot, qddot};
  };
  if (name == "pelvis_tilt") return rotation(-30, 30, 30, 5, 50);
  if (name == "pelvis_tx") return {0, 2, 2, 0, 2, 2, 30};
  if (name == "pelvis_ty") return {0.75, 1.1, 1.1, -2, 2, 2, 30};
  if (starts_with(name, "hip_flexion")) return rotation(-70, 70, 70, 10, 150);
  if (starts_with(name, "knee_angle")) return rotation(-120, 10, 120, 20, 250);
  if (starts_with(name, "ankle_angle")) return rotation(-45, 45, 45, 10, 250);
  if (starts_with(name, "lumbar")) return rotation(-30, 30, 30, 5, 50);
  throw Error(fmt::format(
      "predictive2d: no bounds for coordinate '{}'; the 2D problem knows pelvis_tilt, pelvis_tx, "
      "pelvis_ty, hip_flexion_*, knee_angle_*, ankle_angle_*, lumbar* (docs/formulation.md §2.9)",
      name));
}

Predictive2dProblem::Predictive2dProblem(const ModelFile& model,
                                         std::vector<MuscleSurrogate> surrogates,
                                         Predictive2dOptions options)
    : options_(std::move(options)),
      dyn_("predictive2d", model, std::move(surrogates), options_.paper_friction_min),
      n_dof_(dyn_.n_dof()), n_muscle_(dyn_.n_muscle()) {
  const auto& coords = model.model.coordinates;
  const std::vector<int>& dofs = dyn_.dofs();
  std::vector<std::string> dof_names, muscle_names;
  for (int c : dofs) dof_names.push_back(coords[c].name);
  for (const Muscle& m : model.muscles) muscle_names.push_back(m.name);
  mirror_dof_ = twin_indices(dof_names, "coordinate", "predictive2d");
  mirror_muscle_ = twin_indices(muscle_names, "muscle", "predictive2d");
  feet_ = feet_of(model);
  for (int k = 0; k < n_dof_; ++k) {
    if (coords[dofs[k]].name == options_.forward_coordinate) forward_dof_ = k;
  }
  if (forward_dof_ < 0) {
    throw Error(fmt::format("predictive2d: the model has no unlocked coordinate '{}' (the forward "
                            "position whose rate is the walking speed)",
                            options_.forward_coordinate));
  }
  for (const CoordinateActuatorSpec& act : model.actuators) {
    const int k = dyn_.dof_of(act.coordinate);
    if (k < 0) throw Error(fmt::format("predictive2d: actuator '{}' acts on a locked coordinate", act.name));
    actuator_dof_.push_back(k);
    // Torque = optimal force · control, control = gain-normalized activation in [−1, 1].
    actuator_gain_.push_back(act.optimal_force * std::max(std::abs(act.min_control), std::abs(act.max_control)));
  }
  if (options_.weights.metabolic > 0 || !options_.metabolics.empty()) {
    if (static_cast<int>(options_.metabolics.size()) != n_muscle_) {
      throw Error(fmt::format("predictive2d: metabolic data for {} muscles, the model has {}",
                              options_.metabolics.size(), n_muscle_));
    }
    for (int m = 0; m < n_muscle_; ++m) {
      const MuscleParameters& p = model.muscles[m].parameters;
      muscle_mass_.push_back(gaitopt::muscle_mass(p.max_isometric_force, p.optimal_fiber_length,
                                                  options_.metabolics[m].specific_tension_mpa));
    }
  }

  static_cast<MuscleDrivenLayout&>(*this) = MuscleDrivenLayout(n_muscle_, n_dof_, n_actuator());
  OcpDescription& d = description_;
  d.n_path = n_dof_ + 3 * n_muscle_;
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
  const ActivationDynamics& act = options_.muscle_variables.activation;
  for (int k = 0; k < n_dof_; ++k) {
    const Coordinate& c = coords[dofs[k]];
    const CoordinateBounds b = paper_coordinate_bounds_2d(options_.role_of(c.name));
    const std::string unit = c.rotational ? "rad" : "m";
    set_x(d, x_q(k), b.q_lower, b.q_upper, b.q_scale, c.name, unit);
    set_x(d, x_qdot(k), b.qdot_lower, b.qdot_upper, b.qdot_scale, c.name + "_speed", unit + "/s");
    set_u(d, u_qddot(k), -b.qddot_max, b.qddot_max, b.qddot_max, c.name + "_acceleration", unit + "/s^2");
  }
  for (int j = 0; j < n_actuator(); ++j) {
    const std::string& name = model.actuators[j].name;
    set_x(d, x_actuator(j), -1, 1, 1, "a_" + name, "-");
    set_u(d, u_excitation(j), -1, 1, 1, "e_" + name, "-");
  }
  name_path_constraints(d, dof_names, model.muscles);
  d.x0_bounds = d.x_bounds;
  d.x0_bounds.lower[x_q(forward_dof_)] = d.x0_bounds.upper[x_q(forward_dof_)] = 0.0;

  // Path: generalized-force residuals and Hill equilibria = 0; activation-rate inequalities.
  d.path_bounds.lower.assign(d.n_path, 0.0);
  d.path_bounds.upper.assign(d.n_path, 0.0);
  set_activation_rate_bounds(d, n_dof_ + n_muscle_, act);
  d.boundary_bounds.lower.assign(d.n_boundary, 0.0);
  d.boundary_bounds.upper.assign(d.n_boundary, 0.0);
}

BilateralSymmetry Predictive2dProblem::symmetry() const {
  BilateralSymmetry s;
  s.dof_twin = mirror_dof_;
  s.muscle_twin = mirror_muscle_;
  for (int f = 0; f < feet_.size(); ++f) s.foot_twin.push_back(feet_.twin(f));
  s.forward_dof = forward_dof_;
  return s;
}

}  // namespace gaitopt
