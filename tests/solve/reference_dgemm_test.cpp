// gaitopt's dgemm_ against the reference BLAS's own, bit for bit: every shape MUMPS uses and
// the special values (zeros of either sign, infinities, NaN, beta 0 and 1).

#include <gtest/gtest.h>

#include <dlfcn.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "core/solve/blas_choice.hpp"
#include "tests/test_support.hpp"

extern "C" void dgemm_(const char*, const char*, const int*, const int*, const int*,
                       const double*, const double*, const int*, const double*, const int*,
                       const double*, double*, const int*, std::size_t, std::size_t);

namespace gaitopt {
namespace {

using Dgemm = decltype(&dgemm_);

// The test uses no IPOPT, so nothing loads the BLAS as the gaitopt command does: load the
// system's libblas.so.3 into the global scope, where gaitopt's dgemm_ finds its fallback.
void* const kBlas = dlopen("libblas.so.3", RTLD_NOW | RTLD_GLOBAL);

Dgemm library_dgemm() {
  return kBlas ? reinterpret_cast<Dgemm>(dlsym(kBlas, "dgemm_")) : nullptr;
}

bool same_bits(double x, double y) {
  if (std::isnan(x) && std::isnan(y)) return true;
  std::uint64_t a, b;
  std::memcpy(&a, &x, 8);
  std::memcpy(&b, &y, 8);
  return a == b;
}

TEST(ReferenceDgemm, IsGaitoptsAndReplacesTheLibrarysFunction) {
  // The tests link the core like the gaitopt command: the dgemm_ they call is gaitopt's.
  Dl_info info{};
  ASSERT_NE(dladdr(reinterpret_cast<void*>(&dgemm_), &info), 0);
  EXPECT_EQ(std::string(info.dli_fname).find("libblas"), std::string::npos) << info.dli_fname;
  ASSERT_NE(library_dgemm(), nullptr);
}

TEST(ReferenceDgemm, EveryResultHasTheReferenceBlasBits) {
  GAITOPT_REQUIRE(loaded_blas().family == "reference",
                  "the reference BLAS as the loaded libblas.so.3");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2, 2);
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double specials[] = {0.0, -0.0, inf, -inf, nan, 1e-310, 1e300};
  const double alphas[] = {1.0, -1.0, 0.37, 0.0, -2.5e-3};
  const double betas[] = {0.0, 1.0, -1.0, 2.5, -0.0};
  const char* trans[] = {"N", "n", "T", "C"};
  int cases = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int m = static_cast<int>(rng() % 41), n = static_cast<int>(rng() % 13);
    const int k = static_cast<int>(rng() % 23);
    const char* ta = trial % 3 == 0 ? trans[rng() % 4] : "N";
    const char* tb = trial % 11 == 0 ? trans[rng() % 4] : "N";
    const bool nota = *ta == 'N' || *ta == 'n', notb = *tb == 'N' || *tb == 'n';
    const int lda = (nota ? m : k) + static_cast<int>(rng() % 3) + (nota ? (m == 0) : (k == 0));
    const int ldb = (notb ? k : n) + static_cast<int>(rng() % 3) + (notb ? (k == 0) : (n == 0));
    const int ldc = m + static_cast<int>(rng() % 3) + (m == 0);
    std::vector<double> a(static_cast<std::size_t>(lda) * (nota ? k : m) + 1);
    std::vector<double> b(static_cast<std::size_t>(ldb) * (notb ? n : k) + 1);
    std::vector<double> c(static_cast<std::size_t>(ldc) * n + 1);
    for (auto* v : {&a, &b, &c}) {
      for (double& x : *v) x = rng() % 17 == 0 ? specials[rng() % 7] : u(rng);
    }
    const double alpha = alphas[rng() % 5], beta = betas[rng() % 5];
    std::vector<double> expected = c;
    library_dgemm()(ta, tb, &m, &n, &k, &alpha, a.data(), &lda, b.data(), &ldb, &beta,
                    expected.data(), &ldc, 1, 1);
    dgemm_(ta, tb, &m, &n, &k, &alpha, a.data(), &lda, b.data(), &ldb, &beta, c.data(), &ldc,
           1, 1);
    for (std::size_t i = 0; i < c.size(); ++i) {
      ASSERT_TRUE(same_bits(c[i], expected[i]))
          << "trial " << trial << " " << ta << tb << " m=" << m << " n=" << n << " k=" << k
          << " alpha=" << alpha << " beta=" << beta << " entry " << i << ": " << c[i]
          << " against " << expected[i];
    }
    ++cases;
  }
  EXPECT_EQ(cases, 3000);
}

TEST(ReferenceDgemm, LargeUpdatesOfAFrontHaveTheReferenceBits) {
  GAITOPT_REQUIRE(loaded_blas().family == "reference",
                  "the reference BLAS as the loaded libblas.so.3");
  // Schur-complement shapes of the walking fronts (C -= L·W with up to 250 rows), and the
  // transposed products of its panels.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const auto [m, n, k] : {std::array{248, 200, 48}, std::array{97, 31, 17}, std::array{8, 4, 1}}) {
    std::vector<double> a(static_cast<std::size_t>(m) * k), b(static_cast<std::size_t>(k) * n),
        c(static_cast<std::size_t>(m) * n);
    for (auto* v : {&a, &b, &c}) {
      for (double& x : *v) x = u(rng);
    }
    const double alpha = -1, beta = 1;
    std::vector<double> expected = c;
    library_dgemm()("N", "N", &m, &n, &k, &alpha, a.data(), &m, b.data(), &k, &beta,
                    expected.data(), &m, 1, 1);
    dgemm_("N", "N", &m, &n, &k, &alpha, a.data(), &m, b.data(), &k, &beta, c.data(), &m, 1, 1);
    EXPECT_EQ(std::memcmp(c.data(), expected.data(), c.size() * sizeof(double)), 0) << m;
    // Aᵀ·B with A stored k × m.
    std::vector<double> at(static_cast<std::size_t>(k) * m);
    for (double& x : at) x = u(rng);
    const double half = 0.5;
    std::vector<double> expected_t = c;
    library_dgemm()("T", "N", &m, &n, &k, &alpha, at.data(), &k, b.data(), &k, &half,
                    expected_t.data(), &m, 1, 1);
    dgemm_("T", "N", &m, &n, &k, &alpha, at.data(), &k, b.data(), &k, &half, c.data(), &m, 1, 1);
    EXPECT_EQ(std::memcmp(c.data(), expected_t.data(), c.size() * sizeof(double)), 0) << m;
  }
}

}  // namespace
}  // namespace gaitopt
