#pragma once
// select_less(x, t, a, b) = (x < t ? a : b) for every scalar a model may run on. Models branch
// on values only through it (or smooth approximations), so a traced graph or tape stays valid
// on both sides of the branch: Sym records an if_else node, ADOL-C a condassign, and the
// dependency scalar keeps both operands' dependencies. Overloads for Sym, DependencyScalar and
// adouble live beside those types and are found by argument-dependent lookup.

namespace gaitopt {

inline double select_less(double x, double t, double a, double b) { return x < t ? a : b; }

}  // namespace gaitopt
