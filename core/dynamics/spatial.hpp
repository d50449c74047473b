#pragma once
// Small 3-vectors and 3×3 matrices templated on the scalar (double, Sym, adouble, Taylor2),
// for multibody kinematics. Naming: p_AB_C is the position of point B from A expressed in C;
// R_AB maps coordinates in frame B to frame A.

#include <cmath>
#include <type_traits>

namespace gaitopt {

template <class S>
struct Vec3 {
  S x, y, z;
  Vec3() : x(0.0), y(0.0), z(0.0) {}
  Vec3(S a, S b, S c) : x(a), y(b), z(c) {}
  template <class T>
  explicit Vec3(const Vec3<T>& o) : x(o.x), y(o.y), z(o.z) {}
  const S& operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  S& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
};

template <class S>
Vec3<S> operator+(const Vec3<S>& a, const Vec3<S>& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class S>
Vec3<S> operator-(const Vec3<S>& a, const Vec3<S>& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class S>
Vec3<S> operator-(const Vec3<S>& a) { return {-a.x, -a.y, -a.z}; }
/// Scalar × vector; the scalar may be any type convertible to S (e.g. ADOL-C's expression
/// temporaries, or a double for a Sym vector).
template <class S, class U, class = std::enable_if_t<std::is_convertible_v<const U&, S>>>
Vec3<S> operator*(const U& s, const Vec3<S>& a) {
  const S k(s);
  return {k * a.x, k * a.y, k * a.z};
}
template <class S>
S dot(const Vec3<S>& a, const Vec3<S>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class S>
Vec3<S> cross(const Vec3<S>& a, const Vec3<S>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

template <class S>
struct Mat3 {
  S m[3][3];
  Mat3() {
    for (auto& row : m)
      for (auto& v : row) v = S(0.0);
  }
  static Mat3 identity() {
    Mat3 r;
    r.m[0][0] = r.m[1][1] = r.m[2][2] = S(1.0);
    return r;
  }
  template <class T>
  explicit Mat3(const Mat3<T>& o) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[i][j] = S(o.m[i][j]);
  }
};

template <class S>
Vec3<S> operator*(const Mat3<S>& A, const Vec3<S>& v) {
  return {A.m[0][0] * v.x + A.m[0][1] * v.y + A.m[0][2] * v.z,
          A.m[1][0] * v.x + A.m[1][1] * v.y + A.m[1][2] * v.z,
          A.m[2][0] * v.x + A.m[2][1] * v.y + A.m[2][2] * v.z};
}
template <class S>
Mat3<S> operator*(const Mat3<S>& A, const Mat3<S>& B) {
  Mat3<S> C;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) C.m[i][j] = A.m[i][0] * B.m[0][j] + A.m[i][1] * B.m[1][j] + A.m[i][2] * B.m[2][j];
  return C;
}
template <class S>
Mat3<S> transpose(const Mat3<S>& A) {
  Mat3<S> T;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) T.m[i][j] = A.m[j][i];
  return T;
}

/// Rotation by angle about a unit axis (Rodrigues): R = I cos θ + sin θ [a]× + (1 − cos θ) a aᵀ.
template <class S>
Mat3<S> axis_rotation(const Vec3<double>& a, const S& angle) {
  using std::cos;
  using std::sin;
  const S c = cos(angle), s = sin(angle);
  const S t = S(1.0) - c;
  const S x(a.x), y(a.y), z(a.z), xx(a.x * a.x), yy(a.y * a.y), zz(a.z * a.z), xy(a.x * a.y),
      xz(a.x * a.z), yz(a.y * a.z);
  Mat3<S> R;
  R.m[0][0] = c + t * xx;
  R.m[0][1] = t * xy - s * z;
  R.m[0][2] = t * xz + s * y;
  R.m[1][0] = t * xy + s * z;
  R.m[1][1] = c + t * yy;
  R.m[1][2] = t * yz - s * x;
  R.m[2][0] = t * xz - s * y;
  R.m[2][1] = t * yz + s * x;
  R.m[2][2] = c + t * zz;
  return R;
}

/// Body-fixed X–Y–Z rotation (OpenSim's frame `orientation` convention).
inline Mat3<double> body_fixed_xyz(const Vec3<double>& angles) {
  return axis_rotation<double>({1, 0, 0}, angles.x) * axis_rotation<double>({0, 1, 0}, angles.y) *
         axis_rotation<double>({0, 0, 1}, angles.z);
}

/// The vector of a skew-symmetric matrix W = [w]× (its antisymmetric part, for robustness).
template <class S>
Vec3<S> vee(const Mat3<S>& W) {
  return {S(0.5) * (W.m[2][1] - W.m[1][2]), S(0.5) * (W.m[0][2] - W.m[2][0]),
          S(0.5) * (W.m[1][0] - W.m[0][1])};
}

}  // namespace gaitopt
