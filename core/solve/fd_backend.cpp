#include "core/solve/fd_backend.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "core/common/coloring.hpp"

namespace gaitopt {

double forward_difference_step(double x) {
  const double h = std::sqrt(std::numeric_limits<double>::epsilon()) * std::max(1.0, std::abs(x));
  // Use the step that is exactly representable at x, so (x + h) − x == h.
  volatile double shifted = x + h;
  return shifted - x;
}

namespace {

class FiniteDifferenceKernel : public KernelDerivatives {
 public:
  FiniteDifferenceKernel(const Kernel& kernel, const KernelStructure& structure)
      : kernel_(kernel),
        structure_(structure),
        coloring_(color_columns(structure.jacobian)),
        x_(kernel.n_in()),
        step_(kernel.n_in()),
        out0_(kernel.n_out()),
        out1_(kernel.n_out()) {
    columns_of_color_.resize(coloring_.n_colors);
    for (int c = 0; c < kernel.n_in(); ++c) {
      if (coloring_.color[c] >= 0) columns_of_color_[coloring_.color[c]].push_back(c);
    }
    nz_of_color_.resize(coloring_.n_colors);
    for (int k = 0; k < structure.jacobian.nnz(); ++k) {
      nz_of_color_[coloring_.color[structure.jacobian.col[k]]].push_back(k);
    }
  }

  std::unique_ptr<KernelDerivatives> clone() const override {
    return std::make_unique<FiniteDifferenceKernel>(*this);
  }

  void values(const double* in, const double* param, double* out, double* objective) override {
    kernel_.eval(in, param, out, objective);
  }

  void jacobian(const double* in, const double* param, double* jac_nz) override {
    double objective = 0;
    kernel_.eval(in, param, out0_.data(), &objective);
    x_.assign(in, in + kernel_.n_in());
    for (int c = 0; c < coloring_.n_colors; ++c) {
      for (int col : columns_of_color_[c]) {
        step_[col] = forward_difference_step(in[col]);
        x_[col] = in[col] + step_[col];
      }
      kernel_.eval(x_.data(), param, out1_.data(), &objective);
      for (int k : nz_of_color_[c]) {
        const int r = structure_.jacobian.row[k], col = structure_.jacobian.col[k];
        jac_nz[k] = (out1_[r] - out0_[r]) / step_[col];
      }
      for (int col : columns_of_color_[c]) x_[col] = in[col];
    }
  }

  void gradient(const double* in, const double* param, double* grad) override {
    // A single output row cannot be compressed: one evaluation per input it depends on.
    double f0 = 0, f1 = 0;
    kernel_.eval(in, param, out0_.data(), &f0);
    x_.assign(in, in + kernel_.n_in());
    for (std::size_t k = 0; k < structure_.gradient_deps.size(); ++k) {
      const int col = structure_.gradient_deps[k];
      const double h = forward_difference_step(in[col]);
      x_[col] = in[col] + h;
      kernel_.eval(x_.data(), param, out1_.data(), &f1);
      grad[k] = (f1 - f0) / h;
      x_[col] = in[col];
    }
  }

 private:
  const Kernel& kernel_;
  const KernelStructure structure_;
  ColumnColoring coloring_;
  std::vector<std::vector<int>> columns_of_color_, nz_of_color_;
  std::vector<double> x_, step_, out0_, out1_;
};

}  // namespace

std::unique_ptr<KernelDerivatives> FiniteDifferenceBackend::prepare(
    const Kernel& kernel, const KernelStructure& structure) {
  return std::make_unique<FiniteDifferenceKernel>(kernel, structure);
}

}  // namespace gaitopt
