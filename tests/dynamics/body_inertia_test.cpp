// Rigid-body inertias: which matrices are one, and the closest one to a matrix that is not.

#include "core/dynamics/body_inertia.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gaitopt {
namespace {

Mat3<double> diagonal(double a, double b, double c) {
  Mat3<double> I;
  I.m[0][0] = a;
  I.m[1][1] = b;
  I.m[2][2] = c;
  return I;
}

Mat3<double> product(const Mat3<double>& A, const Mat3<double>& B) {
  Mat3<double> C;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) C.m[i][j] += A.m[i][k] * B.m[k][j];
  return C;
}

Mat3<double> transposed(const Mat3<double>& A) {
  Mat3<double> T;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) T.m[i][j] = A.m[j][i];
  return T;
}

// A rotation by 0.7 rad about (1, 2, 2)/3 (Rodrigues).
Mat3<double> rotation() {
  const double k[3] = {1.0 / 3, 2.0 / 3, 2.0 / 3}, t = 0.7;
  Mat3<double> K;
  K.m[0][1] = -k[2], K.m[0][2] = k[1], K.m[1][0] = k[2], K.m[1][2] = -k[0], K.m[2][0] = -k[1],
  K.m[2][1] = k[0];
  const Mat3<double> K2 = product(K, K);
  Mat3<double> R = Mat3<double>::identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      R.m[i][j] += std::sin(t) * K.m[i][j] + (1 - std::cos(t)) * K2.m[i][j];
  return R;
}

TEST(BodyInertia, ARigidBodysInertiaIsKeptBitForBit) {
  Mat3<double> I = diagonal(0.0815, 0.0815, 0.0445);
  I.m[0][1] = I.m[1][0] = 1e-3;
  const Mat3<double> J = nearest_rigid_body_inertia(I);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_EQ(J.m[i][j], I.m[i][j]);
  // On the boundary (a flat body, I_3 = I_1 + I_2) and a point mass's zero inertia too.
  const Mat3<double> flat = nearest_rigid_body_inertia(diagonal(0.1, 0.2, 0.30000000000000004));
  EXPECT_EQ(flat.m[2][2], 0.30000000000000004);
  EXPECT_EQ(nearest_rigid_body_inertia(diagonal(0, 0, 0)).m[0][0], 0);
}

// The 2022 model's toes: Izz above Ixx + Iyy. The second moment of mass along z,
// (Ixx + Iyy − Izz)/2, is negative; made zero, Izz stays and Ixx, Iyy rise by half the excess.
TEST(BodyInertia, AViolatedTriangleInequalityFlattensTheBodyAlongThatAxis) {
  const double a = 6.8896770091018202e-05, b = 0.0001377935401820364, c = 0.00068896770091018207;
  const Mat3<double> J = nearest_rigid_body_inertia(diagonal(a, b, c));
  const double half = (c - a - b) / 2;
  EXPECT_NEAR(J.m[0][0], a + half, 1e-18);
  EXPECT_NEAR(J.m[1][1], b + half, 1e-18);
  EXPECT_NEAR(J.m[2][2], c, 1e-18);
  EXPECT_EQ(J.m[0][1], 0);
  EXPECT_EQ(J.m[0][2], 0);
  EXPECT_EQ(J.m[1][2], 0);
  const auto p = principal_moments(J);
  EXPECT_LE(p[2], p[0] + p[1] + 1e-18);

  // The same body rotated: the result is the rotated result (the principal axes are kept).
  const Mat3<double> R = rotation();
  const Mat3<double> rotated =
      nearest_rigid_body_inertia(product(product(R, diagonal(a, b, c)), transposed(R)));
  const Mat3<double> expected = product(product(R, diagonal(a + half, b + half, c)), transposed(R));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(rotated.m[i][j], expected.m[i][j], 1e-17) << i << j;
}

// A negative principal moment (a sign slip): every negative second moment becomes zero.
TEST(BodyInertia, ANegativeMomentGivesAValidInertia) {
  const Mat3<double> J = nearest_rigid_body_inertia(diagonal(-0.01, 0.05, 0.05));
  // S = (0.045 + 0.01, 0.045 − 0.05, 0.045 − 0.05) = (0.055, −0.005, −0.005) → (0.055, 0, 0).
  EXPECT_NEAR(J.m[0][0], 0, 1e-17);
  EXPECT_NEAR(J.m[1][1], 0.055, 1e-17);
  EXPECT_NEAR(J.m[2][2], 0.055, 1e-17);
  const auto p = principal_moments(J);
  EXPECT_GE(p[0], -1e-17);
  EXPECT_LE(p[2], p[0] + p[1] + 1e-17);
}

}  // namespace
}  // namespace gaitopt
