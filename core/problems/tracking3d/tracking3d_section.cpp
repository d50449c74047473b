#include "core/problems/tracking3d/tracking3d_section.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/common/warning.hpp"
#include "core/io/model_file.hpp"
#include "core/io/motion_file.hpp"
#include "core/io/surrogate_file.hpp"
#include "core/problems/musculoskeletal/coordinate_locks.hpp"
#include "core/problems/musculoskeletal/foot_contact_keys.hpp"

namespace gaitopt {
namespace fs = std::filesystem;

namespace {

const char* kFreeChoices[] = {"x", "z", "radius"};

Vec3<double> vec3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

void emit_vec3(YAML::Emitter& e, const Vec3<double>& v) {
  e << YAML::Flow << YAML::BeginSeq << v.x << v.y << v.z << YAML::EndSeq;
}

bool is_dof(const ModelFile& m, const std::string& name) {
  for (int c : m.model.dofs()) {
    if (m.model.coordinates[c].name == name) return true;
  }
  return false;
}

std::string dof_list(const ModelFile& m) {
  std::vector<std::string> names;
  for (int c : m.model.dofs()) names.push_back(m.model.coordinates[c].name);
  return fmt::format("{}", fmt::join(names, ", "));
}

// The model's own spheres as the right foot's set: the spheres on bodies ending in _r, each
// with its mirror image (z → −z, same radius) on the _l body; the force law is the model's
// when every sphere has the same one.
void model_spheres(MapReader& contact, const ModelFile& model, Tracking3dOptions& o) {
  if (model.contacts.empty()) {
    contact.fail("spheres", fmt::format(
        "the model ({}) has no contact spheres, and a muscle-driven walking problem needs foot "
        "contact: set model.contact.spheres to paper_subject1 (the seed paper's six spheres per "
        "foot, placed for its subject's calcn and toes) or list the right foot's spheres "
        "[{{name, body, location, radius}}] (docs/own-model.md)", model.model.name));
  }
  const auto body_name = [&](const ContactSphere& c) { return model.model.bodies[c.body].name; };
  const SmoothContactParameters& law = model.contacts.front().parameters;
  o.spheres.clear();
  int left = 0;
  for (const ContactSphere& c : model.contacts) {
    const SmoothContactParameters& p = c.parameters;
    if (p.stiffness != law.stiffness || p.dissipation != law.dissipation ||
        p.static_friction != law.static_friction || p.dynamic_friction != law.dynamic_friction ||
        p.viscous_friction != law.viscous_friction || p.transition_velocity != law.transition_velocity) {
      contact.fail("spheres", fmt::format("the model's sphere '{}' has a force law of its own; "
                                          "tracking3d uses one for every sphere: list the spheres "
                                          "and set model.contact's constants", c.name));
    }
    const std::string body = body_name(c);
    if (!body.ends_with("_r")) {
      left += body.ends_with("_l");
      continue;
    }
    const std::string twin = body.substr(0, body.size() - 2) + "_l";
    bool mirrored = false;
    for (const ContactSphere& d : model.contacts) {
      mirrored |= body_name(d) == twin && std::abs(d.radius - c.radius) < 1e-9 &&
                  std::abs(d.center.x - c.center.x) < 1e-9 && std::abs(d.center.y - c.center.y) < 1e-9 &&
                  std::abs(d.center.z + c.center.z) < 1e-9;
    }
    if (!mirrored) {
      contact.fail("spheres", fmt::format("the model's sphere '{}' on {} has no mirror image on {} "
                                          "(z negated, same radius); tracking3d treats both feet "
                                          "alike: list the right foot's spheres instead", c.name,
                                          body, twin));
    }
    std::string name = c.name;
    if (name.starts_with("SmoothSphereHalfSpaceForce_")) name = name.substr(27);
    if (name.ends_with("_r")) name.resize(name.size() - 2);
    o.spheres.push_back({name, body, c.center, c.radius});
  }
  if (o.spheres.empty() || left != static_cast<int>(o.spheres.size())) {
    contact.fail("spheres", fmt::format("the model's {} contact spheres are not a right foot's (bodies "
                                        "ending in _r) and their mirror images: list the right foot's "
                                        "spheres instead", model.contacts.size()));
  }
  o.contact = law;
  o.contact.paper_friction_min = false;
  o.sphere_set = "model";
}

void read_spheres(MapReader& contact, const ModelFile& model, Tracking3dOptions& o) {
  if (!contact.has("spheres") || !contact.is_list("spheres")) {
    const std::string set = contact.choice("spheres", "model", {"model", "paper_subject1"});
    if (set == "model") {
      model_spheres(contact, model, o);
    } else {
      o.spheres = paper_foot_spheres();
      o.sphere_set = set;
    }
    return;
  }
  o.spheres = read_right_foot_spheres(contact, model);
  o.sphere_set = "spec";
}

// Every degree of freedom has its IK and ID columns, and every value the problem will read is
// a finite number: located errors in `validate`, saying how to lock or map a coordinate.
void check_trial_columns(MapReader& t, const ModelFile& model, const Tracking3dFiles& files,
                         const TrialProcessing& processing, const MotionTable& ik,
                         const MotionTable& id, const MotionTable& grf) {
  auto require_finite = [&](const MotionTable& table, int column, const char* key) {
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
      if (!std::isfinite(table.rows[r][column])) {
        t.fail(key, fmt::format("'{}': row {} of column '{}' is {}; every value the problem uses "
                                "must be a finite number", table.file, r + 1,
                                table.columns[column], table.rows[r][column]));
      }
    }
  };
  for (int c : model.model.dofs()) {
    const Coordinate& co = model.model.coordinates[c];
    const auto mapped = processing.columns.find(co.name);
    const std::string column = mapped == processing.columns.end() ? co.name : mapped->second;
    const int in_ik = ik.column(column);
    if (in_ik < 0) {
      t.fail(mapped == processing.columns.end() ? "ik" : "columns",
             fmt::format("'{}' has no column '{}' for the model's coordinate '{}': lock it "
                         "(model.lock: [{}], held at the model's default) or map it to a column "
                         "(tracking.columns: {{{}: <column>}})", files.ik, column, co.name,
                         co.name, co.name));
    }
    require_finite(ik, in_ik, "ik");
    int in_id = id.column(column + (co.rotational ? "_moment" : "_force"));
    if (in_id < 0) in_id = id.column(column);
    if (in_id < 0) {
      t.fail("id", fmt::format("'{}' has no column '{}{}' (nor '{}') for the model's coordinate "
                               "'{}': lock it or map it (tracking.columns)", files.id, column,
                               co.rotational ? "_moment" : "_force", column, co.name));
    }
    require_finite(id, in_id, "id");
  }
  for (const std::string& prefix : {processing.grf_prefix_right, processing.grf_prefix_left}) {
    for (const char* q : {"force_vx", "force_vy", "force_vz", "force_px", "force_py", "force_pz", "torque_y"}) {
      const int c = grf.column(prefix + q);
      if (c >= 0) require_finite(grf, c, "grf");
    }
  }
}

// Every DOF but the floating base is spanned by a muscle (after model.lock) or driven by one of
// the model's coordinate actuators; the actuators' optimal torque and time constant become
// the defaults of model.actuators (tracking3d drives them alike).
void check_actuated_dofs(MapReader& m, const ModelFile& model, const std::string& surrogates,
                         Tracking3dOptions& o) {
  const auto fits = read_surrogates_yaml(surrogates, model.model, model.muscles);
  std::vector<bool> spanned(model.model.coordinates.size(), false);
  for (const MuscleSurrogate& s : fits) {
    for (int c : s.coordinates) spanned[c] = true;
  }
  const std::vector<bool> base = model.model.floating_base_coordinates();
  std::vector<const CoordinateActuatorSpec*> used;
  for (int c : model.model.dofs()) {
    if (base[c] || spanned[c]) continue;
    const CoordinateActuatorSpec* actuator = nullptr;
    for (const CoordinateActuatorSpec& a : model.actuators) {
      if (a.coordinate == c) actuator = &a;
    }
    if (!actuator) {
      m.fail("file", fmt::format("the model's coordinate '{}' has neither a muscle (in {}) nor an "
                                 "actuator: add a CoordinateActuator on it to the .osim and import "
                                 "it again, or hold it with model.lock",
                                 model.model.coordinates[c].name, surrogates));
    }
    used.push_back(actuator);
  }
  if (used.empty()) return;
  const auto tau = [](const CoordinateActuatorSpec* a) {
    return a->activation_dynamics ? a->activation_time_constant : 0.035;
  };
  bool alike = true;
  for (const CoordinateActuatorSpec* a : used) {
    alike &= a->optimal_force == used.front()->optimal_force && tau(a) == tau(used.front());
  }
  if (alike) {
    o.actuator_optimal_force = used.front()->optimal_force;
    o.actuator_time_constant = tau(used.front());
  } else if (!m.map("actuators").has("optimal_force") || !m.map("actuators").has("time_constant")) {
    m.fail("actuators", "the model's torque actuators differ in optimal force or time constant; "
                        "tracking3d drives them alike: give model.actuators.optimal_force and "
                        "time_constant");
  }
}

void read_passive(MapReader& model_keys, const ModelFile& model, Tracking3dOptions& o) {
  const auto entries = model_keys.list_of_maps("passive_torques");
  if (!model_keys.has("passive_torques")) {
    o.passive_torques = paper_passive_torques_3d();
    o.paper_passive_torques = true;
    return;
  }
  o.passive_torques.clear();
  for (MapReader p : entries) {
    if (!p.has("coordinate")) p.fail("coordinate", "required key missing: the coordinate's name");
    const std::string name = p.string("coordinate", "");
    if (!is_dof(model, name)) {
      p.fail("coordinate", fmt::format("'{}' is not a degree of freedom of the model; they are: {}",
                                       name, dof_list(model)));
    }
    const std::vector<double> k = p.numbers("k", 4);
    const std::vector<double> theta = p.numbers("theta", 2);
    PassiveJointTorque t{k[0], k[1], k[2], k[3], theta[0], theta[1]};
    t.damping = p.number("damping", 0.001, 0, 1e6);
    p.finish();
    o.passive_torques[name] = t;
  }
}

}  // namespace

void Tracking3dSection::read_problem(MapReader& top) {
  const fs::path data = gaitopt_data_dir();
  Tracking3dOptions& o = options;

  MapReader m = top.map("model");
  files.model = m.existing_file("file", (data / "models" / "subject1_3d.yaml").string());
  files.surrogates = m.existing_file("surrogates", (data / "surrogates" / "subject1_3d.yaml").string());
  const ModelFile unlocked = load_model(files.model);
  locks = read_coordinate_locks(m, unlocked);
  const ModelFile model = with_coordinate_locks(unlocked, locks);
  // The model's gravity unless the spec gives one (the paper's specs give its 9.81 m/s²).
  o.gravity = model.model.gravity;
  if (m.has("gravity")) {
    o.gravity = vec3(m.numbers("gravity", 3));
    const GravityCheck gravity = check_gravity(o.gravity);  // as a model file's
    if (!gravity.error.empty()) m.fail("gravity", gravity.error);
    if (!gravity.warning.empty()) warn_once(fmt::format("{}: {}", m.location("gravity"), gravity.warning));
  }
  MapReader contact = m.map("contact");
  read_spheres(contact, model, o);  // first: the model's spheres bring their force law
  o.contact.paper_friction_min = m.choice("contact_friction", "smooth", {"smooth", "paper"}) == "paper";
  read_contact_law(contact, o.contact);
  contact.finish();
  read_passive(m, model, o);
  check_actuated_dofs(m, model, files.surrogates, o);
  MapReader actuators = m.map("actuators");
  o.actuator_optimal_force = actuators.number("optimal_force", o.actuator_optimal_force, 1e-6, 1e6);
  o.actuator_time_constant = actuators.number("time_constant", o.actuator_time_constant, 1e-4, 10);
  actuators.finish();
  m.finish();

  MapReader t = top.map("tracking");
  files.ik = t.existing_file("ik", (data / "tracking3d" / "ik_gait_1.mot").string());
  files.id = t.existing_file("id", (data / "tracking3d" / "id_gait_1.sto").string());
  files.grf = t.existing_file("grf", (data / "tracking3d" / "grf_gait_1.mot").string());
  // Mean EMG over the gait cycle, drawn beside the activations (not tracked): the file given,
  // none for `none`; by default the paper subject's when the model is the paper's subject1 and
  // the shared data are present, else none.
  const std::string subject1_emg =
      (fs::path(shared_data_dir()) / "experimental" / "subject1" / "EMG_mean_std.csv").string();
  std::error_code ec;
  paper_subject = fs::equivalent(files.model, data / "models" / "subject1_3d.yaml", ec);
  if (t.has("emg") && t.string("emg", "") == "none") {
    files.emg.clear();
  } else if (t.has("emg")) {
    files.emg = t.existing_file("emg", "");
  } else {
    files.emg = paper_subject && fs::is_regular_file(subject1_emg) ? subject1_emg : "";
    if (!files.emg.empty()) t.uses_file(files.emg);
  }
  if (t.has("window")) {
    const std::vector<double> w = t.numbers("window", 2);
    if (!(w[1] > w[0])) t.fail("window", fmt::format("expected [start, end] with end > start, got [{}, {}]", w[0], w[1]));
    processing.window_start = w[0];
    processing.window_end = w[1];
  }
  // The trial's three tables, read once for the checks below.
  MotionTable tables[3];
  const std::string* trial_files[3] = {&files.ik, &files.id, &files.grf};
  const char* trial_keys[3] = {"ik", "id", "grf"};
  for (int f = 0; f < 3; ++f) {
    // The window must lie inside every file's data: a located error now, not at solve time.
    const std::string* file = trial_files[f];
    const char* key = trial_keys[f];
    MotionTable& table = tables[f];
    try {
      table = read_motion_table(*file);
    } catch (const Error& e) {
      t.fail(key, e.what());
    }
    const int time = table.column("time");
    if (time < 0 || table.rows.empty()) {
      t.fail(key, fmt::format("'{}' has no time column or no rows", *file));
    }
    const double first = table.rows.front()[time], last = table.rows.back()[time];
    if (processing.window_start < first - 1e-9 || processing.window_end > last + 1e-9) {
      t.fail(t.has("window") ? "window" : "ik",
             fmt::format("the tracking window [{}, {}] s is not inside the data's [{}, {}] s of '{}'",
                         processing.window_start, processing.window_end, first, last, *file));
    }
  }
  processing.sampling = t.choice("sampling", "mesh", {"mesh", "paper"}) == "paper"
                            ? TrackingSampling::kPaper
                            : TrackingSampling::kMesh;
  processing.ik_cutoff_hz = t.number("ik_cutoff_hz", 6.0, 0.01, 1e4);
  processing.acceleration_cutoff_hz = t.number("acceleration_cutoff_hz", 10.0, 0.01, 1e4);
  {
    // Both filters run on the IK's samples: a cutoff at or above half their rate has no filter.
    const MotionTable& ik = tables[0];
    const int time = ik.column("time");
    const double rate = (ik.rows.size() - 1) / (ik.rows.back()[time] - ik.rows.front()[time]);
    for (const char* key : {"ik_cutoff_hz", "acceleration_cutoff_hz"}) {
      const double cutoff = std::string(key) == "ik_cutoff_hz" ? processing.ik_cutoff_hz
                                                               : processing.acceleration_cutoff_hz;
      if (cutoff >= rate / 2) {
        t.fail(key, fmt::format("{:g} Hz is at or above half the sampling rate of '{}' ({:.4g} Hz "
                                "sampled, so below {:.4g} Hz); a low-pass cutoff for gait is "
                                "typically 6–15 Hz", cutoff, files.ik, rate, rate / 2));
      }
    }
  }
  MapReader plates = t.map("grf_prefixes");
  processing.grf_prefix_right = plates.string("right", "1_ground_");
  processing.grf_prefix_left = plates.string("left", "ground_");
  plates.finish();
  MapReader columns = t.map("columns");
  for (const std::string& name : columns.keys()) {
    if (!is_dof(model, name)) {
      columns.fail(name, fmt::format("'{}' is not a degree of freedom of the model; they are: {}",
                                     name, dof_list(model)));
    }
    processing.columns[name] = columns.string(name, "");
  }
  columns.finish();
  check_trial_columns(t, model, files, processing, tables[0], tables[1], tables[2]);
  if (t.has("untracked")) {
    o.untracked_coordinates = t.strings("untracked");
    for (const std::string& name : o.untracked_coordinates) {
      if (!is_dof(model, name)) {
        t.fail("untracked", fmt::format("'{}' is not a degree of freedom of the model; they are: {}",
                                        name, dof_list(model)));
      }
    }
  }
  t.finish();

  MapReader ocp = top.map("ocp");
  MapReader w = ocp.map("weights");
  o.weights.coordinates = w.number("coordinates", 10.0, 0, 1e6);
  o.weights.grf = w.number("grf", 1.0, 0, 1e6);
  o.weights.grm = w.number("grm", 1.0, 0, 1e6);
  o.weights.torques = w.number("torques", 10.0, 0, 1e6);
  o.weights.activations = w.number("activations", 1.0, 0, 1e6);
  o.weights.controls = w.number("controls", 0.001, 0, 1e6);
  w.finish();
  o.torque_scale = ocp.number("torque_scale", 150.0, 1e-6, 1e6);
  MapReader cal = ocp.map("calibration");
  ContactCalibration& c = o.calibration;
  if (cal.has("free")) {
    const std::vector<std::string> free = cal.strings("free");
    c.x = c.z = c.radius = false;
    for (const std::string& f : free) {
      if (std::find(std::begin(kFreeChoices), std::end(kFreeChoices), f) == std::end(kFreeChoices)) {
        cal.fail("free", fmt::format("got '{}'; valid choices: x, z, radius (a list; [] for plain "
                                     "tracking with the spheres as given)", f));
      }
      (f == "x" ? c.x : f == "z" ? c.z : c.radius) = true;
    }
  }
  c.location_deviation = cal.number("location_deviation", 0.025, 0, 1.0);
  if (cal.has("radius")) {
    const std::vector<double> r = cal.numbers("radius", 2);
    if (!(r[0] > 0 && r[1] > r[0])) {
      cal.fail("radius", fmt::format("expected [lower, upper] with 0 < lower < upper, got [{}, {}]", r[0], r[1]));
    }
    c.radius_lower = r[0];
    c.radius_upper = r[1];
  }
  cal.finish();
  if (c.radius) {
    for (const FootSphere& f : o.spheres) {
      if (f.radius < c.radius_lower || f.radius > c.radius_upper) {
        throw Error(fmt::format("{}: sphere '{}' has radius {} m, outside the calibration bounds "
                                "[{}, {}] m of ocp.calibration.radius", top.location("ocp"),
                                f.name, f.radius, c.radius_lower, c.radius_upper));
      }
    }
  }
  ocp.finish();
}

void Tracking3dSection::read_guess(MapReader& top, const TranscriptionOptions& transcription) {
  MapReader g = top.map("initial_guess");
  read_guess_from(g);
  guess.number = g.integer("number", 2, 1, 3);
  guess.acceleration_cutoff_hz = processing.acceleration_cutoff_hz;
  if (guess.number >= 2 && transcription.intervals < 7) {
    g.fail("number", fmt::format("initial guess {} filters the tracked data, which needs at least "
                                 "7 mesh intervals (transcription.intervals is {}); use guess 1",
                                 guess.number, transcription.intervals));
  }
  guess.pelvis_height = g.number("pelvis_height", 0.9385, 0, 10);
  const fs::path data = fs::path(gaitopt_data_dir()) / "tracking3d";
  MapReader muscles = g.map("muscles");
  if (guess.number == 3) {
    files.activation = muscles.existing_file("activation", (data / "muscle_guess_activation.csv").string());
    files.tendon_force = muscles.existing_file("tendon_force", (data / "muscle_guess_tendon_force.csv").string());
    files.activation_rate = muscles.existing_file("activation_rate", (data / "muscle_guess_activation_rate.csv").string());
    files.tendon_force_rate = muscles.existing_file("tendon_force_rate", (data / "muscle_guess_tendon_force_rate.csv").string());
  } else if (g.has("muscles")) {
    g.fail("muscles", fmt::format("only initial guess 3 reads muscle states; remove the key or "
                                  "use number 3 (this is guess {})", guess.number));
  }
  muscles.finish();
  g.finish();
}

void Tracking3dSection::emit_problem(YAML::Emitter& e) const {
  const Tracking3dOptions& o = options;
  e << YAML::Key << "model" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "file" << YAML::Value << files.model;
  e << YAML::Key << "surrogates" << YAML::Value << files.surrogates;
  emit_coordinate_locks(e, locks);
  e << YAML::Key << "gravity" << YAML::Value;
  emit_vec3(e, o.gravity);
  e << YAML::Key << "contact_friction" << YAML::Value << (o.contact.paper_friction_min ? "paper" : "smooth");
  e << YAML::Key << "contact" << YAML::Value << YAML::BeginMap;
  emit_contact_law(e, o.contact);
  emit_right_foot_spheres(e, o.spheres);
  e << YAML::Comment(sphere_set_text(o));
  e << YAML::EndMap;
  e << YAML::Key << "passive_torques" << YAML::Value << YAML::BeginSeq;
  for (const auto& [name, t] : o.passive_torques) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "coordinate" << YAML::Value << name
      << YAML::Key << "k" << YAML::Value << YAML::Flow << YAML::BeginSeq << t.k1 << t.k2 << t.k3
      << t.k4 << YAML::EndSeq << YAML::Key << "theta" << YAML::Value << YAML::Flow
      << YAML::BeginSeq << t.theta_low << t.theta_up << YAML::EndSeq << YAML::Key << "damping"
      << YAML::Value << t.damping << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "actuators" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
    << "optimal_force" << YAML::Value << o.actuator_optimal_force << YAML::Key << "time_constant"
    << YAML::Value << o.actuator_time_constant << YAML::EndMap;
  e << YAML::EndMap;

  e << YAML::Key << "tracking" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "ik" << YAML::Value << files.ik;
  e << YAML::Key << "id" << YAML::Value << files.id;
  e << YAML::Key << "grf" << YAML::Value << files.grf;
  e << YAML::Key << "emg" << YAML::Value << (files.emg.empty() ? std::string("none") : files.emg);
  e << YAML::Key << "grf_prefixes" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
    << "right" << YAML::Value << processing.grf_prefix_right << YAML::Key << "left" << YAML::Value
    << processing.grf_prefix_left << YAML::EndMap;
  e << YAML::Key << "window" << YAML::Value << YAML::Flow << YAML::BeginSeq
    << processing.window_start << processing.window_end << YAML::EndSeq;
  e << YAML::Key << "sampling" << YAML::Value
    << (processing.sampling == TrackingSampling::kPaper ? "paper" : "mesh");
  e << YAML::Key << "ik_cutoff_hz" << YAML::Value << processing.ik_cutoff_hz;
  e << YAML::Key << "acceleration_cutoff_hz" << YAML::Value << processing.acceleration_cutoff_hz;
  if (!processing.columns.empty()) {
    e << YAML::Key << "columns" << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (const auto& [name, column] : processing.columns) e << YAML::Key << name << YAML::Value << column;
    e << YAML::EndMap;
  }
  e << YAML::Key << "untracked" << YAML::Value << YAML::Flow << o.untracked_coordinates;
  e << YAML::EndMap;

  const Tracking3dWeights& w = o.weights;
  const ContactCalibration& c = o.calibration;
  e << YAML::Key << "ocp" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "weights" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
    << "coordinates" << YAML::Value << w.coordinates << YAML::Key << "grf" << YAML::Value << w.grf
    << YAML::Key << "grm" << YAML::Value << w.grm << YAML::Key << "torques" << YAML::Value
    << w.torques << YAML::Key << "activations" << YAML::Value << w.activations << YAML::Key
    << "controls" << YAML::Value << w.controls << YAML::EndMap;
  e << YAML::Key << "torque_scale" << YAML::Value << o.torque_scale;
  std::vector<std::string> free;
  if (c.x) free.push_back("x");
  if (c.z) free.push_back("z");
  if (c.radius) free.push_back("radius");
  e << YAML::Key << "calibration" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "free" << YAML::Value << YAML::Flow << free;
  e << YAML::Key << "location_deviation" << YAML::Value << c.location_deviation;
  e << YAML::Key << "radius" << YAML::Value << YAML::Flow << YAML::BeginSeq << c.radius_lower
    << c.radius_upper << YAML::EndSeq;
  e << YAML::EndMap << YAML::EndMap;
}

void Tracking3dSection::emit_guess(YAML::Emitter& e) const {
  e << YAML::Key << "initial_guess" << YAML::Value << YAML::BeginMap;
  emit_guess_from(e);
  e << YAML::Key << "number" << YAML::Value << guess.number;
  e << YAML::Key << "pelvis_height" << YAML::Value << guess.pelvis_height;
  if (guess.number == 3) {
    e << YAML::Key << "muscles" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "activation" << YAML::Value << files.activation;
    e << YAML::Key << "tendon_force" << YAML::Value << files.tendon_force;
    e << YAML::Key << "activation_rate" << YAML::Value << files.activation_rate;
    e << YAML::Key << "tendon_force_rate" << YAML::Value << files.tendon_force_rate;
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
}

}  // namespace gaitopt
