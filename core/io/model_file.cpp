#include "core/io/model_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include <fmt/ranges.h>

#include <yaml-cpp/yaml.h>

#include "core/common/atomic_file.hpp"
#include "core/common/error.hpp"
#include "core/common/warning.hpp"
#include "core/io/osim_import.hpp"

namespace gaitopt {
namespace {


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
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "slot" << YAML::Value << kAxisSlots[k]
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
  write_file_atomically(path, model_yaml(file, origin));
}

GravityCheck check_gravity(const Vec3<double>& g) {
  GravityCheck c;
  const double magnitude = std::sqrt(dot(g, g));
  const std::string given = fmt::format("[{:.6g}, {:.6g}, {:.6g}]", g.x, g.y, g.z);
  if (magnitude == 0) {
    c.warning = fmt::format("{} is no gravity: the model presses on no ground (Earth's is "
                            "[0, -9.80665, 0])", given);
    return c;
  }
  const double degrees_from_down = std::acos(std::clamp(-g.y / magnitude, -1.0, 1.0)) * 180 / M_PI;
  if (degrees_from_down > 45) {
    c.error = fmt::format("got {}, {:.0f}° from -y; gaitopt's ground is the plane y = 0 with y up "
                          "(contact presses on it, the walk is along x), so gravity must point "
                          "along -y: expected [0, -g, 0], e.g. [0, -9.80665, 0] (a model written "
                          "z-up, or with the components in another order, must be rotated to y-up)",
                          given, degrees_from_down);
    return c;
  }
  std::vector<std::string> doubts;
  if (degrees_from_down > 0.1) {
    doubts.push_back(fmt::format("points {:.2g}° away from -y, so the ground y = 0 acts as a slope "
                                 "of {:.2g}° (expected [0, -g, 0] unless that is meant)",
                                 degrees_from_down, degrees_from_down));
  }
  if (magnitude < 9.7 || magnitude > 9.9) {
    doubts.push_back(fmt::format("has a magnitude of {:.6g} m/s², not Earth's 9.78–9.83 (a unit "
                                 "mistake? 981 is cm/s², 1 is g; expected e.g. [0, -9.80665, 0])",
                                 magnitude));
  }
  if (!doubts.empty()) c.warning = fmt::format("{} {}", given, fmt::join(doubts, "; and it "));
  return c;
}

ModelFile load_model(const std::string& path) {
  if (std::filesystem::path(path).extension() == ".osim") {
    OsimImport imp = import_osim(path);
    const GravityCheck g = check_gravity(imp.model.gravity);
    if (!g.error.empty()) throw Error(fmt::format("{}: <gravity>: {}", path, g.error));
    if (!g.warning.empty()) warn_once(fmt::format("{}: <gravity>: {}", path, g.warning));
    return {std::move(imp.model), std::move(imp.muscles), std::move(imp.contacts), std::move(imp.actuators)};
  }
  return read_model_file(path);
}

}  // namespace gaitopt
