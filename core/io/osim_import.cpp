#include "core/io/osim_import.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <fmt/ranges.h>
#include <pugixml.hpp>

#include "core/common/error.hpp"
#include "core/dynamics/body_inertia.hpp"

namespace gaitopt {
namespace {

std::string trimmed(const char* s) {
  std::string t(s);
  const auto b = t.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return t.substr(b, t.find_last_not_of(" \t\r\n") - b + 1);
}

class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(fmt::format("{}: cannot open the model file", path));
    std::stringstream s;
    s << in.rdbuf();
    text_ = s.str();
    const pugi::xml_parse_result r = doc_.load_buffer(text_.data(), text_.size());
    if (!r) {
      throw Error(fmt::format("{}:{}: not valid XML: {}", path, line_of(r.offset), r.description()));
    }
  }

  const pugi::xml_document& doc() const { return doc_; }
  int line(const pugi::xml_node& n) const { return line_of(n.offset_debug()); }

  [[noreturn]] void fail(const pugi::xml_node& n, const std::string& what) const {
    throw Error(fmt::format("{}:{}: {} '{}': {}", path_, line(n), n.name(),
                            n.attribute("name").as_string(), what));
  }

  std::vector<double> numbers(const pugi::xml_node& owner, const char* child, std::size_t count) const {
    const pugi::xml_node n = owner.child(child);
    std::vector<double> v;
    std::stringstream s(n.child_value());
    for (std::string word; s >> word;) {
      char* end = nullptr;
      v.push_back(std::strtod(word.c_str(), &end));
      if (end != word.c_str() + word.size() || !std::isfinite(v.back())) {
        fail(owner, fmt::format("<{}> should hold finite numbers, has '{}'", child, word));
      }
    }
    if (count > 0 && v.size() != count) {
      fail(owner, fmt::format("<{}> should hold {} numbers, has {}", child, count, v.size()));
    }
    return v;
  }
  /// The finite number held by `owner`'s element `child`; `fallback` when the element is absent
  /// or empty, an error naming the line when there is no fallback or the text is no number.
  double number(const pugi::xml_node& owner, const char* child, std::optional<double> fallback = {}) const {
    const std::string text = trimmed(owner.child(child).child_value());
    if (text.empty()) {
      if (fallback) return *fallback;
      fail(owner, fmt::format("<{}> is missing: expected a number", child));
    }
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || !std::isfinite(v)) {
      fail(owner, fmt::format("<{}> should be a finite number, is '{}'", child, text));
    }
    return v;
  }
  Vec3<double> vec3(const pugi::xml_node& owner, const char* child, Vec3<double> fallback = {0, 0, 0}) const {
    if (!owner.child(child)) return fallback;
    const auto v = numbers(owner, child, 3);
    return {v[0], v[1], v[2]};
  }

 private:
  int line_of(std::ptrdiff_t offset) const {
    if (offset < 0) return 0;
    return 1 + static_cast<int>(std::count(text_.begin(), text_.begin() + std::min<std::ptrdiff_t>(offset, text_.size()), '\n'));
  }
  std::string path_, text_;
  pugi::xml_document doc_;
};

// The 4.x socket's value, else the 3.x element's: the two formats name references differently.
std::string socket_or(const pugi::xml_node& n, const std::string& socket, const std::string& v3) {
  return n.child(socket.c_str()) ? trimmed(n.child_value(socket.c_str())) : trimmed(n.child_value(v3.c_str()));
}

bool as_bool(const pugi::xml_node& n, const char* child) {
  const std::string v = trimmed(n.child_value(child));
  return v == "true" || v == "1";
}

struct JointSpec {
  pugi::xml_node node;
  std::string type, name, parent, child;
  Transform X_PF, X_BM;
  std::vector<pugi::xml_node> coordinates;
};

class Importer {
 public:
  explicit Importer(const std::string& path) : r_(path), path_(path) {}

  OsimImport run() {
    const pugi::xml_node model = r_.doc().child("OpenSimDocument").child("Model");
    if (!model) throw Error(fmt::format("{}: no <OpenSimDocument><Model> element", path_));
    out_.model.name = model.attribute("name").as_string();
    out_.model.gravity = r_.vec3(model, "gravity", {0, -9.81, 0});
    const bool v4 = static_cast<bool>(model.child("JointSet"));
    out_.format = v4 ? "4.x" : "3.x";
    std::vector<JointSpec> joints;
    for (const auto& body : model.child("BodySet").child("objects").children("Body")) {
      if (std::string(body.attribute("name").as_string()) == "ground") continue;  // 3.x lists it
      read_body(body, v4);
      if (!v4) {
        for (const auto& j : body.child("Joint").children()) joints.push_back(joint_3x(j, body));
      }
    }
    if (v4) {
      for (const auto& j : model.child("JointSet").child("objects").children()) joints.push_back(joint_4x(j));
    }
    order_and_add(joints);
    read_muscles(model);
    read_contacts_and_actuators(model);
    report_unsupported(model);
    return std::move(out_);
  }

 private:
  // An inertia no mass distribution has (a principal moment above the sum of the other two)
  // cannot be simulated: Simbody refuses it, gaitopt's model reader too. It is replaced by the
  // closest one that is a rigid body's (core/dynamics/body_inertia.hpp): the second moment of
  // mass along the offending principal axis, negative as given, becomes zero and the other two
  // are kept, so the largest principal moment and the principal axes stay and the two smaller
  // moments each rise by half the excess. Falisse et al. 2022's toes (0.179 kg; Ixx, Iyy, Izz
  // = 6.9e-5, 1.38e-4, 6.89e-4 kg·m²) keep Izz, their moment about the axis of the mtp joint (a
  // PinJoint about their z axis), and get Ixx, Iyy = 3.10e-4, 3.79e-4 kg·m², less than the rest
  // of the foot has about those axes (calcn: 9.6e-4, 2.7e-3 kg·m²). docs/models.md.
  void make_rigid_body_inertia(Body& body, int line) {
    const Mat3<double> valid = nearest_rigid_body_inertia(body.inertia);
    auto six = [](const Mat3<double>& m) {
      return std::array<double, 6>{m.m[0][0], m.m[1][1], m.m[2][2], m.m[0][1], m.m[0][2], m.m[1][2]};
    };
    const std::array<double, 6> given = six(body.inertia), made = six(valid);
    if (given == made) return;
    const std::array<double, 3> p = principal_moments(body.inertia);
    std::string change;
    const char* names[6] = {"Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz"};
    for (int k = 0; k < 6; ++k) {
      if (made[k] == given[k]) continue;
      change += fmt::format("{}{} {:+.3g}", change.empty() ? "" : ", ", names[k], made[k] - given[k]);
    }
    out_.messages.push_back(
        {ImportMessage::Severity::kWarning, body.name, "Body", line,
         fmt::format("inertia (Ixx Iyy Izz Ixy Ixz Iyz) [{:.6g}] kg·m² is no rigid body's: its "
                     "principal moments violate the triangle inequality ({:.6g} > {:.6g} + {:.6g}; "
                     "the second moment of mass along that principal axis would be {:.3g} kg·m²); "
                     "imported as the closest rigid body's, flat along that axis: [{:.6g}] "
                     "({}; docs/models.md)",
                     fmt::join(given, " "), p[2], p[0], p[1], (p[0] + p[1] - p[2]) / 2,
                     fmt::join(made, " "), change)});
    body.inertia = valid;
  }

  void read_body(const pugi::xml_node& b, bool v4) {
    Body body;
    body.name = b.attribute("name").as_string();
    body.mass = r_.number(b, "mass", 0.0);
    body.com = r_.vec3(b, "mass_center");
    double I[6] = {0, 0, 0, 0, 0, 0};  // xx yy zz xy xz yz
    if (v4) {
      const auto v = r_.numbers(b, "inertia", 6);
      std::copy(v.begin(), v.end(), I);
    } else {
      const char* names[6] = {"inertia_xx", "inertia_yy", "inertia_zz", "inertia_xy", "inertia_xz", "inertia_yz"};
      for (int k = 0; k < 6; ++k) I[k] = r_.number(b, names[k], 0.0);
    }
    body.inertia = inertia_from_moments(I);
    make_rigid_body_inertia(body, r_.line(b));
    out_.model.bodies.push_back(body);
  }

  JointSpec joint_3x(const pugi::xml_node& j, const pugi::xml_node& body) {
    JointSpec s{j, j.name(), j.attribute("name").as_string(), trimmed(j.child_value("parent_body")),
                body.attribute("name").as_string(), {}, {}, {}};
    s.X_PF = {body_fixed_xyz(r_.vec3(j, "orientation_in_parent")), r_.vec3(j, "location_in_parent")};
    s.X_BM = {body_fixed_xyz(r_.vec3(j, "orientation")), r_.vec3(j, "location")};
    for (const auto& c : j.child("CoordinateSet").child("objects").children("Coordinate")) s.coordinates.push_back(c);
    return s;
  }

  // A 4.x socket names a frame of the joint (PhysicalOffsetFrame) or a body/ground path.
  std::pair<std::string, Transform> frame(const pugi::xml_node& j, const char* socket) {
    const std::string target = trimmed(j.child_value(socket));
    for (const auto& f : j.child("frames").children("PhysicalOffsetFrame")) {
      if (f.attribute("name").as_string() != target) continue;
      return {body_of(trimmed(f.child_value("socket_parent"))),
              {body_fixed_xyz(r_.vec3(f, "orientation")), r_.vec3(f, "translation")}};
    }
    return {body_of(target), {}};
  }
  static std::string body_of(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
  }

  JointSpec joint_4x(const pugi::xml_node& j) {
    JointSpec s{j, j.name(), j.attribute("name").as_string(), "", "", {}, {}, {}};
    auto [parent, X_PF] = frame(j, "socket_parent_frame");
    auto [child, X_BM] = frame(j, "socket_child_frame");
    s.parent = parent;
    s.child = child;
    s.X_PF = X_PF;
    s.X_BM = X_BM;
    for (const auto& c : j.child("coordinates").children("Coordinate")) s.coordinates.push_back(c);
    return s;
  }

  int add_coordinate(const pugi::xml_node& c) {
    Coordinate co;
    co.name = c.attribute("name").as_string();
    co.default_value = r_.number(c, "default_value", 0.0);
    if (c.child("range")) {
      const auto v = r_.numbers(c, "range", 2);
      co.range_min = v[0];
      co.range_max = v[1];
    }
    co.locked = as_bool(c, "locked");
    out_.model.coordinates.push_back(co);
    coordinate_index_[co.name] = static_cast<int>(out_.model.coordinates.size()) - 1;
    return coordinate_index_[co.name];
  }

  // OpenSim's axis functions in gaitopt's three kinds (a MultiplierFunction scales its inner one).
  AxisFunction function_of(const pugi::xml_node& axis, int coordinate) {
    pugi::xml_node f = axis.child("function");
    if (f && !f.attribute("name")) f = f.first_child();  // 3.x wraps the function
    if (!f) f = axis.find_child([](const pugi::xml_node& n) { return std::string(n.attribute("name").as_string()) == "function"; });
    return parse_function(f, axis, coordinate, 1.0);
  }
  AxisFunction parse_function(const pugi::xml_node& f, const pugi::xml_node& axis, int coordinate, double scale) {
    const std::string type = f.name();
    if (type.empty()) return {AxisFunction::Kind::kConstant, -1, {0.0}};
    if (type == "Constant") {
      return {AxisFunction::Kind::kConstant, -1, {scale * r_.number(f, "value")}};
    }
    if (type == "MultiplierFunction") {
      pugi::xml_node inner = f.child("function");
      if (inner && !inner.attribute("name")) inner = inner.first_child();
      const double s = r_.number(f, "scale", 1.0);
      return parse_function(inner, axis, coordinate, scale * s);
    }
    if (coordinate < 0) r_.fail(axis, fmt::format("a {} needs a coordinate", type));
    if (type == "LinearFunction") {
      const auto c = r_.numbers(f, "coefficients", 2);
      return {AxisFunction::Kind::kLinear, coordinate, {scale * c[0], scale * c[1]}};
    }
    if (type == "PolynomialFunction") {
      auto c = r_.numbers(f, "coefficients", 0);  // OpenSim: highest power first
      std::reverse(c.begin(), c.end());
      for (double& x : c) x *= scale;
      return {AxisFunction::Kind::kPolynomial, coordinate, c};
    }
    if (type == "SimmSpline" || type == "NaturalCubicSpline") {
      // A spline is linear in its y values, so a MultiplierFunction's scale folds into them.
      SimmSpline inner = spline_of(f);
      std::vector<double> y = inner.y();
      for (double& v : y) v *= scale;
      AxisFunction a{AxisFunction::Kind::kSpline, coordinate, {}};
      a.spline = SimmSpline(inner.x(), std::move(y));
      return a;
    }
    r_.fail(axis, fmt::format("transform axis function {} (line {}) is not supported in joints "
                              "(supported: LinearFunction, Constant, MultiplierFunction, "
                              "PolynomialFunction, SimmSpline, NaturalCubicSpline)", type, r_.line(f)));
  }

  // A SimmSpline or NaturalCubicSpline (OpenSim computes both alike: core/common/spline.hpp).
  SimmSpline spline_of(const pugi::xml_node& f) const {
    try {
      return SimmSpline(r_.numbers(f, "x", 0), r_.numbers(f, "y", 0));
    } catch (const Error& e) {
      r_.fail(f, e.what());
    }
  }

  Joint build_joint(const JointSpec& s) {
    Joint j;
    j.name = s.name;
    j.X_PF = s.X_PF;
    j.X_BM = s.X_BM;
    for (auto& ax : j.axes) ax.function = {AxisFunction::Kind::kConstant, -1, {0.0}};
    std::vector<int> coords;
    for (const auto& c : s.coordinates) coords.push_back(add_coordinate(c));
    auto need = [&](std::size_t n) {
      if (coords.size() != n) r_.fail(s.node, fmt::format("a {} has {} coordinates, found {}", s.type, n, coords.size()));
    };
    const Vec3<double> X{1, 0, 0}, Y{0, 1, 0}, Z{0, 0, 1};
    auto linear = [](int c) { return AxisFunction{AxisFunction::Kind::kLinear, c, {1.0, 0.0}}; };
    if (s.type == "CustomJoint") {
      const char* names[6] = {"rotation1", "rotation2", "rotation3", "translation1", "translation2", "translation3"};
      for (const auto& ax : s.node.child("SpatialTransform").children("TransformAxis")) {
        const std::string name = ax.attribute("name").as_string();
        const int k = static_cast<int>(std::find(names, names + 6, name) - names);
        if (k == 6) r_.fail(ax, "unknown transform axis (expected rotation1..3, translation1..3)");
        const std::string cname = trimmed(ax.child_value("coordinates"));
        int ci = -1;
        if (!cname.empty()) {
          if (cname.find(' ') != std::string::npos) r_.fail(ax, "axes driven by several coordinates are not supported");
          if (!coordinate_index_.count(cname)) r_.fail(ax, fmt::format("coordinate '{}' is not one of the joint's", cname));
          ci = coordinate_index_[cname];
        }
        // OpenSim normalizes axes; files carry them rounded (e.g. the ankle's to 8 digits).
        Vec3<double> a = r_.vec3(ax, "axis");
        const double norm = std::sqrt(dot(a, a));
        if (norm > 0) a = Vec3<double>{a.x / norm, a.y / norm, a.z / norm};
        j.axes[k].axis = a;
        j.axes[k].function = function_of(ax, ci);
      }
      // A coordinate is translational when it drives translations only (a knee angle drives
      // its rotation and, through splines, its translations: rotational, as in OpenSim).
      for (int k = 3; k < 6; ++k) {
        const int ci = j.axes[k].function.kind == AxisFunction::Kind::kConstant ? -1 : j.axes[k].function.coordinate;
        bool drives_rotation = false;
        for (int r = 0; r < 3; ++r) {
          drives_rotation |= j.axes[r].function.kind != AxisFunction::Kind::kConstant && j.axes[r].function.coordinate == ci;
        }
        if (ci >= 0 && !drives_rotation) out_.model.coordinates[ci].rotational = false;
      }
    } else if (s.type == "PinJoint") {
      need(1);
      j.axes[0] = {Z, linear(coords[0])};
    } else if (s.type == "PlanarJoint") {
      need(3);
      j.axes[0] = {Z, linear(coords[0])};
      j.axes[3] = {X, linear(coords[1])};
      j.axes[4] = {Y, linear(coords[2])};
      out_.model.coordinates[coords[1]].rotational = out_.model.coordinates[coords[2]].rotational = false;
    } else if (s.type == "WeldJoint") {
      need(0);
    } else if (s.type == "FreeJoint") {
      need(6);
      const Vec3<double> axes[6] = {X, Y, Z, X, Y, Z};
      for (int k = 0; k < 6; ++k) j.axes[k] = {axes[k], linear(coords[k])};
      for (int k = 3; k < 6; ++k) out_.model.coordinates[coords[k]].rotational = false;
      out_.messages.push_back({ImportMessage::Severity::kWarning, s.name, s.type, r_.line(s.node),
                               "imported as body-fixed X-Y-Z rotations and ground translations "
                               "with speeds = coordinate rates (OpenSim's FreeJoint speeds differ)"});
    } else {
      r_.fail(s.node, fmt::format("joint type {} is not supported (supported: CustomJoint, PinJoint, "
                                  "PlanarJoint, WeldJoint, FreeJoint)", s.type));
    }
    return j;
  }

  // Joints in an order where every parent comes before its children.
  void order_and_add(const std::vector<JointSpec>& joints) {
    std::set<std::string> placed{"ground"};
    std::vector<bool> done(joints.size(), false);
    for (bool progress = true; progress;) {
      progress = false;
      for (std::size_t i = 0; i < joints.size(); ++i) {
        if (done[i] || !placed.count(joints[i].parent)) continue;
        Joint j = build_joint(joints[i]);
        j.parent = joints[i].parent == "ground" ? -1 : out_.model.body_index(joints[i].parent);
        j.child = out_.model.body_index(joints[i].child);
        if (j.child < 0) r_.fail(joints[i].node, fmt::format("child body '{}' not found", joints[i].child));
        out_.model.joints.push_back(j);
        placed.insert(joints[i].child);
        done[i] = progress = true;
      }
    }
    for (std::size_t i = 0; i < joints.size(); ++i) {
      if (!done[i]) r_.fail(joints[i].node, fmt::format("parent '{}' is not connected to ground", joints[i].parent));
    }
    for (const Body& b : out_.model.bodies) {
      if (!placed.count(b.name)) throw Error(fmt::format("{}: body '{}' has no joint", path_, b.name));
    }
  }

  // A coordinate named by a 3.x name or a 4.x socket path (/jointset/knee_r/knee_angle_r).
  int coordinate_named(const pugi::xml_node& where, const std::string& path) {
    const std::string name = body_of(path);
    const auto it = coordinate_index_.find(name);
    if (it == coordinate_index_.end()) r_.fail(where, fmt::format("unknown coordinate '{}'", path));
    return it->second;
  }
  int body_named(const pugi::xml_node& where, const std::string& path) {
    const std::string name = body_of(path);
    if (name == "ground") return -1;
    const int b = out_.model.body_index(name);
    if (b < 0) r_.fail(where, fmt::format("unknown body '{}'", path));
    return b;
  }

  CoordinateFunction path_function(const pugi::xml_node& holder, int coordinate) {
    pugi::xml_node f = holder.first_child();
    CoordinateFunction cf;
    cf.coordinate = coordinate;
    while (std::string(f.name()) == "MultiplierFunction") {
      cf.scale *= r_.number(f, "scale", 1.0);
      f = f.child("function").first_child();
    }
    const std::string type = f.name();
    if (type == "Constant") {
      cf.kind = CoordinateFunction::Kind::kConstant;
      cf.constant = r_.number(f, "value");
    } else if (type == "LinearFunction") {
      const auto c = r_.numbers(f, "coefficients", 2);
      cf.kind = CoordinateFunction::Kind::kLinear;
      cf.slope = c[0];
      cf.intercept = c[1];
    } else if (type == "SimmSpline" || type == "NaturalCubicSpline") {
      cf.kind = CoordinateFunction::Kind::kSpline;
      cf.spline = spline_of(f);
    } else {
      r_.fail(holder, fmt::format("path point function {} is not supported (supported: Constant, "
                                  "LinearFunction, SimmSpline, NaturalCubicSpline, MultiplierFunction)", type));
    }
    if (cf.kind != CoordinateFunction::Kind::kConstant && coordinate < 0) {
      r_.fail(holder, "a moving path point function needs a coordinate");
    }
    return cf;
  }

  PathPoint path_point(const pugi::xml_node& p) {
    PathPoint pp;
    pp.name = p.attribute("name").as_string();
    const std::string body = socket_or(p, "socket_parent_frame", "body");
    pp.body = body_named(p, body);
    pp.location = r_.vec3(p, "location");
    const std::string type = p.name();
    if (type == "ConditionalPathPoint") {
      pp.kind = PathPoint::Kind::kConditional;
      const std::string c = socket_or(p, "socket_coordinate", "coordinate");
      pp.coordinate = coordinate_named(p, c);
      const auto range = r_.numbers(p, "range", 2);
      pp.range_min = range[0];
      pp.range_max = range[1];
    } else if (type == "MovingPathPoint") {
      pp.kind = PathPoint::Kind::kMoving;
      const char* axes[3] = {"x", "y", "z"};
      for (int k = 0; k < 3; ++k) {
        const std::string loc = std::string(axes[k]) + "_location";
        const std::string c = socket_or(p, "socket_" + std::string(axes[k]) + "_coordinate",
                                        std::string(axes[k]) + "_coordinate");
        const int ci = c.empty() ? -1 : coordinate_named(p, c);
        if (p.child(loc.c_str())) {
          pp.moving[k] = path_function(p.child(loc.c_str()), ci);
        } else {
          pp.moving[k].constant = pp.location[k];  // an axis without a function stays put
        }
      }
    } else if (type != "PathPoint") {
      r_.fail(p, fmt::format("path point type {} is not supported (supported: PathPoint, "
                             "ConditionalPathPoint, MovingPathPoint)", type));
    }
    return pp;
  }

  void read_muscles(const pugi::xml_node& model) {
    std::vector<pugi::xml_node> candidates;
    for (const auto& c : model.child("components").children()) candidates.push_back(c);
    for (const auto& c : model.child("ForceSet").child("objects").children()) candidates.push_back(c);
    auto ends_with = [](const std::string& s, const std::string& tail) {
      return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
    };
    // Per OpenSim muscle class other than De Groote's: count, first line, properties not used.
    struct Mapped {
      int count = 0, line = 0;
      std::set<std::string> unused;
    };
    std::map<std::string, Mapped> mapped;
    const std::set<std::string> used{"max_isometric_force", "optimal_fiber_length", "tendon_slack_length",
                                     "pennation_angle_at_optimal", "pennation_angle", "max_contraction_velocity",
                                     "GeometryPath"};
    for (const auto& m : candidates) {
      const std::string type = m.name();
      // Thelen2003Muscle, Millard2012EquilibriumMuscle, DeGrooteFregly2016Muscle, and the
      // deprecated ones (Schutte1993Muscle_Deprecated; 3.x: Schutte1993Muscle).
      if (!ends_with(type, "Muscle") && !ends_with(type, "Muscle_Deprecated")) continue;
      if (type != "DeGrooteFregly2016Muscle") {
        Mapped& e = mapped[type];
        if (e.count++ == 0) e.line = r_.line(m);
        for (const auto& property : m.children()) {
          if (property.type() == pugi::node_element && !used.count(property.name())) e.unused.insert(property.name());
        }
      }
      Muscle mu;
      mu.name = m.attribute("name").as_string();
      mu.type = type;
      auto number = [&](const char* key, double fallback) { return r_.number(m, key, fallback); };
      MuscleParameters& p = mu.parameters;
      // A property a file leaves out has OpenSim's Muscle default (1000 N, 0.1 m, 0.2 m, 0, 10).
      p.max_isometric_force = number("max_isometric_force", 1000);
      p.optimal_fiber_length = number("optimal_fiber_length", 0.1);
      p.tendon_slack_length = number("tendon_slack_length", 0.2);
      p.pennation_angle = number("pennation_angle_at_optimal", number("pennation_angle", 0));
      // OpenSim states it in optimal fiber lengths per second.
      p.max_contraction_velocity = number("max_contraction_velocity", 10) * p.optimal_fiber_length;
      for (const auto& pt : m.child("GeometryPath").child("PathPointSet").child("objects").children()) {
        mu.path.push_back(path_point(pt));
      }
      if (mu.path.size() < 2) r_.fail(m, "a muscle path needs at least two points");
      if (m.child("GeometryPath").child("PathWrapSet").child("objects").first_child()) {
        out_.messages.push_back({ImportMessage::Severity::kWarning, mu.name, type, r_.line(m),
                                 "its wrap objects are not supported and are ignored"});
      }
      imported_.insert(m.internal_object());
      out_.muscles.push_back(std::move(mu));
    }
    for (const auto& [type, e] : mapped) {
      std::string unused;
      for (const std::string& name : e.unused) unused += (unused.empty() ? "" : ", ") + name;
      out_.messages.push_back(
          {ImportMessage::Severity::kWarning, "", type, e.line,
           fmt::format("{} muscle(s) imported as De Groote et al. 2016 muscles: their max_isometric_force, "
                       "optimal_fiber_length, tendon_slack_length, pennation_angle_at_optimal and "
                       "max_contraction_velocity are kept, the force-length, force-velocity, passive and "
                       "tendon curves become De Groote's (docs/models.md){}{}",
                       e.count, unused.empty() ? "" : "; not used: ", unused)});
    }
  }

  void read_contacts_and_actuators(const pugi::xml_node& model) {
    // Contact geometry by name: spheres (body, centre, radius) and half spaces (ground only).
    std::map<std::string, pugi::xml_node> geometry;
    for (const auto& g : model.child("ContactGeometrySet").child("objects").children()) {
      geometry[g.attribute("name").as_string()] = g;
    }
    std::vector<pugi::xml_node> forces;
    for (const auto& c : model.child("components").children()) forces.push_back(c);
    for (const auto& c : model.child("ForceSet").child("objects").children()) forces.push_back(c);
    for (const auto& f : forces) {
      const std::string type = f.name();
      if (type == "CoordinateActuator" || type == "ActivationCoordinateActuator") {
        CoordinateActuatorSpec a;
        a.name = f.attribute("name").as_string();
        const std::string coordinate = trimmed(f.child_value("coordinate"));
        if (coordinate.empty()) r_.fail(f, "expected a <coordinate> naming the actuated coordinate");
        a.coordinate = coordinate_named(f, coordinate);
        auto number = [&](const char* k, double d) { return r_.number(f, k, d); };
        a.optimal_force = number("optimal_force", 1);
        a.min_control = number("min_control", -1);
        a.max_control = number("max_control", 1);
        if (!(a.min_control <= a.max_control)) {
          r_.fail(f, fmt::format("expected min_control ≤ max_control, got {} and {}", a.min_control, a.max_control));
        }
        if (type == "ActivationCoordinateActuator") {
          // OpenSim's defaults: τ = 0.01 s, default activation 0.5.
          a.activation_dynamics = true;
          a.activation_time_constant = number("activation_time_constant", 0.01);
          a.default_activation = number("default_activation", 0.5);
          if (!(a.activation_time_constant > 0)) {
            r_.fail(f, fmt::format("expected a positive activation_time_constant, got {}", a.activation_time_constant));
          }
        }
        out_.actuators.push_back(a);
        imported_.insert(f.internal_object());
        continue;
      }
      if (type != "SmoothSphereHalfSpaceForce") continue;
      auto lookup = [&](const char* socket, const char* v3) {
        const std::string path = socket_or(f, socket, v3);
        const auto it = geometry.find(body_of(path));
        if (it == geometry.end()) r_.fail(f, fmt::format("contact geometry '{}' not found", path));
        return it->second;
      };
      const pugi::xml_node sphere = lookup("socket_sphere", "contact_sphere");
      const pugi::xml_node half = lookup("socket_half_space", "contact_half_space");
      ContactSphere c;
      c.name = f.attribute("name").as_string();
      const std::string frame = socket_or(sphere, "socket_frame", "body_name");
      c.body = body_named(sphere, frame);
      c.center = r_.vec3(sphere, "location");
      c.radius = r_.number(sphere, "radius");
      const std::string half_frame = socket_or(half, "socket_frame", "body_name");
      if (body_named(half, half_frame) != -1) r_.fail(half, "only half spaces fixed to ground are supported");
      // Simbody's half space is x > 0 of its frame: the outward normal is −x of that frame.
      const Mat3<double> R = body_fixed_xyz(r_.vec3(half, "orientation"));
      c.normal = {-R.m[0][0], -R.m[1][0], -R.m[2][0]};
      c.offset = dot(c.normal, r_.vec3(half, "location"));
      auto number = [&](const char* k, double d) { return r_.number(f, k, d); };
      SmoothContactParameters& p = c.parameters;
      p.stiffness = number("stiffness", p.stiffness);
      p.dissipation = number("dissipation", p.dissipation);
      p.static_friction = number("static_friction", p.static_friction);
      p.dynamic_friction = number("dynamic_friction", p.dynamic_friction);
      p.viscous_friction = number("viscous_friction", p.viscous_friction);
      p.transition_velocity = number("transition_velocity", p.transition_velocity);
      p.epsilon = number("derivative_smoothing", number("constant_contact_force", p.epsilon));
      p.hertz_smoothing = number("hertz_smoothing", p.hertz_smoothing);
      p.hunt_crossley_smoothing = number("hunt_crossley_smoothing", p.hunt_crossley_smoothing);
      out_.contacts.push_back(c);
      imported_.insert(f.internal_object());
      imported_.insert(sphere.internal_object());
      imported_.insert(half.internal_object());
    }
  }

  // Components not imported: one message per type.
  void report_unsupported(const pugi::xml_node& model) {
    for (const char* set : {"components", "ForceSet", "ContactGeometrySet", "ConstraintSet", "MarkerSet", "ProbeSet"}) {
      std::map<std::string, std::pair<int, int>> by_type;  // type → (count, first line)
      // 4.x models may list components directly under <components>; sets hold <objects>.
      const pugi::xml_node list = std::string(set) == "components" ? model.child(set) : model.child(set).child("objects");
      for (const auto& c : list.children()) {
        if (imported_.count(c.internal_object())) continue;
        auto& e = by_type[c.name()];
        if (e.first++ == 0) e.second = r_.line(c);
      }
      for (const auto& [type, e] : by_type) {
        out_.messages.push_back({ImportMessage::Severity::kWarning, "", type, e.second,
                                 fmt::format("{} component(s) in <{}> not imported yet (this version imports bodies, "
                                             "joints, coordinates, muscles, smooth contacts and "
                                             "coordinate actuators)", e.first, set)});
      }
    }
  }

  Reader r_;
  std::string path_;
  OsimImport out_;
  std::map<std::string, int> coordinate_index_;
  std::set<const void*> imported_;  // components already imported (muscles)
};

}  // namespace

OsimImport import_osim(const std::string& path) { return Importer(path).run(); }

}  // namespace gaitopt
