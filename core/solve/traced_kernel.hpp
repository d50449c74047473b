#pragma once
// A kernel traced with Sym into an expression graph, with the Functions every graph-based
// backend evaluates: values, sparse Jacobian, gradient and (optionally) the lower triangle of
// the Hessian of the Lagrangian σ·objective + λᵀ·out.

#include <memory>

#include "core/ad/function.hpp"
#include "core/ocp/kernel.hpp"
#include "core/ocp/kernel_structure.hpp"

namespace gaitopt {

struct TracedKernel {
  std::unique_ptr<ad::Graph> graph;
  std::unique_ptr<ad::Function> values;    ///< [in | param] → [out | objective]
  std::unique_ptr<ad::Function> jacobian;  ///< [in | param] → nonzeros, structure order
  std::unique_ptr<ad::Function> gradient;  ///< [in | param] → at structure.gradient_deps
  std::unique_ptr<ad::Function> hessian;   ///< [in | param | σ | λ] → nonzeros, or null
  Sparsity hessian_pattern;                ///< lower triangle over in
  double seconds = 0;                      ///< CPU time to trace and differentiate
};

TracedKernel trace_kernel(const Kernel& kernel, const KernelStructure& structure,
                          bool with_hessian);

}  // namespace gaitopt
