// `gaitopt fit-surrogates`: the ranges each coordinate is sampled over by default (the gait
// table, the model's range within 90° of the default), the five standard models within 3 mm
// on fresh samples with the default ranges, and a miss named with its errors.

#include "core/run/fit_surrogates.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>

#include "core/common/error.hpp"
#include "core/io/model_file.hpp"
#include "core/io/osim_import.hpp"
#include "core/io/surrogate_file.hpp"
#include "core/muscle/surrogate.hpp"
#include "core/run/eval_paths.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

using ::testing::HasSubstr;
using ::testing::MatchesRegex;

constexpr double kDeg = M_PI / 180;

Coordinate coordinate(const std::string& name, double lo_deg, double hi_deg,
                      double default_deg = 0) {
  Coordinate c;
  c.name = name;
  c.range_min = lo_deg * kDeg;
  c.range_max = hi_deg * kDeg;
  c.default_value = default_deg * kDeg;
  return c;
}

// Coordinates only, and the joint on ground that makes pelvis_tilt the floating base.
MultibodyModel coordinates_model() {
  MultibodyModel m;
  m.coordinates = {coordinate("pelvis_tilt", -90, 90),
                   coordinate("hip_flexion_r", -120, 120),  // the table's [-50, 50]
                   coordinate("knee_angle_r", -60, 10),     // the table's [-90, 0] within [-60, 10]
                   coordinate("arm_flex_r", -180, 180, 10),  // not in the table: within 90° of 10°
                   coordinate("elbow_flex_r", 0, 150),       // not in the table: [0, 90]
                   coordinate("mtp_angle_r", 60, 90, 70),    // the table's [-20, 50] is outside
                   coordinate("wrist_flex_r", -70, 70),      // locked: not sampled
                   coordinate("lumbar_bending", 0, 0)};      // translational, below
  m.coordinates[6].locked = true;
  m.coordinates[7].rotational = false;
  m.coordinates[7].range_min = -0.02;
  m.coordinates[7].range_max = 0.03;
  Joint base;
  base.name = "ground_pelvis";
  base.axes[0].function = {AxisFunction::Kind::kLinear, 0, {1.0, 0.0}};
  m.joints.push_back(base);
  return m;
}

const SamplingRange& range_of(const MultibodyModel& m, const std::vector<SamplingRange>& ranges,
                              const std::string& name) {
  for (const SamplingRange& r : ranges) {
    if (m.coordinates[r.coordinate].name == name) return r;
  }
  throw std::runtime_error("no sampling range for " + name);
}

TEST(FitSurrogates, DefaultRangesFollowTheGaitTableAndTheModel) {
  const MultibodyModel m = coordinates_model();
  SurrogateFitRequest request;
  const std::vector<SamplingRange> ranges = surrogate_sampling_ranges(m, request);
  ASSERT_EQ(ranges.size(), 6u);  // neither the floating base nor the locked wrist
  for (const SamplingRange& r : ranges) {
    EXPECT_NE(m.coordinates[r.coordinate].name, "pelvis_tilt");
    EXPECT_NE(m.coordinates[r.coordinate].name, "wrist_flex_r");
  }
  const SamplingRange& hip = range_of(m, ranges, "hip_flexion_r");
  EXPECT_NEAR(hip.lower, -50 * kDeg, 1e-15);
  EXPECT_NEAR(hip.upper, 50 * kDeg, 1e-15);
  EXPECT_EQ(hip.source, "gait table");
  const SamplingRange& knee = range_of(m, ranges, "knee_angle_r");
  EXPECT_NEAR(knee.lower, -60 * kDeg, 1e-15);
  EXPECT_NEAR(knee.upper, 0, 1e-15);
  EXPECT_EQ(knee.source, "gait table, within the model's [-60°, 10°]");
  const SamplingRange& arm = range_of(m, ranges, "arm_flex_r");
  EXPECT_NEAR(arm.lower, -80 * kDeg, 1e-15);
  EXPECT_NEAR(arm.upper, 100 * kDeg, 1e-15);
  EXPECT_EQ(arm.source, "model's [-180°, 180°] within 90° of the default");
  const SamplingRange& elbow = range_of(m, ranges, "elbow_flex_r");
  EXPECT_NEAR(elbow.lower, 0, 1e-15);
  EXPECT_NEAR(elbow.upper, 90 * kDeg, 1e-15);
  const SamplingRange& mtp = range_of(m, ranges, "mtp_angle_r");
  EXPECT_NEAR(mtp.lower, 60 * kDeg, 1e-15);
  EXPECT_NEAR(mtp.upper, 90 * kDeg, 1e-15);
  EXPECT_EQ(mtp.source, "model's range (the gait table's [-20°, 50°] is outside it)");
  const SamplingRange& slide = range_of(m, ranges, "lumbar_bending");
  EXPECT_EQ(slide.lower, -0.02);
  EXPECT_EQ(slide.upper, 0.03);
  EXPECT_THAT(slide.source, HasSubstr("translational"));

  // --model-ranges: every candidate over the model's range.
  request.model_ranges = true;
  for (const SamplingRange& r : surrogate_sampling_ranges(m, request)) {
    EXPECT_EQ(r.lower, m.coordinates[r.coordinate].range_min);
    EXPECT_EQ(r.upper, m.coordinates[r.coordinate].range_max);
    EXPECT_EQ(r.source, "model's range");
  }

  // A motion: its coordinates over its range ± the margin, within the model's; the others as
  // by default.
  const auto motion = std::filesystem::temp_directory_path() / "hip.csv";
  std::ofstream(motion) << "hip_flexion_r\n-0.2\n0.4\n0.1\n";
  request.model_ranges = false;
  request.ranges_file = motion.string();
  request.margin_deg = 5;
  const std::vector<SamplingRange> with_motion = surrogate_sampling_ranges(m, request);
  const SamplingRange& hip_motion = range_of(m, with_motion, "hip_flexion_r");
  EXPECT_NEAR(hip_motion.lower, -0.2 - 5 * kDeg, 1e-15);
  EXPECT_NEAR(hip_motion.upper, 0.4 + 5 * kDeg, 1e-15);
  EXPECT_EQ(hip_motion.source, "hip.csv ± 5°");
  EXPECT_EQ(range_of(m, with_motion, "knee_angle_r").source, knee.source);
}

TEST(FitSurrogates, TheGaitTableIsPredSimsAndBadTablesAreNamed) {
  const std::vector<CoordinateRangeDeg> table =
      read_coordinate_ranges_deg(default_gait_ranges_file());
  ASSERT_EQ(table.size(), 19u);  // PredSim's default_msk_geom_bounds.csv, commit 04a892a
  EXPECT_EQ(table[0].name, "hip_flexion_r");
  EXPECT_EQ(table[0].lower, -50);
  EXPECT_EQ(table[14].name, "mtp_angle_r");
  EXPECT_EQ(table[14].upper, 50);

  // A table's text, written to table.yaml, read: the error names the file, line, column and key.
  auto table_with = [](const std::string& text) {
    const std::string path = (std::filesystem::temp_directory_path() / "table.yaml").string();
    std::ofstream(path) << text;
    return [path] { read_coordinate_ranges_deg(path); };
  };
  using ::testing::ThrowsMessage;
  EXPECT_THAT(table_with("coordinates:\n  hip_flexion_r: [-50, 50]\n  knee_angle_r: [0, -90]\n"),
              ThrowsMessage<Error>(HasSubstr("table.yaml:3:17: coordinates.knee_angle_r: expected "
                                             "[lower, upper] in degrees with lower < upper")));
  EXPECT_THAT(table_with("coordinates:\n  knee_angle_r: [-90]\n"),
              ThrowsMessage<Error>(HasSubstr(
                  "coordinates.knee_angle_r: expected a list of 2 numbers, got 1 values")));
  EXPECT_THAT(table_with("ranges:\n  knee_angle_r: [-90, 0]\n"),
              ThrowsMessage<Error>(HasSubstr("coordinates: required key missing")));
}

// Fresh samples, every candidate coordinate uniform within its sampling range at once, through
// eval-paths from the geometry and from the surrogates: per muscle, the RMS difference of l_MT
// and of each moment arm the surrogate has. The fit holds the RMS on its own samples within
// 3 mm; on 1500 fresh ones it differs by the sampling error of errors with long tails (moment
// arms 40 mm off where the hip's paths bend sharply), so 10 % more is allowed.
void expect_within_3mm_on_fresh_samples(const ModelFile& model,
                                        const std::vector<MuscleSurrogate>& fits,
                                        const std::vector<SamplingRange>& ranges,
                                        const std::string& file) {
  MotionTable q;
  for (const SamplingRange& r : ranges)
    q.columns.push_back(model.model.coordinates[r.coordinate].name);
  std::mt19937 rng(17);
  for (int k = 0; k < 1500; ++k) {
    std::vector<double> row;
    for (const SamplingRange& r : ranges)
      row.push_back(std::uniform_real_distribution<double>(r.lower, r.upper)(rng));
    q.rows.push_back(row);
  }
  const PathTable geometry = evaluate_paths(model, q, nullptr),
                  surrogate = evaluate_paths(model, q, &fits);
  std::map<std::string, std::size_t> geometry_column;
  for (std::size_t c = 0; c < geometry.columns.size(); ++c)
    geometry_column[geometry.columns[c]] = c;
  for (std::size_t c = 0; c < surrogate.columns.size(); ++c) {
    const std::string& name = surrogate.columns[c];
    const auto g = geometry_column.find(name);  // absent: a moment arm of zero in every row
    double sum = 0;
    for (std::size_t r = 0; r < q.rows.size(); ++r) {
      const double e =
          surrogate.rows[r][c] - (g == geometry_column.end() ? 0.0 : geometry.rows[r][g->second]);
      sum += e * e;
    }
    EXPECT_LE(std::sqrt(sum / q.rows.size()), 0.0033) << file << " " << name;
  }
}

// The default call, `gaitopt fit-surrogates MODEL.yaml` on what import-osim wrote: every muscle
// of the five standard models within 3 mm (over the models' full ranges instead, 18, 16, 52, 53
// and 52 of them), and on fresh samples too.
TEST(FitSurrogates, EveryStandardModelFitsWithin3mmByDefault) {
  GAITOPT_REQUIRE_SHARED(testing::shared_data() + "/models");
  for (const char* file : {"2D_gait.osim", "gait10dof18musc.osim", "gait2392_thelen2003muscle.osim",
                           "subject1_3d.osim", "Falisse_et_al_2022.osim"}) {
    const std::string osim = testing::shared_data() + "/models/" + file;
    if (!testing::shared_file_present(osim)) continue;
    const OsimImport imp = import_osim(osim);
    const auto dir = std::filesystem::temp_directory_path();
    const std::string yaml = (dir / (std::string(file) + ".yaml")).string();
    write_model_yaml({imp.model, imp.muscles, imp.contacts, imp.actuators}, yaml, file);
    SurrogateFitRequest request;
    request.model_file = yaml;
    request.output_file = (dir / (std::string(file) + ".surrogates.yaml")).string();
    const SurrogateFitSummary summary = fit_model_surrogates(request);
    EXPECT_EQ(summary.within_tolerance, summary.muscles)
        << file << ":\n"
        << ::testing::PrintToString(summary.misses);
    EXPECT_TRUE(summary.misses.empty()) << file;
    const ModelFile model = read_model_file(yaml);
    expect_within_3mm_on_fresh_samples(
        model, read_surrogates_yaml(request.output_file, model.model), summary.ranges, file);
    // The report beside the coefficients says which ranges were used.
    const std::string report = testing::read_text(request.output_file + ".md");
    EXPECT_THAT(report, HasSubstr("| hip_flexion_r | -50° | 50° | gait table |")) << file;
    EXPECT_THAT(report, HasSubstr("| knee_angle_r | -90° | 0° | gait table |")) << file;
  }
}

// Over the default ranges the 2022 model's glut_max3_r meets 3 mm on its own samples at order
// 5, but not on fresh ones (errors with long tails, moment arms 40 mm off where the path,
// without its wrap object, bends sharply): the fit raises the order until both are within.
TEST(FitSurrogates, AnOrderMustHoldOnFreshSamplesToo) {
  const std::string osim = testing::shared_data() + "/models/Falisse_et_al_2022.osim";
  GAITOPT_REQUIRE_SHARED(osim);
  const OsimImport imp = import_osim(osim);
  SurrogateFitOptions o;
  std::vector<int> candidates;
  for (const SamplingRange& r : surrogate_sampling_ranges(imp.model, SurrogateFitRequest{})) {
    candidates.push_back(r.coordinate);
    o.ranges[r.coordinate] = {r.lower, r.upper};
  }
  const auto glut = std::find_if(imp.muscles.begin(), imp.muscles.end(),
                                 [](const Muscle& mu) { return mu.name == "glut_max3_r"; });
  ASSERT_NE(glut, imp.muscles.end());
  const MuscleSurrogate checked = fit_surrogate(imp.model, *glut, candidates, o);
  EXPECT_EQ(checked.order, 6);
  EXPECT_TRUE(within_tolerance(checked, o.tolerance));
  SurrogateFitOptions lower = o;
  lower.max_order = 5;
  const MuscleSurrogate s = fit_surrogate(imp.model, *glut, candidates, lower);
  EXPECT_LE(s.rms_length, o.tolerance);
  for (double r : s.rms_moment_arm) EXPECT_LE(r, o.tolerance);  // within on its own samples
  EXPECT_GT(*std::max_element(s.fresh_rms_moment_arm.begin(), s.fresh_rms_moment_arm.end()),
            o.tolerance);
  EXPECT_FALSE(within_tolerance(s, o.tolerance));
}

// Over its full ranges gait10dof18musc's iliopsoas stays above 3 mm at order 9: the summary
// names both with the error above the tolerance and by how much.
TEST(FitSurrogates, AMissIsNamedWithItsErrors) {
  const std::string osim = testing::shared_data() + "/models/gait10dof18musc.osim";
  GAITOPT_REQUIRE_SHARED(osim);
  SurrogateFitRequest request;
  request.model_file = osim;
  request.output_file = (std::filesystem::temp_directory_path() / "full.yaml").string();
  request.model_ranges = true;
  const SurrogateFitSummary summary = fit_model_surrogates(request);
  EXPECT_EQ(summary.muscles, 18);
  EXPECT_EQ(summary.within_tolerance, 16);
  ASSERT_EQ(summary.misses.size(), 2u);
  EXPECT_THAT(summary.misses[0],
              MatchesRegex("iliopsoas_r: l_MT 4\\.[0-9]+ mm RMS \\(1\\.[0-9]+ mm above 3 mm\\)"
                           ".*, at order 9 \\(10 terms\\)"));
  EXPECT_THAT(summary.misses[1], HasSubstr("iliopsoas_l: l_MT"));
  const std::string report = testing::read_text(request.output_file + ".md");
  EXPECT_THAT(report, HasSubstr("Above 3 mm RMS (2 of 18 muscles):\n\n- iliopsoas_r: l_MT"));
  EXPECT_THAT(report, HasSubstr("| hip_flexion_r | -120° | 120° | model's range |"));
}

}  // namespace
}  // namespace gaitopt
