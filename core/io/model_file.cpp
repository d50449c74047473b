#include "core/io/model_file.hpp"

#include <Eigen/Dense>

#include <filesystem>
#include <fstream>
#include <map>

#include <yaml-cpp/yaml.h>

#include "core/common/error.hpp"
#include "core/io/osim_import.hpp"
#include "core/io/yaml_reader.hpp"

namespace gaitopt {
namespace {

const char* kSlots[6] = {"rotation1", "rotation2", "rotation3", "translation1", "translation2", "translation3"};

void emit_vec(YAML::Emitter& e, const Vec3<double>& v) {
  e << YAML::Flow << YAML::BeginSeq << v.x << v.y << v.z << YAML::EndSeq;
}
void emit_frame(YAML::Emitter& e, const Transform& t) {
  e << YAML::Flow << YAML::BeginMap << YAML::Key << "translation" << YAML::Value;
  emit_vec(e, t.p);
  e << YAML::Key << "rotation" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const auto& row : t.R.m)
    for (double v : row) e << v;
  e << YAML::EndSeq << YAML::EndMap;
}

void emit_function(YAML::Emitter& e, const CoordinateFunction& f, const MultibodyModel& m) {
  e << YAML::Flow << YAML::BeginMap;
  switch (f.kind) {
    case CoordinateFunction::Kind::kConstant:
      e << YAML::Key << "function" << YAML::Value << "constant" << YAML::Key << "value" << YAML::Value << f.constant;
      break;
    case CoordinateFunction::Kind::kLinear:
      e << YAML::Key << "function" << YAML::Value << "linear" << YAML::Key << "coordinate" << YAML::Value
        << m.coordinates[f.coordinate].name << YAML::Key << "coefficients" << YAML::Value << YAML::Flow
        << YAML::BeginSeq << f.slope << f.intercept << YAML::EndSeq;
      break;
    case CoordinateFunction::Kind::kSpline:
      e << YAML::Key << "function" << YAML::Value << "spline" << YAML::Key << "coordinate" << YAML::Value
        << m.coordinates[f.coordinate].name << YAML::Key << "x" << YAML::Value << YAML::Flow << f.spline.x()
        << YAML::Key << "y" << YAML::Value << YAML::Flow << f.spline.y();
      break;
  }
  if (f.scale != 1.0) e << YAML::Key << "scale" << YAML::Value << f.scale;
  e << YAML::EndMap;
}

void emit_muscles(YAML::Emitter& e, const MultibodyModel& m, const std::vector<Muscle>& muscles) {
  e << YAML::Key << "muscles" << YAML::Value << YAML::BeginSeq;
  for (const Muscle& mu : muscles) {
    const MuscleParameters& p = mu.parameters;
    e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << mu.name << YAML::Key << "type"
      << YAML::Value << mu.type << YAML::Key << "max_isometric_force" << YAML::Value << p.max_isometric_force
      << YAML::Key << "optimal_fiber_length" << YAML::Value << p.optimal_fiber_length << YAML::Key
      << "tendon_slack_length" << YAML::Value << p.tendon_slack_length << YAML::Key << "pennation_angle"
      << YAML::Value << p.pennation_angle << YAML::Key << "max_contraction_velocity" << YAML::Value
      << p.max_contraction_velocity << YAML::Key << "path" << YAML::Value << YAML::BeginSeq;
    for (const PathPoint& pp : mu.path) {
      e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << pp.name << YAML::Key << "body"
        << YAML::Value << (pp.body < 0 ? std::string("ground") : m.bodies[pp.body].name);
      if (pp.kind == PathPoint::Kind::kMoving) {
        e << YAML::Key << "moving" << YAML::Value << YAML::BeginSeq;
        for (const auto& f : pp.moving) emit_function(e, f, m);
        e << YAML::EndSeq;
      } else {
        e << YAML::Key << "location" << YAML::Value;
        emit_vec(e, pp.location);
      }
      if (pp.kind == PathPoint::Kind::kConditional) {
        e << YAML::Key << "conditional" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
          << "coordinate" << YAML::Value << m.coordinates[pp.coordinate].name << YAML::Key << "range"
          << YAML::Value << YAML::Flow << YAML::BeginSeq << pp.range_min << pp.range_max << YAML::EndSeq
          << YAML::EndMap;
      }
      e << YAML::EndMap;
    }
    e << YAML::EndSeq << YAML::EndMap;
  }
  e << YAML::EndSeq;
}

}  // namespace

void emit_contacts_and_actuators(YAML::Emitter& e, const ModelFile& f) {
  const MultibodyModel& m = f.model;
  if (!f.contacts.empty()) {
    e << YAML::Key << "contacts" << YAML::Value << YAML::BeginSeq;
    for (const ContactSphere& c : f.contacts) {
      const SmoothContactParameters& p = c.parameters;
      e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << c.name << YAML::Key << "body"
        << YAML::Value << (c.body < 0 ? std::string("ground") : m.bodies[c.body].name) << YAML::Key
        << "center" << YAML::Value;
      emit_vec(e, c.center);
      e << YAML::Key << "radius" << YAML::Value << c.radius << YAML::Key << "normal" << YAML::Value;
      emit_vec(e, c.normal);
      e << YAML::Key << "offset" << YAML::Value << c.offset << YAML::Key << "stiffness" << YAML::Value
        << p.stiffness << YAML::Key << "dissipation" << YAML::Value << p.dissipation << YAML::Key
        << "static_friction" << YAML::Value << p.static_friction << YAML::Key << "dynamic_friction"
        << YAML::Value << p.dynamic_friction << YAML::Key << "viscous_friction" << YAML::Value
        << p.viscous_friction << YAML::Key << "transition_velocity" << YAML::Value << p.transition_velocity
        << YAML::Key << "epsilon" << YAML::Value << p.epsilon << YAML::Key << "hertz_smoothing"
        << YAML::Value << p.hertz_smoothing << YAML::Key << "hunt_crossley_smoothing" << YAML::Value
        << p.hunt_crossley_smoothing << YAML::EndMap;
    }
    e << YAML::EndSeq;
  }
  if (!f.actuators.empty()) {
    e << YAML::Key << "actuators" << YAML::Value << YAML::BeginSeq;
    for (const auto& a : f.actuators) {
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << a.name << YAML::Key
        << "coordinate" << YAML::Value << m.coordinates[a.coordinate].name << YAML::Key << "optimal_force"
        << YAML::Value << a.optimal_force << YAML::Key << "control" << YAML::Value << YAML::Flow
        << YAML::BeginSeq << a.min_control << a.max_control << YAML::EndSeq;
      if (a.activation_dynamics) {
        e << YAML::Key << "activation_time_constant" << YAML::Value << a.activation_time_constant
          << YAML::Key << "default_activation" << YAML::Value << a.default_activation;
      }
      e << YAML::EndMap;
    }
    e << YAML::EndSeq;
  }
}

std::string model_yaml(const ModelFile& file, const std::string& origin) {
  const MultibodyModel& m = file.model;
  const std::vector<Muscle>& muscles = file.muscles;
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << m.name;
  e << YAML::Key << "gravity" << YAML::Value;
  emit_vec(e, m.gravity);
  e << YAML::Key << "coordinates" << YAML::Value << YAML::BeginSeq;
  for (const auto& c : m.coordinates) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << c.name << YAML::Key
      << "default" << YAML::Value << c.default_value << YAML::Key << "range" << YAML::Value
      << YAML::Flow << YAML::BeginSeq << c.range_min << c.range_max << YAML::EndSeq << YAML::Key
      << "locked" << YAML::Value << c.locked << YAML::Key << "rotational" << YAML::Value
      << c.rotational << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "bodies" << YAML::Value << YAML::BeginSeq;
  for (const auto& b : m.bodies) {
    const auto& I = b.inertia.m;
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << b.name << YAML::Key
      << "mass" << YAML::Value << b.mass << YAML::Key << "com" << YAML::Value;
    emit_vec(e, b.com);
    e << YAML::Key << "inertia" << YAML::Value << YAML::Flow << YAML::BeginSeq << I[0][0] << I[1][1]
      << I[2][2] << I[0][1] << I[0][2] << I[1][2] << YAML::EndSeq << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "joints" << YAML::Value << YAML::BeginSeq;
  for (const auto& j : m.joints) {
    e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << j.name;
    e << YAML::Key << "parent" << YAML::Value << (j.parent < 0 ? std::string("ground") : m.bodies[j.parent].name);
    e << YAML::Key << "child" << YAML::Value << m.bodies[j.child].name;
    e << YAML::Key << "parent_frame" << YAML::Value;
    emit_frame(e, j.X_PF);
    e << YAML::Key << "child_frame" << YAML::Value;
    emit_frame(e, j.X_BM);
    e << YAML::Key << "axes" << YAML::Value << YAML::BeginSeq;
    for (int k = 0; k < 6; ++k) {
      const AxisFunction& f = j.axes[k].function;
      const bool unused = f.kind == AxisFunction::Kind::kConstant && (f.coefficients.empty() || f.coefficients[0] == 0.0);
      if (unused) continue;
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "slot" << YAML::Value << kSlots[k]
        << YAML::Key << "axis" << YAML::Value;
      emit_vec(e, j.axes[k].axis);
      const char* kind = f.kind == AxisFunction::Kind::kConstant ? "constant"
                         : f.kind == AxisFunction::Kind::kLinear   ? "linear"
                         : f.kind == AxisFunction::Kind::kSpline   ? "spline"
                                                                   : "polynomial";
      e << YAML::Key << "function" << YAML::Value << kind;
      if (f.coordinate >= 0) e << YAML::Key << "coordinate" << YAML::Value << m.coordinates[f.coordinate].name;
      if (f.kind == AxisFunction::Kind::kSpline) {
        e << YAML::Key << "x" << YAML::Value << YAML::Flow << f.spline.x() << YAML::Key << "y"
          << YAML::Value << YAML::Flow << f.spline.y() << YAML::EndMap;
        continue;
      }
      e << YAML::Key << "coefficients" << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (double c : f.coefficients) e << c;
      e << YAML::EndSeq << YAML::EndMap;
    }
    e << YAML::EndSeq << YAML::EndMap;
  }
  e << YAML::EndSeq;
  if (!muscles.empty()) emit_muscles(e, m, muscles);
  emit_contacts_and_actuators(e, file);
  e << YAML::EndMap;
  return fmt::format("# gaitopt model (docs/models.md), generated by gaitopt import-osim from {}\n{}\n",
                     origin, e.c_str());
}

void write_model_yaml(const ModelFile& file, const std::string& path, const std::string& origin) {
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  std::ofstream out(path);
  if (!out) throw Error(fmt::format("{}: cannot write the model file", path));
  out << model_yaml(file, origin);
}

namespace {

// Why an inertia (about the COM) cannot be a rigid body's, or "" when it can: its principal
// moments must be non-negative and each at most the sum of the other two.
std::string inertia_problem(const Mat3<double>& inertia) {
  Eigen::Matrix3d J;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) J(i, j) = inertia.m[i][j];
  const Eigen::Vector3d p = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(J, Eigen::EigenvaluesOnly).eigenvalues();
  const double tol = 1e-9 * std::max(1e-12, p.cwiseAbs().sum());
  if (p.minCoeff() < -tol) {
    return fmt::format("expected a positive semi-definite inertia; its principal moments are "
                       "{:.6g}, {:.6g}, {:.6g}", p[0], p[1], p[2]);
  }
  if (p[2] > p[0] + p[1] + tol) {
    return fmt::format("expected principal moments that satisfy the triangle inequality; {:.6g} > "
                       "{:.6g} + {:.6g}", p[2], p[0], p[1]);
  }
  return "";
}

}  // namespace

ModelFile read_model_file(const std::string& path) {
  const YAML::Node root = load_yaml_file(path, "model file");
  auto source = std::make_shared<SpecSource>();
  source->file = path;
  source->base_dir = std::filesystem::path(path).parent_path().string();
  MapReader top(root, "", source);
  MultibodyModel m;
  m.name = top.string("name", "");
  const auto g = top.numbers("gravity", 3);
  m.gravity = {g[0], g[1], g[2]};
  std::map<std::string, int> coordinate_of, body_of{{"ground", -1}};
  for (MapReader c : top.list_of_maps("coordinates")) {
    Coordinate co;
    co.name = c.string("name", "");
    if (co.name.empty() || coordinate_of.count(co.name)) c.fail("name", "expected a unique coordinate name");
    co.default_value = c.number("default", 0.0, -1e9, 1e9);
    const auto range = c.numbers("range", 2);
    co.range_min = range[0];
    co.range_max = range[1];
    if (range[0] > range[1]) c.fail("range", "expected [lower, upper] with lower ≤ upper");
    co.locked = c.boolean("locked", false);
    co.rotational = c.boolean("rotational", true);
    c.finish();
    coordinate_of[co.name] = static_cast<int>(m.coordinates.size());
    m.coordinates.push_back(co);
  }
  for (MapReader b : top.list_of_maps("bodies")) {
    Body body;
    body.name = b.string("name", "");
    if (body.name.empty() || body_of.count(body.name)) b.fail("name", "expected a unique body name");
    body.mass = b.number("mass", 0.0, 0.0, 1e6);
    const auto com = b.numbers("com", 3);
    body.com = {com[0], com[1], com[2]};
    const auto I = b.numbers("inertia", 6);  // Ixx Iyy Izz Ixy Ixz Iyz about the COM
    body.inertia = inertia_from_moments(I.data());
    if (const std::string problem = inertia_problem(body.inertia); !problem.empty()) b.fail("inertia", problem);
    b.finish();
    body_of[body.name] = static_cast<int>(m.bodies.size());
    m.bodies.push_back(body);
  }
  auto frame = [](MapReader f) {
    Transform t;
    const auto p = f.numbers("translation", 3);
    const auto R = f.numbers("rotation", 9);
    t.p = {p[0], p[1], p[2]};
    for (int i = 0; i < 9; ++i) t.R.m[i / 3][i % 3] = R[i];
    f.finish();
    return t;
  };
  std::vector<bool> has_joint(m.bodies.size(), false);
  for (MapReader jr : top.list_of_maps("joints")) {
    Joint j;
    j.name = jr.string("name", "");
    const std::vector<std::string> bodies = [&] {
      std::vector<std::string> names{"ground"};
      for (const auto& b : m.bodies) names.push_back(b.name);
      return names;
    }();
    const std::string parent = jr.choice("parent", "", bodies);
    const std::string child = jr.choice("child", "", bodies);
    j.parent = body_of.at(parent);
    j.child = body_of.at(child);
    if (j.child < 0 || has_joint[j.child]) jr.fail("child", "expected a body that has no joint yet");
    if (j.parent >= 0 && !has_joint[j.parent]) jr.fail("parent", "expected a body whose joint comes earlier in the list");
    has_joint[j.child] = true;
    j.X_PF = frame(jr.map("parent_frame"));
    j.X_BM = frame(jr.map("child_frame"));
    for (auto& ax : j.axes) ax.function = {AxisFunction::Kind::kConstant, -1, {0.0}};
    std::vector<std::string> names;
    for (const auto& [name, index] : coordinate_of) names.push_back(name);
    for (MapReader a : jr.list_of_maps("axes")) {
      const std::string slot = a.choice("slot", "", std::vector<std::string>(kSlots, kSlots + 6));
      const int k = static_cast<int>(std::find(kSlots, kSlots + 6, slot) - kSlots);
      const auto axis = a.numbers("axis", 3);
      j.axes[k].axis = {axis[0], axis[1], axis[2]};
      const std::string kind = a.choice("function", "", {"constant", "linear", "polynomial", "spline"});
      AxisFunction& f = j.axes[k].function;
      f.kind = kind == "constant" ? AxisFunction::Kind::kConstant
               : kind == "linear" ? AxisFunction::Kind::kLinear
               : kind == "spline" ? AxisFunction::Kind::kSpline : AxisFunction::Kind::kPolynomial;
      if (kind == "spline") {
        f.coefficients.clear();
        try {
          f.spline = SimmSpline(a.numbers("x", 0), a.numbers("y", 0));
        } catch (const Error& e) {
          a.fail("x", e.what());
        }
      } else {
        f.coefficients = a.numbers("coefficients", kind == "constant" ? 1 : (kind == "linear" ? 2 : 0));
      }
      f.coordinate = kind == "constant" ? -1 : coordinate_of.at(a.choice("coordinate", "", names));
      a.finish();
    }
    jr.finish();
    m.joints.push_back(j);
  }
  for (std::size_t b = 0; b < m.bodies.size(); ++b) {
    if (!has_joint[b]) top.fail("joints", fmt::format("body '{}' has no joint", m.bodies[b].name));
  }
  ModelFile file;
  std::vector<std::string> coordinate_names, body_names{"ground"};
  for (const auto& c : m.coordinates) coordinate_names.push_back(c.name);
  for (const auto& b : m.bodies) body_names.push_back(b.name);
  auto coordinate = [&](MapReader& r) { return coordinate_of.at(r.choice("coordinate", "", coordinate_names)); };
  auto function = [&](MapReader f) {
    CoordinateFunction cf;
    const std::string kind = f.choice("function", "", {"constant", "linear", "spline"});
    if (kind == "constant") {
      cf.constant = f.number("value", 0, -1e9, 1e9);
    } else if (kind == "linear") {
      cf.kind = CoordinateFunction::Kind::kLinear;
      cf.coordinate = coordinate(f);
      const auto c = f.numbers("coefficients", 2);
      cf.slope = c[0];
      cf.intercept = c[1];
    } else {
      cf.kind = CoordinateFunction::Kind::kSpline;
      cf.coordinate = coordinate(f);
      try {
        cf.spline = SimmSpline(f.numbers("x", 0), f.numbers("y", 0));
      } catch (const Error& e) {
        f.fail("x", e.what());
      }
    }
    cf.scale = f.number("scale", 1.0, -1e9, 1e9);
    f.finish();
    return cf;
  };
  for (MapReader mr : top.list_of_maps("muscles")) {
    Muscle mu;
    mu.name = mr.string("name", "");
    mu.type = mr.string("type", "");
    MuscleParameters& p = mu.parameters;
    p.max_isometric_force = mr.number("max_isometric_force", 0, 0, 1e7);
    p.optimal_fiber_length = mr.number("optimal_fiber_length", 0, 0, 10);
    p.tendon_slack_length = mr.number("tendon_slack_length", 0, 0, 10);
    p.pennation_angle = mr.number("pennation_angle", 0, -2, 2);
    for (const auto& [key, value] : {std::pair{"max_isometric_force", p.max_isometric_force},
                                     std::pair{"optimal_fiber_length", p.optimal_fiber_length},
                                     std::pair{"tendon_slack_length", p.tendon_slack_length}}) {
      if (!(value > 0)) mr.fail(key, fmt::format("expected a positive value for muscle '{}', got {}", mu.name, value));
    }
    p.max_contraction_velocity = mr.number("max_contraction_velocity", 0, 0, 100);
    for (MapReader pr : mr.list_of_maps("path")) {
      PathPoint pp;
      pp.name = pr.string("name", "");
      pp.body = body_of.at(pr.choice("body", "", body_names));
      if (pr.has("moving")) {
        pp.kind = PathPoint::Kind::kMoving;
        const auto fs = pr.list_of_maps("moving");
        if (fs.size() != 3) pr.fail("moving", "expected three functions (x, y, z)");
        for (int k = 0; k < 3; ++k) pp.moving[k] = function(fs[k]);
      } else {
        pr.list_of_maps("moving");
        const auto loc = pr.numbers("location", 3);
        pp.location = {loc[0], loc[1], loc[2]};
      }
      MapReader cond = pr.map("conditional");
      if (pr.has("conditional")) {
        pp.kind = PathPoint::Kind::kConditional;
        pp.coordinate = coordinate(cond);
        const auto r = cond.numbers("range", 2);
        pp.range_min = r[0];
        pp.range_max = r[1];
        cond.finish();
      }
      pr.finish();
      mu.path.push_back(std::move(pp));
    }
    if (mu.path.size() < 2) mr.fail("path", "expected at least two path points");
    mr.finish();
    file.muscles.push_back(std::move(mu));
  }
  for (MapReader cr : top.list_of_maps("contacts")) {
    ContactSphere c;
    c.name = cr.string("name", "");
    c.body = body_of.at(cr.choice("body", "", body_names));
    const auto center = cr.numbers("center", 3);
    c.center = {center[0], center[1], center[2]};
    c.radius = cr.number("radius", 0, 0, 10);
    const auto n = cr.numbers("normal", 3);
    c.normal = {n[0], n[1], n[2]};
    c.offset = cr.number("offset", 0, -1e3, 1e3);
    SmoothContactParameters& p = c.parameters;
    p.stiffness = cr.number("stiffness", p.stiffness, 0, 1e12);
    p.dissipation = cr.number("dissipation", p.dissipation, 0, 1e6);
    p.static_friction = cr.number("static_friction", p.static_friction, 0, 10);
    p.dynamic_friction = cr.number("dynamic_friction", p.dynamic_friction, 0, 10);
    p.viscous_friction = cr.number("viscous_friction", p.viscous_friction, 0, 1e3);
    p.transition_velocity = cr.number("transition_velocity", p.transition_velocity, 1e-9, 1e3);
    p.epsilon = cr.number("epsilon", p.epsilon, 0, 1);
    p.hertz_smoothing = cr.number("hertz_smoothing", p.hertz_smoothing, 0, 1e9);
    p.hunt_crossley_smoothing = cr.number("hunt_crossley_smoothing", p.hunt_crossley_smoothing, 0, 1e9);
    cr.finish();
    file.contacts.push_back(c);
  }
  for (MapReader ar : top.list_of_maps("actuators")) {
    CoordinateActuatorSpec a;
    a.name = ar.string("name", "");
    a.coordinate = coordinate(ar);
    a.optimal_force = ar.number("optimal_force", 1, 0, 1e9);
    const auto control = ar.numbers("control", 2);
    a.min_control = control[0];
    a.max_control = control[1];
    if (control[0] > control[1]) ar.fail("control", "expected [lower, upper] with lower ≤ upper");
    if (ar.has("activation_time_constant")) {
      a.activation_dynamics = true;
      a.activation_time_constant = ar.number("activation_time_constant", 0.01, 1e-6, 10);
      a.default_activation = ar.number("default_activation", 0.5, -1e9, 1e9);
    }
    ar.finish();
    file.actuators.push_back(a);
  }
  top.finish();
  file.model = std::move(m);
  return file;
}

ModelFile load_model(const std::string& path) {
  if (std::filesystem::path(path).extension() == ".osim") {
    OsimImport imp = import_osim(path);
    return {std::move(imp.model), std::move(imp.muscles), std::move(imp.contacts), std::move(imp.actuators)};
  }
  return read_model_file(path);
}

}  // namespace gaitopt
