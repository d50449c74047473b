#pragma once
// One solve end to end: spec → problem → transcription → derivatives → IPOPT → report.

#include <string>

#include <memory>

#include "core/run/spec.hpp"
#include "core/ocp/nlp.hpp"
#include "core/solve/derivative_backend.hpp"
#include "core/report/run_report.hpp"
#include "core/solve/ipopt_solver.hpp"

namespace gaitopt {

/// Backend options from the spec (exact Hessian when solver.hessian is exact).
BackendOptions backend_options(const Spec& spec);

struct RunOutcome {
  RunRecord record;
  std::string output_dir;
};

/// Who hears how a solve goes, and the hooks tests steer it with.
struct SolveObservers {
  ProgressCallback progress;  ///< after every IPOPT iteration
  /// Long preparation steps (compiling a kernel), as a line of text.
  std::function<void(const std::string&)> message;
  SolveHooks hooks;  ///< tests only (core/solve/solve_result.hpp)
};

/// Solves `spec` and writes its report into `output_dir` (created if needed), also when the
/// solver does not converge. Throws gaitopt::Error for unusable input or environment. A folder
/// that holds files but no gaitopt report is refused (gaitopt::Error) unless `overwrite`.
RunOutcome solve_spec(const Spec& spec, const std::string& output_dir,
                      const SolveObservers& observers = {}, bool overwrite = false);

/// Checks what solve_spec would need beyond the spec itself (linear solver library, IPOPT
/// options); throws gaitopt::Error.
void check_solvable(const Spec& spec);

}  // namespace gaitopt
