#pragma once
// OpenSim's SimmSpline: the interpolating cubic spline whose third derivative on the first and
// last interval equals that of the cubic through the first (last) four points (the Forsythe,
// Malcolm & Moler end conditions), so cubic data are reproduced exactly. Three points: zero
// third derivative at both ends (a parabola); two points: a line. Outside the knots it is
// extended linearly with the end slopes, as OpenSim does.

#include <vector>

#include "core/common/select.hpp"

namespace gaitopt {

class SimmSpline {
 public:
  SimmSpline() = default;
  /// Throws gaitopt::Error for fewer than two points or knots that do not increase.
  SimmSpline(std::vector<double> x, std::vector<double> y);

  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }

  /// S(v), templated so that it can be traced: the segment is chosen with select_less.
  template <class S>
  S operator()(const S& v) const {
    const int n = static_cast<int>(x_.size());
    // Right of the last knot: the line with the end slope.
    S r = S(y_[n - 1]) + S(slope_end_) * (v - S(x_[n - 1]));
    for (int k = n - 2; k >= 0; --k) {
      const S dx = v - S(x_[k]);
      const S poly = S(y_[k]) + dx * (S(b_[k]) + dx * (S(c_[k]) + dx * S(d_[k])));
      r = select_less(v, S(x_[k + 1]), poly, r);
    }
    return select_less(v, S(x_[0]), S(y_[0]) + S(b_[0]) * (v - S(x_[0])), r);
  }

  /// S(v) for doubles by binary search (no traced branches needed).
  double value(double v) const;
  /// dS/dv and d²S/dv².
  double derivative(double v, int order) const;

 private:
  int segment(double v) const;
  std::vector<double> x_, y_, b_, c_, d_;  // S = y_k + b_k dx + c_k dx² + d_k dx³ on [x_k, x_k+1]
  double slope_end_ = 0;
};

}  // namespace gaitopt
