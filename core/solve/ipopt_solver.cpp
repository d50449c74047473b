#include "core/solve/ipopt_solver.hpp"

#include <cmath>
#include <malloc.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include <IpIpoptApplication.hpp>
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

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*,
                          Index, bool init_lambda, Number*) override {
    if (init_z || init_lambda) return false;  // no multiplier warm start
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
    return guarded("Hessian of the Lagrangian", [&] {
      ev_.hess_l(x, obj_factor, constraint_curvature_ ? lambda : no_multipliers_.data(), values);
      check_finite("Hessian of the Lagrangian", x, values, ev_.hessian_sparsity().nnz());
    });
  }

  bool intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number obj_value,
                             Number inf_pr, Number inf_du, Number, Number, Number, Number,
                             Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    result_.iterations = iter;
    if (mode == Ipopt::RegularMode) result_.objective = obj_value;  // until finalize_solution
    result_.inf_pr = inf_pr;
    result_.inf_du = inf_du;
    if (progress_) {
      try {
        progress_({iter, obj_value, inf_pr, inf_du, mode == Ipopt::RestorationPhaseMode});
      } catch (...) {
        return false;  // stop cleanly rather than unwind through IPOPT
      }
    }
    if (iter == hold_at_iteration_) hold_until_stop_requested(iter);
    return !stop_requested();
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number obj_value,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    result_.x.assign(x, x + n);
    result_.objective = obj_value;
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

  NlpEvaluator& ev_;
  const Nlp& nlp_;
  bool exact_hessian_;
  bool constraint_curvature_;
  std::vector<double> no_multipliers_;  ///< zeros for the constraints (hessian: objective)
  const ProgressCallback& progress_;
  SolveResult& result_;
  int hold_at_iteration_ = hold_at_iteration();
};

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
  opts->SetStringValue("mu_strategy", o.mu_strategy);
  opts->SetStringValue("linear_solver", o.linear_solver);
  opts->SetStringValue("hessian_approximation",
                       o.hessian == "limited-memory" ? "limited-memory" : "exact");
  if (o.hessian == "limited-memory") {
    opts->SetStringValue("limited_memory_aug_solver", o.lbfgs_system);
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

SolveResult solve_with_ipopt(NlpEvaluator& ev, const SolverOptions& options,
                             const std::string& log_file, const ProgressCallback& progress) {
  keep_freed_memory_for_reuse();
  make_orderings_reproducible();
  SolveResult result;
  auto app = configured_application(options);
  if (!log_file.empty()) app->Options()->SetStringValue("output_file", log_file);
  std::istringstream no_options_file;  // never read a stray ipopt.opt from the working folder
  if (app->Initialize(no_options_file) != Ipopt::Solve_Succeeded) {
    throw InternalError("IPOPT failed to initialize with validated options");
  }
  const bool exact = hessian_needs_second_derivatives(options.hessian);
  if (exact && !ev.has_hessian()) {
    throw Error(fmt::format("hessian: {} needs second derivatives, which derivatives: {} "
                            "does not provide; use hessian: limited-memory",
                            options.hessian, ev.backend_name()));
  }
  Ipopt::SmartPtr<Ipopt::TNLP> tnlp =
      new GaitoptTnlp(ev, exact, options.hessian == "exact", progress, result);
  ev.reset_times();
  begin_mumps_accounting(kkt_ordering_from_name(options.ordering));
  const double cpu0 = process_cpu_seconds(), wall0 = wall_seconds();
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(tnlp);
  result.cpu_total = process_cpu_seconds() - cpu0;
  result.wall_total = wall_seconds() - wall0;
  result.status = status_name(status);
  result.success =
      status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  result.times = ev.times();
  result.mumps = mumps_activity();
  if (Ipopt::IsValid(app->Statistics())) {
    result.iterations = app->Statistics()->IterationCount();
  }
  if (result.x.empty()) {  // IPOPT 3.11 skips finalize_solution for some statuses
    result.x = ev.nlp().x_start();
    result.x_is_start = true;
  }
  return result;
}

}  // namespace gaitopt
