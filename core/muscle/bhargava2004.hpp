#pragma once
// Smoothed Bhargava et al. (2004) muscle metabolic energy rate, as the seed paper's 2D
// "metabolic" cases use it (docs/formulation.md §2.8; Falisse's smooth form with tanh switches).
//
// Bhargava LJ, Pandy MG, Anderson FC (2004) A phenomenological model for estimating metabolic
// energy consumption in muscle contraction. J Biomech 37:81–88. The constants below are the
// paper's defaults; the smoothing follows getMetabolicEnergySmooth2004all (Falisse, algodiff /
// 3dpredictsim): no length dependence of the maintenance heat beyond l̃_M, force-dependent
// shortening/lengthening heat, negative total rate and heat below 1 W/kg lifted smoothly.

#include <cmath>

#include "core/common/select.hpp"

namespace gaitopt {

struct Bhargava2004Constants {
  double activation_slow = 40, activation_fast = 133;    ///< W/kg
  double maintenance_slow = 74, maintenance_fast = 111;  ///< W/kg
  double decay = 1.0;                                    ///< activation-heat decay factor
  double shortening_isometric = 0.16, shortening_total = 0.18;  ///< α coefficients
  double lengthening_total = 0.157;
  double minimum_heat_rate = 1.0;   ///< W/kg
  double smoothing = 10.0;          ///< b of the tanh switches
  double muscle_density = 1059.7;   ///< kg/m³ (docs/formulation.md §2.5)
};

/// Muscle mass [kg] from max isometric force [N], optimal fiber length [m] and specific tension
/// [MPa]: PCSA·ρ·l_Mo with PCSA = F_Mo/σ.
inline double muscle_mass(double max_isometric_force, double optimal_fiber_length,
                          double specific_tension_mpa, const Bhargava2004Constants& c = {}) {
  return max_isometric_force * optimal_fiber_length * c.muscle_density /
         (specific_tension_mpa * 1e6);
}

template <class S>
struct MetabolicRate {
  S activation, maintenance, shortening, work;  ///< W (shortening after the non-negativity lift)
  S total;  ///< W: heat (≥ 1 W/kg, smoothly) + work
};

/// The rate of one muscle. `excitation` and `activation` in [0, 1]; `fiber_length_normalized`
/// l̃_M; `fiber_velocity` v_M [m/s] (positive = lengthening); `active_force` F_ce [N] (active
/// + damping, no passive); `passive_force` [N]; `active_force_length` f_l(l̃_M);
/// `max_isometric_force` [N]; `mass` [kg]; `slow_twitch` fraction in [0, 1].
template <class S>
MetabolicRate<S> bhargava2004_smooth(const S& excitation, const S& activation,
                                     const S& fiber_length_normalized, const S& fiber_velocity,
                                     const S& active_force, const S& passive_force,
                                     const S& active_force_length, double max_isometric_force,
                                     double mass, double slow_twitch,
                                     const Bhargava2004Constants& c = {}) {
  using std::cos;
  using std::sin;
  const double b = c.smoothing;
  auto step = [b](const S& x) { return S(0.5) + S(0.5) * stable_tanh<S>(S(b) * x); };  // ≈ (x > 0)
  MetabolicRate<S> r;
  const S slow = S(slow_twitch) * sin(S(M_PI / 2) * excitation);
  const S fast = S(1.0 - slow_twitch) * (S(1.0) - cos(S(M_PI / 2) * excitation));
  r.activation = S(mass * c.decay) * (S(c.activation_slow) * slow + S(c.activation_fast) * fast);
  r.maintenance = S(mass) * fiber_length_normalized *
                  (S(c.maintenance_slow) * slow + S(c.maintenance_fast) * fast);

  const S isometric = activation * active_force_length * S(max_isometric_force);
  const S fiber_total = active_force + passive_force;
  const S lengthening = step(fiber_velocity);
  S alpha = S(c.shortening_isometric) * isometric + S(c.shortening_total) * fiber_total;
  alpha = alpha + (S(c.lengthening_total) * fiber_total - alpha) * lengthening;
  r.shortening = -alpha * fiber_velocity;
  r.work = -active_force * fiber_velocity * (S(1.0) - lengthening);  // positive work only

  // A negative total rate is lifted through the shortening heat.
  const S before = r.activation + r.maintenance + r.shortening + r.work;
  r.shortening = r.shortening - before * step(-before);
  // Heat per kilogram at least the minimum, smoothly.
  S heat = (r.activation + r.maintenance + r.shortening) / S(mass);
  heat = heat + (S(c.minimum_heat_rate) - heat) * step(S(c.minimum_heat_rate) - heat);
  r.total = heat * S(mass) + r.work;
  return r;
}

}  // namespace gaitopt
