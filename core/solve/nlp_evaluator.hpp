#pragma once
// Evaluates an Nlp with one derivative backend: gathers each instance's inputs, calls its
// kernel's KernelDerivatives and scatters the blocks into IPOPT's vectors. Keeps the CPU time
// of each callback (the seed paper's t_proc_* columns).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/ocp/kernel_structure.hpp"
#include "core/ocp/nlp.hpp"
#include "core/common/sparsity.hpp"
#include "core/solve/derivative_backend.hpp"

namespace gaitopt {

/// The first NaN or infinity among the kernel instances' values and derivatives at a point.
struct NonFiniteValue {
  std::size_t instance = 0;
  int output = -1;  ///< the kernel output; -1 = its objective contribution
  int input = -1;   ///< for a derivative: with respect to this kernel input; -1 = a value
  double value = 0;
};

struct CallbackTimes {
  double nlp_f = 0, nlp_g = 0, grad_f = 0, jac_g = 0, hess_l = 0;  ///< CPU seconds
  int n_f = 0, n_g = 0, n_grad_f = 0, n_jac_g = 0, n_hess_l = 0;  ///< call counts
  double sum() const { return nlp_f + nlp_g + grad_f + jac_g + hess_l; }
};

class NlpEvaluator {
 public:
  /// Analyzes every kernel's structure and prepares the backend (timed as setup, wall
  /// clock: it includes compiling generated code). With `threads` > 1 the kernel instances
  /// are split into that many contiguous ranges evaluated concurrently, each with its own
  /// copy of the kernels' derivatives; backends whose kernels cannot be copied (adolc) use
  /// one thread (see threads()).
  NlpEvaluator(const Nlp& nlp, DerivativeBackend& backend, int threads = 1);

  const Nlp& nlp() const { return nlp_; }
  const std::string& backend_name() const { return backend_name_; }
  double setup_seconds() const { return setup_seconds_; }
  const Sparsity& jacobian_sparsity() const { return jacobian_; }
  /// Lower triangle of the Hessian of the Lagrangian (empty without second derivatives).
  const Sparsity& hessian_sparsity() const { return hessian_; }
  bool has_hessian() const { return has_hessian_; }
  int threads() const { return static_cast<int>(workers_.size()); }

  double f(const double* x);
  void g(const double* x, double* g);
  void grad_f(const double* x, double* grad);
  void jac_g(const double* x, double* values);
  /// ∇²(σ f + λᵀ g) at x, lower triangle in hessian_sparsity() order.
  void hess_l(const double* x, double sigma, const double* lambda, double* values);

  /// Evaluates the instances one by one at x (values, then Jacobian and gradient blocks) and
  /// returns the first non-finite entry; nullopt when all are finite.
  std::optional<NonFiniteValue> find_non_finite(const double* x);
  /// A message naming the kernel, the instance's label, the output (by its constraint name),
  /// the derivative's input, and the inputs at or beyond their bounds (physical values).
  std::string describe(const NonFiniteValue& v, const double* x) const;

  const CallbackTimes& times() const { return times_; }
  void reset_times() { times_ = {}; }

 private:
  /// What one thread evaluates with: its copy of every kernel's derivatives, work memory,
  /// and a private accumulator for the sums that instances share (gradient, Hessian).
  struct Worker {
    std::vector<std::unique_ptr<KernelDerivatives>> derivs;  // per kernel
    std::vector<double> in, out, block, accumulator;
    std::size_t first = 0, last = 0;  // instance range
    const double* gather(const KernelInstance& inst, const double* x);
  };
  /// Runs fn(worker, instance index) over every instance, the workers concurrently.
  template <class Fn>
  void for_each_instance(Fn&& fn);
  void build_hessian_structure();

  const Nlp& nlp_;
  std::string backend_name_;
  std::vector<KernelStructure> structures_;                  // per kernel
  std::vector<Worker> workers_;
  Sparsity jacobian_;                                        // of g, global
  std::vector<std::vector<int>> jac_scatter_;                // per instance: local nz → global
  Sparsity hessian_;                                         // lower triangle, global
  std::vector<std::vector<int>> hess_scatter_;               // per instance
  // Per instance: local Hessian entries (r, c), r ≠ c, whose inputs are the same variable; they
  // land on its diagonal twice (∂²/∂v² = H_rr + H_cc + 2·H_rc), so their value counts double.
  std::vector<std::vector<int>> hess_doubled_;
  bool has_hessian_ = false;
  double setup_seconds_ = 0;
  CallbackTimes times_;
};

}  // namespace gaitopt
