#pragma once
// The report of one solve (layout in docs/reports.md): summary.md and metrics.json.

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/solve/blas_choice.hpp"
#include "core/solve/solve_result.hpp"
#include "core/solve/solver_options.hpp"

namespace gaitopt {

/// Everything a report says about one run.
struct RunRecord {
  std::string spec_file;
  std::string spec_yaml;  ///< effective spec, defaults filled in
  std::string spec_hash;  ///< what the result depends on (core/run/spec.hpp, spec_hash)
  std::string problem_name;
  int variables = 0, fixed_variables = 0;
  int equality_constraints = 0, inequality_constraints = 0;
  int jacobian_nonzeros = 0;
  std::string backend;  ///< the derivative backend that ran (codegen may fall back to vm)
  SolverOptions solver;  ///< the spec's solver section, as solved
  /// Every shared option of the spec as solved (options_json of SharedOptions): metrics.json
  /// "options".
  nlohmann::ordered_json options;
  BlasLibrary blas;  ///< the BLAS that ran
  double setup_seconds = 0;
  SolveResult result;
  std::vector<std::string> notes;  ///< things the user should know (regenerated guess, …)
  std::vector<std::string> files;  ///< other files written, for the summary
  std::vector<std::string> sections;  ///< the problem's own Markdown sections (after Result)
  nlohmann::ordered_json results;     ///< the problem's own metrics (metrics.json "results")
};

void write_metrics_json(const std::string& path, const RunRecord& r);
void write_summary_md(const std::string& path, const RunRecord& r);

}  // namespace gaitopt
