#include "core/solve/ipopt_tnlp.hpp"

#include <algorithm>
#include <cmath>

#include <IpIpoptCalculatedQuantities.hpp>

#include "core/common/error.hpp"
#include "core/common/stop_request.hpp"

namespace gaitopt {

GaitoptTnlp::GaitoptTnlp(NlpEvaluator& ev, bool exact_hessian, bool constraint_curvature,
                         const ProgressCallback& progress, const SolveHooks& hooks,
                         SolveResult& result)
    : ev_(ev), nlp_(ev.nlp()), exact_hessian_(exact_hessian),
      constraint_curvature_(constraint_curvature), progress_(progress), hooks_(hooks),
      result_(result) {
  if (!constraint_curvature_) no_multipliers_.assign(nlp_.n_constraints(), 0.0);
}

bool GaitoptTnlp::get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                               IndexStyleEnum& index_style) {
  n = nlp_.n_variables();
  m = nlp_.n_constraints();
  nnz_jac_g = ev_.jacobian_sparsity().nnz();
  nnz_h_lag = exact_hessian_ ? ev_.hessian_sparsity().nnz() : 0;
  index_style = C_STYLE;
  return true;
}

bool GaitoptTnlp::get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                                  Number* g_u) {
  std::copy_n(nlp_.x_lower().data(), n, x_l);
  std::copy_n(nlp_.x_upper().data(), n, x_u);
  std::copy_n(nlp_.g_lower().data(), m, g_l);
  std::copy_n(nlp_.g_upper().data(), m, g_u);
  return true;
}

bool GaitoptTnlp::get_starting_point(Index n, bool init_x, Number* x, bool init_z,
                                     Number* z_lower, Number* z_upper, Index m,
                                     bool init_lambda, Number* lambda) {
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

bool GaitoptTnlp::eval_f(Index, const Number* x, bool, Number& obj) {
  return guarded("objective", [&] {
    obj = ev_.f(x);
    check_finite("objective", x, &obj, 1);
  });
}

bool GaitoptTnlp::eval_grad_f(Index, const Number* x, bool, Number* grad) {
  return guarded("objective gradient", [&] {
    ev_.grad_f(x, grad);
    check_finite("objective gradient", x, grad, nlp_.n_variables());
  });
}

bool GaitoptTnlp::eval_g(Index, const Number* x, bool, Index, Number* g) {
  return guarded("constraints", [&] {
    ev_.g(x, g);
    check_finite("constraints", x, g, nlp_.n_constraints());
  });
}

bool GaitoptTnlp::eval_jac_g(Index, const Number* x, bool, Index, Index, Index* rows,
                             Index* cols, Number* values) {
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

bool GaitoptTnlp::eval_h(Index, const Number* x, bool, Number obj_factor, Index,
                         const Number* lambda, bool, Index, Index* rows, Index* cols,
                         Number* values) {
  if (!exact_hessian_) return false;
  if (values == nullptr) {
    const Sparsity& s = ev_.hessian_sparsity();
    std::copy(s.row.begin(), s.row.end(), rows);
    std::copy(s.col.begin(), s.col.end(), cols);
    return true;
  }
  if (hooks_.fail_finish_hessian && finish_stage_) return false;
  return guarded("Hessian of the Lagrangian", [&] {
    ev_.hess_l(x, obj_factor, constraint_curvature_ ? lambda : no_multipliers_.data(), values);
    check_finite("Hessian of the Lagrangian", x, values, ev_.hessian_sparsity().nnz());
  });
}

bool GaitoptTnlp::intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number obj_value,
                                        Number inf_pr, Number inf_du, Number mu, Number, Number,
                                        Number, Number, Index, const Ipopt::IpoptData*,
                                        Ipopt::IpoptCalculatedQuantities* quantities) {
  iter += earlier_iterations_;
  result_.iterations = iter;
  last_mu_ = mu;
  if (mode == Ipopt::RegularMode) result_.objective = obj_value;  // until finalize_solution
  result_.inf_pr = inf_pr;
  result_.inf_du = inf_du;
  try {
    if (progress_) {
      progress_({iter, obj_value, inf_pr, inf_du, mode == Ipopt::RestorationPhaseMode,
                 finish_stage_});
    }
    if (hooks_.after_iteration) hooks_.after_iteration(iter);
  } catch (...) {
    return false;  // stop cleanly rather than unwind through IPOPT
  }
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

void GaitoptTnlp::finalize_solution(Ipopt::SolverReturn, Index n, const Number* x,
                                    const Number* z_lower, const Number* z_upper, Index m,
                                    const Number*, const Number* lambda, Number obj_value,
                                    const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  result_.x.assign(x, x + n);
  result_.z_lower.assign(z_lower, z_lower + n);
  result_.z_upper.assign(z_upper, z_upper + n);
  result_.lambda.assign(lambda, lambda + m);
  result_.final_mu = last_mu_;
  result_.objective = obj_value;
  final_point_.x.assign(x, x + n);
  final_point_.z_lower.assign(z_lower, z_lower + n);
  final_point_.z_upper.assign(z_upper, z_upper + n);
  final_point_.lambda.assign(lambda, lambda + m);
}

// Keeps the point of the first NaN or infinity IPOPT is handed (IPOPT then cuts the step or
// stops with Invalid_Number_Detected), so that the report can say where it came from.
void GaitoptTnlp::check_finite(const char* what, const Number* x, const Number* values,
                               Index count) {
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
bool GaitoptTnlp::guarded(const char* what, F&& f) {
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

}  // namespace gaitopt
