// The De Groote 2016 muscle, activation dynamics and passive torques against the published
// properties of the curves and against closed forms.

#include <gtest/gtest.h>

#include <cmath>

#include "core/ad/derivatives.hpp"
#include "core/ad/function.hpp"
#include "core/ad/sym.hpp"
#include "core/muscle/degroote2016.hpp"

namespace gaitopt {
namespace {

TEST(DeGroote2016, CurvesHaveThePublishedProperties) {
  // Isometric force-velocity is 1, force vanishes near max shortening velocity (ṽ = −1).
  EXPECT_NEAR(force_velocity(0.0), 1.0021192193, 1e-9);  // the fitted curve: 1 within 0.2 %
  EXPECT_NEAR(force_velocity(-1.0), 0.0, 2e-2);
  EXPECT_GT(force_velocity(0.5), 1.3);  // eccentric enhancement
  // Active force-length peaks at about 1 near the optimal length.
  double best_l = 0, best = 0;
  for (double l = 0.5; l < 1.6; l += 1e-4) {
    if (active_force_length(l) > best) best = active_force_length(l), best_l = l;
  }
  EXPECT_NEAR(best, 1.0, 1e-2);
  EXPECT_NEAR(best_l, 1.0, 5e-2);
  EXPECT_LT(active_force_length(0.4), 0.1);
  // Pointwise: De Groote et al. 2016's three Gaussians, b1·exp(−½(l − b2)²/(b3 + b4·l)²), with
  // the published constants (docs/formulation.md §2.5), typed here independently of the code's table.
  const double g[3][4] = {{0.814483478343008, 1.05503342897057, 0.162384573599574, 0.0633034484654646},
                          {0.433004984392647, 0.716775413397760, -0.0299471169706956, 0.200356847296188},
                          {0.1, 1.0, 0.353553390593274, 0.0}};
  for (double l = 0.3; l <= 1.8; l += 0.05) {
    double f = 0;
    for (const auto& b : g) f += b[0] * std::exp(-0.5 * (l - b[1]) * (l - b[1]) / ((b[2] + b[3] * l) * (b[2] + b[3] * l)));
    EXPECT_NEAR(active_force_length(l), f, 1e-9) << "l = " << l;
  }
  // Passive force: small at l̃ = 1, ≈ 1 at 60 % strain (ε_0 = 0.6).
  EXPECT_NEAR(passive_force_length(1.0), 0.99517205 / 53.5981500331, 1e-12);
  EXPECT_NEAR(passive_force_length(1.6), (std::exp(4.0) - 1 + 0.99517205) / 53.5981500331, 1e-12);
  EXPECT_NEAR(passive_force_length(1.6), 1.0, 0.05);
  // Tendon: F̃_T = 1 stretches it by about 5 % (De Groote 2016 uses ~4.9 % at F_max).
  EXPECT_NEAR(tendon_length_normalized(1.0), std::log(6.25) / 35 + 0.995, 1e-15);
  EXPECT_NEAR(tendon_length_normalized(1.0) - 1.0, 0.047, 2e-3);
}

TEST(DeGroote2016, EquilibriumAtAnIsometricState) {
  // Soleus (docs/formulation.md §2.5). Pick the fiber state, build l_MT from it, and the residual must
  // vanish for the tendon force that state implies.
  const MuscleParameters soleus{5137, 0.048170551125, 0.24085275562, 0.43633231, 0.48170551125};
  const double a = 0.6, l_norm = 1.05;
  const double lm = l_norm * soleus.optimal_fiber_length;
  const double width = soleus.optimal_fiber_length * std::sin(soleus.pennation_angle);
  const double cos_a = std::sqrt(lm * lm - width * width) / lm;
  const double ft = (a * active_force_length(l_norm) * force_velocity(0.0) + passive_force_length(l_norm)) * cos_a;
  const double l_mt = lm * cos_a + soleus.tendon_slack_length * tendon_length_normalized(ft);
  const HillState<double> h = de_groote_2016(soleus, a, l_mt, 0.0, ft, 0.0);
  EXPECT_NEAR(h.residual, 0.0, 1e-12);
  EXPECT_NEAR(h.fiber_length_normalized, l_norm, 1e-12);
  EXPECT_NEAR(h.tendon_force, 5137 * ft, 1e-9);
  // Stretching the tendon at rate ḟ with a fixed l_MT shortens the fiber by the tendon's rate.
  const double ft_dot = 0.5;
  const HillState<double> moving = de_groote_2016(soleus, a, l_mt, 0.0, ft, ft_dot);
  const double lt = tendon_length_normalized(ft);
  const double v_t = soleus.tendon_slack_length * ft_dot / (7 * std::exp(35 * (lt - 0.995)));
  EXPECT_NEAR(moving.fiber_velocity, -v_t * cos_a, 1e-12);
}

TEST(DeGroote2016, ResidualDerivativesThroughTheEngine) {
  const MuscleParameters vasti{5000, 0.10770876366, 0.11676837930, 0.05235988, 1.0770876366};
  ad::Graph g;
  ad::GraphScope scope(g);
  std::vector<int> in;
  for (int i = 0; i < 5; ++i) in.push_back(g.input(i));
  auto s = [&](int i) { return ad::Sym::from_id(in[i]); };
  const ad::Sym r = de_groote_2016(vasti, s(0), s(1), s(2), s(3), s(4)).residual;
  const ad::Function grad("grad", g, in, ad::gradient(g, r.id(), in));
  const double x[5] = {0.4, 0.22, -0.3, 0.3, 1.5};
  std::vector<double> w(grad.n_work()), gr(5);
  grad.eval(x, gr.data(), w.data());
  for (int k = 0; k < 5; ++k) {
    double xp[5], xm[5];
    std::copy(x, x + 5, xp);
    std::copy(x, x + 5, xm);
    xp[k] += 1e-7;
    xm[k] -= 1e-7;
    const double fd = (de_groote_2016(vasti, xp[0], xp[1], xp[2], xp[3], xp[4]).residual -
                       de_groote_2016(vasti, xm[0], xm[1], xm[2], xm[3], xm[4]).residual) / 2e-7;
    EXPECT_NEAR(gr[k], fd, 1e-6 * std::max(1.0, std::abs(fd))) << k;
  }
}

TEST(ActivationDynamics, RaaschExcitationRespectsTheBounds) {
  const ActivationDynamics act;
  // At the bounds the implied excitation is exactly 0 and 1.
  for (double a : {0.05, 0.3, 0.9}) {
    EXPECT_NEAR(act.excitation(a, -a / act.deactivation_time), 0.0, 1e-12);
    EXPECT_NEAR(act.excitation(a, (1 - a) / act.activation_time), 1.0, 1e-12);
    double lower, upper;
    act.bounds_residuals(a, 0.0, lower, upper);
    EXPECT_GE(lower, 0.0);
    EXPECT_LE(upper, 1 / act.activation_time);
  }
  // Raasch's model: ȧ = (e − a)(e/τ_a + (1 − e)/τ_d) reproduces ȧ from e.
  const double a = 0.4, e = 0.7;
  const double a_dot = (e - a) * (e / act.activation_time + (1 - e) / act.deactivation_time);
  EXPECT_NEAR(act.excitation(a, a_dot), e, 1e-12);
}

TEST(PassiveJointTorque, KneeClosedForm) {
  const PassiveJointTorque knee{-6.09, 33.94, 11.03, -11.33, -2.4, 0.13};
  const double q = -0.5, qd = 2.0;
  EXPECT_NEAR(knee(q, qd), -6.09 * std::exp(33.94 * (q - 0.13)) + 11.03 * std::exp(-11.33 * (q + 2.4)) - 0.001 * qd, 1e-15);
  EXPECT_GT(knee(-2.5, 0.0), 10.0);  // resists hyperflexion
  EXPECT_LT(knee(0.3, 0.0), -10.0);  // resists hyperextension
}

}  // namespace
}  // namespace gaitopt
