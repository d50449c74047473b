#pragma once
// Inverse dynamics of a planar serial chain of rigid links on pin joints (rotations about +z),
// templated on the scalar type so it can be evaluated, differentiated and traced.
//
// Conventions (docs/formulation.md §1.1): joint 1 connects ground at the origin to link 1; joint i
// sits on link i-1 at distance L_{i-1} along its axis. q_i is the relative angle of link i
// with respect to link i-1; the absolute angle is θ_i = Σ_{j≤i} q_j, and q = 0 puts every
// link along +y. The unit vector along link i, expressed in ground, is
// e_i = (-sin θ_i, cos θ_i); its derivative direction is n_i = (-cos θ_i, -sin θ_i).

#include <cmath>
#include <vector>

#include "core/common/scratch.hpp"

namespace gaitopt {

struct PlanarLink {
  double mass = 0;     ///< [kg]
  double com = 0;      ///< distance from the proximal joint to the COM along the link [m]
  double inertia = 0;  ///< I_zz about the COM [kg·m²]
  double length = 0;   ///< distance from the proximal joint to the next joint [m]
};

/// Joint torques τ (dim n) = M(q)q̈ + c(q,q̇) − Σ_i J_{C_i}ᵀ F_i, the residual that
/// Simbody's calcResidualForceIgnoringConstraints returns, where F_i (dim 2, ground frame)
/// is the applied force at the COM of link i. Recursive Newton–Euler: accelerations outward
/// from the ground, forces inward from the tip.
///
/// `force_per_mass` is the applied force per unit mass, the same on every link
/// (gravity plus a d'Alembert force of a moving base), [N/kg] in ground.
template <class S>
void planar_chain_inverse_dynamics(const std::vector<PlanarLink>& links, const S* q,
                                   const S* qdot, const S* qddot, const S force_per_mass[2],
                                   S* tau) {
  using std::cos;
  using std::sin;
  const int n = static_cast<int>(links.size());
  Scratch<S> scratch;
  S* ex = scratch.take(n);
  S* ey = scratch.take(n);
  S* alpha = scratch.take(n);
  S* ac_x = scratch.take(n);
  S* ac_y = scratch.take(n);

  // Outward pass: absolute angle θ_i, rate ω_i, acceleration α_i and the COM acceleration
  // a_Ci_G = a_Ji_G + c_i (α_i n_i − ω_i² e_i), with a_J1_G = 0 (the base is fixed; its motion
  // enters as an applied force).
  S theta(0.0), w(0.0), a(0.0), aj_x(0.0), aj_y(0.0);
  for (int i = 0; i < n; ++i) {
    theta = theta + q[i];
    w = w + qdot[i];
    a = a + qddot[i];
    ex[i] = -sin(theta);
    ey[i] = cos(theta);
    alpha[i] = a;
    // n_i = (-ey_i, ex_i) written with e_i's components: (-cos θ, -sin θ).
    const S tx = a * (-ey[i]) - w * w * ex[i];
    const S ty = a * ex[i] - w * w * ey[i];
    ac_x[i] = aj_x + links[i].com * tx;
    ac_y[i] = aj_y + links[i].com * ty;
    aj_x = aj_x + links[i].length * tx;
    aj_y = aj_y + links[i].length * ty;
  }

  // Inward pass. f_i: force of link i-1 on link i at joint i; τ_i: its moment.
  //   f_i = m_i (a_Ci − g) + f_{i+1}
  //   τ_i = I_i α_i + (c_i e_i) × m_i (a_Ci − g) + (L_i e_i) × f_{i+1} + τ_{i+1}
  S f_x(0.0), f_y(0.0), torque(0.0);
  for (int i = n - 1; i >= 0; --i) {
    const PlanarLink& L = links[i];
    const S net_x = L.mass * (ac_x[i] - force_per_mass[0]);
    const S net_y = L.mass * (ac_y[i] - force_per_mass[1]);
    torque = torque + L.inertia * alpha[i] + L.com * (ex[i] * net_y - ey[i] * net_x) +
             L.length * (ex[i] * f_y - ey[i] * f_x);
    f_x = f_x + net_x;
    f_y = f_y + net_y;
    tau[i] = torque;
  }
}

}  // namespace gaitopt
