#pragma once
// OpenSim's SimmSpline: the interpolating cubic spline whose third derivative on the first and
// last interval equals that of the cubic through the first (last) four points (the Forsythe,
// Malcolm & Moler end conditions), so cubic data are reproduced exactly. Three points: zero
// third derivative at both ends (a parabola); two points: a line. Outside the knots it is
// extended linearly with the end slopes, as OpenSim does. OpenSim's NaturalCubicSpline, despite
// its name, computes the same coefficients (its calcCoefficients is SimmSpline's), so both are
// this class. One implementation serves joint axes (core/dynamics) and moving path points.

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
    S f(0.0), df(0.0), ddf(0.0);
    evaluate(v, f, df, ddf);
    return f;
  }

  /// S(v), S'(v) and S''(v) at once, for any scalar: the coefficients of v's segment (the
  /// end lines outside the knots) are chosen with select_less, then one cubic is evaluated,
  /// so a traced graph holds one polynomial and its exact derivatives, valid on every segment.
  template <class S>
  void evaluate(const S& v, S& f, S& df, S& ddf) const {
    const int n = static_cast<int>(x_.size());
    // Right of the last knot: the line with the end slope (c = d = 0).
    S xk(x_[n - 1]), yk(y_[n - 1]), bk(slope_end_), ck(0.0), dk(0.0);
    for (int k = n - 2; k >= 0; --k) {
      const S right(x_[k + 1]);
      xk = select_less(v, right, S(x_[k]), xk);
      yk = select_less(v, right, S(y_[k]), yk);
      bk = select_less(v, right, S(b_[k]), bk);
      ck = select_less(v, right, S(c_[k]), ck);
      dk = select_less(v, right, S(d_[k]), dk);
    }
    // Left of the first knot: the line with the start slope.
    const S left(x_[0]);
    ck = select_less(v, left, S(0.0), ck);
    dk = select_less(v, left, S(0.0), dk);
    const S dx = v - xk;
    f = yk + dx * (bk + dx * (ck + dx * dk));
    df = bk + dx * (S(2.0) * ck + S(3.0) * (dx * dk));
    ddf = S(2.0) * ck + S(6.0) * (dx * dk);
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
