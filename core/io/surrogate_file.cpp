#include "core/io/surrogate_file.hpp"

#include <filesystem>
#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "core/common/atomic_file.hpp"
#include "core/common/error.hpp"
#include "core/io/yaml_reader.hpp"

namespace gaitopt {

void write_surrogates_yaml(const std::string& path, const std::string& origin,
                           const MultibodyModel& model, const std::vector<MuscleSurrogate>& fits) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::BeginMap << YAML::Key << "muscles" << YAML::Value << YAML::BeginSeq;
  for (const auto& s : fits) {
    e << YAML::BeginMap << YAML::Key << "muscle" << YAML::Value << s.muscle;
    e << YAML::Key << "coordinates" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int c : s.coordinates) e << model.coordinates[c].name;
    e << YAML::EndSeq << YAML::Key << "order" << YAML::Value << s.order;
    e << YAML::Key << "coefficients" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (double c : s.coefficients) e << c;
    e << YAML::EndSeq << YAML::Key << "rms_length" << YAML::Value << s.rms_length;
    e << YAML::Key << "rms_moment_arm" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (double r : s.rms_moment_arm) e << r;
    e << YAML::EndSeq << YAML::EndMap;
  }
  e << YAML::EndSeq << YAML::EndMap;
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  write_file_atomically(path, fmt::format("# gaitopt muscle-path surrogates (docs/formulation.md §2.7 basis: total degree ≤ order,\n"
                     "# nested-loop order over the listed coordinates), fitted by gaitopt fit-surrogates "
                     "from {}\n{}\n", origin, e.c_str()));
}

namespace {

// `muscles`, when given, are the names every surrogate must belong to.
std::vector<MuscleSurrogate> read_surrogates(const std::string& path, const MultibodyModel& model,
                                             const std::vector<Muscle>* muscles) {
  const YAML::Node root = load_yaml_file(path, "surrogate file");
  auto source = std::make_shared<SpecSource>();
  source->file = path;
  MapReader top(root, "", source);
  std::vector<std::string> names;
  for (const auto& c : model.coordinates) names.push_back(c.name);
  std::vector<MuscleSurrogate> out;
  for (MapReader m : top.list_of_maps("muscles")) {
    MuscleSurrogate s;
    s.muscle = m.string("muscle", "");
    if (muscles != nullptr) {
      std::vector<std::string> muscle_names;
      for (const Muscle& mu : *muscles) muscle_names.push_back(mu.name);
      if (std::find(muscle_names.begin(), muscle_names.end(), s.muscle) == muscle_names.end()) {
        const std::string near = closest_match(s.muscle, muscle_names);
        m.fail("muscle", fmt::format("'{}' is not a muscle of the model{}", s.muscle,
                                     near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near)));
      }
      for (const MuscleSurrogate& earlier : out) {
        if (earlier.muscle == s.muscle) m.fail("muscle", fmt::format("a second surrogate for '{}'", s.muscle));
      }
    }
    for (const auto& c : m.strings("coordinates")) {
      const auto it = std::find(names.begin(), names.end(), c);
      if (it == names.end()) m.fail("coordinates", fmt::format("'{}' is not a coordinate of the model", c));
      s.coordinates.push_back(static_cast<int>(it - names.begin()));
    }
    s.order = m.integer("order", 3, 0, 20);
    s.exponents = polynomial_exponents(static_cast<int>(s.coordinates.size()), s.order);
    s.coefficients = m.numbers("coefficients", s.exponents.size());
    s.rms_length = m.number("rms_length", 0, 0, 1e9);
    if (m.has("rms_moment_arm")) s.rms_moment_arm = m.numbers("rms_moment_arm", s.coordinates.size());
    m.finish();
    out.push_back(std::move(s));
  }
  top.finish();
  return out;
}

}  // namespace

std::vector<MuscleSurrogate> read_surrogates_yaml(const std::string& path, const MultibodyModel& model) {
  return read_surrogates(path, model, nullptr);
}

std::vector<MuscleSurrogate> read_surrogates_yaml(const std::string& path, const MultibodyModel& model,
                                                  const std::vector<Muscle>& muscles) {
  std::vector<MuscleSurrogate> read = read_surrogates(path, model, &muscles);
  std::vector<MuscleSurrogate> ordered;
  for (const Muscle& mu : muscles) {
    const auto it = std::find_if(read.begin(), read.end(),
                                 [&](const MuscleSurrogate& s) { return s.muscle == mu.name; });
    if (it == read.end()) {
      throw Error(fmt::format("{}: no surrogate for muscle '{}' of the model ({} muscles, {} "
                              "surrogates; refit with gaitopt fit-surrogates)",
                              path, mu.name, muscles.size(), read.size()));
    }
    ordered.push_back(std::move(*it));
  }
  return ordered;
}

std::vector<CoordinateRangeDeg> read_coordinate_ranges_deg(const std::string& path) {
  const YAML::Node root = load_yaml_file(path, "range table");
  auto source = std::make_shared<SpecSource>();
  source->file = path;
  MapReader top(root, "", source);
  if (!top.has("coordinates")) {
    top.fail("coordinates", "required key missing: expected a map of coordinate names to [lower, upper] in degrees");
  }
  MapReader table = top.map("coordinates");
  std::vector<CoordinateRangeDeg> out;
  for (const std::string& name : table.keys()) {
    const std::vector<double> v = table.numbers(name, 2);
    if (!(std::isfinite(v[0]) && std::isfinite(v[1]) && v[0] < v[1] && v[0] >= -360 && v[1] <= 360)) {
      table.fail(name, fmt::format("expected [lower, upper] in degrees with lower < upper, both within "
                                   "[-360, 360], got [{}, {}]", v[0], v[1]));
    }
    out.push_back({name, v[0], v[1]});
  }
  if (out.empty()) {
    top.fail("coordinates", "expected a map of coordinate names to [lower, upper] in degrees, with one entry at least");
  }
  table.finish();
  top.finish();
  return out;
}

std::string surrogate_fit_report(const MultibodyModel& model, const std::vector<MuscleSurrogate>& fits) {
  std::string r = "| muscle | coordinates | order | terms | RMS l_MT [mm] | max l_MT [mm] | worst RMS moment arm [mm] | "
                  "worst max moment arm [mm] | on fresh samples: RMS l_MT, worst RMS moment arm [mm] |\n"
                  "|---|---|---|---|---|---|---|---|---|\n";
  auto largest = [](const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); };
  for (const auto& s : fits) {
    std::string names;
    for (int c : s.coordinates) names += (names.empty() ? "" : ", ") + model.coordinates[c].name;
    r += fmt::format("| {} | {} | {} | {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f}, {:.3f} |\n", s.muscle, names,
                     s.order, s.coefficients.size(), 1e3 * s.rms_length, 1e3 * s.max_length,
                     1e3 * largest(s.rms_moment_arm), 1e3 * largest(s.max_moment_arm), 1e3 * s.fresh_rms_length,
                     1e3 * largest(s.fresh_rms_moment_arm));
  }
  return r;
}

}  // namespace gaitopt
