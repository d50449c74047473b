// The whole 3D predictive pipeline on a coarse mesh (N = 10 intervals over the half gait cycle):
// spec → Falisse et al. 2022 model, surrogates and the measured-cycle guess → codegen (libtcc
// where available: seconds to compile) → IPOPT → a walking gait at the prescribed speed, with
// heel strikes of both feet, its OpenSim files and its curves against PredSim's reference
// cycle. The full solve (N = 50) runs in scripts/predictive3d_reference.sh; the kernels'
// derivatives are checked in tests/problems/predictive3d_test.cpp (and by
// `gaitopt check-derivatives`, 90 s on this problem: the reference script runs it).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/ad/compiler.hpp"
#include "core/io/motion_file.hpp"
#include "tests/app/cli_support.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(Predictive3dCli, CoarseHalfCycleWalksAtTheSpeedWithBothFeetStriking) {
  const std::string out = (fs::temp_directory_path() / "gaitopt_predictive3d_cli" / "walk10").string();
  fs::remove_all(out);
  const std::string compiler = ad::libtcc_available() ? " --set codegen.compiler=libtcc" : "";
#if defined(__SANITIZE_ADDRESS__)
  // Under the sanitizers the whole solve (336 iterations, 3 minutes in the release build)
  // would outgrow the suite; 20 iterations run every part of the pipeline and the report.
  const std::string iterations = " --set solver.max_iter=20";
  const bool whole_solve = false;
#else
  const std::string iterations;
  const bool whole_solve = true;
#endif
  const testing::CliRun r = testing::gaitopt(
      "solve " + testing::source_dir() + "/specs/predictive3d/predsim_falisse2022.yaml -o " + out +
      " -q --set transcription.intervals=10" + compiler + iterations);
  ASSERT_EQ(r.code, whole_solve ? 0 : 1) << r.output;
  const auto m = nlohmann::json::parse(testing::file_text(fs::path(out) / "metrics.json"));
  // 254 initial states + N·(100 interval controls + 3·123 per-point controls + 4·254 states)
  // + the duration; the collocation-point constraints 3·(31 + 92) and 3·(2·92 + 5) per interval.
  EXPECT_EQ(m["problem"]["variables"], 254 + 10 * 1485 + 1);
  EXPECT_EQ(m["problem"]["equality_constraints"], 10 * (3 * 254 + 3 * 123 + 254) + 254);
  EXPECT_EQ(m["problem"]["inequality_constraints"], 10 * 3 * 189);
  EXPECT_THAT(testing::file_text(fs::path(out) / "summary.md"), HasSubstr("## Objective terms"));
  if (!whole_solve) return;
  // The spec ends the solve at IPOPT's acceptable level too (see its solver options).
  EXPECT_THAT(m["solver"]["status"].get<std::string>(),
              ::testing::AnyOf("Solve_Succeeded", "Solved_To_Acceptable_Level"));

  const auto& res = m["results"];
  EXPECT_NEAR(res["speed_m_per_s"].get<double>(), 1.33, 1e-6);
  // A walk, not a run or a shuffle: PredSim's reference strides 1.103 s and 1.467 m with 59 %
  // stance; the coarse mesh lands within a few per cent (1.088 s, 1.447 m, 60 %).
  EXPECT_NEAR(res["stride_time_s"].get<double>(), 1.1027, 0.08);
  EXPECT_NEAR(res["stride_length_m"].get<double>(), 1.4666, 0.1);
  EXPECT_GT(res["stance_fraction"].get<double>(), 0.5);
  EXPECT_LT(res["stance_fraction"].get<double>(), 0.7);
  EXPECT_TRUE(res["heel_strike_found"].get<bool>());
  // The objective near the reference's 339.988 (the coarse mesh: 353.4), and the joint angles
  // close to the reference cycle's.
  EXPECT_GT(m["solver"]["objective"].get<double>(), 330.0);
  EXPECT_LT(m["solver"]["objective"].get<double>(), 380.0);
  EXPECT_GT(res["reference_angle_r2_mean"].get<double>(), 0.7);
  EXPECT_GT(res["curves"]["angle_knee_angle_r"]["r2"].get<double>(), 0.85);
  EXPECT_GT(res["curves"]["angle_hip_flexion_r"]["r2"].get<double>(), 0.85);

  // Both feet strike and leave the ground: each foot's vertical force over the cycle spans
  // swing (≈ 0) and stance (about body weight).
  const MotionTable grf = read_motion_table((fs::path(out) / "grf.mot").string());
  for (const char* column : {"ground_force_r_vy", "ground_force_l_vy"}) {
    const int c = grf.column(column);
    ASSERT_GE(c, 0) << column;
    double lo = 1e9, hi = -1e9;
    for (const auto& row : grf.rows) {
      lo = std::min(lo, row[c]);
      hi = std::max(hi, row[c]);
    }
    EXPECT_LT(lo, 20.0) << column;
    EXPECT_GT(hi, 62 * 9.81 * 0.9) << column;
  }
  const std::string motion = testing::file_text(fs::path(out) / "motion.mot");
  EXPECT_THAT(motion, HasSubstr("inDegrees=yes"));
  EXPECT_THAT(motion, HasSubstr("nRows=20"));
  for (const char* c : {"pelvis_list", "mtp_angle_l", "lumbar_rotation", "elbow_flex_r"}) {
    EXPECT_THAT(motion, HasSubstr(c));
  }
  const std::string summary = testing::file_text(fs::path(out) / "summary.md");
  EXPECT_THAT(summary, HasSubstr("## Objective terms"));
  EXPECT_THAT(summary, HasSubstr("## Against PredSim reference solve"));
}

TEST(Predictive3dCli, SpecErrorsNameTheKey) {
  const std::string spec = (fs::temp_directory_path() / "gaitopt_predictive3d_bad.yaml").string();
  std::ofstream(spec) << "problem: predictive3d\nocp:\n  distances:\n    - {bodies: [calcn_r, heel_l], min: 0.09}\n";
  const testing::CliRun r = testing::gaitopt("solve " + spec + " -q");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.output, HasSubstr("ocp.distances"));
  EXPECT_THAT(r.output, HasSubstr("the model has no body 'heel_l'"));
}

}  // namespace
}  // namespace gaitopt
