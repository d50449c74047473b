// Butterworth filter coefficients and response, zero-phase filtering, not-a-knot splines.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "core/common/error.hpp"
#include "core/common/signal.hpp"

namespace gaitopt {
namespace {

std::complex<double> response(const Biquad& f, double frequency, double rate) {
  const std::complex<double> z = std::polar(1.0, -2 * M_PI * frequency / rate);  // z⁻¹
  return (f.b[0] + f.b[1] * z + f.b[2] * z * z) / (f.a[0] + f.a[1] * z + f.a[2] * z * z);
}

TEST(Butterworth, MatchesMatlabButter) {
  // MATLAB: [b, a] = butter(2, 0.2) → b = [0.0675 0.1349 0.0675], a = [1 −1.1430 0.4128].
  const Biquad f = butterworth2_lowpass(10.0, 100.0);
  EXPECT_NEAR(f.b[0], 0.067455273889072, 1e-12);
  EXPECT_NEAR(f.b[1], 0.134910547778144, 1e-12);
  EXPECT_NEAR(f.b[2], 0.067455273889072, 1e-12);
  EXPECT_NEAR(f.a[1], -1.142980502539901, 1e-12);
  EXPECT_NEAR(f.a[2], 0.412801598096189, 1e-12);
}

TEST(Butterworth, UnitDcGainAndHalfPowerAtCutoff) {
  const Biquad f = butterworth2_lowpass(6.0, 94.8);
  EXPECT_NEAR(std::abs(response(f, 0.0, 94.8)), 1.0, 1e-14);
  EXPECT_NEAR(std::abs(response(f, 6.0, 94.8)), 1 / std::sqrt(2.0), 1e-12);
  EXPECT_THROW(butterworth2_lowpass(50.0, 94.8), Error);
}

TEST(Filtfilt, ZeroPhaseAndSquaredMagnitude) {
  const double rate = 100, slow = 1.0, fast = 30.0;
  const Biquad f = butterworth2_lowpass(6.0, rate);
  std::vector<double> x;
  for (int i = 0; i < 400; ++i) {
    const double t = i / rate;
    x.push_back(2.0 + std::sin(2 * M_PI * slow * t) + 0.5 * std::sin(2 * M_PI * fast * t));
  }
  const std::vector<double> y = filtfilt(f, x);
  ASSERT_EQ(y.size(), x.size());
  // Away from the ends: the slow wave passes with gain |H|² and no phase lag; the fast one is gone.
  const double gain = std::norm(response(f, slow, rate));
  for (int i = 100; i < 300; ++i) {
    const double t = i / rate;
    EXPECT_NEAR(y[i], 2.0 + gain * std::sin(2 * M_PI * slow * t), 2e-3) << i;
  }
  const std::vector<double> constant(50, 3.25);
  for (double v : filtfilt(f, constant)) EXPECT_NEAR(v, 3.25, 1e-12);
  EXPECT_THROW(filtfilt(f, std::vector<double>(6, 1.0)), Error);
}

TEST(NotAKnotSpline, ExactOnCubicsWithUnevenKnots) {
  auto cubic = [](double t) { return 0.5 - 1.5 * t + 2.0 * t * t - 0.7 * t * t * t; };
  const std::vector<double> t{0.0, 0.13, 0.4, 0.55, 0.9, 1.3, 1.31, 2.0};
  std::vector<double> y;
  for (double v : t) y.push_back(cubic(v));
  const NotAKnotSpline s(t, y);
  for (double at = -0.1; at <= 2.1; at += 0.0371) {
    EXPECT_NEAR(s.value(at), cubic(at), 1e-11) << at;
    EXPECT_NEAR(s.derivative(at), -1.5 + 4.0 * at - 2.1 * at * at, 1e-10) << at;
    EXPECT_NEAR(s.second_derivative(at), 4.0 - 4.2 * at, 1e-9) << at;
  }
  // Four points: the single cubic through them.
  const NotAKnotSpline four({0, 1, 2, 3}, {cubic(0), cubic(1), cubic(2), cubic(3)});
  EXPECT_NEAR(four.value(1.7), cubic(1.7), 1e-12);
  EXPECT_THROW(NotAKnotSpline({0, 1, 2}, {0, 1, 2}), Error);
  EXPECT_THROW(NotAKnotSpline({0, 1, 1, 2}, {0, 1, 2, 3}), Error);
}

}  // namespace
}  // namespace gaitopt
