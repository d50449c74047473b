#pragma once
// select_less(x, t, a, b) = (x < t ? a : b) for every scalar a model may run on. Models branch
// on values only through it (or smooth approximations), so a traced graph or tape stays valid
// on both sides of the branch: Sym records an if_else node, ADOL-C a condassign, and the
// dependency scalar keeps both operands' dependencies. Overloads for Sym, DependencyScalar and
// adouble live beside those types and are found by argument-dependent lookup.

#include <cmath>

namespace gaitopt {

inline double select_less(double x, double t, double a, double b) { return x < t ? a : b; }

/// tanh with its argument clamped to ±20, where tanh is ±1 to double precision: the smooth
/// switches of contact and metabolic models then stay finite for any state in every scalar
/// type (ADOL-C's tanh goes through exp(2x), which overflows to NaN beyond x ≈ 355).
template <class S>
S stable_tanh(const S& x) {
  using std::fmax;
  using std::fmin;
  using std::tanh;
  return tanh(fmin(fmax(x, S(-20.0)), S(20.0)));
}

}  // namespace gaitopt
