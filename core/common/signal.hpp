#pragma once
// Small signal-processing routines for preparing measured trajectories: a Butterworth
// low-pass filter applied forward and backward (zero phase, as MATLAB's filtfilt) and the
// not-a-knot cubic interpolating spline (as MATLAB's spline) with its derivatives.

#include <array>
#include <vector>

namespace gaitopt {

/// Second-order digital Butterworth low-pass (bilinear transform with pre-warping):
/// y = (b0 x + b1 x₋₁ + b2 x₋₂ − a1 y₋₁ − a2 y₋₂), a0 = 1. MATLAB: [b, a] = butter(2, fc/(fs/2)).
struct Biquad {
  std::array<double, 3> b{}, a{};
};
Biquad butterworth2_lowpass(double cutoff_hz, double sample_rate_hz);

/// Zero-phase filtering as MATLAB's filtfilt: odd reflection of 3·order samples at both ends,
/// steady-state initial conditions, forward then backward. Needs more than 6 samples.
std::vector<double> filtfilt(const Biquad& f, const std::vector<double>& x);

/// Cubic spline through (t_i, y_i) with not-a-knot end conditions (at least 4 points;
/// t strictly increasing). Exact for cubic data.
class NotAKnotSpline {
 public:
  NotAKnotSpline(std::vector<double> t, std::vector<double> y);
  double value(double t) const { return eval(t, 0); }
  double derivative(double t) const { return eval(t, 1); }
  double second_derivative(double t) const { return eval(t, 2); }

 private:
  double eval(double t, int order) const;
  std::vector<double> t_, y_, m_;  ///< knots, values, second derivatives at the knots
};

}  // namespace gaitopt
