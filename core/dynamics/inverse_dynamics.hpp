#pragma once
// Inverse dynamics of a MultibodyModel, templated on the scalar: generalized forces
// τ = M(q) q̈ + c(q, q̇) − (gravity and external forces), the residual Simbody's
// calcResidualForceIgnoringConstraints returns.
//
// Outward pass: each body's pose is composed from its parent's as a Taylor2 series in time
// (value, first, second derivative), which gives angular velocity ω, angular acceleration α
// and COM acceleration a_C in ground for joints whose transforms are any functions of the
// coordinates. Inward pass: the net force F and moment about the ground origin M_O of every
// subtree; the generalized force of coordinate k is the subtree wrench projected on the
// joint's partial velocities: τ_k = ∂ω/∂q̇_k · (M_O − p_GM × F) + ∂v_M/∂q̇_k · F.

#include <algorithm>
#include <vector>

#include "core/dynamics/multibody_model.hpp"
#include "core/dynamics/taylor.hpp"

namespace gaitopt {

/// A force applied at a point fixed in a body.
template <class S>
struct PointForce {
  int body = -1;
  Vec3<S> point_B;  ///< p_BoP_B
  Vec3<S> force_G;  ///< in ground [N]
};

namespace detail {

/// A spline's value at v for any scalar (the segment chosen by select_less).
template <class T>
T spline_value(const SimmSpline& s, const T& v) {
  return s(v);
}
/// On a time series q(t): (S(q), S'(q) q̇, S''(q) q̇² + S'(q) q̈) with the exact derivatives of
/// q's segment, so joint velocities and accelerations need no differentiation of the branches.
template <class S>
Taylor2<S> spline_value(const SimmSpline& s, const Taylor2<S>& q) {
  S f(0.0), df(0.0), ddf(0.0);
  s.evaluate(q.v, f, df, ddf);
  return {f, df * q.d, ddf * (q.d * q.d) + df * q.dd};
}

/// An axis function's value for coordinates c (any scalar: double, Sym, Taylor2, …).
template <class T>
T axis_value(const AxisFunction& f, const std::vector<T>& c) {
  switch (f.kind) {
    case AxisFunction::Kind::kConstant:
      return T(f.coefficients.empty() ? 0.0 : f.coefficients[0]);
    case AxisFunction::Kind::kLinear:
      return T(f.coefficients[0]) * c[f.coordinate] + T(f.coefficients[1]);
    case AxisFunction::Kind::kPolynomial: {
      T r(0.0);
      for (auto it = f.coefficients.rbegin(); it != f.coefficients.rend(); ++it) {
        r = r * c[f.coordinate] + T(*it);
      }
      return r;
    }
    case AxisFunction::Kind::kSpline:
      return spline_value(f.spline, c[f.coordinate]);
  }
  return T(0.0);
}

template <class T>
Vec3<T> constant_vec(const Vec3<double>& v) { return {T(v.x), T(v.y), T(v.z)}; }
template <class T>
Mat3<T> constant_mat(const Mat3<double>& m) {
  Mat3<T> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = T(m.m[i][j]);
  return r;
}

/// X_FM(q) of a joint for coordinates c of any scalar type (Taylor2 gives its rates too).
template <class T>
void joint_transform(const Joint& j, const std::vector<T>& c, Mat3<T>& R_FM, Vec3<T>& p_FM) {
  R_FM = Mat3<T>::identity();
  for (int k = 0; k < 3; ++k) {
    if (j.axes[k].function.kind == AxisFunction::Kind::kConstant &&
        (j.axes[k].function.coefficients.empty() || j.axes[k].function.coefficients[0] == 0.0)) {
      continue;
    }
    R_FM = R_FM * axis_rotation<T>(j.axes[k].axis, axis_value(j.axes[k].function, c));
  }
  p_FM = Vec3<T>();
  for (int k = 3; k < 6; ++k) {
    const T f = axis_value(j.axes[k].function, c);
    const Vec3<double>& t = j.axes[k].axis;
    p_FM = p_FM + Vec3<T>{f * T(t.x), f * T(t.y), f * T(t.z)};
  }
}

template <class S>
Mat3<S> part(const Mat3<Taylor2<S>>& A, int which) {
  Mat3<S> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = which == 0 ? A.m[i][j].v : (which == 1 ? A.m[i][j].d : A.m[i][j].dd);
  return r;
}
template <class S>
Vec3<S> part(const Vec3<Taylor2<S>>& a, int which) {
  auto pick = [which](const Taylor2<S>& t) { return which == 0 ? t.v : (which == 1 ? t.d : t.dd); };
  return {pick(a.x), pick(a.y), pick(a.z)};
}

}  // namespace detail

/// Poses (R_GB, p_GB) of every body for the values of all coordinates (locked ones included).
template <class S>
void body_poses(const MultibodyModel& m, const std::vector<S>& coordinates, std::vector<Mat3<S>>& R_GB,
                std::vector<Vec3<S>>& p_GB) {
  using detail::constant_mat;
  using detail::constant_vec;
  R_GB.assign(m.bodies.size(), Mat3<S>::identity());
  p_GB.assign(m.bodies.size(), Vec3<S>());
  for (const Joint& j : m.joints) {
    const Mat3<S> R_GP = j.parent < 0 ? Mat3<S>::identity() : R_GB[j.parent];
    const Vec3<S> p_GP = j.parent < 0 ? Vec3<S>() : p_GB[j.parent];
    Mat3<S> R_FM;
    Vec3<S> p_FM;
    detail::joint_transform(j, coordinates, R_FM, p_FM);
    const Mat3<S> R_GF = R_GP * constant_mat<S>(j.X_PF.R);
    const Vec3<S> p_GF = p_GP + R_GP * constant_vec<S>(j.X_PF.p);
    const Mat3<S> R_GM = R_GF * R_FM;
    const Mat3<double> R_MB = transpose(j.X_BM.R);
    R_GB[j.child] = R_GM * constant_mat<S>(R_MB);
    p_GB[j.child] = p_GF + R_GF * p_FM + R_GM * constant_vec<S>(-(R_MB * j.X_BM.p));
  }
}

/// τ (dim model.dofs().size()) from q, q̇, q̈ (same dimension, dofs order) and external forces.
template <class S>
void inverse_dynamics(const MultibodyModel& m, const S* q, const S* qdot, const S* qddot,
                      const std::vector<PointForce<S>>& external, S* tau) {
  using T = Taylor2<S>;
  using detail::constant_mat;
  using detail::constant_vec;
  using detail::part;
  const std::vector<int> dofs = m.dofs();
  const int nc = static_cast<int>(m.coordinates.size());
  const int nb = static_cast<int>(m.bodies.size());

  // Coordinates as time series; locked ones are constants.
  std::vector<T> c(nc);
  std::vector<int> dof_of(nc, -1);
  for (int i = 0; i < nc; ++i) c[i] = T(m.coordinates[i].default_value);
  for (std::size_t k = 0; k < dofs.size(); ++k) {
    c[dofs[k]] = T(q[k], qdot[k], qddot[k]);
    dof_of[dofs[k]] = static_cast<int>(k);
  }

  // Outward: poses of every body in ground, as Taylor2 series.
  std::vector<Mat3<T>> R_GB;
  std::vector<Vec3<T>> p_GB;
  body_poses(m, c, R_GB, p_GB);
  // Values of each joint's F frame orientation and M frame origin, for the projections.
  std::vector<Mat3<S>> R_GF_value(m.joints.size());
  std::vector<Vec3<S>> p_GM_value(m.joints.size());
  for (std::size_t ji = 0; ji < m.joints.size(); ++ji) {
    const Joint& j = m.joints[ji];
    const Mat3<S> R_GP = j.parent < 0 ? Mat3<S>::identity() : part(R_GB[j.parent], 0);
    R_GF_value[ji] = R_GP * constant_mat<S>(j.X_PF.R);
    // M's origin is the point p_BM of the child body.
    p_GM_value[ji] = part(p_GB[j.child], 0) + part(R_GB[j.child], 0) * constant_vec<S>(j.X_BM.p);
  }

  // Net force and moment about the ground origin of each body.
  std::vector<Vec3<S>> F(nb), M(nb);
  const Vec3<S> g = constant_vec<S>(m.gravity);
  for (int b = 0; b < nb; ++b) {
    const Body& body = m.bodies[b];
    const Mat3<S> R = part(R_GB[b], 0), Rd = part(R_GB[b], 1), Rdd = part(R_GB[b], 2);
    const Mat3<S> Rt = transpose(R);
    const Vec3<S> w = vee(Rd * Rt);    // [ω]× = Ṙ Rᵀ
    const Vec3<S> al = vee(Rdd * Rt);  // [α]× = antisymmetric part of R̈ Rᵀ
    const Vec3<T> p_C = p_GB[b] + R_GB[b] * constant_vec<T>(body.com);
    const Vec3<S> r_C = part(p_C, 0), a_C = part(p_C, 2);
    const Mat3<S> I_G = R * constant_mat<S>(body.inertia) * Rt;
    const S mass(body.mass);
    Vec3<S> force = mass * (a_C - g);
    Vec3<S> moment_C = I_G * al + cross(w, I_G * w);
    F[b] = force;
    M[b] = cross(r_C, force) + moment_C;
  }
  for (const auto& e : external) {
    const Vec3<S> r = part(p_GB[e.body], 0) + part(R_GB[e.body], 0) * e.point_B;
    F[e.body] = F[e.body] - e.force_G;
    M[e.body] = M[e.body] - cross(r, e.force_G);
  }

  // Inward: subtree sums, children before parents.
  for (int ji = static_cast<int>(m.joints.size()) - 1; ji >= 0; --ji) {
    const Joint& j = m.joints[ji];
    if (j.parent < 0) continue;
    F[j.parent] = F[j.parent] + F[j.child];
    M[j.parent] = M[j.parent] + M[j.child];
  }

  for (std::size_t k = 0; k < dofs.size(); ++k) tau[k] = S(0.0);
  for (std::size_t ji = 0; ji < m.joints.size(); ++ji) {
    const Joint& j = m.joints[ji];
    std::vector<int> used;
    for (const auto& ax : j.axes) {
      const int ci = ax.function.coordinate;
      if (ax.function.kind != AxisFunction::Kind::kConstant && ci >= 0 && dof_of[ci] >= 0 &&
          std::find(used.begin(), used.end(), ci) == used.end()) {
        used.push_back(ci);
      }
    }
    const Vec3<S> M_joint = M[j.child] - cross(p_GM_value[ji], F[j.child]);
    for (int ci : used) {
      // Partial velocities: the joint transform differentiated along coordinate ci alone.
      std::vector<T> seeded(nc);
      for (int i = 0; i < nc; ++i) seeded[i] = T(c[i].v, S(i == ci ? 1.0 : 0.0), S(0.0));
      Mat3<T> R_FM;
      Vec3<T> p_FM;
      detail::joint_transform(j, seeded, R_FM, p_FM);
      const Mat3<S> R = part(R_FM, 0), dR = part(R_FM, 1);
      const Vec3<S> dw_G = R_GF_value[ji] * vee(dR * transpose(R));
      const Vec3<S> dv_G = R_GF_value[ji] * part(p_FM, 1);
      tau[dof_of[ci]] += dot(dw_G, M_joint) + dot(dv_G, F[j.child]);
    }
  }
}

}  // namespace gaitopt
