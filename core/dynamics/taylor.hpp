#pragma once
// Taylor2<S>: a quantity and its first and second time derivatives (f, ḟ, f̈). Evaluating a
// kinematic chain on Taylor2 coordinates (q, q̇, q̈) gives every pose together with its
// velocity and acceleration, so no velocity or bias-acceleration formulas are written by hand
// for joints whose transforms are arbitrary functions of the coordinates.

#include <cmath>

namespace gaitopt {

template <class S>
struct Taylor2 {
  S v, d, dd;  ///< value, first and second time derivative
  Taylor2() : v(0.0), d(0.0), dd(0.0) {}
  Taylor2(double c) : v(c), d(0.0), dd(0.0) {}  // NOLINT: constants mix freely
  Taylor2(S value, S first, S second) : v(value), d(first), dd(second) {}
};

template <class S>
Taylor2<S> operator+(const Taylor2<S>& a, const Taylor2<S>& b) { return {a.v + b.v, a.d + b.d, a.dd + b.dd}; }
template <class S>
Taylor2<S> operator-(const Taylor2<S>& a, const Taylor2<S>& b) { return {a.v - b.v, a.d - b.d, a.dd - b.dd}; }
template <class S>
Taylor2<S> operator-(const Taylor2<S>& a) { return {-a.v, -a.d, -a.dd}; }
// (ab)' = a'b + ab', (ab)'' = a''b + 2a'b' + ab''
template <class S>
Taylor2<S> operator*(const Taylor2<S>& a, const Taylor2<S>& b) {
  return {a.v * b.v, a.d * b.v + a.v * b.d, a.dd * b.v + S(2.0) * (a.d * b.d) + a.v * b.dd};
}
template <class S>
Taylor2<S> operator*(double c, const Taylor2<S>& a) { return {c * a.v, c * a.d, c * a.dd}; }
template <class S>
Taylor2<S>& operator+=(Taylor2<S>& a, const Taylor2<S>& b) { return a = a + b; }

// f(a)' = f'(a) a', f(a)'' = f''(a) a'² + f'(a) a''
template <class S>
Taylor2<S> sin(const Taylor2<S>& a) {
  using std::cos;
  using std::sin;
  const S s = sin(a.v), c = cos(a.v);
  return {s, c * a.d, c * a.dd - s * (a.d * a.d)};
}
template <class S>
Taylor2<S> cos(const Taylor2<S>& a) {
  using std::cos;
  using std::sin;
  const S s = sin(a.v), c = cos(a.v);
  return {c, -(s * a.d), -(s * a.dd) - c * (a.d * a.d)};
}

}  // namespace gaitopt
