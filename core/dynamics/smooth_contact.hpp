#pragma once
// Smooth sphere–half-space contact (Hunt–Crossley with tanh transitions), docs/formulation.md §2.2
// and Simbody's SmoothSphereHalfSpaceForce (Serrancolí, Falisse et al.), templated on the
// scalar.
//
// The half space is the ground region below the plane n·x = offset (n the unit normal, out of
// the ground). With the sphere's centre c and radius R: deepest point P0 = c − R n,
// indentation δ = offset − n·P0; force application point P = P0 + ½ δ n (fixed in the body at
// this instant), its ground velocity v, indentation rate δ̇ = −n·v, tangential velocity
// v_t = v − (n·v) n.
//   k = ½ E^(2/3);  f_H = (4/3) k √(R k) (δ² + ε)^(3/4)
//   f_n = f_H (1 + (3/2) c δ̇) (½ + ½ tanh(b_d δ)) (½ + ½ tanh(b_v (δ̇ + 2/(3c))))
//   v_s = √(|v_t|² + ε);  r = v_s / v_trans
//   f_f = f_n (min(r, 1) (μ_d + 2(μ_s − μ_d)/(1 + r²)) + μ_v v_s)
//   F = f_n n − f_f v_t / v_s, applied at P, on the sphere's body.
// min(r, 1) is the paper's (and Simbody's) plain minimum, non-smooth at r = 1; the default
// here is a smooth minimum ½(r + 1 − √((r − 1)² + ε_min)), within √ε_min/2 of it.

#include <cmath>
#include <string>
#include <type_traits>

#include "core/common/select.hpp"
#include "core/dynamics/spatial.hpp"

namespace gaitopt {

struct SmoothContactParameters {
  double stiffness = 1e6;            ///< E, plane-strain modulus [N/m²]
  double dissipation = 2.0;          ///< c [s/m]
  double static_friction = 0.8;      ///< μ_s
  double dynamic_friction = 0.8;     ///< μ_d
  double viscous_friction = 0.5;     ///< μ_v [s/m]
  double transition_velocity = 0.2;  ///< v_trans [m/s]
  double epsilon = 1e-5;             ///< ε: keeps √ and derivatives away from zero (Simbody's cf)
  double hertz_smoothing = 300;      ///< b_d [1/m]
  double hunt_crossley_smoothing = 50;  ///< b_v [s/m]
  bool paper_friction_min = false;   ///< true: plain min(r, 1) as the paper and Simbody
  double smooth_min_epsilon = 1e-4;  ///< ε_min of the smooth minimum
};

/// A contact sphere fixed in a body against the ground half space.
struct ContactSphere {
  std::string name;
  int body = -1;
  Vec3<double> center{0, 0, 0};  ///< p_BC_B [m]
  double radius = 0;             ///< [m]
  SmoothContactParameters parameters;
  Vec3<double> normal{0, 1, 0};  ///< ground half-space normal, out of the ground
  double offset = 0;             ///< the plane n·x = offset
};

template <class S>
struct ContactForce {
  Vec3<S> force_G;  ///< on the sphere's body [N]
  Vec3<S> point_G;  ///< application point P in ground
  Vec3<S> point_B;  ///< P in the body frame (for PointForce)
  S indentation;    ///< δ [m]
};

/// The contact force of a sphere (centre p_BC_B, radius) fixed in body B, whose pose is
/// (R_GB, p_GB) and whose velocity is ω_G (angular) and v_GB (origin), on a ground half space.
/// Centre and radius are scalars of the evaluation, so that a calibrated contact model can make
/// them decision variables.
template <class S>
ContactForce<S> smooth_sphere_half_space(const Mat3<S>& R_GB, const Vec3<S>& p_GB,
                                         const Vec3<S>& w_G, const Vec3<S>& v_GB,
                                         const Vec3<S>& p_BC_B, const S& radius,
                                         const SmoothContactParameters& k,
                                         const Vec3<double>& normal = {0, 1, 0},
                                         double offset = 0.0) {
  using std::fmin;
  using std::pow;
  using std::sqrt;
  const Vec3<S> n{S(normal.x), S(normal.y), S(normal.z)};
  const Vec3<S> c_G = p_GB + R_GB * p_BC_B;
  const Vec3<S> P0 = c_G - radius * n;
  const S delta = S(offset) - dot(n, P0);
  const Vec3<S> P = P0 + (S(0.5) * delta) * n;
  const Vec3<S> v = v_GB + cross(w_G, P - p_GB);
  const S delta_dot = -dot(n, v);
  const Vec3<S> v_t = v - dot(n, v) * n;

  const double kk = 0.5 * std::pow(k.stiffness, 2.0 / 3.0);
  const S f_hertz = S(4.0 / 3.0 * kk) * sqrt(radius * S(kk)) * pow(delta * delta + S(k.epsilon), S(0.75));
  const S f_hertz_smooth = f_hertz * (S(0.5) + S(0.5) * stable_tanh<S>(S(k.hertz_smoothing) * delta));
  const S f_hc = f_hertz_smooth * (S(1.0) + S(1.5 * k.dissipation) * delta_dot);
  const S f_n = f_hc * (S(0.5) + S(0.5) * stable_tanh<S>(S(k.hunt_crossley_smoothing) *
                                                 (delta_dot + S(2.0 / (3.0 * k.dissipation)))));

  const S v_slip = sqrt(dot(v_t, v_t) + S(k.epsilon));
  const S r = v_slip / S(k.transition_velocity);
  const S r_min = k.paper_friction_min
                      ? S(fmin(r, S(1.0)))
                      : S(0.5) * (r + S(1.0) - sqrt((r - S(1.0)) * (r - S(1.0)) + S(k.smooth_min_epsilon)));
  const S mu = r_min * (S(k.dynamic_friction) +
                        S(2.0 * (k.static_friction - k.dynamic_friction)) / (S(1.0) + r * r)) +
               S(k.viscous_friction) * v_slip;
  const S f_f = f_n * mu;

  ContactForce<S> out;
  out.force_G = f_n * n - (f_f / v_slip) * v_t;
  out.point_G = P;
  out.point_B = transpose(R_GB) * (P - p_GB);
  out.indentation = delta;
  return out;
}

/// The same for a sphere of fixed centre and radius (for S = double the general form is this).
// (A constraint in C++17 spelling: the Simbody oracle tests compile this header as C++17.)
template <class S, std::enable_if_t<!std::is_same_v<S, double>, int> = 0>
ContactForce<S> smooth_sphere_half_space(const Mat3<S>& R_GB, const Vec3<S>& p_GB,
                                         const Vec3<S>& w_G, const Vec3<S>& v_GB,
                                         const Vec3<double>& p_BC_B, double radius,
                                         const SmoothContactParameters& k,
                                         const Vec3<double>& normal = {0, 1, 0},
                                         double offset = 0.0) {
  return smooth_sphere_half_space<S>(R_GB, p_GB, w_G, v_GB,
                                     Vec3<S>{S(p_BC_B.x), S(p_BC_B.y), S(p_BC_B.z)}, S(radius),
                                     k, normal, offset);
}

}  // namespace gaitopt
