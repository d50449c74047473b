// The smooth friction minimum (gaitopt's default) against the paper's plain minimum, and the
// contact force traced into a graph.

#include <gtest/gtest.h>

#include "core/ad/function.hpp"
#include "core/ad/sym.hpp"
#include "core/dynamics/smooth_contact.hpp"

namespace gaitopt {
namespace {

// Force of a sphere 1 cm deep sliding at speed s along x.
template <class S>
Vec3<S> sliding_force(const S& s, const SmoothContactParameters& k) {
  const Mat3<S> I = Mat3<S>::identity();
  return smooth_sphere_half_space<S>(I, {S(0.0), S(0.035 - 0.01), S(0.0)}, {S(0.0), S(0.0), S(0.0)},
                                     {s, S(0.0), S(0.0)}, {0, 0, 0}, 0.035, k)
      .force_G;
}

TEST(SmoothContact, SmoothMinimumIsCloseToThePapersAndSmooth) {
  SmoothContactParameters smooth, paper;
  paper.paper_friction_min = true;
  for (double s : {0.01, 0.1, 0.19, 0.2, 0.21, 0.5, 2.0}) {
    const Vec3<double> a = sliding_force(s, smooth), b = sliding_force(s, paper);
    EXPECT_NEAR(a.y, b.y, 1e-12) << "normal force unchanged";
    // |Δmin| ≤ √ε_min / 2, so the friction changes by at most that times f_n (μ_d + …) ≤ 2 f_n.
    EXPECT_NEAR(a.x, b.x, std::sqrt(smooth.smooth_min_epsilon) * a.y) << "s = " << s;
  }
  // The plain min has a kink at the transition velocity; the smooth one does not.
  auto slope = [](const SmoothContactParameters& k, double s, double h) {
    return (sliding_force(s + h, k).x - sliding_force(s, k).x) / h;
  };
  // The kink is where v_slip = √(s² + ε) equals the transition velocity.
  const double s_kink = std::sqrt(0.2 * 0.2 - paper.epsilon);
  const double kink_paper = slope(paper, s_kink, 1e-6) - slope(paper, s_kink - 1e-6, 1e-6);
  const double kink_smooth = slope(smooth, s_kink, 1e-6) - slope(smooth, s_kink - 1e-6, 1e-6);
  EXPECT_GT(std::abs(kink_paper), 100 * std::abs(kink_smooth));
}

TEST(SmoothContact, TracedGraphMatchesDouble) {
  SmoothContactParameters k;
  ad::Graph g;
  ad::GraphScope scope(g);
  const ad::Sym s = ad::Sym::from_id(g.input(0));
  const Vec3<ad::Sym> f = sliding_force(s, k);
  const ad::Function fn("contact", g, {s.id()}, {f.x.id(), f.y.id(), f.z.id()});
  std::vector<double> w(fn.n_work()), out(3);
  for (double v : {0.05, 0.3}) {
    fn.eval(&v, out.data(), w.data());
    const Vec3<double> ref = sliding_force(v, k);
    EXPECT_NEAR(out[0], ref.x, 1e-12 * std::abs(ref.y));
    EXPECT_NEAR(out[1], ref.y, 1e-12 * std::abs(ref.y));
  }
}

}  // namespace
}  // namespace gaitopt
