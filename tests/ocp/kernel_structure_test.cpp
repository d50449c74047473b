// The dependency-scalar sparsity of the pendulum kernels against dense finite differences.

#include <gtest/gtest.h>

#include <set>

#include "core/ocp/kernel_structure.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

using testing::dense_jacobian;
using testing::pendulum_options;
using testing::random_vector;

TEST(KernelStructure, IntervalKernelPatternIsExact) {
  for (int n : {2, 4}) {
    const PendulumProblem problem(pendulum_options(n));
    const RadauIntervalKernel<PendulumProblem> kernel(problem);
    const KernelStructure s = analyze_structure(kernel);
    std::set<std::pair<int, int>> pattern;
    for (int k = 0; k < s.jacobian.nnz(); ++k) pattern.insert({s.jacobian.row[k], s.jacobian.col[k]});
    EXPECT_EQ(pattern.size(), static_cast<std::size_t>(s.jacobian.nnz())) << "duplicates";

    const double param[2] = {0.04, 0.2};
    std::set<std::pair<int, int>> seen;
    std::mt19937 rng(7);
    for (int trial = 0; trial < 5; ++trial) {
      const std::vector<double> x = random_vector(kernel.n_in(), rng);
      const auto J = dense_jacobian(
          [&](const double* in, double* out) {
            double f;
            kernel.eval(in, param, out, &f);
          },
          x, kernel.n_out());
      for (int r = 0; r < kernel.n_out(); ++r) {
        for (int c = 0; c < kernel.n_in(); ++c) {
          if (std::abs(J[r * kernel.n_in() + c]) < 1e-8) continue;
          seen.insert({r, c});
          EXPECT_TRUE(pattern.count({r, c})) << "n=" << n << " missing (" << r << "," << c << ")";
        }
      }
    }
    // Every structural nonzero is numerically nonzero somewhere, with one exact cancellation:
    // the last joint's torque does not depend on its own rate (the centripetal force of the
    // last link points along the link, c·e_n × (−ω_n² c·e_n) = 0), yet ω_n appears in the
    // expression. Path row of joint n = 3·nx + n − 1; q̇_n is input 2n − 1 (X_k interleaved).
    const std::pair<int, int> cancellation{6 * n + n - 1, 2 * n - 1};
    for (const auto& rc : pattern) {
      if (rc == cancellation) {
        EXPECT_FALSE(seen.count(rc));
        continue;
      }
      EXPECT_TRUE(seen.count(rc)) << "n=" << n << " (" << rc.first << "," << rc.second
                                  << ") is structural but zero at every random point";
    }
    // The objective depends on the controls only: 2n inputs.
    EXPECT_EQ(s.gradient_deps.size(), static_cast<std::size_t>(2 * n));
  }
}

TEST(KernelStructure, BoundaryKernelIsDiagonal) {
  const PendulumProblem problem(pendulum_options(3));
  const RadauBoundaryKernel<PendulumProblem> kernel(problem);
  const KernelStructure s = analyze_structure(kernel);
  ASSERT_EQ(s.jacobian.nnz(), kernel.n_out());
  for (int k = 0; k < s.jacobian.nnz(); ++k) EXPECT_EQ(s.jacobian.row[k], s.jacobian.col[k]);
  EXPECT_TRUE(s.gradient_deps.empty());
}

}  // namespace
}  // namespace gaitopt
