#include "core/ocp/kernel_structure.hpp"

namespace gaitopt {

KernelStructure analyze_structure(const Kernel& kernel) {
  std::vector<Dep> in(kernel.n_in()), param(kernel.n_param()), out(kernel.n_out());
  for (int i = 0; i < kernel.n_in(); ++i) in[i] = Dep::input(i);
  Dep objective;
  kernel.eval(in.data(), param.data(), out.data(), &objective);

  KernelStructure s;
  s.jacobian.n_rows = kernel.n_out();
  s.jacobian.n_cols = kernel.n_in();
  for (int r = 0; r < kernel.n_out(); ++r) {
    for (int c : out[r].dependencies()) {
      s.jacobian.row.push_back(r);
      s.jacobian.col.push_back(c);
    }
  }
  s.gradient_deps = objective.dependencies();
  return s;
}

}  // namespace gaitopt
