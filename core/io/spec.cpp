#include "core/io/spec.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "core/common/numeric_table.hpp"
#include "core/io/model_file.hpp"
#include "core/io/yaml_reader.hpp"
#include "core/solve/adolc_backend.hpp"
#include "core/solve/derivative_backend.hpp"

#ifndef GAITOPT_SOURCE_DIR
#define GAITOPT_SOURCE_DIR "."
#endif

namespace gaitopt {
namespace fs = std::filesystem;

std::string gaitopt_data_dir() {
  if (const char* env = std::getenv("GAITOPT_DATA_DIR")) return env;
  return (fs::path(GAITOPT_SOURCE_DIR) / "data").string();
}

std::string shared_data_dir() {
  if (const char* env = std::getenv("GAITOPT_SHARED_DATA")) return env;
  return (fs::path(GAITOPT_SOURCE_DIR) / ".." / "shared" / "data").lexically_normal().string();
}

namespace {

// The paper's mesh per pendulum size (FORMULATION §1.3).
int paper_intervals(int dofs) { return dofs <= 6 ? 25 : (dofs <= 9 ? 50 : 100); }

void apply_override(YAML::Node& root, const std::string& assignment, SpecSource& source) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw Error(fmt::format("--set {}: expected key.path=value (e.g. --set solver.tol=1e-8)",
                            assignment));
  }
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(fmt::format("--set {}: the value is not valid YAML: {}", assignment, e.msg));
  }
  std::vector<std::string> keys;
  std::stringstream ss(path);
  for (std::string k; std::getline(ss, k, '.');) {
    if (k.empty()) throw Error(fmt::format("--set {}: empty key in '{}'", assignment, path));
    keys.push_back(k);
  }
  YAML::Node cur = root;
  std::string walked;
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    walked += (walked.empty() ? "" : ".") + keys[i];
    YAML::Node next = cur[keys[i]];
    if (!next || next.IsNull()) {
      cur[keys[i]] = YAML::Node(YAML::NodeType::Map);
      next = cur[keys[i]];
    } else if (!next.IsMap()) {
      throw Error(fmt::format("--set {}: '{}' is a single value in the spec, not a map of keys",
                              assignment, walked));
    }
    cur.reset(next);
  }
  cur[keys.back()] = value;
  source.overridden.insert(path);
}

void read_pendulum(MapReader& top, Spec& spec) {
  MapReader model = top.map("model");
  PendulumOptions& p = spec.pendulum;
  p.dofs = model.required_integer("dofs", 1, 50);
  const auto links = model.list_of_maps("links");
  const std::vector<PlanarLink> paper = paper_pendulum_links(p.dofs);
  if (links.empty()) {
    p.links = paper;
  } else {
    if (static_cast<int>(links.size()) != p.dofs) {
      model.fail("links", fmt::format("expected {} links (one per DOF, model.dofs), got {}",
                                      p.dofs, links.size()));
    }
    for (std::size_t i = 0; i < links.size(); ++i) {
      MapReader l = links[i];
      const PlanarLink& d = paper[i];
      p.links.push_back({l.number("mass", d.mass, 1e-9, 1e6), l.number("com", d.com, -100, 100),
                         l.number("inertia", d.inertia, 0, 1e6),
                         l.number("length", d.length, 0, 100)});
      l.finish();
    }
  }
  spec.perturbation_file = model.existing_file(
      "perturbation", (fs::path(gaitopt_data_dir()) / "pendulum" / "perturbation.csv").string());
  model.finish();

  const NumericTable table = read_numeric_table(spec.perturbation_file);
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    if (row.size() != 2) {
      model.fail("perturbation", fmt::format("'{}' must have 2 columns (time [s], p [g]), has {}",
                                             spec.perturbation_file, row.size()));
    }
    if (r > 0 && row[0] <= p.perturbation_time.back()) {
      model.fail("perturbation",
                 fmt::format("'{}': times must increase (row {})", spec.perturbation_file, r + 1));
    }
    p.perturbation_time.push_back(row[0]);
    p.perturbation_value.push_back(row[1]);
  }
  if (p.perturbation_time.empty()) {
    model.fail("perturbation", fmt::format("'{}' has no data rows", spec.perturbation_file));
  }

  MapReader ocp = top.map("ocp");
  p.duration = ocp.number("duration", 1.0, 1e-6, 1e4);
  p.scaling = ocp.choice("scaling", "intended", {"paper", "intended"}) == "paper"
                  ? PendulumScaling::kPaper
                  : PendulumScaling::kIntended;
  MapReader bounds = ocp.map("bounds");
  p.q_max = bounds.number("q", M_PI / 2, 1e-9, 1e3);
  p.qdot_max = bounds.number("qdot", 20.0, 1e-9, 1e6);
  p.qddot_max = bounds.number("qddot", 500.0, 1e-9, 1e9);
  p.torque_max = bounds.number("torque", 1000.0, 1e-9, 1e9);
  bounds.finish();
  MapReader scale = ocp.map("scale");
  p.q_scale = scale.number("q", 3.0, 1e-9, 1e9);
  p.qdot_scale = scale.number("qdot", 15.0, 1e-9, 1e9);
  p.qddot_scale = scale.number("qddot", 75.0, 1e-9, 1e9);
  p.torque_scale = scale.number("torque", 500.0, 1e-9, 1e9);
  scale.finish();
  p.acceleration_weight = ocp.number("acceleration_weight", 0.1, 0, 1e9);
  ocp.finish();
}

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
    std::stringstream ss(line);
    std::string name, tension, fraction;
    std::getline(ss, name, ',');
    std::getline(ss, tension, ',');
    std::getline(ss, fraction, ',');
    try {
      table[name] = {std::stod(tension), std::stod(fraction)};
    } catch (const std::exception&) {
      where.fail(key, fmt::format("{}:{}: expected muscle,specific_tension_MPa,"
                                  "slow_twitch_fraction, got '{}'", file, line_no, line));
    }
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

void read_predictive2d(MapReader& top, Spec& spec) {
  Predictive2dSpec& p = spec.predictive2d;
  Predictive2dOptions& o = p.options;
  const fs::path data = gaitopt_data_dir();
  MapReader model = top.map("model");
  p.model_file = model.existing_file("file", (data / "models" / "gait2d.yaml").string());
  p.surrogate_file = model.existing_file("surrogates", (data / "surrogates" / "gait2d.yaml").string());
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
  p.metabolic_weight = metabolics.number("weight", 1e-4, 0, 1e6);
  o.weights.metabolic = metabolic_on ? p.metabolic_weight : 0.0;
  p.metabolics_file =
      metabolics.existing_file("parameters", (data / "muscle" / "gait2d_metabolics.csv").string());
  const ModelFile m = load_model(p.model_file);
  o.metabolics = read_metabolic_table(p.metabolics_file, m, metabolics, "parameters");
  metabolics.finish();
  ocp.finish();
}

void read_predictive2d_guess(MapReader& top, Spec& spec) {
  MapReader g = top.map("initial_guess");
  GuessSpec& guess = spec.guess;
  guess.number = g.integer("number", 2, 1, 3);
  const char* motions[] = {"", "ik_walking_half_cycle.mot", "ik_running_half_cycle.mot"};
  guess.file_was_default = !g.has("file");
  if (guess.number == 1) {
    if (g.has("file")) g.fail("file", "initial guess 1 (quasi-random) reads no file; remove the key or use number 2 or 3");
  } else {
    guess.file = g.existing_file(
        "file", (fs::path(gaitopt_data_dir()) / "predictive2d" / motions[guess.number - 1]).string());
  }
  MotionGuessOptions& m = spec.predictive2d.guess;
  m.cutoff_hz = g.number("cutoff_hz", 6.0, 0.01, 1e4);
  if (g.has("columns")) {
    MapReader columns = g.map("columns");
    m.columns.clear();
    for (const auto& [name, column, where] : columns.scalar_entries()) m.columns[name] = column;
  }
  g.finish();
}

void read_guess(MapReader& top, Spec& spec) {
  MapReader g = top.map("initial_guess");
  GuessSpec& guess = spec.guess;
  guess.number = g.integer("number", 1, 1, 1000000);
  guess.seed = static_cast<unsigned>(g.integer("seed", guess.number, 0, 2147483647));
  guess.amplitude_deg = g.number("amplitude_deg", 20.0, 0.0, 180.0);
  guess.file_was_default = !g.has("file");
  const std::string fallback =
      (fs::path(shared_data_dir()) / "pendulum" / "initial_guesses" /
       fmt::format("Pendulum_{}dofs_IG.csv", spec.pendulum.dofs))
          .string();
  if (guess.file_was_default) {
    g.path("file", "");  // mark the key as known
    guess.file = fs::is_regular_file(fallback) ? fallback : "";
  } else {
    guess.file = g.existing_file("file", fallback);
  }
  g.finish();
}

void read_solver(MapReader& top, Spec& spec) {
  MapReader s = top.map("solver");
  SolverOptions& o = spec.solver;
  o.linear_solver = s.choice("linear_solver", "mumps", linear_solver_names());
  o.hessian = s.choice("hessian", "limited-memory", hessian_mode_names());
  o.tol = s.number("tol", 1e-6, 1e-16, 1e3);
  // The seed paper: IPOPT's default 3000 for the pendulums, 10000 for walking (FORMULATION §0.2).
  o.max_iter = s.integer("max_iter", spec.problem == "pendulum" ? 3000 : 10000, 0, 100000000);
  o.mu_strategy = s.choice("mu_strategy", "adaptive", mu_strategy_names());
  // With L-BFGS, IPOPT's default (Sherman–Morrison) pays 2·history extra back-solves per
  // factorization; on the walking KKT system (30 k rows, 1.2 M factor entries) those were half
  // of MUMPS's time, and putting the low-rank columns into the matrix instead is faster overall
  // (docs/design.md). The paper's specs pin IPOPT's default.
  o.lbfgs_system = s.choice("lbfgs_system", "extended", lbfgs_system_names());
  o.print_level = s.integer("print_level", 5, 0, 12);
  o.threads = s.integer("threads", 1, 1, 64);
  // Options with their own spec key, or that gaitopt manages, cannot be passed through.
  const std::vector<std::pair<std::string, std::string>> reserved{
      {"linear_solver", "solver.linear_solver"}, {"hessian_approximation", "solver.hessian"},
      {"tol", "solver.tol"}, {"max_iter", "solver.max_iter"},
      {"mu_strategy", "solver.mu_strategy"}, {"file_print_level", "solver.print_level"},
      {"limited_memory_aug_solver", "solver.lbfgs_system"},
      {"print_level", "solver.print_level (the console shows gaitopt's progress)"},
      {"output_file", "gaitopt solve -o (the log is OUT_DIR/ipopt.log)"},
      {"option_file_name", "solver.ipopt (gaitopt never reads ipopt.opt)"}};
  MapReader extra = s.map("ipopt");
  for (const auto& [name, text, where] : extra.scalar_entries()) {
    for (const auto& [option, instead] : reserved) {
      if (name == option) {
        throw Error(fmt::format("{}: '{}' is set through {}, not solver.ipopt", where, name,
                                instead));
      }
    }
    o.extra.push_back({name, text, where});
  }
  if (o.hessian == "exact" && spec.derivatives == "fd") {
    s.fail("hessian",
           "'exact' needs second derivatives, which derivatives: fd does not provide "
           "(finite differences give first derivatives only); use hessian: limited-memory");
  }
  s.finish();
}

}  // namespace

Spec load_spec(const std::string& file, const std::vector<std::string>& overrides) {
  auto source = std::make_shared<SpecSource>();
  source->file = file;
  source->base_dir = fs::path(file).parent_path().string();
  YAML::Node root = load_yaml_file(file, "spec file");
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  for (const auto& o : overrides) apply_override(root, o, *source);

  MapReader top(root, "", source);
  Spec spec;
  spec.file = file;
  spec.name = fs::path(file).stem().string();
  if (!top.has("problem")) {
    top.fail("problem", "required key missing; valid choices: pendulum, predictive2d");
  }
  spec.problem = top.choice("problem", "", {"pendulum", "predictive2d"});
  if (top.string("derivatives", "") == "adolc" && !adolc_available()) {
    top.fail("derivatives", fmt::format("adolc is unavailable: gaitopt was built without ADOL-C "
                                        "(install libadolc-dev and rebuild); available: {}",
                                        fmt::join(derivative_backend_names(), ", ")));
  }
  spec.derivatives = top.choice("derivatives", "codegen", derivative_backend_names());
  MapReader cg = top.map("codegen");
  spec.compiler = cg.string("compiler", "cc");
  spec.compiler_flags = cg.string("flags", "-O1");
  spec.cache_dir = cg.path("cache_dir", "");
  cg.finish();
  const bool pendulum = spec.problem == "pendulum";
  if (pendulum) {
    read_pendulum(top, spec);
  } else {
    read_predictive2d(top, spec);
  }

  MapReader t = top.map("transcription");
  spec.scheme = t.choice("scheme", "radau3", {"radau3"});
  spec.intervals = t.integer("intervals", pendulum ? paper_intervals(spec.pendulum.dofs) : 50,
                             pendulum ? 1 : 3, 100000);
  t.finish();

  read_solver(top, spec);
  if (pendulum) {
    read_guess(top, spec);
  } else {
    read_predictive2d_guess(top, spec);
  }

  MapReader out = top.map("output");
  spec.output_dir = out.string("dir", (fs::path("reports") / spec.name).string());
  out.finish();
  top.finish();
  return spec;
}

namespace {

void emit_predictive2d(YAML::Emitter& e, const Spec& s) {
  const Predictive2dSpec& p = s.predictive2d;
  const Predictive2dOptions& o = p.options;
  e << YAML::Key << "model" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "file" << YAML::Value << p.model_file;
  e << YAML::Key << "surrogates" << YAML::Value << p.surrogate_file;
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
    << p.metabolic_weight << YAML::Key << "parameters" << YAML::Value << p.metabolics_file
    << YAML::EndMap;
  e << YAML::EndMap;
}

void emit_predictive2d_guess(YAML::Emitter& e, const Spec& s) {
  e << YAML::Key << "initial_guess" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "number" << YAML::Value << s.guess.number;
  if (s.guess.number > 1) {
    e << YAML::Key << "file" << YAML::Value << s.guess.file;
    e << YAML::Key << "cutoff_hz" << YAML::Value << s.predictive2d.guess.cutoff_hz;
    e << YAML::Key << "columns" << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (const auto& [name, column] : s.predictive2d.guess.columns) {
      e << YAML::Key << name << YAML::Value << column;
    }
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
}

void emit_pendulum(YAML::Emitter& e, const Spec& s) {
  e << YAML::Key << "model" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "dofs" << YAML::Value << s.pendulum.dofs;
  e << YAML::Key << "links" << YAML::Value << YAML::BeginSeq;
  for (const auto& l : s.pendulum.links) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "mass" << YAML::Value << l.mass
      << YAML::Key << "com" << YAML::Value << l.com << YAML::Key << "inertia" << YAML::Value
      << l.inertia << YAML::Key << "length" << YAML::Value << l.length << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "perturbation" << YAML::Value << s.perturbation_file << YAML::EndMap;
  const PendulumOptions& p = s.pendulum;
  e << YAML::Key << "ocp" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "duration" << YAML::Value << p.duration;
  e << YAML::Key << "scaling" << YAML::Value
    << (p.scaling == PendulumScaling::kPaper ? "paper" : "intended");
  e << YAML::Key << "bounds" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "q"
    << YAML::Value << p.q_max << YAML::Key << "qdot" << YAML::Value << p.qdot_max << YAML::Key
    << "qddot" << YAML::Value << p.qddot_max << YAML::Key << "torque" << YAML::Value
    << p.torque_max << YAML::EndMap;
  e << YAML::Key << "scale" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "q"
    << YAML::Value << p.q_scale << YAML::Key << "qdot" << YAML::Value << p.qdot_scale
    << YAML::Key << "qddot" << YAML::Value << p.qddot_scale << YAML::Key << "torque"
    << YAML::Value << p.torque_scale << YAML::EndMap;
  e << YAML::Key << "acceleration_weight" << YAML::Value << p.acceleration_weight;
  e << YAML::EndMap;
}

void emit_pendulum_guess(YAML::Emitter& e, const Spec& s) {
  e << YAML::Key << "initial_guess" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "number" << YAML::Value << s.guess.number;
  e << YAML::Key << "file" << YAML::Value << (s.guess.file.empty() ? "none" : s.guess.file);
  e << YAML::Key << "seed" << YAML::Value << s.guess.seed;
  e << YAML::Key << "amplitude_deg" << YAML::Value << s.guess.amplitude_deg;
  e << YAML::EndMap;
}

}  // namespace

std::string effective_spec_yaml(const Spec& s) {
  YAML::Emitter e;
  e.SetDoublePrecision(10);
  e << YAML::BeginMap;
  e << YAML::Key << "problem" << YAML::Value << s.problem;
  if (s.problem == "pendulum") {
    emit_pendulum(e, s);
  } else {
    emit_predictive2d(e, s);
  }
  e << YAML::Key << "transcription" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
    << "scheme" << YAML::Value << s.scheme << YAML::Key << "intervals" << YAML::Value
    << s.intervals << YAML::EndMap;
  e << YAML::Key << "derivatives" << YAML::Value << s.derivatives;
  e << YAML::Key << "codegen" << YAML::Value << YAML::BeginMap << YAML::Key << "compiler"
    << YAML::Value << s.compiler << YAML::Key << "flags" << YAML::Value << s.compiler_flags
    << YAML::Key << "cache_dir" << YAML::Value << (s.cache_dir.empty() ? "default" : s.cache_dir)
    << YAML::EndMap;
  const SolverOptions& o = s.solver;
  e << YAML::Key << "solver" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "linear_solver" << YAML::Value << o.linear_solver;
  e << YAML::Key << "hessian" << YAML::Value << o.hessian;
  e << YAML::Key << "tol" << YAML::Value << o.tol;
  e << YAML::Key << "max_iter" << YAML::Value << o.max_iter;
  e << YAML::Key << "mu_strategy" << YAML::Value << o.mu_strategy;
  e << YAML::Key << "lbfgs_system" << YAML::Value << o.lbfgs_system;
  e << YAML::Key << "print_level" << YAML::Value << o.print_level;
  e << YAML::Key << "threads" << YAML::Value << o.threads;
  if (!o.extra.empty()) {
    e << YAML::Key << "ipopt" << YAML::Value << YAML::BeginMap;
    for (const auto& x : o.extra) e << YAML::Key << x.name << YAML::Value << x.text;
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
  if (s.problem == "pendulum") {
    emit_pendulum_guess(e, s);
  } else {
    emit_predictive2d_guess(e, s);
  }
  e << YAML::Key << "output" << YAML::Value << YAML::BeginMap << YAML::Key << "dir"
    << YAML::Value << s.output_dir << YAML::EndMap;
  e << YAML::EndMap;
  return e.c_str();
}

}  // namespace gaitopt
