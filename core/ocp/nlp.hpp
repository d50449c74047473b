#pragma once
// A nonlinear program assembled from kernel instances.
//
// Variables are the (scaled) decision variables IPOPT sees, with bounds and a starting point.
// Each kernel instance reads some variables (its input map), gets constant data, and owns a
// contiguous range of constraint rows; the objective is the sum of the instances' objective
// contributions. Derivative backends work per kernel and the evaluator scatters the blocks.

#include <memory>
#include <string>
#include <vector>

#include "core/ocp/kernel.hpp"

namespace gaitopt {

struct KernelInstance {
  int kernel = -1;            ///< index into Nlp::kernels()
  std::vector<int> inputs;    ///< NLP variable index of each kernel input (dim n_in)
  std::vector<double> param;  ///< constant data (dim n_param)
  int first_row = 0;          ///< rows [first_row, first_row + n_out) of g
  std::string label;          ///< where it sits, for messages (e.g. "mesh interval 17")
};

class Nlp {
 public:
  /// Appends `count` variables; returns the index of the first.
  int add_variables(int count, double lower, double upper, double start);
  void set_variable(int index, double lower, double upper, double start);

  /// Takes ownership of a kernel; returns its id.
  int add_kernel(std::unique_ptr<Kernel> kernel);
  /// Appends an instance of kernel `id` whose outputs become new constraint rows with the
  /// given bounds (dim n_out each; equal bounds make an equality).
  void add_instance(int id, std::vector<int> inputs, std::vector<double> param,
                    const std::vector<double>& lower, const std::vector<double>& upper,
                    std::string label = "");

  int n_variables() const { return static_cast<int>(x_lower_.size()); }
  int n_constraints() const { return static_cast<int>(g_lower_.size()); }
  int n_equality_constraints() const;
  int n_inequality_constraints() const { return n_constraints() - n_equality_constraints(); }

  const std::vector<double>& x_lower() const { return x_lower_; }
  const std::vector<double>& x_upper() const { return x_upper_; }
  const std::vector<double>& x_start() const { return x_start_; }
  std::vector<double>& x_start() { return x_start_; }
  const std::vector<double>& g_lower() const { return g_lower_; }
  const std::vector<double>& g_upper() const { return g_upper_; }

  const std::vector<std::unique_ptr<Kernel>>& kernels() const { return kernels_; }
  const std::vector<KernelInstance>& instances() const { return instances_; }

 private:
  std::vector<double> x_lower_, x_upper_, x_start_;
  std::vector<double> g_lower_, g_upper_;
  std::vector<std::unique_ptr<Kernel>> kernels_;
  std::vector<KernelInstance> instances_;
};

}  // namespace gaitopt
