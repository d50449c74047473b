#include "core/problems/predictive3d/predictive3d_section.hpp"

#include <filesystem>

#include "core/io/data_dirs.hpp"
#include "core/io/surrogate_file.hpp"
#include "core/problems/musculoskeletal/gait_keys.hpp"
#include "core/problems/musculoskeletal/named_rows.hpp"

namespace gaitopt {
namespace fs = std::filesystem;

namespace {

/// Every unlocked coordinate's bounds from a CSV of PredSim's Default_Coordinate_Bounds form.
std::map<std::string, CoordinateLimits> read_coordinate_limits(const std::string& file,
                                                               const ModelFile& model,
                                                               MapReader& where, const std::string& key) {
  const auto rows = read_named_rows(file, {"q_lower", "q_upper", "qdot_lower", "qdot_upper",
                                           "qddot_lower", "qddot_upper"}, where, key);
  std::map<std::string, CoordinateLimits> out;
  for (int c : model.model.dofs()) {
    const std::string& name = model.model.coordinates[c].name;
    const auto it = rows.find(name);
    if (it == rows.end()) where.fail(key, fmt::format("{} has no row for coordinate '{}'", file, name));
    const std::vector<double>& v = it->second;
    for (int i = 0; i < 6; i += 2) {
      if (!(v[i] < v[i + 1])) {
        where.fail(key, fmt::format("{}: coordinate '{}': lower bound {} is not below the upper {}",
                                    file, name, v[i], v[i + 1]));
      }
    }
    out[name] = {v[0], v[1], v[2], v[3], v[4], v[5]};
  }
  return out;
}

/// Limit torques K1·exp(K2·(q − θ2)) + K3·exp(K4·(q − θ1)) per coordinate (§6.5).
std::map<std::string, PassiveJointTorque> read_limit_torques(const std::string& file, const ModelFile& model,
                                                             MapReader& where, const std::string& key) {
  const auto rows = read_named_rows(file, {"K_1", "K_2", "K_3", "K_4", "theta_1", "theta_2"}, where, key);
  std::map<std::string, PassiveJointTorque> out;
  for (const auto& [name, v] : rows) {
    bool found = false;
    for (int c : model.model.dofs()) found |= model.model.coordinates[c].name == name;
    if (!found) where.fail(key, fmt::format("{}: '{}' is no unlocked coordinate of the model", file, name));
    PassiveJointTorque t;
    t.k1 = v[0];
    t.k2 = v[1];
    t.k3 = v[2];
    t.k4 = v[3];
    t.theta_low = v[4];
    t.theta_up = v[5];
    t.damping = 0;
    out[name] = t;
  }
  return out;
}

}  // namespace

ModelFile Predictive3dSection::model() const { return load_model(model_file); }

void Predictive3dSection::read_problem(MapReader& top) {
  Predictive3dOptions& o = options;
  const fs::path data = gaitopt_data_dir();
  MapReader model = top.map("model");
  model_file = model.existing_file("file", (data / "models" / "falisse2022.yaml").string());
  surrogate_file = model.existing_file("surrogates", (data / "surrogates" / "falisse2022.yaml").string());
  o.forward_coordinate = model.string("forward_coordinate", o.forward_coordinate);
  const ModelFile m = load_model(model_file);
  if (m.contacts.empty()) {
    model.fail("file", fmt::format("the model ({}) has no contact spheres, and a walking simulation "
                                   "needs foot contact (SmoothSphereHalfSpaceForce in the .osim)",
                                   m.model.name));
  }
  (void)read_surrogates_yaml(surrogate_file, m.model, m.muscles);  // a mismatch fails here
  model.finish();

  MapReader ocp = top.map("ocp");
  read_half_cycle_timing(ocp, {o.speed, o.duration_guess, o.duration_lower, o.duration_upper});
  o.start_at_origin = ocp.boolean("start_at_origin", true);
  bounds_file = ocp.existing_file("coordinate_bounds", (data / "predictive3d" / "coordinate_bounds.csv").string());
  o.limits = read_coordinate_limits(bounds_file, m, ocp, "coordinate_bounds");
  if (ocp.has("pelvis_height")) {
    MapReader h = ocp.map("pelvis_height");
    height_coordinate = h.string("coordinate", "pelvis_ty");
    if (!o.limits.count(height_coordinate)) {
      h.fail("coordinate", fmt::format("'{}' is no unlocked coordinate of the model", height_coordinate));
    }
    height_relative = h.has("relative_bounds") ? h.numbers("relative_bounds", 2) : std::vector<double>{0.5, 1.2};
    if (!(0 < height_relative[0] && height_relative[0] < height_relative[1])) {
      h.fail("relative_bounds", "expected [lower, upper] with 0 < lower < upper (× the reference pelvis height)");
    }
    h.finish();
  }
  limit_torques_file = ocp.existing_file("limit_torques", (data / "predictive3d" / "limit_torques.csv").string());
  o.limit_torques = read_limit_torques(limit_torques_file, m, ocp, "limit_torques");
  o.default_damping = ocp.number("damping", 0.1, 0, 1e4);
  {
    MapReader springs = ocp.map("spring_dampers");
    for (const std::string& name : springs.keys()) {
      if (!o.limits.count(name)) springs.fail(name, fmt::format("'{}' is no unlocked coordinate of the model", name));
      MapReader s = springs.map(name);
      o.spring_dampers[name] = {s.number("stiffness", 0, 0, 1e6), s.number("damping", o.default_damping, 0, 1e4)};
      s.finish();
    }
    springs.finish();
  }
  auto coordinate_names = [&](const std::string& key) {
    const std::vector<std::string> names = ocp.has(key) ? ocp.strings(key) : std::vector<std::string>{};
    for (const std::string& name : names) {
      if (!o.limits.count(name)) ocp.fail(key, fmt::format("'{}' is no unlocked coordinate of the model", name));
    }
    return names;
  };
  o.muscle_moments_dropped = coordinate_names("muscle_moments_dropped");
  o.mirror_negated = coordinate_names("mirror_negated");
  for (MapReader d : ocp.list_of_maps("distances")) {
    if (!d.has("bodies")) d.fail("bodies", "required key missing: the two bodies, e.g. [calcn_r, calcn_l]");
    const std::vector<std::string> bodies = d.strings("bodies");
    if (bodies.size() != 2) d.fail("bodies", fmt::format("expected two bodies, got {}", bodies.size()));
    for (const std::string& b : bodies) {
      if (m.model.body_index(b) < 0) d.fail("bodies", fmt::format("the model has no body '{}'", b));
    }
    BodyDistance b{bodies[0], bodies[1], d.number("min", 0.0, 0.0, 10.0), d.number("max", 2.0, 0.0, 100.0)};
    if (!(b.min < b.max)) d.fail("max", fmt::format("must exceed min ({})", b.min));
    d.finish();
    o.distances.push_back(b);
  }
  MapReader muscles = ocp.map("muscles");
  o.activation_lower = muscles.number("activation_lower", 0.05, 0.0, 0.5);
  o.tendon_force_upper = muscles.number("tendon_force_upper", 5.0, 0.1, 100.0);
  muscles.finish();
  metabolics_file = ocp.existing_file("metabolics", (data / "muscle" / "falisse2022_metabolics.csv").string());
  o.metabolics = read_metabolic_table(metabolics_file, m, ocp, "metabolics");
  MapReader w = ocp.map("weights");
  Predictive3dWeights& wt = o.weights;
  wt.metabolic = w.number("metabolic", wt.metabolic, 0, 1e9);
  wt.activation = w.number("activation", wt.activation, 0, 1e9);
  wt.acceleration = w.number("acceleration", wt.acceleration, 0, 1e9);
  wt.limit_torque = w.number("limit_torque", wt.limit_torque, 0, 1e9);
  wt.slack = w.number("slack", wt.slack, 0, 1e9);
  wt.actuator_excitation = w.number("actuator_excitation", wt.actuator_excitation, 0, 1e9);
  w.finish();
  ocp.finish();
  MapReader reference = top.map("reference");
  if (reference.has("motion")) {
    reference_file = reference.existing_file("motion", "");
    reference_label = reference.string("label", "reference");
  } else if (reference.has("label")) {
    reference.fail("label", "a label without reference.motion; give the motion (.mot of one gait cycle)");
  }
  reference.finish();
}

void Predictive3dSection::read_guess(MapReader& top, const TranscriptionOptions&) {
  MapReader g = top.map("initial_guess");
  read_guess_from(g);
  guess_file = g.existing_file("file", (fs::path(gaitopt_data_dir()) / "predictive3d" / "ik_guess_full_cycle.mot").string());
  guess_motion.cutoff_hz = g.number("cutoff_hz", 6.0, 0.01, 1e4);
  guess_motion.fraction = g.number("fraction", 0.5, 0.05, 1.0);
  guess_motion.columns.clear();
  g.finish();
}

void Predictive3dSection::emit_problem(YAML::Emitter& e) const {
  const Predictive3dOptions& o = options;
  e << YAML::Key << "model" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "file" << YAML::Value << model_file;
  e << YAML::Key << "surrogates" << YAML::Value << surrogate_file;
  e << YAML::Key << "forward_coordinate" << YAML::Value << o.forward_coordinate;
  e << YAML::EndMap;
  e << YAML::Key << "ocp" << YAML::Value << YAML::BeginMap;
  emit_half_cycle_timing(e, o.speed, o.duration_guess, o.duration_lower, o.duration_upper);
  e << YAML::Key << "start_at_origin" << YAML::Value << o.start_at_origin;
  e << YAML::Key << "coordinate_bounds" << YAML::Value << bounds_file;
  if (!height_coordinate.empty()) {
    e << YAML::Key << "pelvis_height" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
      << "coordinate" << YAML::Value << height_coordinate << YAML::Key << "relative_bounds"
      << YAML::Value << YAML::Flow << YAML::BeginSeq << height_relative[0] << height_relative[1]
      << YAML::EndSeq << YAML::EndMap;
  }
  e << YAML::Key << "limit_torques" << YAML::Value << limit_torques_file;
  e << YAML::Key << "damping" << YAML::Value << o.default_damping;
  e << YAML::Key << "spring_dampers" << YAML::Value << YAML::BeginMap;
  for (const auto& [name, s] : o.spring_dampers) {
    e << YAML::Key << name << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "stiffness"
      << YAML::Value << s.stiffness << YAML::Key << "damping" << YAML::Value << s.damping << YAML::EndMap;
  }
  e << YAML::EndMap;
  e << YAML::Key << "muscle_moments_dropped" << YAML::Value << YAML::Flow << o.muscle_moments_dropped;
  e << YAML::Key << "mirror_negated" << YAML::Value << YAML::Flow << o.mirror_negated;
  e << YAML::Key << "distances" << YAML::Value << YAML::BeginSeq;
  for (const BodyDistance& b : o.distances) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "bodies" << YAML::Value << YAML::Flow
      << YAML::BeginSeq << b.body_a << b.body_b << YAML::EndSeq << YAML::Key << "min" << YAML::Value
      << b.min << YAML::Key << "max" << YAML::Value << b.max << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "muscles" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
    << "activation_lower" << YAML::Value << o.activation_lower << YAML::Key << "tendon_force_upper"
    << YAML::Value << o.tendon_force_upper << YAML::EndMap;
  e << YAML::Key << "metabolics" << YAML::Value << metabolics_file;
  const Predictive3dWeights& w = o.weights;
  e << YAML::Key << "weights" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
    << "metabolic" << YAML::Value << w.metabolic << YAML::Key << "activation" << YAML::Value
    << w.activation << YAML::Key << "acceleration" << YAML::Value << w.acceleration << YAML::Key
    << "limit_torque" << YAML::Value << w.limit_torque << YAML::Key << "slack" << YAML::Value
    << w.slack << YAML::Key << "actuator_excitation" << YAML::Value << w.actuator_excitation
    << YAML::EndMap;
  e << YAML::EndMap;
  if (!reference_file.empty()) {
    e << YAML::Key << "reference" << YAML::Value << YAML::BeginMap << YAML::Key << "motion"
      << YAML::Value << reference_file << YAML::Key << "label" << YAML::Value << reference_label
      << YAML::EndMap;
  }
}

void Predictive3dSection::emit_guess(YAML::Emitter& e) const {
  e << YAML::Key << "initial_guess" << YAML::Value << YAML::BeginMap;
  emit_guess_from(e);
  e << YAML::Key << "file" << YAML::Value << guess_file;
  e << YAML::Key << "cutoff_hz" << YAML::Value << guess_motion.cutoff_hz;
  e << YAML::Key << "fraction" << YAML::Value << guess_motion.fraction;
  e << YAML::EndMap;
}

}  // namespace gaitopt
