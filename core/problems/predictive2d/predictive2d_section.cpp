#include "core/problems/predictive2d/predictive2d_section.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/common/numeric_table.hpp"
#include "core/io/model_file.hpp"

namespace gaitopt {
namespace fs = std::filesystem;

namespace {

/// Metabolic parameters per model muscle, matched by the muscle name without its side suffix.
std::vector<MetabolicMuscle> read_metabolic_table(const std::string& file, const ModelFile& model,
                                                  MapReader& where, const std::string& key) {
  std::ifstream in(file);
  std::map<std::string, MetabolicMuscle> table;
  std::string line;
  int line_no = 0;
  bool header = true;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    const std::vector<std::string> cells = split_table_line(line);
    if (cells.size() != 3) {
      where.fail(key, fmt::format("{}:{}: expected muscle,specific_tension_MPa,"
                                  "slow_twitch_fraction, got '{}'", file, line_no, line));
    }
    table[cells[0]] = {parse_table_cell(cells[1], file, line_no, 2, "specific_tension_MPa"),
                       parse_table_cell(cells[2], file, line_no, 3, "slow_twitch_fraction")};
  }
  std::vector<MetabolicMuscle> out;
  for (const Muscle& m : model.muscles) {
    std::string base = m.name;
    if (base.size() > 2 && (base.ends_with("_l") || base.ends_with("_r"))) base.resize(base.size() - 2);
    const auto it = table.count(m.name) ? table.find(m.name) : table.find(base);
    if (it == table.end()) {
      where.fail(key, fmt::format("{} has no row for muscle '{}' (nor '{}')", file, m.name, base));
    }
    out.push_back(it->second);
  }
  return out;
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
  model.finish();

  MapReader ocp = top.map("ocp");
  o.speed = ocp.number("speed", 1.33, 0.05, 10.0);
  MapReader duration = ocp.map("duration");
  o.duration_guess = duration.number("guess", 0.6, 0.01, 10.0);
  o.duration_lower = duration.number("lower", 0.1, 0.001, 10.0);
  o.duration_upper = duration.number("upper", 1.0, 0.001, 10.0);
  if (o.duration_lower >= o.duration_upper) {
    duration.fail("upper", fmt::format("must exceed ocp.duration.lower ({})", o.duration_lower));
  }
  duration.finish();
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
  const ModelFile m = load_model(model_file);
  o.metabolics = read_metabolic_table(metabolics_file, m, metabolics, "parameters");
  metabolics.finish();
  ocp.finish();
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
  e << YAML::EndMap;
  e << YAML::Key << "ocp" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "speed" << YAML::Value << o.speed;
  e << YAML::Key << "duration" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
    << "guess" << YAML::Value << o.duration_guess << YAML::Key << "lower" << YAML::Value
    << o.duration_lower << YAML::Key << "upper" << YAML::Value << o.duration_upper << YAML::EndMap;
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
