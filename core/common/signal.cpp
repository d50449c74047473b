#include "core/common/signal.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "core/common/error.hpp"

namespace gaitopt {

Biquad butterworth2_lowpass(double cutoff_hz, double sample_rate_hz) {
  if (!(cutoff_hz > 0) || !(cutoff_hz < sample_rate_hz / 2)) {
    throw Error(fmt::format("Butterworth filter: the cutoff {} Hz must lie in (0, {} Hz), half "
                            "the sampling rate",
                            cutoff_hz, sample_rate_hz / 2));
  }
  const double k = std::tan(M_PI * cutoff_hz / sample_rate_hz);  // pre-warped analog cutoff
  const double norm = 1.0 / (1.0 + std::sqrt(2.0) * k + k * k);
  Biquad f;
  f.b = {k * k * norm, 2 * k * k * norm, k * k * norm};
  f.a = {1.0, 2 * (k * k - 1) * norm, (1 - std::sqrt(2.0) * k + k * k) * norm};
  return f;
}

namespace {

/// Direct form II transposed, starting from the state the filter has after a constant input
/// equal to `x0` forever (no start-up transient for a signal that begins at x0).
std::vector<double> filter_steady(const Biquad& f, const std::vector<double>& x) {
  const auto& b = f.b;
  const auto& a = f.a;
  const double gain = (b[0] + b[1] + b[2]) / (a[0] + a[1] + a[2]);
  double z1 = (gain - b[0]) * x.front(), z2 = (b[2] - a[2] * gain) * x.front();
  std::vector<double> y(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    y[i] = b[0] * x[i] + z1;
    z1 = b[1] * x[i] - a[1] * y[i] + z2;
    z2 = b[2] * x[i] - a[2] * y[i];
  }
  return y;
}

}  // namespace

std::vector<double> filtfilt(const Biquad& f, const std::vector<double>& x) {
  constexpr int kPad = 6;  // 3·(filter order), MATLAB's choice
  const int n = static_cast<int>(x.size());
  if (n <= kPad) {
    throw Error(fmt::format("zero-phase filtering needs more than {} samples, got {}", kPad, n));
  }
  std::vector<double> ext;
  ext.reserve(n + 2 * kPad);
  for (int i = kPad; i >= 1; --i) ext.push_back(2 * x[0] - x[i]);
  ext.insert(ext.end(), x.begin(), x.end());
  for (int i = n - 2; i >= n - 1 - kPad; --i) ext.push_back(2 * x[n - 1] - x[i]);
  std::vector<double> y = filter_steady(f, ext);
  std::reverse(y.begin(), y.end());
  y = filter_steady(f, y);
  std::reverse(y.begin(), y.end());
  return {y.begin() + kPad, y.begin() + kPad + n};
}

NotAKnotSpline::NotAKnotSpline(std::vector<double> t, std::vector<double> y)
    : t_(std::move(t)), y_(std::move(y)) {
  const int n = static_cast<int>(t_.size());
  if (n < 4 || static_cast<int>(y_.size()) != n) {
    throw Error(fmt::format("not-a-knot spline: needs at least 4 points and as many values as "
                            "times (got {} times, {} values)",
                            n, y_.size()));
  }
  for (int i = 1; i < n; ++i) {
    if (!(t_[i] > t_[i - 1])) throw Error(fmt::format("not-a-knot spline: times must increase (point {})", i + 1));
  }
  // Unknowns: second derivatives M_i. Interior rows: C² continuity; end rows: the third
  // derivative is continuous at the second and the second-to-last knots (not-a-knot).
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd r = Eigen::VectorXd::Zero(n);
  auto h = [&](int i) { return t_[i + 1] - t_[i]; };
  for (int i = 1; i + 1 < n; ++i) {
    A(i, i - 1) = h(i - 1);
    A(i, i) = 2 * (h(i - 1) + h(i));
    A(i, i + 1) = h(i);
    r(i) = 6 * ((y_[i + 1] - y_[i]) / h(i) - (y_[i] - y_[i - 1]) / h(i - 1));
  }
  A(0, 0) = -1 / h(0);
  A(0, 1) = 1 / h(0) + 1 / h(1);
  A(0, 2) = -1 / h(1);
  A(n - 1, n - 3) = -1 / h(n - 3);
  A(n - 1, n - 2) = 1 / h(n - 3) + 1 / h(n - 2);
  A(n - 1, n - 1) = -1 / h(n - 2);
  const Eigen::VectorXd m = A.partialPivLu().solve(r);
  m_.assign(m.data(), m.data() + n);
}

double NotAKnotSpline::eval(double t, int order) const {
  const int n = static_cast<int>(t_.size());
  int i = static_cast<int>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
  i = std::clamp(i, 0, n - 2);  // outside: extend the end cubics
  const double h = t_[i + 1] - t_[i];
  const double A = (t_[i + 1] - t) / h, B = (t - t_[i]) / h;
  const double c0 = m_[i], c1 = m_[i + 1];
  switch (order) {
    case 0:
      return A * y_[i] + B * y_[i + 1] + ((A * A * A - A) * c0 + (B * B * B - B) * c1) * h * h / 6;
    case 1:
      return (y_[i + 1] - y_[i]) / h - (3 * A * A - 1) * h / 6 * c0 + (3 * B * B - 1) * h / 6 * c1;
    default:
      return A * c0 + B * c1;
  }
}

}  // namespace gaitopt
