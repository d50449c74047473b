// Polynomial surrogates: the paper's basis enumeration, exact recovery of a polynomial path,
// and the 3 mm fit on every muscle of the 2D subject.

#include <gtest/gtest.h>

#include "core/io/osim_import.hpp"
#include "core/muscle/surrogate.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

TEST(Surrogate, BasisSizesAndOrderMatchThePaper) {
  // FORMULATION §2.7: 2D orders/#coefficients: 1 DOF order 3 → 4, 2 DOFs order 3 → 10,
  // 1 DOF order 4 → 5, 2 DOFs order 5 → 21.
  EXPECT_EQ(polynomial_exponents(1, 3).size(), 4u);
  EXPECT_EQ(polynomial_exponents(2, 3).size(), 10u);
  EXPECT_EQ(polynomial_exponents(1, 4).size(), 5u);
  EXPECT_EQ(polynomial_exponents(2, 5).size(), 21u);
  EXPECT_EQ(polynomial_exponents(3, 3).size(), 20u);
  const auto e = polynomial_exponents(2, 2);  // nested loops: e1 outer, e2 inner
  const std::vector<std::vector<int>> expected{{0, 0}, {0, 1}, {0, 2}, {1, 0}, {1, 1}, {2, 0}};
  EXPECT_EQ(e, expected);
}

TEST(Surrogate, MomentArmsAreExactDerivativesOfTheLength) {
  MuscleSurrogate s;
  s.coordinates = {0, 1};
  s.exponents = polynomial_exponents(2, 3);
  for (std::size_t k = 0; k < s.exponents.size(); ++k) s.coefficients.push_back(0.01 * (k + 1) * (k % 2 ? -1 : 1));
  const double q[2] = {0.3, -0.7};
  for (std::size_t i = 0; i < 2; ++i) {
    double qp[2] = {q[0], q[1]}, qm[2] = {q[0], q[1]};
    qp[i] += 1e-6;
    qm[i] -= 1e-6;
    EXPECT_NEAR(s.moment_arm(q, i), -(s.length(qp) - s.length(qm)) / 2e-6, 1e-9);
  }
}

TEST(Surrogate, EveryMuscleOfThe2dSubjectWithin3mm) {
  const std::string path = testing::shared_data() + "/models/2D_gait.osim";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared model not found";
  const OsimImport imp = import_osim(path);
  std::vector<int> candidates;  // the legs: every coordinate but the floating base and lumbar
  for (std::size_t i = 0; i < imp.model.coordinates.size(); ++i) {
    const std::string& n = imp.model.coordinates[i].name;
    if (n.rfind("pelvis", 0) != 0 && n != "lumbar") candidates.push_back(static_cast<int>(i));
  }
  SurrogateFitOptions o;
  o.samples = 600;
  for (const Muscle& mu : imp.muscles) {
    const MuscleSurrogate s = fit_surrogate(imp.model, mu, candidates, o);
    ASSERT_FALSE(s.coordinates.empty()) << mu.name;
    EXPECT_LE(s.rms_length, 0.003) << mu.name;
    for (double r : s.rms_moment_arm) EXPECT_LE(r, 0.003) << mu.name;
    EXPECT_LE(s.coordinates.size(), 2u) << mu.name;  // the 2D muscles span one or two joints
    RecordProperty(mu.name + "_order", s.order);
  }
}

}  // namespace
}  // namespace gaitopt
