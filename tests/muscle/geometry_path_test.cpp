// Muscle paths: closed forms for fixed, conditional and moving points; moment arms of the
// imported models as derivatives of the traced length against differences; plausible lengths.

#include <gtest/gtest.h>

#include <random>

#include "core/ad/derivatives.hpp"
#include "core/ad/function.hpp"
#include "core/ad/sym.hpp"
#include "core/io/osim_import.hpp"
#include "core/muscle/geometry_path.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

// Two links on a pin about z; link 1 hangs 0.4 m below the pin.
MultibodyModel knee() {
  MultibodyModel m;
  m.bodies = {{"thigh", 1.0, {}, Mat3<double>::identity()}, {"shank", 1.0, {}, Mat3<double>::identity()}};
  Joint hip;
  hip.name = "weld";
  hip.child = 0;
  for (auto& a : hip.axes) a.function = {AxisFunction::Kind::kConstant, -1, {0.0}};
  Joint k = hip;
  k.name = "knee";
  k.parent = 0;
  k.child = 1;
  k.X_PF.p = {0, -0.4, 0};
  k.axes[0] = {{0, 0, 1}, {AxisFunction::Kind::kLinear, 0, {1.0, 0.0}}};
  m.joints = {hip, k};
  m.coordinates = {{"knee_angle", 0.0}};
  return m;
}

PathPoint fixed(int body, Vec3<double> p) {
  PathPoint pp;
  pp.body = body;
  pp.location = p;
  return pp;
}

TEST(GeometryPath, FixedPointsClosedForm) {
  const MultibodyModel m = knee();
  Muscle mu{"m", "test", {}, {fixed(0, {0.05, -0.1, 0}), fixed(1, {0.03, -0.2, 0})}};
  for (double q : {-1.2, -0.3, 0.0, 0.4}) {
    // Shank point in the thigh frame: (0, −0.4) + R(q)(0.03, −0.2).
    const double x = 0.03 * std::cos(q) + 0.2 * std::sin(q), y = -0.4 + 0.03 * std::sin(q) - 0.2 * std::cos(q);
    EXPECT_NEAR(muscle_tendon_length(m, mu, std::vector<double>{q}), std::hypot(x - 0.05, y + 0.1), 1e-15);
  }
}

TEST(GeometryPath, ConditionalPointIsOnlyUsedInItsRange) {
  const MultibodyModel m = knee();
  PathPoint via = fixed(0, {0.08, -0.38, 0});
  via.kind = PathPoint::Kind::kConditional;
  via.coordinate = 0;
  via.range_min = -2.0;
  via.range_max = -0.5;
  const Muscle with{"m", "test", {}, {fixed(0, {0.05, -0.1, 0}), via, fixed(1, {0.03, -0.2, 0})}};
  const Muscle without{"m", "test", {}, {fixed(0, {0.05, -0.1, 0}), fixed(1, {0.03, -0.2, 0})}};
  const Muscle only_via{"m", "test", {}, {fixed(0, {0.05, -0.1, 0}), fixed(0, {0.08, -0.38, 0}), fixed(1, {0.03, -0.2, 0})}};
  for (double q : {-1.5, -0.8}) {
    EXPECT_NEAR(muscle_tendon_length(m, with, std::vector<double>{q}), muscle_tendon_length(m, only_via, std::vector<double>{q}), 1e-15);
  }
  for (double q : {-2.5, -0.2, 0.3}) {
    EXPECT_NEAR(muscle_tendon_length(m, with, std::vector<double>{q}), muscle_tendon_length(m, without, std::vector<double>{q}), 1e-15);
  }
  // Traced once, the graph switches the point on and off by itself.
  ad::Graph g;
  ad::GraphScope scope(g);
  const ad::Sym q = ad::Sym::from_id(g.input(0));
  const ad::Function f("l", g, {q.id()}, {muscle_tendon_length(m, with, std::vector<ad::Sym>{q}).id()});
  std::vector<double> w(f.n_work());
  for (double v : {-2.5, -1.5, -0.8, -0.2, 0.3}) {
    double out = 0;
    f.eval(&v, &out, w.data());
    EXPECT_NEAR(out, muscle_tendon_length(m, with, std::vector<double>{v}), 1e-15) << v;
  }
}

TEST(GeometryPath, MovingPointFollowsItsFunction) {
  const MultibodyModel m = knee();
  PathPoint moving = fixed(1, {});
  moving.kind = PathPoint::Kind::kMoving;
  moving.moving[0] = {CoordinateFunction::Kind::kLinear, 0, 0, 0.02, 0.03, 1.0, {}};
  moving.moving[1] = {CoordinateFunction::Kind::kConstant, -1, -0.2, 0, 0, 1.0, {}};
  moving.moving[2] = {CoordinateFunction::Kind::kConstant, -1, 0.0, 0, 0, 1.0, {}};
  const Muscle mu{"m", "test", {}, {fixed(0, {0.05, -0.1, 0}), moving}};
  const double q = -0.7;
  const Muscle same{"m", "test", {}, {fixed(0, {0.05, -0.1, 0}), fixed(1, {0.02 * q + 0.03, -0.2, 0})}};
  EXPECT_NEAR(muscle_tendon_length(m, mu, std::vector<double>{q}), muscle_tendon_length(m, same, std::vector<double>{q}), 1e-15);
}

TEST(GeometryPath, ImportedMomentArmsAreDerivativesOfTheLength) {
  const std::string path = testing::shared_data() + "/models/2D_gait.osim";
  GAITOPT_REQUIRE_SHARED(path);
  const OsimImport imp = import_osim(path);
  ASSERT_EQ(imp.muscles.size(), 18u);
  const MultibodyModel& m = imp.model;
  const int nc = static_cast<int>(m.coordinates.size());
  std::mt19937 rng(2);
  for (const Muscle& mu : imp.muscles) {
    ad::Graph g;
    ad::GraphScope scope(g);
    std::vector<ad::Sym> c;
    std::vector<int> in;
    for (int i = 0; i < nc; ++i) {
      in.push_back(g.input(i));
      c.push_back(ad::Sym::from_id(in.back()));
    }
    const int l = muscle_tendon_length(m, mu, c).id();
    const ad::Function grad("dl", g, in, ad::gradient(g, l, in));
    std::vector<double> q(nc), w(grad.n_work()), dl(nc);
    for (int i = 0; i < nc; ++i) {
      const Coordinate& co = m.coordinates[i];
      q[i] = co.range_min + (co.range_max - co.range_min) * std::uniform_real_distribution<double>(0.2, 0.8)(rng);
    }
    grad.eval(q.data(), dl.data(), w.data());
    for (int i = 0; i < nc; ++i) {
      auto qp = q, qm = q;
      qp[i] += 1e-6;
      qm[i] -= 1e-6;
      const double fd = (muscle_tendon_length(m, mu, qp) - muscle_tendon_length(m, mu, qm)) / 2e-6;
      EXPECT_NEAR(dl[i], fd, 1e-7) << mu.name << " d/d" << m.coordinates[i].name;
    }
    // Plausible at the neutral pose: tendon slack plus a fiber near its optimal length.
    const MuscleParameters& p = mu.parameters;
    const double l0 = muscle_tendon_length(m, mu, std::vector<double>(nc, 0.0));
    EXPECT_GT(l0, p.tendon_slack_length + 0.3 * p.optimal_fiber_length) << mu.name;
    EXPECT_LT(l0, p.tendon_slack_length + 1.8 * p.optimal_fiber_length) << mu.name;
  }
}

TEST(GeometryPath, ImportsEveryMuscleOfTheSubjects) {
  GAITOPT_REQUIRE_SHARED(testing::shared_data() + "/models");
  for (const auto& [file, count] : {std::pair{"subject1_3d.osim", 92u}, std::pair{"Falisse_et_al_2022.osim", 92u}}) {
    const std::string path = testing::shared_data() + "/models/" + file;
    if (!testing::shared_file_present(path)) continue;
    const OsimImport imp = import_osim(path);
    EXPECT_EQ(imp.muscles.size(), count) << file;
    int moving = 0, conditional = 0;
    for (const auto& mu : imp.muscles) {
      for (const auto& p : mu.path) {
        moving += p.kind == PathPoint::Kind::kMoving;
        conditional += p.kind == PathPoint::Kind::kConditional;
      }
      const double l0 = muscle_tendon_length(imp.model, mu, [&] {
        std::vector<double> c;
        for (const auto& co : imp.model.coordinates) c.push_back(co.default_value);
        return c;
      }());
      EXPECT_GT(l0, 0.0) << mu.name;
      EXPECT_LT(l0, 1.0) << mu.name;
    }
    EXPECT_GT(moving, 0) << file;
    EXPECT_GT(conditional, 0) << file;
  }
}

}  // namespace
}  // namespace gaitopt
