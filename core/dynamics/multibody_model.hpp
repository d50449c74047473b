#pragma once
// An immutable multibody tree: bodies, and one joint per body connecting it to its parent
// (ground = -1). Every joint is the general OpenSim CustomJoint (docs/formulation.md §3.1): three
// rotations about given axes, successive and body-fixed, then three translations along axes
// of the parent-side joint frame F, each a function of the coordinates. PinJoint, PlanarJoint,
// WeldJoint and FreeJoint are special cases.
//
// Frames of joint i: P (parent body), F (fixed in P: X_PF), M (fixed in the child body B:
// X_BM). The joint transform X_FM(q) has R_FM = R(a1, f1)·R(a2, f2)·R(a3, f3) and origin
// p_FM_F = Σ_k f_{3+k} t_k.

#include <string>
#include <vector>

#include "core/common/spline.hpp"
#include "core/dynamics/spatial.hpp"

namespace gaitopt {

/// A function of one coordinate used by a transform axis.
struct AxisFunction {
  enum class Kind { kConstant, kLinear, kPolynomial, kSpline };
  Kind kind = Kind::kConstant;
  int coordinate = -1;               ///< index into MultibodyModel::coordinates (unused: constant)
  std::vector<double> coefficients;  ///< constant {c}; linear {slope, intercept};
                                     ///< polynomial {c0, c1, …} (ascending powers); spline: none
  SimmSpline spline{};               ///< kSpline: OpenSim's SimmSpline / NaturalCubicSpline
};

struct TransformAxis {
  Vec3<double> axis{0, 0, 0};  ///< unit vector (rotations: in the rotated frame; translations: in F)
  AxisFunction function;       ///< a constant zero when the axis is unused
};

struct Transform {
  Mat3<double> R = Mat3<double>::identity();
  Vec3<double> p{0, 0, 0};
};

struct Joint {
  std::string name;
  int parent = -1;  ///< parent body, -1 = ground
  int child = -1;   ///< child body
  Transform X_PF, X_BM;
  TransformAxis axes[6];  ///< rotation1..3, translation1..3
};

struct Body {
  std::string name;
  double mass = 0;
  Vec3<double> com{0, 0, 0};         ///< p_BoBc_B [m]
  Mat3<double> inertia;              ///< about the COM, in B [kg·m²]
};

/// The symmetric inertia matrix from (Ixx, Iyy, Izz, Ixy, Ixz, Iyz), OpenSim's order.
inline Mat3<double> inertia_from_moments(const double I[6]) {
  Mat3<double> J;
  J.m[0][0] = I[0];
  J.m[1][1] = I[1];
  J.m[2][2] = I[2];
  J.m[0][1] = J.m[1][0] = I[3];
  J.m[0][2] = J.m[2][0] = I[4];
  J.m[1][2] = J.m[2][1] = I[5];
  return J;
}

struct Coordinate {
  std::string name;
  double default_value = 0;
  double range_min = -1e20, range_max = 1e20;
  bool locked = false;     ///< held at default_value; not a degree of freedom
  bool rotational = true;  ///< radians (else meters)
};

struct MultibodyModel {
  std::string name;
  std::vector<Body> bodies;
  std::vector<Joint> joints;  ///< in an order where parents come before children
  std::vector<Coordinate> coordinates;
  Vec3<double> gravity{0, -9.81, 0};

  /// Indices of the unlocked coordinates: the degrees of freedom, in coordinate order.
  std::vector<int> dofs() const;
  /// Per coordinate: whether it moves the floating base (an axis of a joint on ground).
  std::vector<bool> floating_base_coordinates() const;
  int body_index(const std::string& name) const;  ///< -1 when absent
  double total_mass() const;                      ///< Σ body masses [kg]
};

}  // namespace gaitopt
