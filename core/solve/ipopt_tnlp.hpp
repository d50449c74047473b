#pragma once
// The TNLP adapter between IPOPT and an NlpEvaluator: one object per stage of a solve. No
// exception ever crosses into IPOPT; a failed callback returns false and the result says why.

#include <optional>
#include <vector>

#include <IpTNLP.hpp>

#include "core/solve/nlp_evaluator.hpp"
#include "core/solve/solve_result.hpp"

namespace gaitopt {

/// IPOPT's primal–dual iterate: variables, bound multipliers, constraint multipliers.
struct PrimalDualPoint {
  std::vector<double> x, z_lower, z_upper, lambda;
};

class GaitoptTnlp : public Ipopt::TNLP {
 public:
  using Index = Ipopt::Index;
  using Number = Ipopt::Number;

  /// `exact_hessian`: IPOPT gets second derivatives; `constraint_curvature` false drops the
  /// constraints' terms from them (the objective's Hessian alone, hessian: objective).
  /// `progress`, `hooks` and `result` must outlive the adapter.
  GaitoptTnlp(NlpEvaluator& ev, bool exact_hessian, bool constraint_curvature,
              const ProgressCallback& progress, const SolveHooks& hooks, SolveResult& result);

  /// Start from `p` (with IPOPT's warm_start_init_point) instead of the problem's guess.
  void warm_start_from(const PrimalDualPoint& p) { warm_start_ = p; }
  /// Stop the solve (User_Requested_Stop) at the first regular iteration whose barrier
  /// parameter is at most `mu` and whose scaled optimality error is at most `error`.
  void stop_when(double mu, double error) {
    stop_mu_ = mu;
    stop_error_ = error;
  }
  /// Number the iterations after `earlier` ones (a later stage of one solve); `finish` marks
  /// the exact-Hessian finish.
  void continue_after(int earlier, bool finish) {
    earlier_iterations_ = earlier;
    finish_stage_ = finish;
  }
  bool stopped_at_switch() const { return stopped_at_switch_; }
  double last_mu() const { return last_mu_; }
  double last_error() const { return last_error_; }
  /// The point IPOPT handed finalize_solution (empty if it did not call it).
  const PrimalDualPoint& final_point() const { return final_point_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override;
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_lower,
                          Number* z_upper, Index m, bool init_lambda, Number* lambda) override;
  bool eval_f(Index n, const Number* x, bool new_x, Number& obj) override;
  bool eval_grad_f(Index n, const Number* x, bool new_x, Number* grad) override;
  bool eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) override;
  bool eval_jac_g(Index n, const Number* x, bool new_x, Index m, Index nnz, Index* rows,
                  Index* cols, Number* values) override;
  bool eval_h(Index n, const Number* x, bool new_x, Number obj_factor, Index m,
              const Number* lambda, bool new_lambda, Index nnz, Index* rows, Index* cols,
              Number* values) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number obj_value,
                             Number inf_pr, Number inf_du, Number mu, Number d_norm,
                             Number regularization_size, Number alpha_du, Number alpha_pr,
                             Index ls_trials, const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x,
                         const Number* z_lower, const Number* z_upper, Index m,
                         const Number* g, const Number* lambda, Number obj_value,
                         const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 private:
  void check_finite(const char* what, const Number* x, const Number* values, Index count);
  template <class F>
  bool guarded(const char* what, F&& f);

  NlpEvaluator& ev_;
  const Nlp& nlp_;
  bool exact_hessian_;
  bool constraint_curvature_;
  std::vector<double> no_multipliers_;  ///< zeros for the constraints (hessian: objective)
  const ProgressCallback& progress_;
  const SolveHooks& hooks_;
  SolveResult& result_;
  std::optional<PrimalDualPoint> warm_start_;
  std::optional<double> stop_mu_;
  double stop_error_ = 0;
  int earlier_iterations_ = 0;
  bool finish_stage_ = false;
  bool stopped_at_switch_ = false;
  double last_mu_ = 0, last_error_ = 0;
  PrimalDualPoint final_point_;
};

}  // namespace gaitopt
