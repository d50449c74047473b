#include "core/solve/ipopt_solver.hpp"

#include <cmath>
#include <malloc.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <IpIpoptApplication.hpp>
#include <IpIpoptCalculatedQuantities.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <charconv>
#include <sstream>

#include "core/common/cpu_timer.hpp"
#include "core/common/error.hpp"
#include "core/common/stop_request.hpp"

namespace gaitopt {
namespace {

using Ipopt::Index;
using Ipopt::Number;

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

// IPOPT's primal–dual iterate: variables, bound multipliers, constraint multipliers.
struct PrimalDualPoint {
  std::vector<double> x, z_lower, z_upper, lambda;
};

// The TNLP adapter: forwards to NlpEvaluator; no exception ever crosses into IPOPT.
class GaitoptTnlp : public Ipopt::TNLP {
 public:
  /// `exact_hessian`: IPOPT gets second derivatives; `constraint_curvature` false drops the
  /// constraints' terms from them (the objective's Hessian alone, hessian: objective).
  GaitoptTnlp(NlpEvaluator& ev, bool exact_hessian, bool constraint_curvature,
              const ProgressCallback& progress, SolveResult& result)
      : ev_(ev), nlp_(ev.nlp()), exact_hessian_(exact_hessian),
        constraint_curvature_(constraint_curvature), progress_(progress), result_(result) {
    if (!constraint_curvature_) no_multipliers_.assign(nlp_.n_constraints(), 0.0);
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = nlp_.n_variables();
    m = nlp_.n_constraints();
    nnz_jac_g = ev_.jacobian_sparsity().nnz();
    nnz_h_lag = exact_hessian_ ? ev_.hessian_sparsity().nnz() : 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    std::copy_n(nlp_.x_lower().data(), n, x_l);
    std::copy_n(nlp_.x_upper().data(), n, x_u);
    std::copy_n(nlp_.g_lower().data(), m, g_l);
    std::copy_n(nlp_.g_upper().data(), m, g_u);
    return true;
  }

  /// Start from `p` (with IPOPT's warm_start_init_point) instead of the problem's guess.
  void warm_start_from(const PrimalDualPoint& p) { warm_start_ = p; }
  /// Stop the solve (User_Requested_Stop) at the first regular iteration whose barrier
  /// parameter is at most `mu` and whose scaled optimality error is at most `error`.
  void stop_when(double mu, double error) {
    stop_mu_ = mu;
    stop_error_ = error;
  }
  /// Number the iterations after `earlier` ones (a later stage of one solve).
  void continue_after(int earlier, bool finish) {
    earlier_iterations_ = earlier;
    finish_stage_ = finish;
  }
  bool stopped_at_switch() const { return stopped_at_switch_; }
  double last_mu() const { return last_mu_; }
  double last_error() const { return last_error_; }
  /// The point IPOPT handed finalize_solution (empty if it did not call it).
  const PrimalDualPoint& final_point() const { return final_point_; }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_lower,
                          Number* z_upper, Index m, bool init_lambda, Number* lambda) override {
    if (warm_start_) {
      if (init_x) std::copy_n(warm_start_->x.data(), n, x);
      if (init_z) {
        std::copy_n(warm_start_->z_lower.data(), n, z_lower);
        std::copy_n(warm_start_->z_upper.data(), n, z_upper);
      }
      if (init_lambda) std::copy_n(warm_start_->lambda.data(), m, lambda);
      return true;
    }
    if (init_z || init_lambda) return false;  // the problem's guess has no multipliers
    if (init_x) std::copy_n(nlp_.x_start().data(), n, x);
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& obj) override {
    return guarded("objective", [&] {
      obj = ev_.f(x);
      check_finite("objective", x, &obj, 1);
    });
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* grad) override {
    return guarded("objective gradient", [&] {
      ev_.grad_f(x, grad);
      check_finite("objective gradient", x, grad, nlp_.n_variables());
    });
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    return guarded("constraints", [&] {
      ev_.g(x, g);
      check_finite("constraints", x, g, nlp_.n_constraints());
    });
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* rows, Index* cols,
                  Number* values) override {
    if (values == nullptr) {  // structure request
      const Sparsity& s = ev_.jacobian_sparsity();
      std::copy(s.row.begin(), s.row.end(), rows);
      std::copy(s.col.begin(), s.col.end(), cols);
      return true;
    }
    return guarded("constraint Jacobian", [&] {
      ev_.jac_g(x, values);
      check_finite("constraint Jacobian", x, values, ev_.jacobian_sparsity().nnz());
    });
  }

  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool,
              Index, Index* rows, Index* cols, Number* values) override {
    if (!exact_hessian_) return false;
    if (values == nullptr) {
      const Sparsity& s = ev_.hessian_sparsity();
      std::copy(s.row.begin(), s.row.end(), rows);
      std::copy(s.col.begin(), s.col.end(), cols);
      return true;
    }
    if (fail_finish_hessian_ && finish_stage_) return false;  // test hook, below
    return guarded("Hessian of the Lagrangian", [&] {
      ev_.hess_l(x, obj_factor, constraint_curvature_ ? lambda : no_multipliers_.data(), values);
      check_finite("Hessian of the Lagrangian", x, values, ev_.hessian_sparsity().nnz());
    });
  }

  bool intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number obj_value,
                             Number inf_pr, Number inf_du, Number mu, Number, Number, Number,
                             Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities* quantities) override {
    iter += earlier_iterations_;
    result_.iterations = iter;
    last_mu_ = mu;
    if (mode == Ipopt::RegularMode) result_.objective = obj_value;  // until finalize_solution
    result_.inf_pr = inf_pr;
    result_.inf_du = inf_du;
    if (progress_) {
      try {
        progress_({iter, obj_value, inf_pr, inf_du, mode == Ipopt::RestorationPhaseMode,
                   finish_stage_});
      } catch (...) {
        return false;  // stop cleanly rather than unwind through IPOPT
      }
    }
    if (iter == hold_at_iteration_) hold_until_stop_requested(iter);
    if (stop_requested()) return false;
    if (stop_mu_ && mode == Ipopt::RegularMode && mu <= *stop_mu_ && quantities != nullptr) {
      last_error_ = quantities->curr_nlp_error();
      if (last_error_ <= stop_error_) {
        stopped_at_switch_ = true;
        return false;
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_lower,
                         const Number* z_upper, Index m, const Number*, const Number* lambda,
                         Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    result_.x.assign(x, x + n);
    result_.objective = obj_value;
    final_point_.x.assign(x, x + n);
    final_point_.z_lower.assign(z_lower, z_lower + n);
    final_point_.z_upper.assign(z_upper, z_upper + n);
    final_point_.lambda.assign(lambda, lambda + m);
  }

 private:
  // Keeps the point of the first NaN or infinity IPOPT is handed (IPOPT then cuts the step or
  // stops with Invalid_Number_Detected), so that the report can say where it came from.
  void check_finite(const char* what, const Number* x, const Number* values, Index count) {
    if (!result_.non_finite_x.empty()) return;
    for (Index i = 0; i < count; ++i) {
      if (!std::isfinite(values[i])) {
        result_.non_finite_callback = what;
        result_.non_finite_x.assign(x, x + nlp_.n_variables());
        return;
      }
    }
  }

  template <class F>
  bool guarded(const char* what, F&& f) {
    try {
      f();
      return true;
    } catch (const std::exception& e) {
      if (result_.callback_error.empty()) {
        result_.callback_error = fmt::format("evaluating the {}: {}", what, e.what());
      }
    } catch (...) {
      if (result_.callback_error.empty()) {
        result_.callback_error = fmt::format("evaluating the {}: unknown exception", what);
      }
    }
    return false;
  }

  // Test hook: GAITOPT_TEST_HOLD_AT_ITERATION=K makes the solve wait at iteration K until a
  // stop is requested, so that a test can interrupt a solve in progress without racing it.
  static int hold_at_iteration() {
    const char* k = std::getenv("GAITOPT_TEST_HOLD_AT_ITERATION");
    return k && *k ? std::atoi(k) : -1;
  }
  static void hold_until_stop_requested(int iter) {
    std::fprintf(stderr, "gaitopt: holding at iteration %d (GAITOPT_TEST_HOLD_AT_ITERATION) "
                         "until interrupted\n", iter);
    while (!stop_requested()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }

  // Test hook: GAITOPT_TEST_FAIL_FINISH=1 makes every Hessian evaluation of an exact-Hessian
  // finish fail, so that a test can watch the solve go on with L-BFGS.
  static bool fail_finish_hessian() {
    const char* v = std::getenv("GAITOPT_TEST_FAIL_FINISH");
    return v && std::string(v) == "1";
  }

  NlpEvaluator& ev_;
  const Nlp& nlp_;
  bool exact_hessian_;
  bool constraint_curvature_;
  std::vector<double> no_multipliers_;  ///< zeros for the constraints (hessian: objective)
  const ProgressCallback& progress_;
  SolveResult& result_;
  int hold_at_iteration_ = hold_at_iteration();
  bool fail_finish_hessian_ = fail_finish_hessian();
  std::optional<PrimalDualPoint> warm_start_;
  std::optional<double> stop_mu_;
  double stop_error_ = 0;
  int earlier_iterations_ = 0;
  bool finish_stage_ = false;
  bool stopped_at_switch_ = false;
  double last_mu_ = 0, last_error_ = 0;
  PrimalDualPoint final_point_;
};

// IPOPT's spellings of gaitopt's modes (the spec's names are gaitopt's: they happen to agree
// today, but only this mapping is IPOPT's).
const char* ipopt_value(LinearSolver s) {
  switch (s) {
    case LinearSolver::kMumps: return "mumps";
    case LinearSolver::kMa27: return "ma27";
    case LinearSolver::kMa57: return "ma57";
    case LinearSolver::kMa77: return "ma77";
    case LinearSolver::kMa86: return "ma86";
    case LinearSolver::kMa97: return "ma97";
    case LinearSolver::kPardiso: return "pardiso";
  }
  throw InternalError("internal error: unknown linear solver");
}

const char* ipopt_value(MuStrategy m) {
  return m == MuStrategy::kMonotone ? "monotone" : "adaptive";
}

const char* ipopt_value(LbfgsSystem l) {
  return l == LbfgsSystem::kShermanMorrison ? "sherman-morrison" : "extended";
}

// Sets one pass-through option with the type IPOPT registered for it.
void set_extra_option(Ipopt::IpoptApplication& app, const IpoptOption& opt) {
  auto reg = app.RegOptions()->GetOption(opt.name);
  if (!Ipopt::IsValid(reg)) {
    throw Error(fmt::format("{}: '{}' is not an IPOPT 3.11 option (see `gaitopt solve --help` "
                            "or IPOPT's option list)",
                            opt.location, opt.name));
  }
  auto options = app.Options();
  bool ok = false;
  const char* b = opt.text.data();
  const char* e = b + opt.text.size();
  switch (reg->Type()) {
    case Ipopt::OT_Number: {
      double v = 0;
      const auto r = std::from_chars(b, e, v);
      if (r.ec != std::errc() || r.ptr != e) {
        throw Error(fmt::format("{}: IPOPT option '{}' expects a number, got '{}'", opt.location,
                                opt.name, opt.text));
      }
      ok = options->SetNumericValue(opt.name, v) && reg->IsValidNumberSetting(v);
      break;
    }
    case Ipopt::OT_Integer: {
      int v = 0;
      const auto r = std::from_chars(b, e, v);
      if (r.ec != std::errc() || r.ptr != e) {
        throw Error(fmt::format("{}: IPOPT option '{}' expects an integer, got '{}'",
                                opt.location, opt.name, opt.text));
      }
      ok = options->SetIntegerValue(opt.name, v) && reg->IsValidIntegerSetting(v);
      break;
    }
    case Ipopt::OT_String: {
      if (!reg->IsValidStringSetting(opt.text)) {
        std::vector<std::string> valid;
        for (const auto& s : reg->GetValidStrings()) valid.push_back(s.value_);
        throw Error(fmt::format("{}: IPOPT option '{}' got '{}'; valid: {}", opt.location,
                                opt.name, opt.text, fmt::join(valid, ", ")));
      }
      ok = options->SetStringValue(opt.name, opt.text);
      break;
    }
    default:
      break;
  }
  if (!ok) {
    throw Error(fmt::format("{}: IPOPT rejected '{}' = '{}' (out of its range?)", opt.location,
                            opt.name, opt.text));
  }
}

Ipopt::SmartPtr<Ipopt::IpoptApplication> configured_application(const SolverOptions& o) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
  auto opts = app->Options();
  opts->SetNumericValue("tol", o.tol);
  opts->SetIntegerValue("max_iter", o.max_iter);
  opts->SetStringValue("mu_strategy", ipopt_value(o.mu_strategy));
  opts->SetStringValue("linear_solver", ipopt_value(o.linear_solver));
  opts->SetStringValue("hessian_approximation", o.hessian == HessianMode::kLimitedMemory
                                                    ? "limited-memory"
                                                    : "exact");
  if (o.hessian == HessianMode::kLimitedMemory) {
    opts->SetStringValue("limited_memory_aug_solver", ipopt_value(o.lbfgs_system));
  }
  opts->SetIntegerValue("file_print_level", o.print_level);
  opts->SetIntegerValue("print_level", 0);  // the console shows gaitopt's progress instead
  opts->SetStringValue("sb", "yes");
  for (const auto& extra : o.extra) set_extra_option(*app, extra);
  return app;
}

}  // namespace

void check_ipopt_options(const SolverOptions& options) { configured_application(options); }

namespace {

// MUMPS allocates its factor workspace anew at every factorization. glibc serves large blocks
// with fresh mmap pages that the kernel zero-fills and faults in each time, and unmaps them on
// free: on the 2D walking problem that was half of the solve's wall time (page faults and
// clearing; measured 8.0–8.9 s → 4.1 s for 60 iterations). Serving every block from the heap
// and never trimming it lets each factorization reuse the previous one's memory. (Raising the
// mmap threshold is not enough: glibc caps it at 32 MiB, below MUMPS's workspace.)
// GAITOPT_REUSE_FREED_MEMORY=0 keeps glibc's defaults (for comparisons).
void keep_freed_memory_for_reuse() {
  static const bool done = [] {
    const char* env = std::getenv("GAITOPT_REUSE_FREED_MEMORY");  // "0": glibc's defaults
    if (env != nullptr && std::string(env) == "0") return false;
    mallopt(M_MMAP_MAX, 0);  // no block is served by mmap
    mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
    return true;
  }();
  (void)done;
}

// MUMPS orders the KKT matrix with SCOTCH (Debian's MUMPS has no METIS), and SCOTCH 7 splits
// the ordering over threads, which makes the ordering — and from a few iterations on, the
// whole solve — differ from run to run (185–235 iterations from one guess, or a different
// outcome). One SCOTCH thread gives identical runs at the same speed. A value the user set is
// kept.
void make_orderings_reproducible() { setenv("SCOTCH_PTHREAD_NUMBER", "1", /*overwrite=*/0); }

}  // namespace

namespace {

// Options for a restart from a primal–dual point: IPOPT takes the point's multipliers and
// barrier parameter and moves it off its bounds by almost nothing (pushing by 1e-6 cost the
// walk's guess 1 32 finish iterations instead of 21: the restart then wanders first).
void set_warm_start(Ipopt::IpoptApplication& app, double mu) {
  auto o = app.Options();
  o->SetStringValue("warm_start_init_point", "yes");
  o->SetNumericValue("mu_init", mu);
  for (const char* push : {"warm_start_bound_push", "warm_start_bound_frac",
                           "warm_start_slack_bound_push", "warm_start_slack_bound_frac",
                           "warm_start_mult_bound_push"}) {
    o->SetNumericValue(push, 1e-9);
  }
}

struct StageOutcome {
  Ipopt::ApplicationReturnStatus status;
  int iterations = 0;
  double cpu = 0;
};

// The adapter for a stage solved with `o` (its Hessian mode).
Ipopt::SmartPtr<GaitoptTnlp> make_tnlp(NlpEvaluator& ev, const SolverOptions& o,
                                       const ProgressCallback& progress, SolveResult& result) {
  return new GaitoptTnlp(ev, needs_second_derivatives(o.hessian), o.hessian == HessianMode::kExact,
                         progress, result);
}

StageOutcome run_stage(Ipopt::IpoptApplication& app, const Ipopt::SmartPtr<GaitoptTnlp>& stage) {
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

// A later stage of one solve: IPOPT with `o`, restarted from `point` at barrier parameter
// `mu`, its iterations numbered after the `earlier` ones, its log beside the first stage's.
StageOutcome run_restart(NlpEvaluator& ev, const SolverOptions& o, const PrimalDualPoint& point,
                         double mu, int earlier, bool finish, const std::string& log_file,
                         const std::string& stage_name, const ProgressCallback& progress,
                         SolveResult& result) {
  auto app = configured_application(o);
  if (!log_file.empty()) {
    app->Options()->SetStringValue("output_file", stage_log_path(log_file, stage_name));
  }
  set_warm_start(*app, mu);
  const auto tnlp = make_tnlp(ev, o, progress, result);
  tnlp->warm_start_from(point);
  tnlp->continue_after(earlier, finish);
  return run_stage(*app, tnlp);
}

// A failed finish gives way to L-BFGS again; running out of iterations or time, or a stop
// request, ends the solve as it would have ended anyway.
bool finish_failed(Ipopt::ApplicationReturnStatus s) {
  return s != Ipopt::Solve_Succeeded && s != Ipopt::Solved_To_Acceptable_Level &&
         s != Ipopt::User_Requested_Stop && s != Ipopt::Maximum_Iterations_Exceeded &&
         s != Ipopt::Maximum_CpuTime_Exceeded;
}

}  // namespace

std::string stage_log_path(const std::string& log_file, const std::string& stage) {
  const bool dot_log = log_file.size() > 4 && log_file.compare(log_file.size() - 4, 4, ".log") == 0;
  return (dot_log ? log_file.substr(0, log_file.size() - 4) : log_file) + "_" + stage + ".log";
}

SolveResult solve_with_ipopt(NlpEvaluator& ev, const SolverOptions& options,
                             const std::string& log_file, const ProgressCallback& progress) {
  keep_freed_memory_for_reuse();
  make_orderings_reproducible();
  SolveResult result;
  const bool exact = needs_second_derivatives(options.hessian);
  const FinishOptions& finish = options.finish;
  if ((exact || finish.enabled()) && !ev.has_hessian()) {
    throw Error(fmt::format("hessian: {} needs second derivatives, which derivatives: {} "
                            "does not provide; use hessian: limited-memory",
                            exact ? enum_name(options.hessian) : "exact (solver.finish)",
                            ev.backend_name()));
  }
  auto app = configured_application(options);
  if (!log_file.empty()) app->Options()->SetStringValue("output_file", log_file);
  const auto tnlp = make_tnlp(ev, options, progress, result);
  if (finish.enabled()) tnlp->stop_when(finish.mu, finish.error);
  ev.reset_times();
  begin_mumps_accounting(options.ordering);
  const double cpu0 = process_cpu_seconds(), wall0 = wall_seconds();
  StageOutcome stage = run_stage(*app, tnlp);
  Ipopt::ApplicationReturnStatus status = stage.status;
  result.iterations = stage.iterations;

  FinishRecord& f = result.finish;
  f.requested = finish.enabled();
  if (finish.enabled() && tnlp->stopped_at_switch() && !tnlp->final_point().x.empty()) {
    f.ran = true;
    f.switch_iteration = stage.iterations;
    f.switch_mu = tnlp->last_mu();
    f.switch_error = tnlp->last_error();
    f.switch_objective = result.objective;
    const PrimalDualPoint& switch_point = tnlp->final_point();  // the first stage's, kept alive
    SolverOptions exact_options = options;
    exact_options.hessian = HessianMode::kExact;
    exact_options.tol = finish.tol;
    exact_options.max_iter = std::max(0, options.max_iter - stage.iterations);
    const StageOutcome fin = run_restart(ev, exact_options, switch_point, f.switch_mu,
                                         stage.iterations, /*finish=*/true, log_file, "finish",
                                         progress, result);
    f.iterations = fin.iterations;
    f.status = status_name(fin.status);
    f.cpu = fin.cpu;
    status = fin.status;
    result.iterations = stage.iterations + fin.iterations;
    if (finish_failed(fin.status) && !stop_requested()) {
      // L-BFGS goes on from where it stopped (its memory of curvature pairs is lost).
      SolverOptions resumed_options = options;
      resumed_options.max_iter = std::max(0, options.max_iter - result.iterations);
      f.error = result.callback_error;  // the failed finish's, reported with it
      result.callback_error.clear();
      result.non_finite_callback.clear();
      result.non_finite_x.clear();
      const StageOutcome again =
          run_restart(ev, resumed_options, switch_point, f.switch_mu, result.iterations,
                      /*finish=*/false, log_file, "resumed", progress, result);
      f.resumed_lbfgs = true;
      f.resumed_iterations = again.iterations;
      status = again.status;
      result.iterations = stage.iterations + fin.iterations + again.iterations;
    }
  }
  result.cpu_total = process_cpu_seconds() - cpu0;
  result.wall_total = wall_seconds() - wall0;
  result.status = status_name(status);
  result.success =
      status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  result.times = ev.times();
  result.mumps = mumps_activity();
  if (result.x.empty()) {  // IPOPT 3.11 skips finalize_solution for some statuses
    result.x = ev.nlp().x_start();
    result.x_is_start = true;
  }
  return result;
}

}  // namespace gaitopt
