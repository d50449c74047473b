// The Radau-3 coefficients computed from their nodes against docs/formulation.md §0.1's tables.

#include <gtest/gtest.h>

#include <cmath>

#include "core/ocp/ocp_problem.hpp"
#include "core/ocp/radau.hpp"
#include "core/problems/pendulum/pendulum_problem.hpp"
#include "core/problems/predictive2d/predictive2d_problem.hpp"
#include "core/problems/tracking3d/tracking3d_problem.hpp"

namespace gaitopt {
namespace {

TEST(Radau3, MatchesThePaperTables) {
  const RadauScheme& s = radau3();
  const double tau[4] = {0, 0.155051025721682, 0.644948974278318, 1};
  const double C[4][4] = {{-9.000000000000, -4.139387691340, 1.739387691340, -3.000000000000},
                          {10.048809399827, 3.224744871392, -3.567840084690, 5.531972647422},
                          {-1.382142733161, 1.167840084690, 0.775255128608, -7.531972647422},
                          {0.333333333333, -0.253197264742, 1.053197264742, 5.000000000000}};
  const double B[4] = {0, 0.376403062700466, 0.512485826188421, 0.111111111111111};
  for (int j = 0; j < 4; ++j) {
    EXPECT_NEAR(s.tau[j], tau[j], 1e-14);
    EXPECT_NEAR(s.B[j], B[j], 1e-14);
    EXPECT_NEAR(s.D[j], j == 3 ? 1.0 : 0.0, 1e-14);
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(s.C[j][r], C[j][r], 1e-11) << j << "," << r;
  }
}

TEST(Radau3, IsExactForCubics) {
  // The derivative matrix differentiates any cubic exactly and the weights integrate a
  // degree-4 polynomial exactly (Radau with 3 points is exact to degree 2·3−2 = 4).
  const RadauScheme& s = radau3();
  auto p = [](double t) { return 2 - t + 3 * t * t - 0.5 * t * t * t; };
  auto dp = [](double t) { return -1 + 6 * t - 1.5 * t * t; };
  for (int r = 0; r < 4; ++r) {
    double d = 0;
    for (int j = 0; j < 4; ++j) d += s.C[j][r] * p(s.tau[j]);
    EXPECT_NEAR(d, dp(s.tau[r]), 1e-12);
  }
  double integral = 0;
  for (int j = 0; j < 4; ++j) integral += s.B[j] * std::pow(s.tau[j], 4);
  EXPECT_NEAR(integral, 0.2, 1e-14);
}

}  // namespace
// The problem interface is a concept: every problem class meets it, and a class without one of
// its members does not (tests/ocp/ocp_problem_probe.cpp shows the compiler's message).
static_assert(OcpProblem<PendulumProblem>);
static_assert(OcpProblem<Predictive2dProblem>);
static_assert(OcpProblem<Tracking3dProblem>);
struct WithoutDynamics {
  std::string name() const { return "x"; }
  const OcpDescription& description() const { return d; }
  template <class S> S lagrange(const S*, const S*, const S*, const S*) const { return S(0.0); }
  template <class S> void boundary(const S*, const S*, const S*, const S&, S*) const {}
  template <class S> void path(const S*, const S*, const S*, const S*, S*) const {}
  std::vector<double> interval_data(int, double) const { return {}; }
  OcpDescription d;
};
static_assert(!OcpProblem<WithoutDynamics>);

}  // namespace gaitopt
