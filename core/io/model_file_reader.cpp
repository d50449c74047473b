// Reading gaitopt's model YAML (docs/models.md): one reader per section, each checking its
// keys with MapReader so that every error names the file, line, key path and expectation.

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>

#include "core/common/error.hpp"
#include "core/common/warning.hpp"
#include "core/dynamics/body_inertia.hpp"
#include "core/io/model_file.hpp"
#include "core/io/yaml_reader.hpp"

namespace gaitopt {
namespace {

// Why an inertia (about the COM) cannot be a rigid body's, or "" when it can: its principal
// moments must be non-negative and each at most the sum of the other two.
std::string inertia_problem(const Mat3<double>& inertia) {
  const std::array<double, 3> p = principal_moments(inertia);
  const double tol = 1e-9 * std::max(1e-12, std::abs(p[0]) + std::abs(p[1]) + std::abs(p[2]));
  if (p[0] < -tol) {
    return fmt::format("expected a positive semi-definite inertia; its principal moments are "
                       "{:.6g}, {:.6g}, {:.6g}", p[0], p[1], p[2]);
  }
  if (p[2] > p[0] + p[1] + tol) {
    return fmt::format("expected principal moments that satisfy the triangle inequality; {:.6g} > "
                       "{:.6g} + {:.6g}", p[2], p[0], p[1]);
  }
  return "";
}

SimmSpline read_spline(MapReader& r) {
  try {
    return SimmSpline(r.numbers("x", 0), r.numbers("y", 0));
  } catch (const Error& e) {
    r.fail("x", e.what());
  }
}

// The sections in the file's order; each later one refers to the names of earlier ones.
class ModelReader {
 public:
  explicit ModelReader(MapReader& top) : top_(top) {}

  ModelFile read() {
    m_.name = top_.string("name", "");
    const auto g = top_.numbers("gravity", 3);
    m_.gravity = {g[0], g[1], g[2]};
    const GravityCheck gravity = check_gravity(m_.gravity);
    if (!gravity.error.empty()) top_.fail("gravity", gravity.error);
    if (!gravity.warning.empty()) warn_once(fmt::format("{}: {}", top_.location("gravity"), gravity.warning));
    for (MapReader c : top_.list_of_maps("coordinates")) read_coordinate(c);
    for (MapReader b : top_.list_of_maps("bodies")) read_body(b);
    has_joint_.assign(m_.bodies.size(), false);
    for (MapReader j : top_.list_of_maps("joints")) read_joint(j);
    for (std::size_t b = 0; b < m_.bodies.size(); ++b) {
      if (!has_joint_[b]) top_.fail("joints", fmt::format("body '{}' has no joint", m_.bodies[b].name));
    }
    for (MapReader mr : top_.list_of_maps("muscles")) file_.muscles.push_back(read_muscle(mr));
    for (MapReader cr : top_.list_of_maps("contacts")) file_.contacts.push_back(read_contact(cr));
    for (MapReader ar : top_.list_of_maps("actuators")) file_.actuators.push_back(read_actuator(ar));
    top_.finish();
    file_.model = std::move(m_);
    return std::move(file_);
  }

 private:
  void read_coordinate(MapReader& c) {
    Coordinate co;
    co.name = c.string("name", "");
    if (co.name.empty() || coordinate_of_.count(co.name)) c.fail("name", "expected a unique coordinate name");
    co.default_value = c.number("default", 0.0, -1e9, 1e9);
    const auto range = c.numbers("range", 2);
    co.range_min = range[0];
    co.range_max = range[1];
    if (range[0] > range[1]) c.fail("range", "expected [lower, upper] with lower ≤ upper");
    co.locked = c.boolean("locked", false);
    co.rotational = c.boolean("rotational", true);
    c.finish();
    coordinate_of_[co.name] = static_cast<int>(m_.coordinates.size());
    coordinate_names_.push_back(co.name);
    m_.coordinates.push_back(co);
  }

  void read_body(MapReader& b) {
    Body body;
    body.name = b.string("name", "");
    if (body.name.empty() || body_of_.count(body.name)) b.fail("name", "expected a unique body name");
    body.mass = b.number("mass", 0.0, 0.0, 1e6);
    const auto com = b.numbers("com", 3);
    body.com = {com[0], com[1], com[2]};
    const auto I = b.numbers("inertia", 6);  // Ixx Iyy Izz Ixy Ixz Iyz about the COM
    body.inertia = inertia_from_moments(I.data());
    if (const std::string problem = inertia_problem(body.inertia); !problem.empty()) b.fail("inertia", problem);
    b.finish();
    body_of_[body.name] = static_cast<int>(m_.bodies.size());
    body_names_.push_back(body.name);
    m_.bodies.push_back(body);
  }

  static Transform read_frame(MapReader f) {
    Transform t;
    const auto p = f.numbers("translation", 3);
    const auto R = f.numbers("rotation", 9);
    t.p = {p[0], p[1], p[2]};
    for (int i = 0; i < 9; ++i) t.R.m[i / 3][i % 3] = R[i];
    f.finish();
    return t;
  }

  // The coordinate a key names; its error lists the coordinates in model order, or (an axis's)
  // alphabetically.
  int coordinate(MapReader& r, bool alphabetical = false) {
    std::vector<std::string> names = coordinate_names_;
    if (alphabetical) std::sort(names.begin(), names.end());
    return coordinate_of_.at(r.choice("coordinate", "", names));
  }

  void read_axis(MapReader& a, Joint& j) {
    const std::string slot = a.choice("slot", "", std::vector<std::string>(kAxisSlots, kAxisSlots + 6));
    const int k = static_cast<int>(std::find(kAxisSlots, kAxisSlots + 6, slot) - kAxisSlots);
    const auto axis = a.numbers("axis", 3);
    j.axes[k].axis = {axis[0], axis[1], axis[2]};
    const std::string kind = a.choice("function", "", {"constant", "linear", "polynomial", "spline"});
    AxisFunction& f = j.axes[k].function;
    f.kind = kind == "constant" ? AxisFunction::Kind::kConstant
             : kind == "linear" ? AxisFunction::Kind::kLinear
             : kind == "spline" ? AxisFunction::Kind::kSpline : AxisFunction::Kind::kPolynomial;
    if (kind == "spline") {
      f.coefficients.clear();
      f.spline = read_spline(a);
    } else {
      f.coefficients = a.numbers("coefficients", kind == "constant" ? 1 : (kind == "linear" ? 2 : 0));
    }
    f.coordinate = kind == "constant" ? -1 : coordinate(a, /*alphabetical=*/true);
    a.finish();
  }

  void read_joint(MapReader& jr) {
    Joint j;
    j.name = jr.string("name", "");
    const std::string parent = jr.choice("parent", "", body_names_);
    const std::string child = jr.choice("child", "", body_names_);
    j.parent = body_of_.at(parent);
    j.child = body_of_.at(child);
    if (j.child < 0 || has_joint_[j.child]) jr.fail("child", "expected a body that has no joint yet");
    if (j.parent >= 0 && !has_joint_[j.parent]) jr.fail("parent", "expected a body whose joint comes earlier in the list");
    has_joint_[j.child] = true;
    j.X_PF = read_frame(jr.map("parent_frame"));
    j.X_BM = read_frame(jr.map("child_frame"));
    for (auto& ax : j.axes) ax.function = {AxisFunction::Kind::kConstant, -1, {0.0}};
    for (MapReader a : jr.list_of_maps("axes")) read_axis(a, j);
    jr.finish();
    m_.joints.push_back(j);
  }

  CoordinateFunction read_function(MapReader f) {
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
      cf.spline = read_spline(f);
    }
    cf.scale = f.number("scale", 1.0, -1e9, 1e9);
    f.finish();
    return cf;
  }

  PathPoint read_path_point(MapReader& pr) {
    PathPoint pp;
    pp.name = pr.string("name", "");
    pp.body = body_of_.at(pr.choice("body", "", body_names_));
    if (pr.has("moving")) {
      pp.kind = PathPoint::Kind::kMoving;
      const auto fs = pr.list_of_maps("moving");
      if (fs.size() != 3) pr.fail("moving", "expected three functions (x, y, z)");
      for (int k = 0; k < 3; ++k) pp.moving[k] = read_function(fs[k]);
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
    return pp;
  }

  Muscle read_muscle(MapReader& mr) {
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
    for (MapReader pr : mr.list_of_maps("path")) mu.path.push_back(read_path_point(pr));
    if (mu.path.size() < 2) mr.fail("path", "expected at least two path points");
    mr.finish();
    return mu;
  }

  ContactSphere read_contact(MapReader& cr) {
    ContactSphere c;
    c.name = cr.string("name", "");
    c.body = body_of_.at(cr.choice("body", "", body_names_));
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
    return c;
  }

  CoordinateActuatorSpec read_actuator(MapReader& ar) {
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
    return a;
  }

  MapReader& top_;
  MultibodyModel m_;
  ModelFile file_;
  std::map<std::string, int> coordinate_of_, body_of_{{"ground", -1}};
  std::vector<std::string> coordinate_names_, body_names_{"ground"};
  std::vector<bool> has_joint_;
};

}  // namespace

ModelFile read_model_file(const std::string& path) {
  const YAML::Node root = load_yaml_file(path, "model file");
  auto source = std::make_shared<SpecSource>();
  source->file = path;
  source->base_dir = std::filesystem::path(path).parent_path().string();
  MapReader top(root, "", source);
  return ModelReader(top).read();
}

}  // namespace gaitopt
