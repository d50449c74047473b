// Compressed forward differences against dense central differences, and the coloring.

#include <gtest/gtest.h>

#include "core/ocp/kernel_structure.hpp"
#include "core/common/coloring.hpp"
#include "core/solve/fd_backend.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

using testing::dense_jacobian;
using testing::pendulum_options;
using testing::random_vector;

TEST(Coloring, NoTwoColumnsOfAColorShareARow) {
  const PendulumProblem problem(pendulum_options(5));
  const RadauIntervalKernel<PendulumProblem> kernel(problem);
  const KernelStructure s = analyze_structure(kernel);
  const ColumnColoring c = color_columns(s.jacobian);
  std::vector<std::vector<int>> row_colors(s.jacobian.n_rows);
  for (int k = 0; k < s.jacobian.nnz(); ++k) {
    const int color = c.color[s.jacobian.col[k]];
    ASSERT_GE(color, 0);
    for (int other : row_colors[s.jacobian.row[k]]) EXPECT_NE(other, color);
    row_colors[s.jacobian.row[k]].push_back(color);
  }
  // Compression is worth it: far fewer perturbations than inputs.
  EXPECT_LT(c.n_colors, kernel.n_in() / 2) << c.n_colors << " colors for " << kernel.n_in();
}

TEST(FiniteDifferenceBackend, MatchesCentralDifferences) {
  const PendulumProblem problem(pendulum_options(3));
  const RadauIntervalKernel<PendulumProblem> kernel(problem);
  const KernelStructure s = analyze_structure(kernel);
  FiniteDifferenceBackend backend;
  auto fd = backend.prepare(kernel, s);
  const double param[2] = {0.04, -0.3};
  std::mt19937 rng(3);
  const std::vector<double> x = random_vector(kernel.n_in(), rng);

  std::vector<double> jac(s.jacobian.nnz());
  fd->jacobian(x.data(), param, jac.data());
  const auto J = dense_jacobian(
      [&](const double* in, double* out) {
        double f;
        kernel.eval(in, param, out, &f);
      },
      x, kernel.n_out());
  for (int k = 0; k < s.jacobian.nnz(); ++k) {
    const double expected = J[s.jacobian.row[k] * kernel.n_in() + s.jacobian.col[k]];
    EXPECT_NEAR(jac[k], expected, 1e-6 * std::max(1.0, std::abs(expected))) << k;
  }

  std::vector<double> grad(s.gradient_deps.size());
  fd->gradient(x.data(), param, grad.data());
  const auto G = dense_jacobian(
      [&](const double* in, double* out) {
        std::vector<double> g(kernel.n_out());
        kernel.eval(in, param, g.data(), out);
      },
      x, 1);
  for (std::size_t k = 0; k < grad.size(); ++k) {
    EXPECT_NEAR(grad[k], G[s.gradient_deps[k]], 1e-6);
  }
}

TEST(FiniteDifferenceBackend, StepIsExactlyRepresentable) {
  for (double x : {0.0, 1e-3, 0.7, -3.0, 1234.5}) {
    const double h = forward_difference_step(x);
    EXPECT_EQ((x + h) - x, h);
    EXPECT_GT(h, 1e-9 * std::max(1.0, std::abs(x)));
  }
}

}  // namespace
}  // namespace gaitopt
