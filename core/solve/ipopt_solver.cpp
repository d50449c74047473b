#include "core/solve/ipopt_solver.hpp"

#include <algorithm>
#include <sstream>

#include <IpSolveStatistics.hpp>

#include "core/common/cpu_timer.hpp"
#include "core/common/error.hpp"
#include "core/common/stop_request.hpp"
#include "core/solve/ipopt_tnlp.hpp"

namespace gaitopt {
namespace {

std::string status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
#define GAITOPT_STATUS(name) \
  case Ipopt::name:          \
    return #name;
    GAITOPT_STATUS(Solve_Succeeded)
    GAITOPT_STATUS(Solved_To_Acceptable_Level)
    GAITOPT_STATUS(Infeasible_Problem_Detected)
    GAITOPT_STATUS(Search_Direction_Becomes_Too_Small)
    GAITOPT_STATUS(Diverging_Iterates)
    GAITOPT_STATUS(User_Requested_Stop)
    GAITOPT_STATUS(Feasible_Point_Found)
    GAITOPT_STATUS(Maximum_Iterations_Exceeded)
    GAITOPT_STATUS(Restoration_Failed)
    GAITOPT_STATUS(Error_In_Step_Computation)
    GAITOPT_STATUS(Maximum_CpuTime_Exceeded)
    GAITOPT_STATUS(Not_Enough_Degrees_Of_Freedom)
    GAITOPT_STATUS(Invalid_Problem_Definition)
    GAITOPT_STATUS(Invalid_Option)
    GAITOPT_STATUS(Invalid_Number_Detected)
    GAITOPT_STATUS(Unrecoverable_Exception)
    GAITOPT_STATUS(NonIpopt_Exception_Thrown)
    GAITOPT_STATUS(Insufficient_Memory)
    GAITOPT_STATUS(Internal_Error)
#undef GAITOPT_STATUS
  }
  return "Unknown_Status";
}

struct StageOutcome {
  Ipopt::ApplicationReturnStatus status;
  int iterations = 0;
  double cpu = 0;
};

// Everything one solve's stages share.
struct Stages {
  NlpEvaluator& ev;
  const std::string& log_file;
  const ProgressCallback& progress;
  const SolveHooks& hooks;
  SolveResult& result;

  // The adapter for a stage solved with `o` (its Hessian mode).
  Ipopt::SmartPtr<GaitoptTnlp> adapter(const SolverOptions& o) const {
    return new GaitoptTnlp(ev, needs_second_derivatives(o.hessian),
                           o.hessian == HessianMode::kExact, progress, hooks, result);
  }

  static StageOutcome run(Ipopt::IpoptApplication& app, const Ipopt::SmartPtr<GaitoptTnlp>& stage) {
    const Ipopt::SmartPtr<Ipopt::TNLP> tnlp = Ipopt::GetRawPtr(stage);
    std::istringstream no_options_file;  // never read a stray ipopt.opt from the working folder
    if (app.Initialize(no_options_file) != Ipopt::Solve_Succeeded) {
      throw InternalError("IPOPT failed to initialize with validated options");
    }
    StageOutcome out;
    const double cpu0 = process_cpu_seconds();
    out.status = app.OptimizeTNLP(tnlp);
    out.cpu = process_cpu_seconds() - cpu0;
    if (Ipopt::IsValid(app.Statistics())) out.iterations = app.Statistics()->IterationCount();
    return out;
  }

  // A later stage: IPOPT with `o`, restarted from `point` at barrier parameter `mu`, its
  // iterations numbered after the `earlier` ones, its log beside the first stage's.
  StageOutcome restart(const SolverOptions& o, const PrimalDualPoint& point, double mu,
                       int earlier, bool finish, const std::string& stage_name) const {
    auto app = configured_application(o);
    if (!log_file.empty()) {
      app->Options()->SetStringValue("output_file", stage_log_path(log_file, stage_name));
    }
    set_warm_start(*app, mu);
    const auto tnlp = adapter(o);
    tnlp->warm_start_from(point);
    tnlp->continue_after(earlier, finish);
    return run(*app, tnlp);
  }
};

// A failed finish gives way to L-BFGS again; running out of iterations or time, or a stop
// request, ends the solve as it would have ended anyway.
bool finish_failed(Ipopt::ApplicationReturnStatus s) {
  return s != Ipopt::Solve_Succeeded && s != Ipopt::Solved_To_Acceptable_Level &&
         s != Ipopt::User_Requested_Stop && s != Ipopt::Maximum_Iterations_Exceeded &&
         s != Ipopt::Maximum_CpuTime_Exceeded;
}

// The exact-Hessian finish from the L-BFGS stage's switch point, then L-BFGS resumed from the
// same point when the finish failed. Returns the status the solve ends with.
Ipopt::ApplicationReturnStatus finish_from_switch_point(const Stages& stages,
                                                        const SolverOptions& options,
                                                        const GaitoptTnlp& first,
                                                        int first_iterations) {
  SolveResult& result = stages.result;
  FinishRecord& f = result.finish;
  f.ran = true;
  f.switch_iteration = first_iterations;
  f.switch_mu = first.last_mu();
  f.switch_error = first.last_error();
  f.switch_objective = result.objective;
  const PrimalDualPoint& switch_point = first.final_point();
  SolverOptions exact_options = options;
  exact_options.hessian = HessianMode::kExact;
  exact_options.tol = options.finish.tol;
  exact_options.max_iter = std::max(0, options.max_iter - first_iterations);
  const StageOutcome fin = stages.restart(exact_options, switch_point, f.switch_mu,
                                          first_iterations, /*finish=*/true, "finish");
  f.iterations = fin.iterations;
  f.status = status_name(fin.status);
  f.cpu = fin.cpu;
  result.iterations = first_iterations + fin.iterations;
  if (!finish_failed(fin.status) || stop_requested()) return fin.status;

  // L-BFGS goes on from where it stopped (its memory of curvature pairs is lost).
  SolverOptions resumed_options = options;
  resumed_options.max_iter = std::max(0, options.max_iter - result.iterations);
  f.error = result.callback_error;  // the failed finish's, reported with it
  result.callback_error.clear();
  result.non_finite_callback.clear();
  result.non_finite_x.clear();
  const StageOutcome again = stages.restart(resumed_options, switch_point, f.switch_mu,
                                            result.iterations, /*finish=*/false, "resumed");
  f.resumed_lbfgs = true;
  f.resumed_iterations = again.iterations;
  result.iterations = first_iterations + fin.iterations + again.iterations;
  return again.status;
}

}  // namespace

std::string stage_log_path(const std::string& log_file, const std::string& stage) {
  const bool dot_log = log_file.size() > 4 && log_file.compare(log_file.size() - 4, 4, ".log") == 0;
  return (dot_log ? log_file.substr(0, log_file.size() - 4) : log_file) + "_" + stage + ".log";
}

void check_linear_system_available(const SolverOptions& options, const std::string& where) {
  if (options.ordering == KktOrdering::kMetis && mumps_interposer() == nullptr) {
    throw Error(fmt::format("{}: solver.ordering: metis hands MUMPS gaitopt's METIS ordering "
                            "through gaitopt's MUMPS interposer, which this program does not "
                            "link (the gaitopt command does); use automatic",
                            where));
  }
}

SolveResult solve_with_ipopt(NlpEvaluator& ev, const SolverOptions& options,
                             const std::string& log_file, const ProgressCallback& progress,
                             const SolveHooks& hooks, const PrimalDualStart* start) {
  SolveResult result;
  const bool exact = needs_second_derivatives(options.hessian);
  const FinishOptions& finish = options.finish;
  if ((exact || finish.enabled()) && !ev.has_hessian()) {
    throw Error(fmt::format("hessian: {} needs second derivatives, which derivatives: {} "
                            "does not provide; use hessian: limited-memory",
                            exact ? enum_name(options.hessian) : "exact (solver.finish)",
                            ev.backend_name()));
  }
  check_linear_system_available(options, "solver.ordering");
  const Stages stages{ev, log_file, progress, hooks, result};
  auto app = configured_application(options);
  if (!log_file.empty()) app->Options()->SetStringValue("output_file", log_file);
  const auto tnlp = stages.adapter(options);
  if (start != nullptr) {
    set_warm_start(*app, start->mu);
    tnlp->warm_start_from({start->x, start->z_lower, start->z_upper, start->lambda});
  }
  if (finish.enabled()) tnlp->stop_when(finish.mu, finish.error);
  ev.reset_times();
  const MumpsInterposer* mumps = mumps_interposer();
  if (mumps != nullptr) mumps->begin(options.ordering);
  const double cpu0 = process_cpu_seconds(), wall0 = wall_seconds();
  const StageOutcome first = Stages::run(*app, tnlp);
  Ipopt::ApplicationReturnStatus status = first.status;
  result.iterations = first.iterations;
  result.finish.requested = finish.enabled();
  if (finish.enabled() && tnlp->stopped_at_switch() && !tnlp->final_point().x.empty()) {
    status = finish_from_switch_point(stages, options, *tnlp, first.iterations);
  }
  result.cpu_total = process_cpu_seconds() - cpu0;
  result.wall_total = wall_seconds() - wall0;
  result.status = status_name(status);
  result.success =
      status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  result.times = ev.times();
  if (mumps != nullptr) result.mumps = mumps->activity();
  if (result.x.empty()) {  // IPOPT 3.11 skips finalize_solution for some statuses
    result.x = ev.nlp().x_start();
    result.x_is_start = true;
  }
  return result;
}

}  // namespace gaitopt
