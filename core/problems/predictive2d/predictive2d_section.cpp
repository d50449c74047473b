#include "core/problems/predictive2d/predictive2d_section.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/common/numeric_table.hpp"
#include "core/dynamics/inverse_dynamics.hpp"
#include "core/io/model_file.hpp"
#include "core/io/surrogate_file.hpp"
#include "core/problems/musculoskeletal/gait_keys.hpp"

namespace gaitopt {
namespace fs = std::filesystem;

namespace {

// The 2D gait model's coordinate names: the roles model.roles gives other names.
const std::vector<std::string> kGaitRoles{"pelvis_tilt", "pelvis_tx", "pelvis_ty", "hip_flexion_r",
                                          "hip_flexion_l", "knee_angle_r", "knee_angle_l",
                                          "ankle_angle_r", "ankle_angle_l", "lumbar_extension"};

// predictive2d walks in the sagittal (x–y) plane: every body must stay in it whatever each
// degree of freedom does. Each DOF in turn is moved from the default pose, and every body's
// orientation must remain a rotation about z and its z position unchanged.
void check_planar(MapReader& m, const ModelFile& model) {
  const MultibodyModel& mb = model.model;
  std::vector<double> q0;
  for (const Coordinate& c : mb.coordinates) q0.push_back(c.default_value);
  std::vector<Mat3<double>> R0, R;
  std::vector<Vec3<double>> p0, p;
  body_poses(mb, q0, R0, p0);
  for (int c : mb.dofs()) {
    const Coordinate& co = mb.coordinates[c];
    std::vector<double> q = q0;
    q[c] = std::clamp(co.default_value + 0.3, co.range_min, co.range_max);
    if (q[c] == co.default_value) q[c] = std::clamp(co.default_value - 0.3, co.range_min, co.range_max);
    body_poses(mb, q, R, p);
    for (std::size_t b = 0; b < mb.bodies.size(); ++b) {
      // The rotation the move adds, R·R0ᵀ: about z for a planar motion (a body may rest at
      // any orientation, a forearm's pronation say).
      const Mat3<double> added = R[b] * transpose(R0[b]);
      const auto& r = added.m;
      const double out_of_plane = std::max({std::abs(r[0][2]), std::abs(r[1][2]), std::abs(r[2][0]),
                                            std::abs(r[2][1]), std::abs(p[b].z - p0[b].z)});
      if (out_of_plane > 1e-9) {
        m.fail("file", fmt::format(
            "predictive2d simulates walking in the sagittal (x–y) plane, and this model is not "
            "planar: moving '{}' takes body '{}' out of it. Hold the out-of-plane coordinates "
            "(model.lock: [...]) or track the model in 3D (problem: tracking3d)",
            co.name, mb.bodies[b].name));
      }
    }
  }
}

// A muscle-driven walk needs foot contact, and every DOF but the floating base a muscle or
// an actuator.
void check_driven(MapReader& m, const ModelFile& model, const std::string& surrogates) {
  if (model.contacts.empty()) {
    m.fail("file", fmt::format(
        "the model ({}) has no contact spheres, and a walking simulation needs foot contact: add "
        "the right foot's spheres to the spec (model.contact.spheres: [{{name, body, location, "
        "radius}}], mirrored onto the left foot) or SmoothSphereHalfSpaceForce spheres to the .osim "
        "(docs/own-model.md)", model.model.name));
  }
  std::vector<bool> driven = model.model.floating_base_coordinates();
  for (const MuscleSurrogate& s : read_surrogates_yaml(surrogates, model.model, model.muscles)) {
    for (int c : s.coordinates) driven[c] = true;
  }
  for (const CoordinateActuatorSpec& a : model.actuators) driven[a.coordinate] = true;
  for (int c : model.model.dofs()) {
    if (!driven[c]) {
      m.fail("file", fmt::format("the model's coordinate '{}' has neither a muscle (in {}) nor an "
                                 "actuator: give one in the spec (model.actuators: [{{coordinate: {}, "
                                 "optimal_force: 150}}]) or the model (a CoordinateActuator), or "
                                 "hold it with model.lock",
                                 model.model.coordinates[c].name, surrogates,
                                 model.model.coordinates[c].name));
    }
  }
}

}  // namespace

void Predictive2dSection::read_problem(MapReader& top) {
  Predictive2dOptions& o = options;
  const fs::path data = gaitopt_data_dir();
  MapReader model = top.map("model");
  model_file = model.existing_file("file", (data / "models" / "gait2d.yaml").string());
  surrogate_file = model.existing_file("surrogates", (data / "surrogates" / "gait2d.yaml").string());
  o.paper_friction_min = model.choice("contact_friction", "smooth", {"smooth", "paper"}) == "paper";
  o.forward_coordinate = model.string("forward_coordinate", o.forward_coordinate);
  const ModelFile file = load_model(model_file);
  {
    // Roles of coordinates named otherwise than the 2D gait model's; every DOF needs one.
    MapReader roles = model.map("roles");
    for (const std::string& name : roles.keys()) {
      bool coordinate = false;
      for (const Coordinate& c : file.model.coordinates) coordinate |= c.name == name;
      if (!coordinate) roles.fail(name, fmt::format("the model has no coordinate '{}'", name));
      o.roles[name] = roles.choice(name, "", kGaitRoles);
    }
    roles.finish();
  }
  locks = read_coordinate_locks(model, file);
  model_spheres = static_cast<int>(file.contacts.size());
  MapReader contact = model.map("contact");
  if (!file.contacts.empty()) contact_law = file.contacts.front().parameters;
  if (contact.has("spheres")) spheres = read_right_foot_spheres(contact, file);
  read_contact_law(contact, contact_law);
  if ((contact.has("stiffness") || contact.has("dissipation") || contact.has("static_friction") ||
       contact.has("dynamic_friction") || contact.has("viscous_friction") ||
       contact.has("transition_velocity")) && spheres.empty()) {
    contact.fail("spheres", "the force law is given without spheres: the model's own keep their "
                            "own law; list the spheres (on the right foot) to give them this one");
  }
  contact.finish();
  for (MapReader a : model.list_of_maps("actuators")) {
    CoordinateActuatorSpec spec;
    if (!a.has("coordinate")) a.fail("coordinate", "required key missing: the coordinate it drives, e.g. lumbar_extension");
    const std::string name = a.string("coordinate", "");
    for (std::size_t c = 0; c < file.model.coordinates.size(); ++c) {
      if (file.model.coordinates[c].name == name) spec.coordinate = static_cast<int>(c);
    }
    if (spec.coordinate < 0) a.fail("coordinate", fmt::format("the model has no coordinate '{}'", name));
    for (const CoordinateActuatorSpec& existing : file.actuators) {
      if (existing.coordinate == spec.coordinate) {
        a.fail("coordinate", fmt::format("the model already has an actuator on '{}' ({})", name, existing.name));
      }
    }
    spec.name = "spec_actuator_" + name;
    if (!a.has("optimal_force")) a.fail("optimal_force", "required key missing: the torque at control 1 [N·m]");
    spec.optimal_force = a.number("optimal_force", 1, 1e-6, 1e6);
    const std::vector<double> control = a.has("control") ? a.numbers("control", 2) : std::vector<double>{-1, 1};
    if (!(control[0] < control[1])) a.fail("control", "expected [lower, upper] with lower < upper");
    spec.min_control = control[0];
    spec.max_control = control[1];
    a.finish();
    actuators.push_back({name, spec});
  }
  const ModelFile m = model_from(file);
  check_planar(model, m);
  // Every DOF needs a role (after the locks: a held coordinate has none to play).
  for (int c : m.model.dofs()) {
    const std::string& name = m.model.coordinates[c].name;
    try {
      paper_coordinate_bounds_2d(o.role_of(name));
    } catch (const Error&) {
      model.fail("roles", fmt::format("the model's coordinate '{}' has no role in the 2D gait "
                                      "problem: name its role (model.roles: {{{}: <role>}}; roles: "
                                      "{}) or hold it (model.lock)", name, name, fmt::join(kGaitRoles, ", ")));
    }
  }
  check_driven(model, m, surrogate_file);
  model.finish();

  MapReader ocp = top.map("ocp");
  read_half_cycle_timing(ocp, {o.speed, o.duration_guess, o.duration_lower, o.duration_upper});
  MapReader weights = ocp.map("weights");
  o.weights.activation = weights.number("activation", 1.0, 0, 1e6);
  o.weights.actuator = weights.number("actuator", 1.0, 0, 1e6);
  o.weights.acceleration = weights.number("acceleration", 1.0, 0, 1e6);
  o.weights.controls = weights.number("controls", 0.001, 0, 1e6);
  weights.finish();
  MapReader metabolics = ocp.map("metabolics");
  const bool metabolic_on = metabolics.boolean("enabled", false);
  metabolic_weight = metabolics.number("weight", 1e-4, 0, 1e6);
  o.weights.metabolic = metabolic_on ? metabolic_weight : 0.0;
  metabolics_file =
      metabolics.existing_file("parameters", (data / "muscle" / "gait2d_metabolics.csv").string());
  // On, every muscle needs its row. Off, the table serves only the report's cost of transport,
  // when it covers the model's muscles; another model's need no rows.
  try {
    o.metabolics = read_metabolic_table(metabolics_file, m, metabolics, "parameters");
  } catch (const Error&) {
    if (metabolic_on) throw;
    o.metabolics.clear();
  }
  metabolics.finish();
  ocp.finish();
}

ModelFile Predictive2dSection::model() const { return model_from(load_model(model_file)); }

ModelFile Predictive2dSection::model_from(ModelFile file) const {
  ModelFile m = with_coordinate_locks(std::move(file), locks);
  if (!spheres.empty()) m = with_mirrored_foot_spheres(std::move(m), spheres, contact_law, "predictive2d");
  for (const SpecActuator& a : actuators) m.actuators.push_back(a.actuator);
  return m;
}

void Predictive2dSection::read_guess(MapReader& top, const TranscriptionOptions&) {
  MapReader g = top.map("initial_guess");
  read_guess_from(g);
  guess.number = g.integer("number", 2, 1, 3);
  const char* motions[] = {"", "ik_walking_half_cycle.mot", "ik_running_half_cycle.mot"};
  guess.file_was_default = !g.has("file");
  if (guess.number == 1) {
    if (g.has("file")) g.fail("file", "initial guess 1 (quasi-random) reads no file; remove the key or use number 2 or 3");
  } else {
    guess.file = g.existing_file(
        "file", (fs::path(gaitopt_data_dir()) / "predictive2d" / motions[guess.number - 1]).string());
  }
  MotionGuessOptions& m = guess.motion;
  m.cutoff_hz = g.number("cutoff_hz", 6.0, 0.01, 1e4);
  if (g.has("columns")) {
    MapReader columns = g.map("columns");
    m.columns.clear();
    for (const auto& [name, column, where] : columns.scalar_entries()) m.columns[name] = column;
  }
  g.finish();
}

void Predictive2dSection::emit_problem(YAML::Emitter& e) const {
  const Predictive2dOptions& o = options;
  e << YAML::Key << "model" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "file" << YAML::Value << model_file;
  e << YAML::Key << "surrogates" << YAML::Value << surrogate_file;
  e << YAML::Key << "contact_friction" << YAML::Value << (o.paper_friction_min ? "paper" : "smooth");
  e << YAML::Key << "forward_coordinate" << YAML::Value << o.forward_coordinate;
  if (!o.roles.empty()) {
    e << YAML::Key << "roles" << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (const auto& [name, role] : o.roles) e << YAML::Key << name << YAML::Value << role;
    e << YAML::EndMap;
  }
  emit_coordinate_locks(e, locks);
  if (!spheres.empty()) {
    e << YAML::Key << "contact" << YAML::Value << YAML::BeginMap;
    emit_contact_law(e, contact_law);
    emit_right_foot_spheres(e, spheres);
    e << YAML::EndMap;
  }
  if (!actuators.empty()) {
    e << YAML::Key << "actuators" << YAML::Value << YAML::BeginSeq;
    for (const SpecActuator& a : actuators) {
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "coordinate" << YAML::Value << a.coordinate
        << YAML::Key << "optimal_force" << YAML::Value << a.actuator.optimal_force << YAML::Key
        << "control" << YAML::Value << YAML::Flow << YAML::BeginSeq << a.actuator.min_control
        << a.actuator.max_control << YAML::EndSeq << YAML::EndMap;
    }
    e << YAML::EndSeq;
  }
  e << YAML::EndMap;
  e << YAML::Key << "ocp" << YAML::Value << YAML::BeginMap;
  emit_half_cycle_timing(e, o.speed, o.duration_guess, o.duration_lower, o.duration_upper);
  e << YAML::Key << "weights" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
    << "activation" << YAML::Value << o.weights.activation << YAML::Key << "actuator"
    << YAML::Value << o.weights.actuator << YAML::Key << "acceleration" << YAML::Value
    << o.weights.acceleration << YAML::Key << "controls" << YAML::Value << o.weights.controls
    << YAML::EndMap;
  e << YAML::Key << "metabolics" << YAML::Value << YAML::BeginMap << YAML::Key << "enabled"
    << YAML::Value << (o.weights.metabolic > 0) << YAML::Key << "weight" << YAML::Value
    << metabolic_weight << YAML::Key << "parameters" << YAML::Value << metabolics_file
    << YAML::EndMap;
  e << YAML::EndMap;
}

void Predictive2dSection::emit_guess(YAML::Emitter& e) const {
  e << YAML::Key << "initial_guess" << YAML::Value << YAML::BeginMap;
  emit_guess_from(e);
  e << YAML::Key << "number" << YAML::Value << guess.number;
  if (guess.number > 1) {
    e << YAML::Key << "file" << YAML::Value << guess.file;
    e << YAML::Key << "cutoff_hz" << YAML::Value << guess.motion.cutoff_hz;
    e << YAML::Key << "columns" << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (const auto& [name, column] : guess.motion.columns) {
      e << YAML::Key << name << YAML::Value << column;
    }
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
}

}  // namespace gaitopt
