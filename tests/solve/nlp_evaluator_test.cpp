// The assembled NLP: global Jacobian structure and values, gradient, against dense
// differences of the assembled functions.

#include <gtest/gtest.h>

#include "core/solve/derivative_backend.hpp"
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

// Two threads evaluate the same NLP as one: constraint values and Jacobian bit for bit, the
// sums (objective, gradient, Hessian) up to the order of additions.
TEST(NlpEvaluator, TwoThreadsEvaluateLikeOne) {
  const int n = 3, N = 7;
  const PendulumProblem problem(testing::pendulum_options(n, PendulumScaling::kIntended));
  const Nlp nlp = transcribe_radau(problem, N, pendulum_guess(problem, zero_trajectories(n, N)));
  BackendOptions options;
  options.exact_hessian = true;
  auto backend = make_derivative_backend(DerivativeMethod::kVm, options);
  NlpEvaluator one(nlp, *backend), two(nlp, *backend, 2);
  EXPECT_EQ(one.threads(), 1);
  EXPECT_EQ(two.threads(), 2);
  std::mt19937 rng(4);
  const std::vector<double> x = testing::random_vector(nlp.n_variables(), rng, -0.5, 0.5);
  const std::vector<double> lambda = testing::random_vector(nlp.n_constraints(), rng);
  EXPECT_NEAR(one.f(x.data()), two.f(x.data()), 1e-14);
  std::vector<double> g1(nlp.n_constraints()), g2(g1.size());
  one.g(x.data(), g1.data());
  two.g(x.data(), g2.data());
  EXPECT_EQ(g1, g2);
  std::vector<double> j1(one.jacobian_sparsity().nnz()), j2(j1.size());
  one.jac_g(x.data(), j1.data());
  two.jac_g(x.data(), j2.data());
  EXPECT_EQ(j1, j2);
  std::vector<double> d1(nlp.n_variables()), d2(d1.size());
  one.grad_f(x.data(), d1.data());
  two.grad_f(x.data(), d2.data());
  for (std::size_t i = 0; i < d1.size(); ++i) EXPECT_NEAR(d1[i], d2[i], 1e-13 * std::max(1.0, std::abs(d1[i])));
  std::vector<double> h1(one.hessian_sparsity().nnz()), h2(h1.size());
  one.hess_l(x.data(), 0.7, lambda.data(), h1.data());
  two.hess_l(x.data(), 0.7, lambda.data(), h2.data());
  for (std::size_t i = 0; i < h1.size(); ++i) EXPECT_NEAR(h1[i], h2[i], 1e-12 * std::max(1.0, std::abs(h1[i])));
}

// A kernel whose instances may read one variable through two inputs.
class CrossTermKernel : public KernelFor<CrossTermKernel> {
 public:
  std::string name() const override { return "cross_term"; }
  int n_in() const override { return 2; }
  int n_param() const override { return 0; }
  int n_out() const override { return 1; }
  bool has_objective() const override { return true; }
  template <class S>
  void compute(const S* in, const S*, S* out, S* objective) const {
    using std::sin;
    out[0] = in[0] * in[1] * in[1];
    *objective = sin(in[0]) * in[1] + in[0] * in[0];
  }
};

// Reading a variable twice puts an off-diagonal kernel entry on the NLP's diagonal: it must
// count twice there (and once per input in the Jacobian and gradient).
TEST(NlpEvaluator, VariableReadTwiceHasTheRightHessian) {
  Nlp nlp;
  nlp.add_variables(2, -10, 10, 0.0);
  const int id = nlp.add_kernel(std::make_unique<CrossTermKernel>());
  nlp.add_instance(id, {0, 0}, {}, {0.0}, {0.0});
  nlp.add_instance(id, {1, 0}, {}, {0.0}, {0.0});
  BackendOptions options;
  options.exact_hessian = true;
  auto backend = make_derivative_backend(DerivativeMethod::kVm, options);
  NlpEvaluator ev(nlp, *backend);
  const std::vector<double> x{0.7, -0.4};
  const double sigma = 1.3;
  const std::vector<double> lambda{0.5, -2.0};
  // Lagrangian by hand: σ(sin x0·x0 + x0² + sin x1·x0 + x1²) + λ0 x0³ + λ1 x1 x0².
  auto lagrangian_hessian = [&](int r, int c) {
    const double x0 = x[0], x1 = x[1];
    if (r == 0 && c == 0) {
      return sigma * (2 * std::cos(x0) - x0 * std::sin(x0) + 2) + lambda[0] * 6 * x0 +
             lambda[1] * 2 * x1;
    }
    if (r == 1 && c == 1) return sigma * (-std::sin(x1) * x0 + 2);
    return sigma * std::cos(x1) + lambda[1] * 2 * x0;
  };
  const Sparsity& s = ev.hessian_sparsity();
  std::vector<double> values(s.nnz());
  ev.hess_l(x.data(), sigma, lambda.data(), values.data());
  ASSERT_EQ(s.nnz(), 3);
  for (int k = 0; k < s.nnz(); ++k) {
    EXPECT_NEAR(values[k], lagrangian_hessian(s.row[k], s.col[k]), 1e-12)
        << s.row[k] << "," << s.col[k];
  }
  std::vector<double> grad(2);
  ev.grad_f(x.data(), grad.data());
  EXPECT_NEAR(grad[0], std::cos(x[0]) * x[0] + std::sin(x[0]) + 2 * x[0] + std::sin(x[1]), 1e-12);
}

}  // namespace
}  // namespace gaitopt
