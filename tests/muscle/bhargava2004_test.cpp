// The smoothed Bhargava 2004 metabolic rate against the unsmoothed model, away from its
// switches, and its two lower limits.

#include <gtest/gtest.h>

#include <cmath>

#include "core/ad/function.hpp"
#include "core/ad/graph.hpp"
#include "core/ad/sym.hpp"
#include "core/muscle/bhargava2004.hpp"

namespace gaitopt {
namespace {

constexpr double kMass = 0.5, kFmax = 2700, kSlow = 0.5425;

TEST(Bhargava2004, MuscleMassFromSpecificTension) {
  // Hamstrings of the 2D subject: 2700 N · 0.10906 m · 1059.7 kg/m³ / 0.62222 MPa.
  EXPECT_NEAR(muscle_mass(2700, 0.10905928771, 0.62222), 0.501494, 1e-6);
}

TEST(Bhargava2004, ShorteningMatchesThePiecewiseModel) {
  const double e = 0.6, a = 0.5, lm = 1.05, vm = -0.4, fl = 0.97;
  const double fce = 900, fpass = 40;
  const auto r = bhargava2004_smooth(e, a, lm, vm, fce, fpass, fl, kFmax, kMass, kSlow);
  // Unsmoothed: recruitment, activation and maintenance heat, shortening heat and work.
  const double slow = kSlow * std::sin(M_PI / 2 * e), fast = (1 - kSlow) * (1 - std::cos(M_PI / 2 * e));
  EXPECT_NEAR(r.activation, kMass * (40 * slow + 133 * fast), 1e-12);
  EXPECT_NEAR(r.maintenance, kMass * lm * (74 * slow + 111 * fast), 1e-12);
  const double alpha = 0.16 * a * fl * kFmax + 0.18 * (fce + fpass);
  EXPECT_NEAR(r.shortening, -alpha * vm, 1e-3 * alpha * std::abs(vm));  // tanh(10·0.4) ≠ 1
  EXPECT_NEAR(r.work, -fce * vm, 1e-3 * fce * std::abs(vm));
  EXPECT_NEAR(r.total, r.activation + r.maintenance + r.shortening + r.work, 1e-6 * r.total);
}

TEST(Bhargava2004, LengtheningHasNoWorkAndTheLengtheningCoefficient) {
  const double vm = 0.5, fce = 600, fpass = 100;
  const auto r = bhargava2004_smooth(0.8, 0.7, 1.1, vm, fce, fpass, 0.9, kFmax, kMass, kSlow);
  EXPECT_NEAR(r.work, 0.0, 1e-3 * fce * vm);
  EXPECT_NEAR(r.shortening, -0.157 * (fce + fpass) * vm, 1e-3 * (fce + fpass) * vm);
}

TEST(Bhargava2004, RestingMuscleHeatIsLiftedToOneWattPerKilogram) {
  const auto r = bhargava2004_smooth(0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, kFmax, kMass, kSlow);
  EXPECT_NEAR(r.total, kMass * 1.0, 1e-6);
  // A strongly negative total (large lengthening work absorbed) is lifted to non-negative.
  const auto neg = bhargava2004_smooth(0.05, 0.05, 1.0, 1.0, 2000.0, 0.0, 1.0, kFmax, kMass, kSlow);
  EXPECT_GE(neg.activation + neg.maintenance + neg.shortening + neg.work, -1e-6);
}

TEST(Bhargava2004, TracesWithTheEngine) {
  ad::Graph g;
  ad::GraphScope scope(g);
  const std::vector<int> inputs{g.input(0), g.input(1)};
  const ad::Sym e = ad::Sym::from_id(inputs[0]), v = ad::Sym::from_id(inputs[1]);
  const auto r = bhargava2004_smooth(e, e, ad::Sym(1.0), v, ad::Sym(500.0), ad::Sym(20.0), ad::Sym(0.9), kFmax, kMass, kSlow);
  const ad::Function f("metabolic", g, inputs, {r.total.id()});
  const std::vector<double> in{0.3, -0.2};
  std::vector<double> out(1), work(f.n_work());
  f.eval(in.data(), out.data(), work.data());
  const auto direct = bhargava2004_smooth(0.3, 0.3, 1.0, -0.2, 500.0, 20.0, 0.9, kFmax, kMass, kSlow);
  EXPECT_NEAR(out[0], direct.total, 1e-12 * direct.total);
}

}  // namespace
}  // namespace gaitopt
