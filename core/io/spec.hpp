#pragma once
// The YAML problem spec (documented in docs/spec.md): parsing, validation, --set overrides.

#include <string>
#include <vector>

#include "core/problems/pendulum/pendulum_problem.hpp"
#include "core/problems/predictive2d/predictive2d_guess.hpp"
#include "core/problems/predictive2d/predictive2d_problem.hpp"
#include "core/solve/solver_options.hpp"

namespace gaitopt {

struct GuessSpec {
  /// pendulum: 1 = zeros, 2..10 = the paper's frozen random guesses;
  /// predictive2d: 1 = quasi-random, 2 = walking data, 3 = running data
  int number = 1;
  std::string file;        ///< guess table or motion; "" = none found (pendulum: regenerate)
  bool file_was_default = true;
  unsigned seed = 0;       ///< for regenerated guesses
  double amplitude_deg = 20.0;
};

/// The 2D predictive walking problem's inputs (docs/spec.md, FORMULATION §2).
struct Predictive2dSpec {
  std::string model_file, surrogate_file;
  std::string metabolics_file;  ///< specific tensions and slow-twitch fractions per muscle type
  Predictive2dOptions options;  ///< metabolics filled from metabolics_file
  double metabolic_weight = 1e-4;  ///< ocp.metabolics.weight (options.weights.metabolic is 0 when off)
  MotionGuessOptions guess;
};

struct Spec {
  std::string file;     ///< the spec file as given
  std::string name;     ///< its stem, e.g. "pendulum3"
  std::string problem;  ///< "pendulum" or "predictive2d"
  PendulumOptions pendulum;
  Predictive2dSpec predictive2d;
  std::string perturbation_file;
  std::string scheme = "radau3";
  int intervals = 25;
  std::string derivatives = "codegen";
  std::string compiler = "cc";      ///< codegen.compiler
  std::string compiler_flags = "-O1";  ///< codegen.flags
  std::string cache_dir;            ///< codegen.cache_dir ("" = default)
  SolverOptions solver;
  GuessSpec guess;
  std::string output_dir;
};

/// Where gaitopt's own data folder is (GAITOPT_DATA_DIR, else the source tree's data/).
std::string gaitopt_data_dir();
/// Where the shared reference data are (GAITOPT_SHARED_DATA, else ../shared/data beside the
/// source tree); may not exist.
std::string shared_data_dir();

/// Parses `file` after applying `overrides` ("key.path=value", YAML values), validates every
/// key and loads the data files it names. Throws gaitopt::Error with file, line, column, key
/// path, expectation and valid choices.
Spec load_spec(const std::string& file, const std::vector<std::string>& overrides = {});

/// The spec with every default filled in, as YAML (echoed into reports).
std::string effective_spec_yaml(const Spec& spec);

}  // namespace gaitopt
