// Oracle test: the general multibody inverse dynamics against Simbody's residual-force
// inverse dynamics on the same systems, built with FunctionBased mobilizers (what OpenSim
// builds for a CustomJoint): random trees with random axes, offsets, linear, constant and
// polynomial axis functions, a locked coordinate, and an external point force.

#include <Simbody.h>
#include <gtest/gtest.h>

#include <map>
#include <random>

#include <cstdlib>
#include <filesystem>

#include <pugixml.hpp>

#include <sstream>

#include "core/dynamics/inverse_dynamics.hpp"
#include "core/io/osim_import.hpp"
#include "tests/dynamics/simbody_oracle.hpp"

namespace gaitopt {
namespace {

using testing::OpenSimSpline;
using testing::SimbodyOracle;

Vec3<double> random_unit(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  Vec3<double> v{n(rng), n(rng), n(rng)};
  const double s = std::sqrt(dot(v, v));
  return {v.x / s, v.y / s, v.z / s};
}

// A random tree: body i hangs from a random earlier body (or ground); each joint has up to
// three rotations and three translations about random axes, driven by its own coordinates
// (linear, sometimes polynomial) or constants; one coordinate is locked.
MultibodyModel random_tree(int n_bodies, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1), pos(0.3, 1.0);
  MultibodyModel m;
  m.gravity = {0.3, -9.81, 0.2};
  for (int b = 0; b < n_bodies; ++b) {
    Body body;
    body.name = "b" + std::to_string(b);
    body.mass = 1 + 5 * pos(rng);
    body.com = {0.2 * u(rng), -0.3 * pos(rng), 0.1 * u(rng)};
    // A symmetric positive definite inertia: diagonal plus small products.
    // Principal moments within a factor 1.5 of each other satisfy the triangle inequality.
    const double a = 0.5 + 0.5 * pos(rng), bb = 0.5 + 0.5 * pos(rng), c = 0.5 + 0.5 * pos(rng), xy = 0.05 * u(rng), xz = 0.05 * u(rng), yz = 0.05 * u(rng);
    body.inertia.m[0][0] = a; body.inertia.m[1][1] = bb; body.inertia.m[2][2] = c;
    body.inertia.m[0][1] = body.inertia.m[1][0] = xy;
    body.inertia.m[0][2] = body.inertia.m[2][0] = xz;
    body.inertia.m[1][2] = body.inertia.m[2][1] = yz;
    m.bodies.push_back(body);

    Joint j;
    j.name = "j" + std::to_string(b);
    j.child = b;
    j.parent = b == 0 ? -1 : static_cast<int>(rng() % b);
    j.X_PF.R = body_fixed_xyz({u(rng), u(rng), u(rng)});
    j.X_PF.p = {0.2 * u(rng), -0.4 * pos(rng), 0.1 * u(rng)};
    j.X_BM.R = body_fixed_xyz({u(rng), u(rng), u(rng)});
    j.X_BM.p = {0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng)};
    const int n_rot = 1 + static_cast<int>(rng() % 3), n_trans = b == 0 ? 3 : static_cast<int>(rng() % 2);
    for (int k = 0; k < 6; ++k) {
      TransformAxis& ax = j.axes[k];
      ax.axis = random_unit(rng);
      const bool used = k < 3 ? k < n_rot : (k - 3) < n_trans;
      if (!used) {
        ax.function = {AxisFunction::Kind::kConstant, -1, {k < 3 ? 0.0 : 0.05 * u(rng)}};
        continue;
      }
      Coordinate c;
      c.name = j.name + "_q" + std::to_string(k);
      c.default_value = 0.2 * u(rng);
      c.rotational = k < 3;
      m.coordinates.push_back(c);
      const int ci = static_cast<int>(m.coordinates.size()) - 1;
      if (rng() % 4 == 0) {
        ax.function = {AxisFunction::Kind::kPolynomial, ci, {0.1 * u(rng), 1 + 0.3 * u(rng), 0.2 * u(rng), 0.1 * u(rng)}};
      } else {
        ax.function = {AxisFunction::Kind::kLinear, ci, {1 + 0.5 * u(rng), 0.1 * u(rng)}};
      }
    }
    m.joints.push_back(j);
  }
  m.coordinates[1].locked = true;
  return m;
}

struct TreeOptions {
  bool offsets = true, translations = true, polynomials = true, products = true;
};

// One or two bodies with the chosen features, for locating a disagreement.
MultibodyModel simple_model(const TreeOptions& o, int n_rot, int n_trans, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  MultibodyModel m;
  for (int b = 0; b < 2; ++b) {
    Body body{"b" + std::to_string(b), 2.0 + b, {0.1, -0.3, 0.05}, {}};
    body.inertia.m[0][0] = 0.3; body.inertia.m[1][1] = 0.2; body.inertia.m[2][2] = 0.4;
    if (o.products) body.inertia.m[0][1] = body.inertia.m[1][0] = 0.02;
    m.bodies.push_back(body);
    Joint j;
    j.child = b;
    j.parent = b - 1;
    if (o.offsets) {
      j.X_PF.R = body_fixed_xyz({0.3, -0.2, 0.5});
      j.X_PF.p = {0.1, -0.5, 0.05};
      j.X_BM.R = body_fixed_xyz({-0.1, 0.4, 0.2});
      j.X_BM.p = {0.02, 0.1, -0.03};
    }
    for (int k = 0; k < 6; ++k) {
      j.axes[k].axis = random_unit(rng);
      const bool used = k < 3 ? k < n_rot : k - 3 < n_trans;
      if (!used) {
        j.axes[k].function = {AxisFunction::Kind::kConstant, -1, {0.0}};
        continue;
      }
      m.coordinates.push_back({"q" + std::to_string(m.coordinates.size()), 0.0});
      const int ci = static_cast<int>(m.coordinates.size()) - 1;
      j.axes[k].function = o.polynomials
                               ? AxisFunction{AxisFunction::Kind::kPolynomial, ci, {0.1, 1.2, 0.3, 0.1}}
                               : AxisFunction{AxisFunction::Kind::kLinear, ci, {1.0, 0.0}};
    }
    m.joints.push_back(j);
  }
  return m;
}


void compare(const MultibodyModel& m, std::mt19937& rng, bool external, const std::string& what) {
  std::uniform_real_distribution<double> u(-1, 1);
  SimbodyOracle oracle(m);
  const int n = static_cast<int>(m.dofs().size());
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<double> q(n), qd(n), qdd(n), tau(n);
    for (int k = 0; k < n; ++k) {
      q[k] = u(rng);
      qd[k] = 2 * u(rng);
      qdd[k] = 10 * u(rng);
    }
    std::vector<PointForce<double>> ext;
    if (external) {
      ext.push_back({static_cast<int>(m.bodies.size()) - 1, {0.05, -0.1, 0.02},
                     {30 * u(rng), 200 * u(rng), 10 * u(rng)}});
    }
    inverse_dynamics(m, q.data(), qd.data(), qdd.data(), ext, tau.data());
    const std::vector<double> expected = oracle.residual(q, qd, qdd, ext);
    for (int k = 0; k < n; ++k) {
      EXPECT_NEAR(tau[k], expected[k], 1e-9 * std::max(1.0, std::abs(expected[k])))
          << what << " trial " << trial << " dof " << k;
    }
    if (::testing::Test::HasFailure()) return;
  }
}

TEST(InverseDynamicsVsSimbody, RandomTrees) {
  std::mt19937 rng(7);
  for (int model = 0; model < 6; ++model) {
    compare(random_tree(3 + model, rng), rng, true, "random tree " + std::to_string(model));
  }
}

TEST(InverseDynamicsVsSimbody, FeatureByFeature) {
  std::mt19937 rng(3);
  TreeOptions plain{false, false, false, false};
  compare(simple_model(plain, 1, 0, rng), rng, false, "one rotation");
  compare(simple_model(plain, 3, 0, rng), rng, false, "three rotations");
  TreeOptions products = plain;
  products.products = true;
  compare(simple_model(products, 3, 0, rng), rng, false, "inertia products");
  TreeOptions offsets = products;
  offsets.offsets = true;
  compare(simple_model(offsets, 3, 0, rng), rng, false, "frame offsets");
  compare(simple_model(offsets, 0, 2, rng), rng, false, "translations only");
  compare(simple_model(offsets, 2, 2, rng), rng, false, "rotations and translations");
  compare(simple_model(offsets, 2, 2, rng), rng, true, "external force");
  TreeOptions poly = offsets;
  poly.polynomials = true;
  compare(simple_model(poly, 2, 2, rng), rng, true, "polynomials");
  compare(simple_model(offsets, 3, 3, rng), rng, false, "six axes");
  for (int which : {0, 1, 2, 3, 4}) {
    MultibodyModel locked = simple_model(offsets, 3, 1, rng);
    locked.coordinates[which].locked = true;
    locked.coordinates[which].default_value = 0.3;
    compare(locked, rng, false, "locked coordinate " + std::to_string(which));
  }
}

// A spline through n knots in [-0.8, 0.8] of a smooth random curve of amplitude `size`;
// coordinates drawn in [-1, 1] then also reach the linear extensions outside the knots.
SimmSpline random_spline(int n, double size, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> x(n), y(n);
  for (int i = 0; i < n; ++i) x[i] = -0.8 + 1.6 * (i + 0.35 * u(rng) * (i > 0 && i + 1 < n)) / (n - 1);
  const double a = u(rng), b = u(rng), phase = 3 * u(rng);
  for (int i = 0; i < n; ++i) y[i] = size * (a + 1.3 * x[i] + b * std::sin(2.5 * x[i] + phase));
  return SimmSpline(x, y);
}

// Every second linear axis of a random tree becomes a spline of its coordinate (2, 3, 4 or
// 5–12 knots: OpenSim's line, parabola and cubic end-condition cases).
MultibodyModel with_spline_axes(MultibodyModel m, std::mt19937& rng) {
  int count = 0;
  for (Joint& j : m.joints) {
    for (int k = 0; k < 6; ++k) {
      AxisFunction& f = j.axes[k].function;
      if (f.kind != AxisFunction::Kind::kLinear || count++ % 2 == 1) continue;
      const int n = std::vector<int>{2, 3, 4, 5, 8, 12}[count % 6];
      f.kind = AxisFunction::Kind::kSpline;
      f.coefficients.clear();
      f.spline = random_spline(n, k < 3 ? 1.0 : 0.1, rng);
    }
  }
  return m;
}

TEST(InverseDynamicsVsSimbody, SplineAxes) {
  std::mt19937 rng(23);
  for (int model = 0; model < 6; ++model) {
    compare(with_spline_axes(random_tree(3 + model, rng), rng), rng, true, "random tree with splines " + std::to_string(model));
  }
  TreeOptions offsets{true, true, false, true};
  compare(with_spline_axes(simple_model(offsets, 2, 2, rng), rng), rng, true, "two bodies with splines");
}

std::string shared_models() {
  const char* env = std::getenv("GAITOPT_SHARED_DATA");
  return (env ? env : std::string(GAITOPT_TEST_SOURCE_DIR) + "/../shared/data") + "/models";
}

// tests/test_support.hpp is C++20 and this file C++17: the same rule, written out. True when
// the file exists; otherwise a failure under CI, else a note, and the caller skips it.
bool shared_model_present(const std::string& path) {
  if (std::filesystem::exists(path)) return true;
  const char* ci = std::getenv("CI");
  if (ci && std::string(ci) == "true") {
    ADD_FAILURE() << "shared data missing: " << path;
  } else {
    std::printf("note: shared model not found, its checks skipped: %s\n", path.c_str());
  }
  return false;
}

std::vector<double> numbers_of(const pugi::xml_node& n) {
  std::vector<double> v;
  std::stringstream text(n.child_value());
  for (double x; text >> x;) v.push_back(x);
  return v;
}

// The knee translations of OpenSim's standard models, read from the .osim directly: at the
// knots they are the file's y values, between and beyond them OpenSim's spline (written out in
// OpenSimSpline); gaitopt's body poses and Simbody's FunctionBased mobilizer (its X_FM and
// its velocity across the joint) must both give them, and the same rates.
TEST(InverseDynamicsVsSimbody, KneeTranslationsAreOpenSimsSplines) {
  for (const char* file : {"gait10dof18musc.osim", "gait2392_thelen2003muscle.osim"}) {
    const std::string path = shared_models() + "/" + file;
    if (!shared_model_present(path)) continue;
    pugi::xml_document doc;
    ASSERT_TRUE(doc.load_file(path.c_str())) << path;
    MultibodyModel m = import_osim(path).model;
    SimbodyOracle oracle(m);
    const std::vector<int> dofs = m.dofs();
    int knees = 0;
    for (const pugi::xpath_node& xj : doc.select_nodes("//CustomJoint[starts-with(@name, 'knee_')]")) {
      const pugi::xml_node xml_joint = xj.node();
      const std::string name = xml_joint.attribute("name").as_string();
      const auto ji = std::find_if(m.joints.begin(), m.joints.end(), [&](const Joint& j) { return j.name == name; });
      ASSERT_NE(ji, m.joints.end()) << name;
      const Joint& joint = *ji;
      std::vector<OpenSimSpline> splines;
      std::vector<Vec3<double>> axes;
      std::vector<std::vector<double>> knots_x, knots_y;
      std::string coordinate;
      for (const pugi::xml_node& ax : xml_joint.child("SpatialTransform").children("TransformAxis")) {
        const pugi::xml_node f = ax.child("SimmSpline");
        if (!f) continue;
        knots_x.push_back(numbers_of(f.child("x")));
        knots_y.push_back(numbers_of(f.child("y")));
        splines.emplace_back(knots_x.back(), knots_y.back());
        const std::vector<double> a = numbers_of(ax.child("axis"));
        axes.push_back({a[0], a[1], a[2]});
        coordinate = ax.child_value("coordinates");
      }
      ASSERT_EQ(splines.size(), 2u) << file << " " << name << ": two spline translations";
      ++knees;
      const int ci = static_cast<int>(std::find_if(m.coordinates.begin(), m.coordinates.end(),
                                                   [&](const Coordinate& c) { return c.name == coordinate; }) -
                                      m.coordinates.begin());
      const int dof = static_cast<int>(std::find(dofs.begin(), dofs.end(), ci) - dofs.begin());
      ASSERT_LT(dof, static_cast<int>(dofs.size())) << coordinate;
      // Knee angles: every knot of either spline, midpoints, and beyond both ends.
      std::vector<std::pair<double, bool>> angles;  // (angle, is a knot of spline 0 and 1)
      for (std::size_t s = 0; s < 2; ++s) {
        const std::vector<double>& x = knots_x[s];
        for (std::size_t i = 0; i < x.size(); ++i) {
          angles.push_back({x[i], true});
          if (i + 1 < x.size()) angles.push_back({0.5 * (x[i] + x[i + 1]), false});
          angles.push_back({x[i] + 0.3 * (i + 1 < x.size() ? x[i + 1] - x[i] : 1.0), false});
        }
        angles.push_back({x.front() - 0.25, false});
      }
      for (const auto& [angle, knot] : angles) {
        std::vector<double> c;
        for (const Coordinate& co : m.coordinates) c.push_back(co.default_value);
        c[ci] = angle;
        std::vector<Mat3<double>> R;
        std::vector<Vec3<double>> p;
        body_poses(m, c, R, p);
        const Mat3<double> R_GP = joint.parent < 0 ? Mat3<double>::identity() : R[joint.parent];
        const Vec3<double> p_GP = joint.parent < 0 ? Vec3<double>() : p[joint.parent];
        const Mat3<double> R_GF = R_GP * joint.X_PF.R;
        const Vec3<double> p_GF = p_GP + R_GP * joint.X_PF.p;
        const Vec3<double> p_GM = p[joint.child] + R[joint.child] * joint.X_BM.p;
        const Vec3<double> p_FM = transpose(R_GF) * (p_GM - p_GF);  // gaitopt's knee translation, in F
        Vec3<double> expected{0, 0, 0}, rate{0, 0, 0};
        for (std::size_t s = 0; s < 2; ++s) {
          double value = splines[s].eval(angle, 0);
          // At its own knots OpenSim's spline is the file's y exactly.
          const auto at = std::find(knots_x[s].begin(), knots_x[s].end(), angle);
          if (knot && at != knots_x[s].end()) value = knots_y[s][at - knots_x[s].begin()];
          expected = expected + Vec3<double>{value * axes[s].x, value * axes[s].y, value * axes[s].z};
          const double slope = splines[s].eval(angle, 1);
          rate = rate + Vec3<double>{slope * axes[s].x, slope * axes[s].y, slope * axes[s].z};
        }
        // gaitopt's rate across the joint at knee rate 1.7 rad/s (the Taylor series the
        // inverse dynamics composes).
        std::vector<Taylor2<double>> series(c.begin(), c.end());
        series[ci] = Taylor2<double>(angle, 1.7, 0.0);
        Mat3<Taylor2<double>> R_FM_series;
        Vec3<Taylor2<double>> p_FM_series;
        detail::joint_transform(joint, series, R_FM_series, p_FM_series);
        for (int r = 0; r < 3; ++r) {
          EXPECT_NEAR(p_FM[r], expected[r], 1e-12) << file << " " << name << " at " << angle << " axis " << r;
          EXPECT_NEAR(p_FM_series[r].d, 1.7 * rate[r], 1e-12) << file << " " << name << " rate at " << angle;
        }
        // Simbody: the same translation and, at knee rate 1.7 rad/s, its rate.
        std::vector<double> q(dofs.size()), qd(dofs.size(), 0.0);
        for (std::size_t k = 0; k < dofs.size(); ++k) q[k] = c[dofs[k]];
        qd[dof] = 1.7;
        const SimTK::State state = oracle.state(q, qd);
        const SimTK::MobilizedBody& tibia = oracle.mobilized_body(joint.child);
        const SimTK::Vec3 p_sim = tibia.getMobilizerTransform(state).p();
        const SimTK::Vec3 v_sim = tibia.getMobilizerVelocity(state)[1];
        for (int r = 0; r < 3; ++r) {
          EXPECT_NEAR(p_sim[r], expected[r], 1e-12) << file << " " << name << " Simbody at " << angle;
          EXPECT_NEAR(v_sim[r], 1.7 * rate[r], 1e-12) << file << " " << name << " Simbody rate at " << angle;
        }
      }
    }
    EXPECT_EQ(knees, 2) << file;
  }
}

TEST(InverseDynamicsVsSimbody, ImportedOpenSimModels) {
  const std::string shared = shared_models() + "/..";
  std::mt19937 rng(11);
  if (!std::filesystem::exists(shared + "/models")) {
    const char* ci = std::getenv("CI");
    if (ci && std::string(ci) == "true") FAIL() << "shared data missing: " << shared << "/models";
    GTEST_SKIP() << "shared data not found: " << shared << "/models";
  }
  for (const char* file : {"2D_gait.osim", "subject1_3d.osim", "Falisse_et_al_2022.osim", "gait10dof18musc.osim",
                           "gait2392_thelen2003muscle.osim"}) {
    const std::string path = shared + "/models/" + file;
    if (!std::filesystem::exists(path)) {  // tests/test_support.hpp is C++20; this file C++17
      const char* ci = std::getenv("CI");
      if (ci && std::string(ci) == "true") {
        ADD_FAILURE() << "shared data missing: " << path;
      } else {
        std::printf("note: shared model not found, its checks skipped: %s\n", path.c_str());
      }
      continue;
    }
    // Simbody refuses an inertia that violates the triangle inequality (the 2022 model's toes
    // do in the file): the importer's replacement must be one it accepts.
    const MultibodyModel m = import_osim(path).model;
    compare(m, rng, true, file);
  }
}

// The 3D predictive problem's distance constraints read body origins from body_poses, and its
// symmetry map swaps _r/_l coordinates and negates pelvis_list, pelvis_rotation, pelvis_tz,
// lumbar_bending and lumbar_rotation (tests/problems/predictive3d_test.cpp). In Simbody, on the
// Falisse et al. 2022 model: the origins are Simbody's, and that map puts every body at the
// mirror image (z → −z) of its twin.
TEST(InverseDynamicsVsSimbody, Falisse2022BodyOriginsAndTheirMirrorImage) {
  const std::string path = shared_models() + "/Falisse_et_al_2022.osim";
  if (!std::filesystem::exists(path)) {
    const char* ci = std::getenv("CI");
    if (ci && std::string(ci) == "true") FAIL() << "shared data missing: " << path;
    GTEST_SKIP() << "shared model not found: " << path;
  }
  const MultibodyModel m = import_osim(path).model;
  testing::SimbodyOracle oracle(m);
  const std::vector<int> dofs = m.dofs();
  const int n = static_cast<int>(dofs.size());
  auto twin_name = [](const std::string& s) {
    if (s.size() > 2 && s.compare(s.size() - 2, 2, "_r") == 0) return s.substr(0, s.size() - 2) + "_l";
    if (s.size() > 2 && s.compare(s.size() - 2, 2, "_l") == 0) return s.substr(0, s.size() - 2) + "_r";
    return s;
  };
  const std::vector<std::string> negated{"pelvis_list", "pelvis_rotation", "pelvis_tz", "lumbar_bending",
                                         "lumbar_rotation"};
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> q(n), mirrored(n), zero(n, 0.0);
    for (double& v : q) v = u(rng);
    for (int k = 0; k < n; ++k) {
      const std::string& name = m.coordinates[dofs[k]].name;
      int t = -1;
      for (int j = 0; j < n; ++j) {
        if (m.coordinates[dofs[j]].name == twin_name(name)) t = j;
      }
      ASSERT_GE(t, 0) << name;
      const bool flips = std::find(negated.begin(), negated.end(), name) != negated.end();
      mirrored[t] = flips ? -q[k] : q[k];
    }
    std::vector<double> all(m.coordinates.size(), 0.0);
    for (int k = 0; k < n; ++k) all[dofs[k]] = q[k];
    std::vector<Mat3<double>> R;
    std::vector<Vec3<double>> p;
    body_poses(m, all, R, p);
    const SimTK::State s = oracle.state(q, zero);
    const SimTK::State sm = oracle.state(mirrored, zero);
    for (std::size_t b = 0; b < m.bodies.size(); ++b) {
      const SimTK::Vec3 origin = oracle.mobilized_body(static_cast<int>(b)).getBodyOriginLocation(s);
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(p[b][a], origin[a], 1e-12) << m.bodies[b].name;
      const int t = m.body_index(twin_name(m.bodies[b].name));
      ASSERT_GE(t, 0) << m.bodies[b].name;
      const SimTK::Vec3 image = oracle.mobilized_body(t).getBodyOriginLocation(sm);
      EXPECT_NEAR(image[0], origin[0], 1e-12) << m.bodies[b].name;
      EXPECT_NEAR(image[1], origin[1], 1e-12) << m.bodies[b].name;
      EXPECT_NEAR(image[2], -origin[2], 1e-12) << m.bodies[b].name;
    }
  }
}

}  // namespace
}  // namespace gaitopt
