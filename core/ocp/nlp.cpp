#include "core/ocp/nlp.hpp"

#include "core/common/error.hpp"

namespace gaitopt {

int Nlp::add_variables(int count, double lower, double upper, double start) {
  const int first = n_variables();
  x_lower_.insert(x_lower_.end(), count, lower);
  x_upper_.insert(x_upper_.end(), count, upper);
  x_start_.insert(x_start_.end(), count, start);
  return first;
}

void Nlp::set_variable(int index, double lower, double upper, double start) {
  GAITOPT_ASSERT(index >= 0 && index < n_variables(), "variable {}", index);
  x_lower_[index] = lower;
  x_upper_[index] = upper;
  x_start_[index] = start;
}

int Nlp::add_kernel(std::unique_ptr<Kernel> kernel) {
  kernels_.push_back(std::move(kernel));
  return static_cast<int>(kernels_.size()) - 1;
}

void Nlp::add_instance(int id, std::vector<int> inputs, std::vector<double> param,
                       const std::vector<double>& lower, const std::vector<double>& upper,
                       std::string label) {
  GAITOPT_ASSERT(id >= 0 && id < static_cast<int>(kernels_.size()), "kernel id {}", id);
  const Kernel& k = *kernels_[id];
  GAITOPT_ASSERT(static_cast<int>(inputs.size()) == k.n_in(), "{}: inputs", k.name());
  GAITOPT_ASSERT(static_cast<int>(param.size()) == k.n_param(), "{}: param", k.name());
  GAITOPT_ASSERT(static_cast<int>(lower.size()) == k.n_out() &&
                     static_cast<int>(upper.size()) == k.n_out(),
                 "{}: bounds", k.name());
  for (int v : inputs) GAITOPT_ASSERT(v >= 0 && v < n_variables(), "{}: input {}", k.name(), v);
  KernelInstance inst{id, std::move(inputs), std::move(param), n_constraints(), std::move(label)};
  g_lower_.insert(g_lower_.end(), lower.begin(), lower.end());
  g_upper_.insert(g_upper_.end(), upper.begin(), upper.end());
  instances_.push_back(std::move(inst));
}

int Nlp::n_equality_constraints() const {
  int n = 0;
  for (int i = 0; i < n_constraints(); ++i) n += (g_lower_[i] == g_upper_[i]);
  return n;
}

}  // namespace gaitopt
