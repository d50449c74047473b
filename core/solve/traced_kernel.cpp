#include "core/solve/traced_kernel.hpp"

#include <map>

#include "core/ad/derivatives.hpp"
#include "core/common/cpu_timer.hpp"
#include "core/common/error.hpp"

namespace gaitopt {

TracedKernel trace_kernel(const Kernel& kernel, const KernelStructure& structure,
                          bool with_hessian) {
  TracedKernel t;
  ScopedCpuTimer timer(t.seconds);
  t.graph = std::make_unique<ad::Graph>();
  ad::Graph& g = *t.graph;
  ad::GraphScope scope(g);
  const int n_in = kernel.n_in(), n_param = kernel.n_param(), n_out = kernel.n_out();

  std::vector<ad::Sym> in, param, out(n_out);
  std::vector<int> x_nodes, all_inputs;
  for (int i = 0; i < n_in; ++i) {
    in.push_back(ad::Sym::from_id(g.input(i)));
    x_nodes.push_back(in.back().id());
  }
  for (int i = 0; i < n_param; ++i) param.push_back(ad::Sym::from_id(g.input(n_in + i)));
  ad::Sym objective;
  kernel.eval(in.data(), param.data(), out.data(), &objective);

  for (const auto& s : in) all_inputs.push_back(s.id());
  for (const auto& s : param) all_inputs.push_back(s.id());
  std::vector<int> out_nodes;
  for (const auto& s : out) out_nodes.push_back(s.id());

  std::vector<int> value_nodes = out_nodes;
  value_nodes.push_back(objective.id());
  t.values = std::make_unique<ad::Function>(kernel.name() + "_values", g, all_inputs, value_nodes);

  // The graph's pattern is within the structure from DependencyScalar (simplification can
  // only remove dependencies); entries it lacks are exact zeros.
  const std::vector<int> jac = ad::sparse_jacobian(g, out_nodes, x_nodes, structure.jacobian);
  t.jacobian = std::make_unique<ad::Function>(kernel.name() + "_jacobian", g, all_inputs, jac);

  const std::vector<int> grad_all = ad::gradient(g, objective.id(), x_nodes);
  std::vector<int> grad;
  for (int dep : structure.gradient_deps) grad.push_back(grad_all[dep]);
  t.gradient = std::make_unique<ad::Function>(kernel.name() + "_gradient", g, all_inputs, grad);

  if (with_hessian) {
    std::vector<int> hess_inputs = all_inputs;
    const ad::Sym sigma = ad::Sym::from_id(g.input(n_in + n_param));
    hess_inputs.push_back(sigma.id());
    ad::Sym lagrangian = sigma * objective;
    for (int i = 0; i < n_out; ++i) {
      const ad::Sym lambda = ad::Sym::from_id(g.input(n_in + n_param + 1 + i));
      hess_inputs.push_back(lambda.id());
      lagrangian += lambda * out[i];
    }
    const ad::SparseHessian h = ad::sparse_hessian(g, lagrangian.id(), x_nodes);
    t.hessian_pattern = h.pattern;
    t.hessian = std::make_unique<ad::Function>(kernel.name() + "_hessian", g, hess_inputs, h.entries);
  }
  return t;
}

}  // namespace gaitopt
