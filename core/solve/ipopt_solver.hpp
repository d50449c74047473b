#pragma once
// Solving an Nlp with IPOPT: the staged strategy. One IPOPT solve from the problem's guess;
// with solver.finish, an L-BFGS stage that stops at the switch point, an exact-Hessian stage
// restarted from that primal–dual point, and, when that stage fails, L-BFGS resumed from the
// same point. The TNLP adapter is core/solve/ipopt_tnlp.hpp, the option mapping
// core/solve/ipopt_options.hpp.

#include <string>

#include "core/solve/ipopt_options.hpp"
#include "core/solve/nlp_evaluator.hpp"
#include "core/solve/solve_result.hpp"
#include "core/solve/solver_options.hpp"

namespace gaitopt {

/// The log of a later stage of one solve ("finish", "resumed"): ipopt.log → ipopt_finish.log.
std::string stage_log_path(const std::string& log_file, const std::string& stage);

/// Runs IPOPT from nlp.x_start(). IPOPT's own output goes to `log_file`; an exact-Hessian
/// finish (options.finish) writes its own to stage_log_path(log_file, "finish"), and L-BFGS
/// resumed after a failed finish to stage_log_path(log_file, "resumed"). Without gaitopt's
/// MUMPS interposer in the program, `result.mumps` stays empty (and KktOrdering::kMetis is
/// refused: check_linear_system_available). With `start`, IPOPT starts from it instead,
/// multipliers included (warm_start_init_point, at its barrier parameter).
SolveResult solve_with_ipopt(NlpEvaluator& evaluator, const SolverOptions& options,
                             const std::string& log_file, const ProgressCallback& progress,
                             const SolveHooks& hooks = {}, const PrimalDualStart* start = nullptr);

/// Throws gaitopt::Error naming `where` when `options` need what this program lacks:
/// solver.ordering: metis without the MUMPS interposer.
void check_linear_system_available(const SolverOptions& options, const std::string& where);

}  // namespace gaitopt
