#include "core/dynamics/body_inertia.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace gaitopt {
namespace {

Eigen::Matrix3d eigen_of(const Mat3<double>& I) {
  Eigen::Matrix3d J;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) J(i, j) = I.m[i][j];
  return J;
}

}  // namespace

std::array<double, 3> principal_moments(const Mat3<double>& I) {
  const Eigen::Vector3d p =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(eigen_of(I), Eigen::EigenvaluesOnly)
          .eigenvalues();
  return {p[0], p[1], p[2]};
}

Mat3<double> nearest_rigid_body_inertia(const Mat3<double>& I, double tolerance) {
  const Eigen::Matrix3d J = eigen_of(I);
  const Eigen::Matrix3d S = 0.5 * J.trace() * Eigen::Matrix3d::Identity() - J;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(S);
  const Eigen::Vector3d s = eig.eigenvalues();  // ascending
  const std::array<double, 3> moments = principal_moments(I);
  const double scale = std::abs(moments[0]) + std::abs(moments[1]) + std::abs(moments[2]);
  if (s[0] >= -tolerance * scale) return I;
  const Eigen::Matrix3d V = eig.eigenvectors();
  const Eigen::Matrix3d S_kept = V * s.cwiseMax(0.0).asDiagonal() * V.transpose();
  const Eigen::Matrix3d K = S_kept.trace() * Eigen::Matrix3d::Identity() - S_kept;
  Mat3<double> out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.m[i][j] = 0.5 * (K(i, j) + K(j, i));
  return out;
}

}  // namespace gaitopt
