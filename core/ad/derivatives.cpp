#include "core/ad/derivatives.hpp"

#include <algorithm>
#include <iterator>

#include "core/ad/sym.hpp"
#include "core/common/coloring.hpp"
#include "core/common/error.hpp"

namespace gaitopt::ad {
namespace {

int add(Graph& g, int a, int b) { return g.make(Op::kAdd, a, b); }
int mul(Graph& g, int a, int b) { return g.make(Op::kMul, a, b); }

// ∂ node / ∂ operand k, as a node.
int partial_node(const Graph& g, int id, int k) {
  const Node n = g.node(id);
  const Sym x = Sym::from_id(n.a);
  const Sym y = n.b >= 0 ? Sym::from_id(n.b) : Sym::from_id(g.zero());
  const Sym z = n.c >= 0 ? Sym::from_id(n.c) : Sym::from_id(g.zero());
  return partial(n.op, k, x, y, z, Sym::from_id(id)).id();
}

Sparsity transpose(const Sparsity& s) {
  Sparsity t;
  t.n_rows = s.n_cols;
  t.n_cols = s.n_rows;
  std::vector<std::pair<int, int>> e;
  for (int k = 0; k < s.nnz(); ++k) e.push_back({s.col[k], s.row[k]});
  std::sort(e.begin(), e.end());
  for (auto [r, c] : e) {
    t.row.push_back(r);
    t.col.push_back(c);
  }
  return t;
}

}  // namespace

std::vector<std::vector<int>> dependencies(const Graph& g, const std::vector<int>& outputs,
                                           const std::vector<int>& inputs) {
  const std::vector<char> reached = reachable(g, outputs);
  std::vector<std::vector<int>> deps(static_cast<std::size_t>(g.size()));
  std::vector<int> position(static_cast<std::size_t>(g.size()), -1);
  for (std::size_t k = 0; k < inputs.size(); ++k) position[inputs[k]] = static_cast<int>(k);
  for (int id = 0; id < g.size(); ++id) {
    if (!reached[id]) continue;
    const Node& n = g.node(id);
    if (n.op == Op::kInput) {
      if (position[id] >= 0) deps[id] = {position[id]};
      continue;
    }
    std::vector<int> acc;
    for (int operand : {n.a, n.b, n.c}) {
      if (operand < 0 || deps[operand].empty()) continue;
      std::vector<int> merged;
      std::set_union(acc.begin(), acc.end(), deps[operand].begin(), deps[operand].end(),
                     std::back_inserter(merged));
      acc.swap(merged);
    }
    deps[id] = std::move(acc);
  }
  std::vector<std::vector<int>> out;
  for (int o : outputs) out.push_back(deps[o]);
  return out;
}

Sparsity jacobian_sparsity(const Graph& g, const std::vector<int>& outputs,
                           const std::vector<int>& inputs) {
  const auto deps = dependencies(g, outputs, inputs);
  Sparsity s;
  s.n_rows = static_cast<int>(outputs.size());
  s.n_cols = static_cast<int>(inputs.size());
  for (int r = 0; r < s.n_rows; ++r) {
    for (int c : deps[r]) {
      s.row.push_back(r);
      s.col.push_back(c);
    }
  }
  return s;
}

std::vector<int> forward(Graph& g, const std::vector<int>& outputs, const std::vector<int>& inputs,
                         const std::vector<int>& seeds) {
  GraphScope scope(g);
  const int n_before = g.size();
  const std::vector<char> reached = reachable(g, outputs);
  std::vector<int> tangent(static_cast<std::size_t>(n_before), g.zero());
  for (std::size_t k = 0; k < inputs.size(); ++k) tangent[inputs[k]] = seeds[k];
  for (int id = 0; id < n_before; ++id) {
    if (!reached[id]) continue;
    const Node n = g.node(id);  // a copy: making nodes may move the graph's storage
    if (n.op == Op::kConst || n.op == Op::kInput) continue;
    int t = g.zero();
    const int operands[3] = {n.a, n.b, n.c};
    for (int k = 0; k < arity(n.op); ++k) {
      const int dt = tangent[operands[k]];
      if (dt == g.zero()) continue;
      t = add(g, t, mul(g, partial_node(g, id, k), dt));
    }
    tangent[id] = t;
  }
  std::vector<int> out;
  for (int o : outputs) out.push_back(tangent[o]);
  return out;
}

std::vector<int> reverse(Graph& g, const std::vector<int>& outputs,
                         const std::vector<int>& output_seeds, const std::vector<int>& inputs) {
  GraphScope scope(g);
  const int n_before = g.size();
  const std::vector<char> reached = reachable(g, outputs);
  std::vector<int> adjoint(static_cast<std::size_t>(n_before), g.zero());
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    adjoint[outputs[k]] = add(g, adjoint[outputs[k]], output_seeds[k]);
  }
  for (int id = n_before - 1; id >= 0; --id) {
    if (!reached[id] || adjoint[id] == g.zero()) continue;
    const Node n = g.node(id);  // a copy: making nodes may move the graph's storage
    if (n.op == Op::kConst || n.op == Op::kInput) continue;
    const int operands[3] = {n.a, n.b, n.c};
    for (int k = 0; k < arity(n.op); ++k) {
      if (g.is_constant(operands[k])) continue;
      adjoint[operands[k]] = add(g, adjoint[operands[k]], mul(g, partial_node(g, id, k), adjoint[id]));
    }
  }
  std::vector<int> out;
  for (int i : inputs) out.push_back(adjoint[i]);
  return out;
}

std::vector<int> sparse_jacobian(Graph& g, const std::vector<int>& outputs,
                                 const std::vector<int>& inputs, const Sparsity& pattern) {
  const ColumnColoring by_column = color_columns(pattern);
  const Sparsity transposed = transpose(pattern);
  const ColumnColoring by_row = color_columns(transposed);
  std::vector<int> entries(static_cast<std::size_t>(pattern.nnz()), g.zero());
  if (by_column.n_colors <= by_row.n_colors) {
    for (int color = 0; color < by_column.n_colors; ++color) {
      std::vector<int> seeds(inputs.size(), g.zero());
      for (std::size_t j = 0; j < inputs.size(); ++j) {
        if (by_column.color[j] == color) seeds[j] = g.one();
      }
      const std::vector<int> t = forward(g, outputs, inputs, seeds);
      for (int k = 0; k < pattern.nnz(); ++k) {
        if (by_column.color[pattern.col[k]] == color) entries[k] = t[pattern.row[k]];
      }
    }
  } else {
    for (int color = 0; color < by_row.n_colors; ++color) {
      std::vector<int> seeds(outputs.size(), g.zero());
      for (std::size_t r = 0; r < outputs.size(); ++r) {
        if (by_row.color[r] == color) seeds[r] = g.one();
      }
      const std::vector<int> a = reverse(g, outputs, seeds, inputs);
      for (int k = 0; k < pattern.nnz(); ++k) {
        if (by_row.color[pattern.row[k]] == color) entries[k] = a[pattern.col[k]];
      }
    }
  }
  return entries;
}

std::vector<int> gradient(Graph& g, int output, const std::vector<int>& inputs) {
  return reverse(g, {output}, {g.one()}, inputs);
}

SparseHessian sparse_hessian(Graph& g, int output, const std::vector<int>& inputs) {
  const std::vector<int> grad = gradient(g, output, inputs);
  const Sparsity full = jacobian_sparsity(g, grad, inputs);
  const std::vector<int> all = sparse_jacobian(g, grad, inputs, full);
  SparseHessian h;
  h.pattern.n_rows = h.pattern.n_cols = static_cast<int>(inputs.size());
  for (int k = 0; k < full.nnz(); ++k) {
    if (full.col[k] > full.row[k]) continue;
    h.pattern.row.push_back(full.row[k]);
    h.pattern.col.push_back(full.col[k]);
    h.entries.push_back(all[k]);
  }
  return h;
}

}  // namespace gaitopt::ad
