#pragma once
// The YAML problem spec (documented in docs/spec.md): the keys every problem shares, --set
// overrides, and the hand-over of the problem's own sections to the problem that owns them.
//
// A spec names its problem (`problem: pendulum`); everything else in it is either shared
// (transcription, derivatives, codegen, solver, output) and read here, or the problem's own
// (model, ocp, initial_guess) and read by the problem's `ProblemSpec`. core/io knows no
// problem: the caller hands `load_spec` the list of problems it may name (core/problems/
// registry.hpp has gaitopt's).

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/common/error.hpp"
#include "core/io/yaml_reader.hpp"
#include "core/solve/solver_options.hpp"

namespace gaitopt {

struct Spec;

/// The sections of a spec that belong to its problem. One subclass per problem; it reads,
/// defaults, validates and echoes its keys, and may set the defaults of shared keys that
/// depend on it.
class ProblemSpec {
 public:
  virtual ~ProblemSpec() = default;

  /// Reads the problem's sections that precede the shared ones (`model:`, `ocp:`). Called
  /// once, right after `problem:` and the derivative keys.
  virtual void read_problem(MapReader& top) = 0;
  /// Reads `initial_guess:` (after transcription and solver, which it may consult).
  virtual void read_guess(MapReader& top, const Spec& spec) = 0;

  /// Defaults and lower bound of `transcription.intervals`, `solver.max_iter` (known once
  /// read_problem has run).
  virtual int default_intervals() const { return 50; }
  virtual int min_intervals() const { return 3; }
  virtual int default_max_iter() const { return 10000; }

  /// The problem's sections of the effective spec, every default filled in: those before the
  /// shared keys (model, ocp) and the guess after them.
  virtual void emit_problem(YAML::Emitter& e) const = 0;
  virtual void emit_guess(YAML::Emitter& e) const = 0;
};

/// A problem a spec may name, as `load_spec` needs it: its name and a maker of its empty
/// section reader.
struct ProblemSpecMaker {
  std::string name;
  std::function<std::unique_ptr<ProblemSpec>()> make;
};

struct Spec {
  std::string file;     ///< the spec file as given
  std::string name;     ///< its stem, e.g. "pendulum3"
  std::string problem;  ///< the problem's registered name, e.g. "pendulum"
  /// The problem's own sections; its type is the problem's (see `section<T>()`).
  std::shared_ptr<const ProblemSpec> problem_spec;
  std::string scheme = "radau3";
  int intervals = 25;
  std::string derivatives = "codegen";
  std::string compiler = "cc";      ///< codegen.compiler
  std::string compiler_flags = "-O1";  ///< codegen.flags
  std::string cache_dir;            ///< codegen.cache_dir ("" = default)
  SolverOptions solver;
  std::string output_dir;

  /// The problem's sections as the problem's own type. Throws InternalError when the spec is
  /// of another problem.
  template <class T>
  const T& section() const {
    const T* s = dynamic_cast<const T*>(problem_spec.get());
    if (s == nullptr) {
      throw InternalError("the spec of problem '" + problem + "' was read as another problem's");
    }
    return *s;
  }
};

/// Where gaitopt's own data folder is (GAITOPT_DATA_DIR, else the source tree's data/).
std::string gaitopt_data_dir();
/// Where the shared reference data are (GAITOPT_SHARED_DATA, else ../shared/data beside the
/// source tree); may not exist.
std::string shared_data_dir();

/// Parses `file` after applying `overrides` ("key.path=value", YAML values), validates every
/// key and loads the data files it names; `problems` are the values `problem:` may take.
/// Throws gaitopt::Error with file, line, column, key path, expectation and valid choices.
Spec load_spec(const std::string& file, const std::vector<std::string>& overrides,
               const std::vector<ProblemSpecMaker>& problems);

/// The spec with every default filled in, as YAML (echoed into reports).
std::string effective_spec_yaml(const Spec& spec);

}  // namespace gaitopt
