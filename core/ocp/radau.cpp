#include "core/ocp/radau.hpp"

#include <cmath>

namespace gaitopt {
namespace {

// Monomial coefficients (ascending powers) of the Lagrange basis polynomial l_j.
std::array<double, RadauScheme::kNodes> lagrange_coefficients(
    const std::array<double, RadauScheme::kNodes>& tau, int j) {
  std::array<double, RadauScheme::kNodes> p{};
  p[0] = 1.0;
  int degree = 0;
  for (int m = 0; m < RadauScheme::kNodes; ++m) {
    if (m == j) continue;
    const double denom = tau[j] - tau[m];
    // p(t) <- p(t) * (t - tau_m) / denom
    for (int k = degree + 1; k >= 0; --k) {
      const double shifted = k > 0 ? p[k - 1] : 0.0;
      p[k] = (shifted - tau[m] * p[k]) / denom;
    }
    ++degree;
  }
  return p;
}

RadauScheme make_radau3() {
  RadauScheme s;
  const double r6 = std::sqrt(6.0);
  s.tau = {0.0, (4.0 - r6) / 10.0, (4.0 + r6) / 10.0, 1.0};
  for (int j = 0; j < RadauScheme::kNodes; ++j) {
    const auto p = lagrange_coefficients(s.tau, j);
    for (int r = 0; r < RadauScheme::kNodes; ++r) {
      double derivative = 0.0, power = 1.0;  // Σ k p_k t^(k-1)
      for (int k = 1; k < RadauScheme::kNodes; ++k) {
        derivative += k * p[k] * power;
        power *= s.tau[r];
      }
      s.C[j][r] = derivative;
    }
    double at_one = 0.0, integral = 0.0;
    for (int k = 0; k < RadauScheme::kNodes; ++k) {
      at_one += p[k];
      integral += p[k] / (k + 1);
    }
    s.D[j] = at_one;
    s.B[j] = integral;
  }
  return s;
}

}  // namespace

const RadauScheme& radau3() {
  static const RadauScheme scheme = make_radau3();
  return scheme;
}

}  // namespace gaitopt
