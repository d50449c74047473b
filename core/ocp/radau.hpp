#pragma once
// Legendre–Radau (right Radau) collocation coefficients, docs/formulation.md §0.1.

#include <array>

namespace gaitopt {

/// Coefficients of the 3rd-order Radau scheme on the interval-local nodes
/// tau = [0, (4-√6)/10, (4+√6)/10, 1] with the Lagrange basis l_j on those 4 nodes.
struct RadauScheme {
  static constexpr int kDegree = 3;
  static constexpr int kNodes = kDegree + 1;

  std::array<double, kNodes> tau{};                      ///< node positions in [0, 1]
  std::array<std::array<double, kNodes>, kNodes> C{};   ///< C[j][r] = l_j'(tau_r)
  std::array<double, kNodes> D{};                        ///< D[j] = l_j(1) (continuity)
  std::array<double, kNodes> B{};                        ///< B[j] = ∫_0^1 l_j (quadrature)
};

/// The scheme computed from its nodes (so the tables in docs/formulation.md §0.1 are a test, not an input).
const RadauScheme& radau3();

}  // namespace gaitopt
