#include "core/problems/musculoskeletal/coordinate_locks.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace gaitopt {
namespace {

constexpr double kDegree = M_PI / 180.0;

int coordinate_index(const ModelFile& m, const std::string& name) {
  for (std::size_t i = 0; i < m.model.coordinates.size(); ++i) {
    if (m.model.coordinates[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

std::string unlocked_names(const ModelFile& m) {
  std::vector<std::string> names;
  for (int c : m.model.dofs()) names.push_back(m.model.coordinates[c].name);
  return fmt::format("{}", fmt::join(names, ", "));
}

double display_value(const CoordinateLock& l) { return l.rotational ? l.value / kDegree : l.value; }

}  // namespace

std::vector<CoordinateLock> read_coordinate_locks(MapReader& m, const ModelFile& model) {
  std::vector<CoordinateLock> locks;
  if (!m.has("lock")) {
    m.path("lock", "");  // mark the key as known
    return locks;
  }
  std::vector<std::pair<std::string, std::optional<double>>> given;
  if (m.is_map("lock")) {
    MapReader values = m.map("lock");
    for (const std::string& name : values.keys()) given.emplace_back(name, values.number(name, 0, -1e6, 1e6));
    values.finish();
  } else {
    for (const std::string& name : m.strings("lock")) given.emplace_back(name, std::nullopt);
  }
  for (const auto& [name, value] : given) {
    const int c = coordinate_index(model, name);
    if (c < 0 || model.model.coordinates[c].locked) {
      m.fail("lock", fmt::format("'{}' is not an unlocked coordinate of the model; they are: {}",
                                 name, unlocked_names(model)));
    }
    if (model.model.floating_base_coordinates()[c]) {
      m.fail("lock", fmt::format("'{}' moves the floating base (the joint on ground); a walking "
                                 "model cannot hold it", name));
    }
    for (const CoordinateLock& other : locks) {
      if (other.name == name) m.fail("lock", fmt::format("'{}' is listed twice", name));
    }
    const Coordinate& co = model.model.coordinates[c];
    CoordinateLock l{name, co.default_value, co.rotational, !value.has_value()};
    if (value) l.value = co.rotational ? *value * kDegree : *value;
    if (l.value < co.range_min - 1e-12 || l.value > co.range_max + 1e-12) {
      const double f = co.rotational ? 1 / kDegree : 1;
      m.fail("lock", fmt::format("'{}' held at {:.6g} {} is outside its range [{:.6g}, {:.6g}] {}", name,
                         display_value(l), co.rotational ? "deg" : "m", co.range_min * f,
                         co.range_max * f, co.rotational ? "deg" : "m"));
    }
    locks.push_back(l);
  }
  return locks;
}

ModelFile with_coordinate_locks(ModelFile model, const std::vector<CoordinateLock>& locks) {
  for (const CoordinateLock& l : locks) {
    const int c = coordinate_index(model, l.name);
    GAITOPT_ASSERT(c >= 0, "a lock read against this model");
    model.model.coordinates[c].locked = true;
    model.model.coordinates[c].default_value = l.value;
  }
  return model;
}

void emit_coordinate_locks(YAML::Emitter& e, const std::vector<CoordinateLock>& locks) {
  if (locks.empty()) return;
  e << YAML::Key << "lock" << YAML::Value << YAML::Flow << YAML::BeginMap;
  for (const CoordinateLock& l : locks) e << YAML::Key << l.name << YAML::Value << display_value(l);
  e << YAML::EndMap;
}

std::string coordinate_locks_note(const std::vector<CoordinateLock>& locks) {
  if (locks.empty()) return "";
  std::vector<std::string> parts;
  for (const CoordinateLock& l : locks) {
    parts.push_back(fmt::format("{} at {:.6g}{}{}", l.name, display_value(l), l.rotational ? "°" : " m",
                                l.at_default ? " (the model's default)" : ""));
  }
  return fmt::format("coordinates locked by the spec (model.lock): {}", fmt::join(parts, ", "));
}

}  // namespace gaitopt
