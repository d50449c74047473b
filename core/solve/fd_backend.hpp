#pragma once
// Forward finite differences on the double kernels: the seed paper's baseline, made fair by
// compressing each kernel's Jacobian with a column coloring of its known sparsity.
// Step h_j = sqrt(eps)·max(1, |x_j|). No Hessian: use hessian: limited-memory.

#include <memory>

#include "core/solve/derivative_backend.hpp"

namespace gaitopt {

class FiniteDifferenceBackend : public DerivativeBackend {
 public:
  std::string name() const override { return "fd"; }
  bool provides_exact_hessian() const override { return false; }
  std::unique_ptr<KernelDerivatives> prepare(const Kernel& kernel,
                                             const KernelStructure& structure) override;
};

/// The forward-difference step for a variable at value x.
double forward_difference_step(double x);

}  // namespace gaitopt
