#pragma once
// De Groote et al. 2016 (Ann Biomed Eng 44:2922) Hill-type muscle with the normalized tendon
// force F̃_T as state and the implicit equilibrium residual, as docs/formulation.md §2.5 states the
// seed paper's code; activation dynamics bounds and Raasch's excitation (§2.6); passive joint
// torques of Anderson & Pandy 2001 (§3.4). Templated on the scalar.

#include <cmath>

namespace gaitopt {

/// Muscle–tendon parameters: max isometric force [N], optimal fiber length [m], tendon slack
/// length [m], pennation at optimal length [rad], max contraction velocity [m/s].
struct MuscleParameters {
  double max_isometric_force = 0, optimal_fiber_length = 0, tendon_slack_length = 0;
  double pennation_angle = 0, max_contraction_velocity = 0;
};

/// Curve constants of De Groote et al. 2016 as the seed paper's code uses them
/// (Faparam, Fvparam, Fpparam; ../shared/data/muscle/DeGroote2016_curve_params.csv).
struct DeGroote2016Curves {
  double active[3][4] = {{0.8144834783, 1.055033429, 0.1623845736, 0.0633034485},
                         {0.4330049844, 0.7167754134, -0.029947117, 0.2003568473},
                         {0.1, 1.0, 0.35355339059327373 /* 0.5·√0.5 */, 0.0}};
  double velocity[4] = {-0.3183234369, -8.1491560435, -0.3741215086, 0.8856440599};
  double passive[2] = {-0.99517205, 53.5981500331};
  double tendon_stiffness = 35.0;  ///< k_T
  double tendon_shift = 0.995;     ///< l̃_T offset in l̃_T = ln(5(F̃_T + 0.25))/k_T + 0.995
  double fiber_damping = 0.01;     ///< d, normalized
  double passive_strain = 0.6;     ///< ε_0 of the passive force–length curve
};

template <class S>
struct HillState {
  S residual;       ///< (a f_l f_v + d ṽ_M + f_pe) cos α − F̃_T, = 0 at equilibrium
  S fiber_length;   ///< l_M [m]
  S fiber_length_normalized, fiber_velocity /* [m/s], + lengthening */, fiber_velocity_normalized;
  S cos_pennation, active_force_length, force_velocity, passive_force;
  S tendon_force;   ///< F_T [N]
};

/// Normalized active force–length: a sum of three Gaussians of l̃_M.
template <class S>
S active_force_length(const S& l, const DeGroote2016Curves& c = {}) {
  using std::exp;
  S f(0.0);
  for (const auto& b : c.active) {
    const S w = S(b[2]) + S(b[3]) * l;
    const S d = l - S(b[1]);
    f += S(b[0]) * exp(S(-0.5) * d * d / (w * w));
  }
  return f;
}

/// Normalized force–velocity, ṽ_M in units of the max contraction velocity (+ lengthening).
template <class S>
S force_velocity(const S& v, const DeGroote2016Curves& c = {}) {
  using std::log;
  using std::sqrt;
  const S x = S(c.velocity[1]) * v + S(c.velocity[2]);
  return S(c.velocity[0]) * log(x + sqrt(x * x + S(1.0))) + S(c.velocity[3]);
}

/// Normalized passive fiber force.
template <class S>
S passive_force_length(const S& l, const DeGroote2016Curves& c = {}) {
  using std::exp;
  return ((exp(S(4.0 / c.passive_strain) * (l - S(1.0))) - S(1.0)) - S(c.passive[0])) / S(c.passive[1]);
}

/// l̃_T from F̃_T (the inverse of the exponential tendon force–length curve).
template <class S>
S tendon_length_normalized(const S& ft, const DeGroote2016Curves& c = {}) {
  using std::log;
  return log(S(5.0) * (ft + S(0.25))) / S(c.tendon_stiffness) + S(c.tendon_shift);
}

/// The Hill equilibrium of docs/formulation.md §2.5 for activation a, muscle–tendon length and
/// lengthening velocity, normalized tendon force and its time derivative.
template <class S>
HillState<S> de_groote_2016(const MuscleParameters& p, const S& a, const S& l_mt, const S& v_mt,
                            const S& ft, const S& ft_dot, const DeGroote2016Curves& c = {}) {
  using std::exp;
  using std::sin;
  using std::sqrt;
  HillState<S> h;
  const S lt = tendon_length_normalized(ft, c);
  const S width = S(p.optimal_fiber_length * std::sin(p.pennation_angle));
  const S along = l_mt - S(p.tendon_slack_length) * lt;
  h.fiber_length = sqrt(width * width + along * along);
  h.fiber_length_normalized = h.fiber_length / S(p.optimal_fiber_length);
  h.cos_pennation = along / h.fiber_length;
  // v_T = l_Ts · dF̃_T/dt / (dF̃_T/dl̃_T), with dF̃_T/dl̃_T = 0.2 k_T exp(k_T (l̃_T − 0.995)).
  const S v_t = S(p.tendon_slack_length) * ft_dot /
                (S(0.2 * c.tendon_stiffness) * exp(S(c.tendon_stiffness) * (lt - S(c.tendon_shift))));
  h.fiber_velocity = (v_mt - v_t) * h.cos_pennation;
  h.fiber_velocity_normalized = h.fiber_velocity / S(p.max_contraction_velocity);
  h.active_force_length = active_force_length(h.fiber_length_normalized, c);
  h.force_velocity = force_velocity(h.fiber_velocity_normalized, c);
  h.passive_force = passive_force_length(h.fiber_length_normalized, c);
  h.residual = (a * h.active_force_length * h.force_velocity +
                S(c.fiber_damping) * h.fiber_velocity_normalized + h.passive_force) *
                   h.cos_pennation -
               ft;
  h.tendon_force = S(p.max_isometric_force) * ft;
  return h;
}

/// Activation dynamics of De Groote et al. 2009 (Raasch's model, implicit): with ȧ free,
/// −a/τ_d ≤ ȧ ≤ (1 − a)/τ_a keeps the implied excitation in [0, 1] (docs/formulation.md §2.6).
struct ActivationDynamics {
  double activation_time = 0.015;    ///< τ_a [s]
  double deactivation_time = 0.060;  ///< τ_d [s]

  /// ȧ + a/τ_d (must be ≥ 0) and ȧ + a/τ_a (must be ≤ 1/τ_a).
  template <class S>
  void bounds_residuals(const S& a, const S& a_dot, S& lower, S& upper) const {
    lower = a_dot + a / S(deactivation_time);
    upper = a_dot + a / S(activation_time);
  }

  /// The excitation that produces ȧ at a (post-processing; not for tracing: it branches).
  double excitation(double a, double a_dot) const {
    if (a_dot <= 0) return deactivation_time * a_dot + a;
    const double c1 = 1 / activation_time - 1 / deactivation_time, c2 = 1 / deactivation_time;
    const double D = (c2 + c1 * a) * (c2 + c1 * a) + 4 * c1 * a_dot;
    return (a * c1 - c2 + std::sqrt(D)) / (2 * c1);
  }
};

/// Passive joint torque, Anderson & Pandy 2001 form as the seed paper's code uses it:
/// k1 exp(k2 (q − θ_up)) + k3 exp(k4 (q − θ_low)) − damping q̇ (docs/formulation.md §3.4).
struct PassiveJointTorque {
  double k1 = 0, k2 = 0, k3 = 0, k4 = 0, theta_low = 0, theta_up = 0;
  double damping = 0.001;  ///< [N·m·s/rad]

  template <class S>
  S operator()(const S& q, const S& qdot) const {
    using std::exp;
    return S(k1) * exp(S(k2) * (q - S(theta_up))) + S(k3) * exp(S(k4) * (q - S(theta_low))) -
           S(damping) * qdot;
  }
};

}  // namespace gaitopt
