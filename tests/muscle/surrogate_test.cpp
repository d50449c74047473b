// Polynomial surrogates: the paper's basis enumeration, exact recovery of a polynomial path,
// and the 3 mm fit on every muscle of the 2D subject.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/common/error.hpp"

#include "core/io/model_file.hpp"
#include "core/io/osim_import.hpp"
#include "core/io/surrogate_file.hpp"
#include "core/muscle/surrogate.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

TEST(Surrogate, BasisSizesAndOrderMatchThePaper) {
  // docs/formulation.md §2.7: 2D orders/#coefficients: 1 DOF order 3 → 4, 2 DOFs order 3 → 10,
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

// Two sliders in series along x (coordinates q0, q1) and a muscle from the ground origin to
// a point 0.3 m along the second: l = 0.3 + q0 + q1 exactly, a polynomial the fit must recover.
TEST(Surrogate, RecoversAPolynomialPathExactly) {
  MultibodyModel m;
  m.bodies = {{"slider0", 1.0, {}, Mat3<double>::identity()}, {"slider1", 1.0, {}, Mat3<double>::identity()}};
  for (int b = 0; b < 2; ++b) {
    Joint j;
    j.name = "slide" + std::to_string(b);
    j.parent = b - 1;
    j.child = b;
    for (auto& a : j.axes) a.function = {AxisFunction::Kind::kConstant, -1, {0.0}};
    j.axes[3] = {{1, 0, 0}, {AxisFunction::Kind::kLinear, b, {1.0, 0.0}}};
    m.joints.push_back(j);
    Coordinate c;
    c.name = "q" + std::to_string(b);
    c.range_min = -0.1;
    c.range_max = 0.1;
    c.rotational = false;
    m.coordinates.push_back(c);
  }
  PathPoint origin, end;
  origin.body = -1;
  end.body = 1;
  end.location = {0.3, 0, 0};
  const Muscle mu{"slide_muscle", "test", {}, {origin, end}};
  SurrogateFitOptions options;
  options.samples = 200;
  const MuscleSurrogate s = fit_surrogate(m, mu, {0, 1}, options);
  ASSERT_EQ(s.coordinates, (std::vector<int>{0, 1}));
  EXPECT_EQ(s.order, 3);  // the lowest order tried
  ASSERT_EQ(s.coefficients.size(), s.exponents.size());
  for (std::size_t k = 0; k < s.exponents.size(); ++k) {
    const std::vector<int>& e = s.exponents[k];
    const double expected = e == std::vector<int>{0, 0} ? 0.3 : (e == std::vector<int>{1, 0} || e == std::vector<int>{0, 1}) ? 1.0 : 0.0;
    EXPECT_NEAR(s.coefficients[k], expected, 1e-10) << "q0^" << e[0] << " q1^" << e[1];
  }
  EXPECT_LT(s.rms_length, 1e-12);
  EXPECT_LT(s.max_moment_arm[0], 1e-10);
  EXPECT_LT(s.fresh_rms_length, 1e-12);  // and on the fresh samples
  ASSERT_EQ(s.fresh_rms_moment_arm.size(), 2u);
  EXPECT_LT(s.fresh_rms_moment_arm[1], 1e-10);
}

TEST(Surrogate, EveryMuscleOfThe2dSubjectWithin3mm) {
  const std::string path = testing::shared_data() + "/models/2D_gait.osim";
  GAITOPT_REQUIRE_SHARED(path);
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

#include "core/io/motion_file.hpp"

namespace gaitopt {
namespace {

TEST(MotionTable, ReadsOpenSimMotionsAndCsv) {
  const std::string mot = testing::shared_data() + "/experimental/subject1/IK_gait_1.mot";
  GAITOPT_REQUIRE_SHARED(mot);
  const MotionTable t = read_motion_table(mot);
  EXPECT_TRUE(t.in_degrees);
  EXPECT_EQ(t.columns.front(), "time");
  EXPECT_GE(t.column("hip_flexion_r"), 1);
  EXPECT_EQ(t.rows.size(), 146u);
  const auto dir = std::filesystem::temp_directory_path() / "gaitopt_motion_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "q.csv") << "knee_angle_r,ankle_angle_r\n-0.5,0.1\n-0.6,0.2\n";
  const MotionTable c = read_motion_table((dir / "q.csv").string());
  EXPECT_FALSE(c.in_degrees);
  EXPECT_EQ(c.rows[1][1], 0.2);
  std::ofstream(dir / "bad.csv") << "a,b\n1,x\n";
  EXPECT_THROW(read_motion_table((dir / "bad.csv").string()), Error);
}

TEST(Surrogate, HipMusclesOfThe3dSubjectWithin3mmOverGaitRanges) {
  const std::string osim = testing::shared_data() + "/models/subject1_3d.osim";
  const std::string mot = testing::shared_data() + "/experimental/subject1/IK_gait_1.mot";
  GAITOPT_REQUIRE_SHARED(osim);
  GAITOPT_REQUIRE_SHARED(mot);
  const OsimImport imp = import_osim(osim);
  const MotionTable t = read_motion_table(mot);
  SurrogateFitOptions o;
  o.samples = 800;
  std::vector<int> candidates;
  for (std::size_t i = 0; i < imp.model.coordinates.size(); ++i) {
    const Coordinate& co = imp.model.coordinates[i];
    if (co.locked || co.name.rfind("pelvis", 0) == 0) continue;
    candidates.push_back(static_cast<int>(i));
    const int col = t.column(co.name);
    if (col < 0) continue;
    double lo = 1e9, hi = -1e9;
    for (const auto& row : t.rows) lo = std::min(lo, row[col] * M_PI / 180), hi = std::max(hi, row[col] * M_PI / 180);
    o.ranges[static_cast<int>(i)] = {lo - 10 * M_PI / 180, hi + 10 * M_PI / 180};
  }
  for (const Muscle& mu : imp.muscles) {
    if (mu.name.rfind("glut_m", 0) != 0 || mu.name.back() != 'r') continue;  // the hardest: 3-DOF hip
    const MuscleSurrogate s = fit_surrogate(imp.model, mu, candidates, o);
    EXPECT_EQ(s.coordinates.size(), 3u) << mu.name;
    EXPECT_LE(s.rms_length, 0.003) << mu.name;
    for (double r : s.rms_moment_arm) EXPECT_LE(r, 0.003) << mu.name;
  }
}

// OpenSim's generic models (Millard2012 and Thelen2003 muscles as De Groote's; spline knees):
// every muscle's surrogate, fitted over the walking ranges of the 3D subject's trial (±10°),
// checked on fresh samples against the path geometry: the length directly, the moment arms by
// central differences of the geometric length; RMS within 3 mm for every muscle.
TEST(Surrogate, StandardModelsWithin3mmOverWalkingRanges) {
  const std::string mot = testing::shared_data() + "/experimental/subject1/IK_gait_1.mot";
  GAITOPT_REQUIRE_SHARED(mot);
  const MotionTable t = read_motion_table(mot);
  for (const char* file : {"gait10dof18musc.osim", "gait2392_thelen2003muscle.osim"}) {
    const std::string osim = testing::shared_data() + "/models/" + file;
    if (!testing::shared_file_present(osim)) continue;
    const OsimImport imp = import_osim(osim);
    const MultibodyModel& m = imp.model;
    SurrogateFitOptions o;
    o.samples = 800;
    std::vector<int> candidates;
    for (std::size_t i = 0; i < m.coordinates.size(); ++i) {
      const Coordinate& co = m.coordinates[i];
      if (co.locked || co.name.rfind("pelvis", 0) == 0) continue;
      candidates.push_back(static_cast<int>(i));
      const int col = t.column(co.name);
      ASSERT_GE(col, 0) << file << ": the trial has no " << co.name;
      double lo = 1e9, hi = -1e9;
      for (const auto& row : t.rows) lo = std::min(lo, row[col] * M_PI / 180), hi = std::max(hi, row[col] * M_PI / 180);
      o.ranges[static_cast<int>(i)] = {std::max(co.range_min, lo - 10 * M_PI / 180), std::min(co.range_max, hi + 10 * M_PI / 180)};
    }
    std::mt19937 rng(17);
    double worst_length = 0, worst_arm = 0;
    for (const Muscle& mu : imp.muscles) {
      const MuscleSurrogate s = fit_surrogate(m, mu, candidates, o);
      ASSERT_FALSE(s.coordinates.empty()) << file << " " << mu.name;
      const int n = static_cast<int>(s.coordinates.size());
      double sum_length = 0;
      std::vector<double> sum_arm(n, 0.0);
      const int checks = 150;
      for (int k = 0; k < checks; ++k) {
        std::vector<double> c;
        for (const Coordinate& co : m.coordinates) c.push_back(co.default_value);
        std::vector<double> q(n);
        for (int i = 0; i < n; ++i) {
          const auto [lo, hi] = o.ranges.at(s.coordinates[i]);
          q[i] = c[s.coordinates[i]] = std::uniform_real_distribution<double>(lo, hi)(rng);
        }
        const double e = s.length(q.data()) - muscle_tendon_length(m, mu, c);
        sum_length += e * e;
        for (int i = 0; i < n; ++i) {
          auto plus = c, minus = c;
          plus[s.coordinates[i]] += 1e-6;
          minus[s.coordinates[i]] -= 1e-6;
          const double arm = -(muscle_tendon_length(m, mu, plus) - muscle_tendon_length(m, mu, minus)) / 2e-6;
          const double ea = s.moment_arm(q.data(), i) - arm;
          sum_arm[i] += ea * ea;
        }
      }
      const double rms_length = std::sqrt(sum_length / checks);
      EXPECT_LE(rms_length, 0.003) << file << " " << mu.name;
      worst_length = std::max(worst_length, rms_length);
      for (int i = 0; i < n; ++i) {
        const double rms = std::sqrt(sum_arm[i] / checks);
        EXPECT_LE(rms, 0.003) << file << " " << mu.name << " moment arm " << m.coordinates[s.coordinates[i]].name;
        worst_arm = std::max(worst_arm, rms);
      }
    }
    RecordProperty(std::string(file) + "_worst_rms_length_mm", std::to_string(1e3 * worst_length));
    RecordProperty(std::string(file) + "_worst_rms_moment_arm_mm", std::to_string(1e3 * worst_arm));
    std::printf("%s: worst held-out RMS %.3f mm (length), %.3f mm (moment arm)\n", file, 1e3 * worst_length, 1e3 * worst_arm);
  }
}

}  // namespace
}  // namespace gaitopt

namespace gaitopt {
namespace {

// The shipped 2D surrogate file with one edit, read against the 2D model's muscles.
std::string edited_surrogate_file(const std::string& from, const std::string& to, const std::string& name) {
  const std::string text = testing::read_text(testing::source_dir() + "/data/surrogates/gait2d.yaml");
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos);
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text.substr(0, at) + to + text.substr(at + from.size());
  return path;
}

TEST(SurrogateFile, MusclesMustBeTheModelsOneEach) {
  const ModelFile model = read_model_file(testing::source_dir() + "/data/models/gait2d.yaml");
  const auto all = read_surrogates_yaml(testing::source_dir() + "/data/surrogates/gait2d.yaml",
                                        model.model, model.muscles);
  ASSERT_EQ(all.size(), model.muscles.size());
  for (std::size_t i = 0; i < all.size(); ++i) EXPECT_EQ(all[i].muscle, model.muscles[i].name);

  const std::string unknown = edited_surrogate_file("muscle: bifemsh_r", "muscle: bifemsh_x", "unknown.yaml");
  EXPECT_THAT([&] { read_surrogates_yaml(unknown, model.model, model.muscles); },
              ::testing::ThrowsMessage<Error>(::testing::AllOf(
                  ::testing::HasSubstr("unknown.yaml:10:"),
                  ::testing::HasSubstr("'bifemsh_x' is not a muscle of the model (did you mean 'bifemsh_r'?)"))));

  const std::string twice = edited_surrogate_file("muscle: bifemsh_r", "muscle: hamstrings_r", "twice.yaml");
  EXPECT_THAT([&] { read_surrogates_yaml(twice, model.model, model.muscles); },
              ::testing::ThrowsMessage<Error>(::testing::HasSubstr("a second surrogate for 'hamstrings_r'")));

  const std::string text = testing::read_text(testing::source_dir() + "/data/surrogates/gait2d.yaml");
  const std::size_t first = text.find("  - muscle: bifemsh_r"), next = text.find("  - muscle:", first + 5);
  const std::string missing = (std::filesystem::temp_directory_path() / "missing.yaml").string();
  std::ofstream(missing) << text.substr(0, first) + text.substr(next);
  EXPECT_THAT([&] { read_surrogates_yaml(missing, model.model, model.muscles); },
              ::testing::ThrowsMessage<Error>(::testing::AllOf(
                  ::testing::HasSubstr("missing.yaml: no surrogate for muscle 'bifemsh_r'"),
                  ::testing::HasSubstr("18 muscles, 17 surrogates"))));
}

}  // namespace
}  // namespace gaitopt

namespace gaitopt {
namespace {

// model.lock: a surrogate held at a coordinate's value equals the fitted polynomial on that
// slice — length and the remaining moment arms — and has the basis a surrogate file lists.
TEST(Surrogate, HoldingACoordinateIsTheFittedPolynomialOnItsSlice) {
  MuscleSurrogate s;
  s.muscle = "m";
  s.coordinates = {2, 5, 7};
  s.order = 4;
  s.exponents = polynomial_exponents(3, 4);
  for (std::size_t k = 0; k < s.exponents.size(); ++k) s.coefficients.push_back(0.02 * std::sin(1.0 + k));
  s.rms_moment_arm = {1e-3, 2e-3, 3e-3};
  s.max_moment_arm = {4e-3, 5e-3, 6e-3};
  const double held = -0.37;
  const MuscleSurrogate r = hold_coordinates(s, {{5, held}});
  ASSERT_EQ(r.coordinates, (std::vector<int>{2, 7}));
  EXPECT_EQ(r.exponents, polynomial_exponents(2, 4));
  EXPECT_EQ(r.rms_moment_arm, (std::vector<double>{1e-3, 3e-3}));
  for (double a : {-0.8, 0.1, 0.9}) {
    for (double b : {-0.5, 0.4}) {
      const double full[3] = {a, held, b}, slice[2] = {a, b};
      EXPECT_NEAR(r.length(slice), s.length(full), 1e-14);
      EXPECT_NEAR(r.moment_arm(slice, 0), s.moment_arm(full, 0), 1e-14);
      EXPECT_NEAR(r.moment_arm(slice, 1), s.moment_arm(full, 2), 1e-14);
    }
  }
  // Holding every coordinate leaves the constant length on that point.
  const MuscleSurrogate all = hold_coordinates(s, {{2, 0.2}, {5, held}, {7, -0.1}});
  const double point[3] = {0.2, held, -0.1};
  EXPECT_TRUE(all.coordinates.empty());
  EXPECT_NEAR(all.length(static_cast<const double*>(nullptr)), s.length(point), 1e-14);
}

}  // namespace
}  // namespace gaitopt
