// The assembled NLP: global Jacobian structure and values, gradient, against dense
// differences of the assembled functions.

#include <gtest/gtest.h>

#include "core/solve/fd_backend.hpp"
#include "core/solve/nlp_evaluator.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

TEST(NlpEvaluator, JacobianAndGradientMatchDenseDifferences) {
  const int n = 2, N = 3;
  const PendulumProblem problem(testing::pendulum_options(n, PendulumScaling::kIntended));
  const Nlp nlp = transcribe_radau(problem, N, pendulum_guess(problem, zero_trajectories(n, N)));
  ASSERT_EQ(nlp.n_variables(), 2 * n + 10 * n * N);
  ASSERT_EQ(nlp.n_constraints(), 4 * n + 9 * n * N);
  FiniteDifferenceBackend backend;
  NlpEvaluator ev(nlp, backend);

  // Structure: sorted row-major, unique, in range.
  const Sparsity& s = ev.jacobian_sparsity();
  for (int k = 0; k < s.nnz(); ++k) {
    ASSERT_LT(s.row[k], nlp.n_constraints());
    ASSERT_LT(s.col[k], nlp.n_variables());
    if (k > 0) {
      ASSERT_TRUE(s.row[k - 1] < s.row[k] || (s.row[k - 1] == s.row[k] && s.col[k - 1] < s.col[k]));
    }
  }

  std::mt19937 rng(11);
  const std::vector<double> x = testing::random_vector(nlp.n_variables(), rng, -0.5, 0.5);
  std::vector<double> values(s.nnz());
  ev.jac_g(x.data(), values.data());
  const int m = nlp.n_constraints(), nv = nlp.n_variables();
  const auto J = testing::dense_jacobian([&](const double* in, double* out) { ev.g(in, out); }, x, m);
  std::vector<double> sparse_dense(J.size(), 0.0);
  for (int k = 0; k < s.nnz(); ++k) sparse_dense[s.row[k] * nv + s.col[k]] = values[k];
  for (std::size_t i = 0; i < J.size(); ++i) {
    EXPECT_NEAR(sparse_dense[i], J[i], 1e-5 * std::max(1.0, std::abs(J[i])))
        << "row " << i / nv << " col " << i % nv;
  }

  std::vector<double> grad(nv);
  ev.grad_f(x.data(), grad.data());
  const auto G = testing::dense_jacobian([&](const double* in, double* out) { *out = ev.f(in); }, x, 1);
  for (int i = 0; i < nv; ++i) EXPECT_NEAR(grad[i], G[i], 1e-6) << i;

  EXPECT_GT(ev.times().n_jac_g, 0);
}

}  // namespace
}  // namespace gaitopt
