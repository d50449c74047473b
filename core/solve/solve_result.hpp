#pragma once
// What a solve with IPOPT reports as it goes (IterationInfo) and when it ends (SolveResult),
// and the hooks through which tests steer it.

#include <functional>
#include <string>
#include <vector>

#include "core/solve/mumps_activity.hpp"
#include "core/solve/nlp_evaluator.hpp"

namespace gaitopt {

struct IterationInfo {
  int iteration = 0;
  double objective = 0, inf_pr = 0, inf_du = 0;
  bool restoration = false;
  bool finish = false;  ///< an iteration of the exact-Hessian finish (solver.finish)
};
using ProgressCallback = std::function<void(const IterationInfo&)>;

/// Ways for a test to steer a solve at moments it could not reach from outside without racing
/// it. The gaitopt command passes none; only the test build's command sets them
/// (tests/app/gaitopt_with_test_hooks.cpp).
struct SolveHooks {
  /// Called at the end of every iteration, after the progress report, with its number.
  std::function<void(int iteration)> after_iteration;
  /// Every Hessian evaluation of an exact-Hessian finish fails (the finish then fails).
  bool fail_finish_hessian = false;
};

/// What the exact-Hessian finish (solver.finish) did, when a spec asked for one.
struct FinishRecord {
  bool requested = false;
  bool ran = false;           ///< the L-BFGS stage reached the switch point
  int switch_iteration = 0;   ///< L-BFGS iterations before the switch
  double switch_mu = 0, switch_error = 0, switch_objective = 0;
  int iterations = 0;         ///< the exact-Hessian stage's iterations
  std::string status;         ///< its IPOPT status
  std::string error;          ///< why a callback of it failed, when one did
  double cpu = 0;             ///< its CPU seconds
  /// It failed, and L-BFGS went on from the switch point for `resumed_iterations`.
  bool resumed_lbfgs = false;
  int resumed_iterations = 0;
};

/// A start for IPOPT with its multipliers (a restart of an earlier solve of the same NLP):
/// scaled variables, bound and constraint multipliers, and the barrier parameter to resume at.
struct PrimalDualStart {
  std::vector<double> x, z_lower, z_upper, lambda;
  double mu = 0.1;
};

struct SolveResult {
  std::string status;   ///< IPOPT's return status, e.g. "Solve_Succeeded"
  bool success = false; ///< converged to the requested (or acceptable) tolerance
  int iterations = 0;
  double objective = 0;   ///< at x; the last iterate's when IPOPT returned no point
  double inf_pr = 0, inf_du = 0;
  std::vector<double> x;  ///< final (scaled) variables, the last iterate if not converged
  bool x_is_start = false;  ///< IPOPT returned no point (e.g. CPU time exceeded): x = the start
  /// IPOPT's multipliers at x (bounds, constraints) and its last barrier parameter: with x, what
  /// a restart on the same NLP needs (empty when IPOPT returned no point).
  std::vector<double> z_lower, z_upper, lambda;
  double final_mu = 0;
  CallbackTimes times;
  MumpsActivity mumps;  ///< MUMPS's analyses, factorizations and solves (linear_solver: mumps)
  FinishRecord finish;
  double cpu_total = 0;   ///< CPU seconds in IPOPT's optimize call, callbacks included
  double wall_total = 0;
  std::string callback_error;  ///< why a callback failed, when one did
  /// The first callback that returned a NaN or an infinity, and the point it was given
  /// (empty when every value was finite); solve_spec turns them into `non_finite`.
  std::string non_finite_callback;
  std::vector<double> non_finite_x;
  std::string non_finite;  ///< which kernel, interval, output and inputs (see NlpEvaluator)
};

}  // namespace gaitopt
