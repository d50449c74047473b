#pragma once
// Derivatives as graph transformations: forward and reverse mode build new nodes in the same
// graph (sharing subexpressions through hash-consing), from which sparse Jacobians,
// gradients and the lower triangle of the Lagrangian's Hessian are assembled. All functions
// take node ids and must run inside a GraphScope of `g`.

#include <vector>

#include "core/ad/graph.hpp"
#include "core/common/sparsity.hpp"

namespace gaitopt::ad {

/// For each output, the sorted positions (in `inputs`) of the inputs it depends on.
std::vector<std::vector<int>> dependencies(const Graph& g, const std::vector<int>& outputs,
                                           const std::vector<int>& inputs);

/// The pattern d outputs / d inputs (rows = outputs), row-major.
Sparsity jacobian_sparsity(const Graph& g, const std::vector<int>& outputs,
                           const std::vector<int>& inputs);

/// Forward mode: the directional derivative of each output along `seeds` (one node per
/// input; the graph's zero for none).
std::vector<int> forward(Graph& g, const std::vector<int>& outputs, const std::vector<int>& inputs,
                         const std::vector<int>& seeds);

/// Reverse mode: Σ_k seed_k · d output_k / d input, one node per input.
std::vector<int> reverse(Graph& g, const std::vector<int>& outputs,
                         const std::vector<int>& output_seeds, const std::vector<int>& inputs);

/// The nonzeros of d outputs / d inputs in the order of `pattern` (which must contain the
/// true pattern), computed by compressed forward or reverse sweeps, whichever needs fewer.
std::vector<int> sparse_jacobian(Graph& g, const std::vector<int>& outputs,
                                 const std::vector<int>& inputs, const Sparsity& pattern);

/// The gradient of one output with respect to inputs (one node per input).
std::vector<int> gradient(Graph& g, int output, const std::vector<int>& inputs);

struct SparseHessian {
  Sparsity pattern;          ///< lower triangle (row ≥ col), row-major, over the inputs
  std::vector<int> entries;  ///< one node per nonzero
};

/// The Hessian of the scalar `output` with respect to `inputs`, lower triangle:
/// forward over reverse (the reverse-mode gradient, differentiated by compressed forward
/// sweeps).
SparseHessian sparse_hessian(Graph& g, int output, const std::vector<int>& inputs);

}  // namespace gaitopt::ad
