// The whole walking pipeline on a coarser mesh: spec → 2D model, surrogates and measured guess
// → codegen → IPOPT → gait analysis, OpenSim files and plots. The full-size cases (N = 50, the
// three guesses) run in scripts/predictive2d_runs.sh.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/app/cli_support.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// IPOPT's defaults for the two options walk.yaml sets for its 50 intervals (see there).
const std::string kCoarseIpopt =
    " --set solver.ipopt.quality_function_centrality=none --set solver.ipopt.corrector_type=none";

TEST(Predictive2dCli, CoarseWalkSolvesWalksAndWritesTheGaitReport) {
  const std::string out = (fs::temp_directory_path() / "gaitopt_predictive2d_cli" / "walk25").string();
  fs::remove_all(out);
  // 25 intervals (the paper's mesh is 50), with IPOPT's default barrier update and no
  // corrector: walk.yaml's centrality and corrector, chosen on the paper's mesh, end in another
  // gait at 25 intervals (0.19).
  const testing::CliRun r = testing::gaitopt(
      "solve " + testing::source_dir() + "/specs/predictive2d/walk.yaml -o " + out +
      " -q --set transcription.intervals=25" + kCoarseIpopt);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto m = nlohmann::json::parse(read_file(fs::path(out) / "metrics.json"));
  EXPECT_EQ(m["solver"]["status"], "Solve_Succeeded");
  EXPECT_EQ(m["problem"]["variables"], 57 + 25 * 275 + 1);
  EXPECT_EQ(m["problem"]["ipopt_variables"], 57 + 25 * 275);
  // Baseline: walk.yaml at N = 25 from guess 2 (codegen, MUMPS with reference BLAS, L-BFGS
  // extended system, alpha_for_y bound-mult) reached J = 0.0635143 (295 iterations) when
  // recorded on 2026-12-16; solved to tol 1e-6 it reproduces to ~1e-6 relative. A 1 % change of
  // one weight moved it by 0.6 % (acceleration) and a 0.75 % faster speed by 1.5 %: the 2e-4
  // tolerance catches a changed model, weight or constraint, not round-off.
  EXPECT_NEAR(m["solver"]["objective"].get<double>(), 0.0635143, 2e-4 * 0.0635143);
  // walk.yaml finishes with the exact Hessian (solver.finish): L-BFGS alone took 295
  // iterations to the same optimum, with the finish 212 + 24, and with walk.yaml's iterative
  // refinement setting too 177 + 18.
  EXPECT_TRUE(m["solver"]["finish"]["ran"].get<bool>());
  EXPECT_EQ(m["solver"]["finish"]["status"], "Solve_Succeeded");
  const auto& g = m["results"];
  // It walks: a heel strike, human-like timing and loads.
  EXPECT_TRUE(g["heel_strike_found"].get<bool>());
  EXPECT_GT(g["stance_fraction"].get<double>(), 0.5);
  EXPECT_LT(g["stance_fraction"].get<double>(), 0.7);
  EXPECT_GT(g["cadence_steps_per_min"].get<double>(), 90.0);
  EXPECT_LT(g["cadence_steps_per_min"].get<double>(), 150.0);
  EXPECT_GT(g["peak_vertical_grf_bw"].get<double>(), 1.0);
  EXPECT_LT(g["peak_vertical_grf_bw"].get<double>(), 2.5);
  if (testing::shared_file_present(testing::shared_data() + "/experimental/subject1")) {
    // Against measured gait the hip and ankle moments follow the pattern (paper Fig 5).
    EXPECT_GT(g["curves"]["angle_hip_flexion_r"]["r2"].get<double>(), 0.3);
    EXPECT_GT(g["curves"]["torque_ankle_angle_r"]["r2"].get<double>(), 0.5);
  }

  // OpenSim files: every model coordinate in degrees over the 2N rows; GRFs per foot.
  const std::string motion = read_file(fs::path(out) / "motion.mot");
  EXPECT_THAT(motion, HasSubstr("inDegrees=yes"));
  EXPECT_THAT(motion, HasSubstr("nRows=50"));
  for (const char* c : {"pelvis_tilt", "pelvis_tx", "hip_flexion_r", "knee_angle_l", "ankle_angle_r", "lumbar"}) {
    EXPECT_THAT(motion, HasSubstr(c));
  }
  const std::string grf = read_file(fs::path(out) / "grf.mot");
  EXPECT_THAT(grf, HasSubstr("ground_force_r_vy"));
  EXPECT_THAT(grf, HasSubstr("ground_torque_l_z"));
  for (const char* f : {"summary.md", "gait_cycle.csv", "solution.csv", "plots/gait.gp"}) {
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  }
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    EXPECT_TRUE(fs::exists(fs::path(out) / "plots" / "kinematics.png"));
    EXPECT_TRUE(fs::exists(fs::path(out) / "plots" / "activations.svg"));
  }
  const std::string summary = read_file(fs::path(out) / "summary.md");
  EXPECT_THAT(summary, HasSubstr("## Gait"));
  EXPECT_THAT(summary, HasSubstr("stride length"));
}

TEST(Predictive2dCli, IdenticalRunsGiveIdenticalIterates) {
  // MUMPS's SCOTCH ordering is threaded; gaitopt runs it on one thread so that a spec solved
  // twice takes the same path (without it, runs diverged after 3 iterations).
  std::vector<std::string> logs;
  for (int run = 0; run < 2; ++run) {
    const std::string out = (fs::temp_directory_path() / "gaitopt_predictive2d_cli" /
                             ("repeat" + std::to_string(run))).string();
    const testing::CliRun r = testing::gaitopt(
        "solve " + testing::source_dir() + "/specs/predictive2d/walk.yaml -o " + out +
        " -q --set transcription.intervals=25 --set solver.max_iter=40");
    EXPECT_EQ(r.code, 1) << r.output;  // stopped by max_iter
    const std::string log = read_file(fs::path(out) / "ipopt.log");
    const auto first = log.find("iter    objective");
    const auto last = log.find("Number of Iterations");
    ASSERT_NE(first, std::string::npos);
    logs.push_back(log.substr(first, last - first));
  }
  EXPECT_EQ(logs[0], logs[1]);
}

TEST(Predictive2dCli, CheckDerivativesPassesOnTheWalkingKernels) {
  const testing::CliRun r = testing::gaitopt(
      "check-derivatives " + testing::source_dir() +
      "/specs/predictive2d/walk.yaml --set transcription.intervals=3 --points 1");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("predictive2d_interval"));
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr("FAIL")));
}

TEST(Predictive2dCli, SpecErrorsNameTheKeyAndTheChoices) {
  const std::string dir = (fs::temp_directory_path() / "gaitopt_predictive2d_cli").string();
  fs::create_directories(dir);
  const std::string bad = dir + "/bad.yaml";
  std::ofstream(bad) << "problem: predictive2d\nmodel:\n  contact_friction: smoth\n";
  const testing::CliRun r = testing::gaitopt("validate " + bad);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.output, HasSubstr("bad.yaml:3"));
  EXPECT_THAT(r.output, HasSubstr("model.contact_friction"));
  EXPECT_THAT(r.output, HasSubstr("smooth"));
  std::ofstream(bad) << "problem: predictive2d\ninitial_guess:\n  number: 1\n  file: x.mot\n";
  EXPECT_THAT(testing::gaitopt("validate " + bad).output, HasSubstr("initial_guess.file"));
}

}  // namespace
}  // namespace gaitopt
