#include "core/common/spline.hpp"

#include <algorithm>

#include <Eigen/Dense>

#include "core/common/error.hpp"

namespace gaitopt {

SimmSpline::SimmSpline(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)) {
  const int n = static_cast<int>(x_.size());
  if (n < 2 || y_.size() != x_.size()) {
    throw Error(fmt::format("a spline needs at least two (x, y) points of equal count, got {} x and {} y",
                            x_.size(), y_.size()));
  }
  // The knots' system is solved densely: bound its size (OpenSim's splines have tens of knots).
  constexpr int kMaxKnots = 2000;
  if (n > kMaxKnots) {
    throw Error(fmt::format("a spline of {} knots is more than gaitopt takes ({})", n, kMaxKnots));
  }
  for (int i = 0; i + 1 < n; ++i) {
    if (!(x_[i + 1] > x_[i])) throw Error(fmt::format("spline knots must increase (x[{}] = {}, x[{}] = {})", i, x_[i], i + 1, x_[i + 1]));
  }
  b_.assign(n, 0.0);
  c_.assign(n, 0.0);
  d_.assign(n, 0.0);
  std::vector<double> h(n - 1), delta(n - 1);
  for (int i = 0; i + 1 < n; ++i) {
    h[i] = x_[i + 1] - x_[i];
    delta[i] = (y_[i + 1] - y_[i]) / h[i];
  }
  if (n == 2) {
    b_[0] = b_[1] = slope_end_ = delta[0];
    return;
  }
  // Second derivatives M at the knots: interior continuity of S'' and S', plus the end
  // conditions on the third derivative (M_1 − M_0)/h_0 = 6 f[x0..x3] and likewise at the end.
  auto third_divided_difference = [&](int i) {  // f[x_i, …, x_i+3]
    const double f01 = delta[i], f12 = delta[i + 1], f23 = delta[i + 2];
    const double f012 = (f12 - f01) / (x_[i + 2] - x_[i]), f123 = (f23 - f12) / (x_[i + 3] - x_[i + 1]);
    return (f123 - f012) / (x_[i + 3] - x_[i]);
  };
  const double d3_start = n > 3 ? third_divided_difference(0) : 0.0;
  const double d3_end = n > 3 ? third_divided_difference(n - 4) : 0.0;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd rhs(n);
  A(0, 0) = -1;
  A(0, 1) = 1;
  rhs(0) = 6 * h[0] * d3_start;
  for (int i = 1; i + 1 < n; ++i) {
    A(i, i - 1) = h[i - 1];
    A(i, i) = 2 * (h[i - 1] + h[i]);
    A(i, i + 1) = h[i];
    rhs(i) = 6 * (delta[i] - delta[i - 1]);
  }
  A(n - 1, n - 2) = -1;
  A(n - 1, n - 1) = 1;
  rhs(n - 1) = 6 * h[n - 2] * d3_end;
  const Eigen::VectorXd M = A.partialPivLu().solve(rhs);
  for (int k = 0; k + 1 < n; ++k) {
    c_[k] = M(k) / 2;
    d_[k] = (M(k + 1) - M(k)) / (6 * h[k]);
    b_[k] = delta[k] - h[k] * (2 * M(k) + M(k + 1)) / 6;
  }
  slope_end_ = b_[n - 2] + h[n - 2] * (2 * c_[n - 2] + 3 * h[n - 2] * d_[n - 2]);
  b_[n - 1] = slope_end_;
  c_[n - 1] = M(n - 1) / 2;
}

int SimmSpline::segment(double v) const {
  const auto it = std::upper_bound(x_.begin(), x_.end(), v);
  return std::clamp(static_cast<int>(it - x_.begin()) - 1, 0, static_cast<int>(x_.size()) - 2);
}

double SimmSpline::value(double v) const {
  const int n = static_cast<int>(x_.size());
  if (v < x_[0]) return y_[0] + b_[0] * (v - x_[0]);
  if (v > x_[n - 1]) return y_[n - 1] + slope_end_ * (v - x_[n - 1]);
  const int k = segment(v);
  const double dx = v - x_[k];
  return y_[k] + dx * (b_[k] + dx * (c_[k] + dx * d_[k]));
}

double SimmSpline::derivative(double v, int order) const {
  const int n = static_cast<int>(x_.size());
  if (v < x_[0]) return order == 1 ? b_[0] : 0.0;
  if (v > x_[n - 1]) return order == 1 ? slope_end_ : 0.0;
  const int k = segment(v);
  const double dx = v - x_[k];
  return order == 1 ? b_[k] + dx * (2 * c_[k] + 3 * dx * d_[k]) : 2 * c_[k] + 6 * dx * d_[k];
}

}  // namespace gaitopt
