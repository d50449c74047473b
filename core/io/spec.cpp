#include "core/io/spec.hpp"

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "core/solve/adolc_backend.hpp"
#include "core/solve/blas_choice.hpp"
#include "core/solve/mumps_hook.hpp"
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

// solver.finish: the exact-Hessian finish of an L-BFGS solve (FinishOptions).
void read_finish(MapReader& solver, Spec& spec) {
  MapReader f = solver.map("finish");
  FinishOptions& o = spec.solver.finish;
  o.hessian = f.choice("hessian", "none", finish_hessian_names());
  o.mu = f.number("mu", 1e-7, 0, 1e10);
  o.error = f.number("error", 1e-2, 0, 1e10);
  o.tol = f.number("tol", spec.solver.tol / 100, 1e-16, 1e3);
  if (o.enabled() && spec.solver.hessian != "limited-memory") {
    f.fail("hessian", fmt::format("a finish with the exact Hessian follows an L-BFGS solve; "
                                  "solver.hessian is already '{}' (use hessian: none here, or "
                                  "solver.hessian: limited-memory)",
                                  spec.solver.hessian));
  }
  if (o.enabled() && spec.derivatives == "fd") {
    f.fail("hessian", "'exact' needs second derivatives, which derivatives: fd does not provide "
                      "(finite differences give first derivatives only); use hessian: none");
  }
  f.finish();
}

void read_solver(MapReader& top, Spec& spec) {
  MapReader s = top.map("solver");
  SolverOptions& o = spec.solver;
  o.linear_solver = s.choice("linear_solver", "mumps", linear_solver_names());
  o.hessian = s.choice("hessian", "limited-memory", hessian_mode_names());
  o.tol = s.number("tol", 1e-6, 1e-16, 1e3);
  // The seed paper: IPOPT's default 3000 for the pendulums, 10000 for walking (FORMULATION
  // §0.2): the problem says.
  o.max_iter = s.integer("max_iter", spec.problem_spec->default_max_iter(), 0, 100000000);
  o.mu_strategy = s.choice("mu_strategy", "adaptive", mu_strategy_names());
  // With L-BFGS, IPOPT's default (Sherman–Morrison) pays 2·history extra back-solves per
  // factorization; on the walking KKT system (30 k rows, 1.2 M factor entries) those were half
  // of MUMPS's time, and putting the low-rank columns into the matrix instead is faster overall
  // (docs/design.md). The paper's specs pin IPOPT's default.
  o.lbfgs_system = s.choice("lbfgs_system", "extended", lbfgs_system_names());
  o.ordering = s.choice("ordering", "automatic", kkt_ordering_names());
  if (o.ordering != "automatic" && o.linear_solver != "mumps") {
    s.fail("ordering", "'" + o.ordering + "' is an ordering for MUMPS; linear_solver: " +
                           o.linear_solver + " orders the matrix itself (use automatic)");
  }
  // The reference BLAS follows the same round-off path on every x86-64 machine (a spec gives
  // the same iterates anywhere); OpenBLAS is faster and CPU-specific (docs/design.md).
  o.blas = s.choice("blas", "reference", blas_choice_names());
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
  if (hessian_needs_second_derivatives(o.hessian) && spec.derivatives == "fd") {
    s.fail("hessian",
           "'" + o.hessian + "' needs second derivatives, which derivatives: fd does not provide "
           "(finite differences give first derivatives only); use hessian: limited-memory");
  }
  read_finish(s, spec);
  s.finish();
}

}  // namespace

Spec load_spec(const std::string& file, const std::vector<std::string>& overrides,
               const std::vector<ProblemSpecMaker>& problems) {
  auto source = std::make_shared<SpecSource>();
  source->file = file;
  source->base_dir = fs::path(file).parent_path().string();
  YAML::Node root = load_yaml_file(file, "spec file");
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  // A spec that is a single value or a list is refused before --set writes keys into it.
  MapReader(root, "", source);
  for (const auto& o : overrides) apply_override(root, o, *source);

  MapReader top(root, "", source);
  Spec spec;
  spec.file = file;
  spec.name = fs::path(file).stem().string();
  std::vector<std::string> names;
  for (const auto& p : problems) names.push_back(p.name);
  if (!top.has("problem")) {
    top.fail("problem", fmt::format("required key missing; valid choices: {}", fmt::join(names, ", ")));
  }
  spec.problem = top.choice("problem", "", names);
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

  std::shared_ptr<ProblemSpec> section;
  for (const auto& p : problems) {
    if (p.name == spec.problem) section = p.make();
  }
  GAITOPT_ASSERT(section != nullptr, "no section reader for problem '{}'", spec.problem);
  section->read_problem(top);
  spec.problem_spec = section;

  MapReader t = top.map("transcription");
  spec.scheme = t.choice("scheme", "radau3", {"radau3"});
  spec.intervals = t.integer("intervals", spec.problem_spec->default_intervals(),
                             spec.problem_spec->min_intervals(), 100000);
  t.finish();

  read_solver(top, spec);
  section->read_guess(top, spec);

  MapReader out = top.map("output");
  spec.output_dir = out.string("dir", (fs::path("reports") / spec.name).string());
  out.finish();
  top.finish();
  return spec;
}

std::string effective_spec_yaml(const Spec& s) {
  YAML::Emitter e;
  e.SetDoublePrecision(10);
  e << YAML::BeginMap;
  e << YAML::Key << "problem" << YAML::Value << s.problem;
  s.problem_spec->emit_problem(e);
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
  e << YAML::Key << "ordering" << YAML::Value << o.ordering;
  e << YAML::Key << "blas" << YAML::Value << o.blas;
  e << YAML::Key << "lbfgs_system" << YAML::Value << o.lbfgs_system;
  e << YAML::Key << "print_level" << YAML::Value << o.print_level;
  e << YAML::Key << "threads" << YAML::Value << o.threads;
  if (o.finish.enabled()) {  // absent when off: earlier reports keep their spec hashes
    e << YAML::Key << "finish" << YAML::Value << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "hessian" << YAML::Value << o.finish.hessian << YAML::Key << "mu"
      << YAML::Value << o.finish.mu << YAML::Key << "error" << YAML::Value << o.finish.error
      << YAML::Key << "tol" << YAML::Value << o.finish.tol;
    e << YAML::EndMap;
  }
  if (!o.extra.empty()) {
    e << YAML::Key << "ipopt" << YAML::Value << YAML::BeginMap;
    for (const auto& x : o.extra) e << YAML::Key << x.name << YAML::Value << x.text;
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
  s.problem_spec->emit_guess(e);
  e << YAML::Key << "output" << YAML::Value << YAML::BeginMap << YAML::Key << "dir"
    << YAML::Value << s.output_dir << YAML::EndMap;
  e << YAML::EndMap;
  return e.c_str();
}

}  // namespace gaitopt
