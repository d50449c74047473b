#pragma once
// The structural sparsity of a kernel, found by evaluating it with DependencyScalar.

#include <vector>

#include "core/ocp/kernel.hpp"
#include "core/common/sparsity.hpp"

namespace gaitopt {

struct KernelStructure {
  Sparsity jacobian;               ///< d out / d in (n_out × n_in), row-major
  std::vector<int> gradient_deps;  ///< inputs the objective depends on, sorted
};

KernelStructure analyze_structure(const Kernel& kernel);

}  // namespace gaitopt
