// SimmSpline: exact for cubic data (its end conditions), interpolating, C² at the knots,
// linear outside, and the same when traced (if_else over segments) as by binary search.

#include <gtest/gtest.h>

#include <cmath>

#include "core/ad/function.hpp"
#include "core/ad/sym.hpp"
#include "core/common/error.hpp"
#include "core/common/spline.hpp"

namespace gaitopt {
namespace {

TEST(SimmSpline, ReproducesCubicsExactly) {
  auto f = [](double x) { return 0.3 - 1.2 * x + 0.7 * x * x - 0.25 * x * x * x; };
  const std::vector<double> x{-2.0, -1.3, -0.2, 0.4, 1.1, 2.5, 3.0};
  std::vector<double> y;
  for (double v : x) y.push_back(f(v));
  const SimmSpline s(x, y);
  for (double v = -2.0; v <= 3.0; v += 0.01) {
    EXPECT_NEAR(s.value(v), f(v), 1e-12) << v;
    EXPECT_NEAR(s.derivative(v, 1), -1.2 + 1.4 * v - 0.75 * v * v, 1e-11) << v;
    EXPECT_NEAR(s.derivative(v, 2), 1.4 - 1.5 * v, 1e-10) << v;
  }
}

TEST(SimmSpline, InterpolatesIsTwiceContinuousAndExtendsLinearly) {
  // A knee translation as OpenSim models tabulate it (irregular knots, non-polynomial data).
  const std::vector<double> x{-2.0944, -1.7453, -1.3963, -1.0472, -0.6981, -0.3491, -0.1745, 0.1974, 0.3374, 0.4901, 1.5215, 2.0944};
  const std::vector<double> y{-0.0032, 0.00179, 0.00411, 0.0041, 0.00212, -0.001, -0.0031, -0.005227, -0.005435, -0.005574, -0.005435, -0.00525};
  const SimmSpline s(x, y);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(s.value(x[i]), y[i], 1e-15);
  for (std::size_t i = 1; i + 1 < x.size(); ++i) {
    const double e = 1e-9;
    EXPECT_NEAR(s.derivative(x[i] - e, 1), s.derivative(x[i] + e, 1), 1e-7) << i;
    EXPECT_NEAR(s.derivative(x[i] - e, 2), s.derivative(x[i] + e, 2), 1e-6) << i;
  }
  EXPECT_NEAR(s.value(x.back() + 0.5), y.back() + 0.5 * s.derivative(x.back(), 1), 1e-15);
  EXPECT_NEAR(s.value(x.front() - 0.5), y.front() - 0.5 * s.derivative(x.front(), 1), 1e-15);
  EXPECT_EQ(s.derivative(x.front() - 0.5, 2), 0.0);
}

TEST(SimmSpline, SmallCases) {
  const SimmSpline line({0.0, 2.0}, {1.0, 5.0});
  EXPECT_DOUBLE_EQ(line.value(1.5), 4.0);
  const SimmSpline parabola({0.0, 1.0, 3.0}, {0.0, 1.0, 9.0});  // y = x² through three points
  EXPECT_NEAR(parabola.value(2.0), 4.0, 1e-12);
  EXPECT_THROW(SimmSpline({0.0}, {1.0}), Error);
  EXPECT_THROW(SimmSpline({0.0, 0.0, 1.0}, {1.0, 2.0, 3.0}), Error);
}

TEST(SimmSpline, TracedSplineMatchesBinarySearchOnEverySegment) {
  const SimmSpline s({-1.0, -0.2, 0.5, 0.9, 1.7}, {0.2, -0.1, 0.4, 0.3, -0.5});
  ad::Graph g;
  ad::GraphScope scope(g);
  const ad::Sym v = ad::Sym::from_id(g.input(0));
  const ad::Function f("spline", g, {v.id()}, {s(v).id()});
  std::vector<double> w(f.n_work());
  for (double x = -1.5; x <= 2.2; x += 0.05) {
    double out = 0;
    f.eval(&x, &out, w.data());
    EXPECT_NEAR(out, s.value(x), 1e-14) << x;
    EXPECT_NEAR(s(x), s.value(x), 1e-14);
  }
}

}  // namespace
}  // namespace gaitopt
