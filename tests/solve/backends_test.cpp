// The pendulum kernels agree across backends: codegen and vm exactly (1e-13), fd to ~1e-6,
// the Lagrangian Hessian against differences of exact first derivatives; and the exact-Hessian
// solve reaches the paper's optimum.

#include <gtest/gtest.h>

#include "core/run/spec.hpp"
#include "core/ocp/kernel_structure.hpp"
#include "core/run/solve.hpp"
#include "tests/test_support.hpp"

#include "core/solve/adolc_backend.hpp"
#include "core/ad/compiler.hpp"
#include "core/solve/derivative_backend.hpp"

namespace gaitopt {
namespace {

namespace fs = std::filesystem;

BackendOptions options_with_hessian() {
  BackendOptions o;
  o.exact_hessian = true;
  o.codegen.cache_dir = (fs::temp_directory_path() / "gaitopt_backends_test_cache").string();
  return o;
}

double rel(double a, double b) { return std::abs(a - b) / std::max(1.0, std::abs(b)); }

// Setup installs every backend, so under CI a missing one is a broken setup, not a skip of
// the tests that compare it (they include ADOL-C and libtcc only where available).
TEST(Backends, EveryBackendIsBuiltAndRunsUnderCi) {
  const bool all = adolc_available() && ad::libtcc_available() && ad::compiler_available("cc");
  if (!all && !testing::running_under_ci()) {
    GTEST_SKIP() << "not every backend is available here: adolc " << adolc_available()
                 << ", libtcc " << ad::libtcc_available() << ", cc " << ad::compiler_available("cc");
  }
  EXPECT_TRUE(adolc_available()) << "gaitopt was built without ADOL-C (libadolc-dev)";
  EXPECT_TRUE(ad::libtcc_available()) << "gaitopt was built without libtcc (libtcc-dev)";
  EXPECT_TRUE(ad::compiler_available("cc")) << "no C compiler 'cc' for the codegen backend";
  EXPECT_EQ(make_derivative_backend(DerivativeMethod::kCodegen, options_with_hessian())->name(), "codegen");
}

class PendulumKernels : public ::testing::TestWithParam<int> {};

TEST_P(PendulumKernels, AgreeAcrossBackends) {
  const int n = GetParam();
  const PendulumProblem problem(testing::pendulum_options(n));
  const RadauIntervalKernel<PendulumProblem> kernel(problem);
  const KernelStructure s = analyze_structure(kernel);
  auto codegen = make_derivative_backend(DerivativeMethod::kCodegen, options_with_hessian());
  ASSERT_EQ(codegen->name(), "codegen") << "codegen fell back to the vm: no C compiler";
  auto vm = make_derivative_backend(DerivativeMethod::kVm, options_with_hessian());
  auto fd = make_derivative_backend(DerivativeMethod::kFd);
  auto dc = codegen->prepare(kernel, s), dv = vm->prepare(kernel, s), df = fd->prepare(kernel, s);
  std::unique_ptr<DerivativeBackend> adolc;
  std::unique_ptr<KernelDerivatives> da;
  if (adolc_available()) {
    adolc = make_derivative_backend(DerivativeMethod::kAdolc, options_with_hessian());
    da = adolc->prepare(kernel, s);
    ASSERT_NE(da->hessian_structure(), nullptr);
    EXPECT_EQ(da->hessian_structure()->row, dc->hessian_structure()->row) << "same Hessian pattern";
    EXPECT_EQ(da->hessian_structure()->col, dc->hessian_structure()->col);
  }
  ASSERT_NE(dc->hessian_structure(), nullptr);
  const Sparsity& hp = *dc->hessian_structure();
  EXPECT_EQ(hp.row, dv->hessian_structure()->row);
  for (int k = 0; k < hp.nnz(); ++k) ASSERT_GE(hp.row[k], hp.col[k]) << "lower triangle only";

  const double param[2] = {0.04, 0.25};
  std::mt19937 rng(n);
  const int ni = kernel.n_in(), no = kernel.n_out(), nj = s.jacobian.nnz();
  for (int trial = 0; trial < 5; ++trial) {
    const std::vector<double> x = testing::random_vector(ni, rng, -0.8, 0.8);
    std::vector<double> g0(no), g1(no), g2(no), j0(nj), j1(nj), j2(nj);
    double f0, f1, f2;
    kernel.eval(x.data(), param, g0.data(), &f0);
    dc->values(x.data(), param, g1.data(), &f1);
    dv->values(x.data(), param, g2.data(), &f2);
    EXPECT_LT(rel(f1, f0), 1e-13);
    EXPECT_LT(rel(f2, f0), 1e-13);
    for (int i = 0; i < no; ++i) {
      EXPECT_LT(rel(g1[i], g0[i]), 1e-13) << i;
      EXPECT_LT(rel(g2[i], g0[i]), 1e-13) << i;
    }
    dc->jacobian(x.data(), param, j1.data());
    dv->jacobian(x.data(), param, j2.data());
    df->jacobian(x.data(), param, j0.data());
    if (da) {
      std::vector<double> ga(no), ja(nj);
      double fa;
      da->values(x.data(), param, ga.data(), &fa);
      EXPECT_LT(rel(fa, f0), 1e-13);
      for (int i = 0; i < no; ++i) EXPECT_LT(rel(ga[i], g0[i]), 1e-13) << "adolc value " << i;
      da->jacobian(x.data(), param, ja.data());
      for (int k = 0; k < nj; ++k) EXPECT_LT(rel(ja[k], j2[k]), 1e-12) << "adolc jac " << k;
    }
    for (int k = 0; k < nj; ++k) {
      EXPECT_LT(rel(j1[k], j2[k]), 1e-13) << k;
      EXPECT_LT(rel(j1[k], j0[k]), 1e-5) << "fd " << k;  // forward differences: O(sqrt(eps))
    }
    const std::size_t ng = s.gradient_deps.size();
    std::vector<double> gr1(ng), gr2(ng), gr0(ng);
    dc->gradient(x.data(), param, gr1.data());
    dv->gradient(x.data(), param, gr2.data());
    df->gradient(x.data(), param, gr0.data());
    if (da) {
      std::vector<double> gra(ng);
      da->gradient(x.data(), param, gra.data());
      for (std::size_t k = 0; k < ng; ++k) EXPECT_LT(rel(gra[k], gr2[k]), 1e-12) << "adolc grad";
    }
    for (std::size_t k = 0; k < ng; ++k) {
      EXPECT_LT(rel(gr1[k], gr2[k]), 1e-13);
      EXPECT_LT(rel(gr1[k], gr0[k]), 1e-5);
    }

    // Hessian of σ f + λᵀ g against central differences of its exact gradient
    // σ ∇f + Jᵀ λ (from the vm's first derivatives).
    const double sigma = 0.7;
    const std::vector<double> lambda = testing::random_vector(no, rng);
    std::vector<double> h1(hp.nnz()), h2(hp.nnz());
    dc->hessian(x.data(), param, sigma, lambda.data(), h1.data());
    dv->hessian(x.data(), param, sigma, lambda.data(), h2.data());
    if (da) {
      std::vector<double> ha(hp.nnz());
      da->hessian(x.data(), param, sigma, lambda.data(), ha.data());
      for (int k = 0; k < hp.nnz(); ++k) EXPECT_LT(rel(ha[k], h2[k]), 1e-12) << "adolc hess " << k;
    }
    auto lagrangian_gradient = [&](const std::vector<double>& at) {
      std::vector<double> grad(ni, 0.0), jac(nj), gf(ng);
      dv->jacobian(at.data(), param, jac.data());
      dv->gradient(at.data(), param, gf.data());
      for (std::size_t k = 0; k < ng; ++k) grad[s.gradient_deps[k]] += sigma * gf[k];
      for (int k = 0; k < nj; ++k) grad[s.jacobian.col[k]] += lambda[s.jacobian.row[k]] * jac[k];
      return grad;
    };
    std::vector<double> dense(static_cast<std::size_t>(ni) * ni);
    for (int c = 0; c < ni; ++c) {
      auto plus = x, minus = x;
      plus[c] += 1e-6;
      minus[c] -= 1e-6;
      const auto gp = lagrangian_gradient(plus), gm = lagrangian_gradient(minus);
      for (int r = 0; r < ni; ++r) dense[r * ni + c] = (gp[r] - gm[r]) / 2e-6;
    }
    std::vector<char> covered(dense.size(), 0);
    for (int k = 0; k < hp.nnz(); ++k) {
      EXPECT_LT(rel(h1[k], h2[k]), 1e-13);
      EXPECT_NEAR(h1[k], dense[hp.row[k] * ni + hp.col[k]], 1e-5 * std::max(1.0, std::abs(h1[k])));
      covered[hp.row[k] * ni + hp.col[k]] = 1;
    }
    for (int r = 0; r < ni; ++r) {
      for (int c = 0; c <= r; ++c) {
        if (!covered[r * ni + c]) {
          EXPECT_NEAR(dense[r * ni + c], 0.0, 1e-6) << "missing " << r << "," << c;
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, PendulumKernels, ::testing::Values(2, 5));

TEST(ExactHessian, ReachesThePapersOptimumInFewIterations) {
  const std::string file = testing::source_dir() + "/specs/pendulum/pendulum3.yaml";
  std::vector<std::string> backends{"codegen", "vm"};
  if (adolc_available()) backends.push_back("adolc");
  for (const std::string& backend : backends) {
    const Spec spec = load_spec(file, {"derivatives=" + backend, "solver.hessian=exact",
                                       "codegen.cache_dir=" + options_with_hessian().codegen.cache_dir});
    const RunOutcome o =
        solve_spec(spec, (fs::temp_directory_path() / "gaitopt_exact" / backend).string(), {});
    ASSERT_TRUE(o.record.result.success) << backend;
    EXPECT_NEAR(o.record.result.objective, 0.017456555, 1e-5 * 0.017456555) << backend;
    EXPECT_LT(o.record.result.iterations, 14) << "exact Hessian needs fewer iterations than L-BFGS";
    EXPECT_GT(o.record.result.times.n_hess_l, 0);
  }
}

// y ← a·sin(y) + b, iterated: a tape of about 600 k operations, more than ADOL-C's default
// buffers (524 288 entries) hold.
class LongRecurrenceKernel : public KernelFor<LongRecurrenceKernel> {
 public:
  static constexpr int kSteps = 200000;
  std::string name() const override { return "long_recurrence"; }
  int n_in() const override { return 2; }
  int n_param() const override { return 0; }
  int n_out() const override { return 1; }
  bool has_objective() const override { return false; }
  template <class S>
  void compute(const S* in, const S*, S* out, S*) const {
    using std::sin;
    S y = in[1];
    for (int k = 0; k < kSteps; ++k) y = in[0] * sin(y) + in[1];
    out[0] = y;
  }
};

// A tape larger than ADOL-C's buffers stays in memory: no ADOLC-*.tap file appears in the
// working directory, and its derivatives are the recurrence's, differentiated by hand.
TEST(AdolcBackend, TapesALargeKernelInMemory) {
  GAITOPT_REQUIRE(adolc_available(), "ADOL-C (gaitopt was built without libadolc-dev)");
  const fs::path dir = fs::temp_directory_path() / "gaitopt_adolc_large_tape";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path before = fs::current_path();
  fs::current_path(dir);
  const LongRecurrenceKernel kernel;
  const KernelStructure s = analyze_structure(kernel);
  auto backend = make_derivative_backend(DerivativeMethod::kAdolc);
  auto derivatives = backend->prepare(kernel, s);
  const double in[2] = {0.6, 0.3};
  std::vector<double> jac(s.jacobian.nnz()), out(1);
  derivatives->jacobian(in, nullptr, jac.data());
  double objective = 0;
  derivatives->values(in, nullptr, out.data(), &objective);
  fs::current_path(before);
  for (const auto& entry : fs::directory_iterator(dir))
    ADD_FAILURE() << "ADOL-C wrote " << entry.path().filename() << " into the working directory";
  // dy/da and dy/db along the same recurrence.
  double y = in[1], dy_da = 0, dy_db = 1;
  for (int k = 0; k < LongRecurrenceKernel::kSteps; ++k) {
    dy_da = std::sin(y) + in[0] * std::cos(y) * dy_da;
    dy_db = in[0] * std::cos(y) * dy_db + 1;
    y = in[0] * std::sin(y) + in[1];
  }
  EXPECT_NEAR(out[0], y, 1e-12);
  ASSERT_EQ(s.jacobian.nnz(), 2);
  for (int k = 0; k < 2; ++k)
    EXPECT_NEAR(jac[k], s.jacobian.col[k] == 0 ? dy_da : dy_db, 1e-10) << "column " << s.jacobian.col[k];
}

}  // namespace
}  // namespace gaitopt
