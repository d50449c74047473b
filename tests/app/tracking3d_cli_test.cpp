// The whole 3D tracking pipeline on a coarser mesh (N = 10 over the paper's 0.8 s window):
// spec → 3D model, surrogates, trial and data-informed guess → codegen (libtcc: seconds to
// compile) → IPOPT → tracked curves, calibrated spheres, OpenSim files and plots; and
// check-derivatives on the tracking kernel. The full-size solves (N = 50, the three guesses)
// run in scripts/tracking3d_runs.sh.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/ad/compiler.hpp"
#include "tests/app/cli_support.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string compiler_setting() {
  return ad::libtcc_available() ? " --set codegen.compiler=libtcc" : "";
}

TEST(Tracking3dCli, CoarseTrackingSolvesCalibratesAndWritesTheReport) {
  const std::string out = (fs::temp_directory_path() / "gaitopt_tracking3d_cli" / "track10").string();
  fs::remove_all(out);
  const testing::CliRun r = testing::gaitopt(
      "solve " + testing::source_dir() + "/specs/tracking3d/track.yaml -o " + out +
      " -q --set transcription.intervals=10" + compiler_setting());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto m = nlohmann::json::parse(read_file(fs::path(out) / "metrics.json"));
  EXPECT_EQ(m["solver"]["status"], "Solve_Succeeded");
  // 18 parameters + 250 initial states + N·(221 controls + 4·250 states), N = 10.
  EXPECT_EQ(m["problem"]["variables"], 18 + 250 + 10 * 1221);
  EXPECT_EQ(m["problem"]["equality_constraints"], 10 * 1121);
  EXPECT_EQ(m["problem"]["inequality_constraints"], 10 * 184);

  // Every calibrated parameter within its bounds (IPOPT may sit on them up to its bound_push).
  const auto& params = m["results"]["contact_parameters"];
  ASSERT_EQ(params.size(), 18u);
  int moved = 0;
  for (const auto& [name, p] : params.items()) {
    const double v = p["value"], lo = p["lower"], hi = p["upper"], g = p["generic"];
    EXPECT_GE(v, lo - 1e-8) << name;
    EXPECT_LE(v, hi + 1e-8) << name;
    moved += std::abs(v - g) > 1e-3;  // calibrated: at least a millimetre from the generic
  }
  EXPECT_GT(moved, 6);

  // The motion is tracked. Thresholds: the coordinate term carries weight 10 and the model
  // follows its own IK data; every one of the 12 joint angles of the paper's Fig 5 reaches
  // R² ≥ 0.9 (0.96–0.996 here), the vertical GRFs — what the calibration is for — ≥ 0.95, and
  // the mean over the 36 curves ≥ 0.9 (the paper: 0.95 ± 0.17; a torque or a small GRM
  // component may fall low, the paper's SD says so).
  const auto& tracking = m["results"]["tracking"];
  const auto& r2 = tracking["r2"];
  ASSERT_EQ(r2.size(), 36u);
  for (const char* joint : {"hip_flexion", "hip_adduction", "hip_rotation", "knee_angle",
                            "ankle_angle", "subtalar_angle"}) {
    for (const char* side : {"_r", "_l"}) {
      const std::string id = std::string("angle_") + joint + side;
      EXPECT_GE(r2[id].get<double>(), 0.9) << id;
    }
  }
  EXPECT_GE(r2["grf_right_y"].get<double>(), 0.95);
  EXPECT_GE(r2["grf_left_y"].get<double>(), 0.95);
  EXPECT_GE(tracking["r2_mean"].get<double>(), 0.9);

  // OpenSim files and the sphere table.
  const std::string motion = read_file(fs::path(out) / "motion.mot");
  EXPECT_THAT(motion, HasSubstr("inDegrees=yes"));
  EXPECT_THAT(motion, HasSubstr("nRows=11"));
  for (const char* c : {"pelvis_tilt", "pelvis_tz", "hip_rotation_l", "subtalar_angle_r", "pro_sup_r", "elbow_flex_l"}) {
    EXPECT_THAT(motion, HasSubstr(c));
  }
  const std::string grf = read_file(fs::path(out) / "grf.mot");
  for (const char* c : {"ground_force_r_vy", "ground_force_l_px", "ground_torque_r_y"}) {
    EXPECT_THAT(grf, HasSubstr(c));
  }
  const std::string spheres = read_file(fs::path(out) / "contact_spheres.csv");
  EXPECT_THAT(spheres, HasSubstr("sphere,body,x,y,z,radius,x_generic,z_generic,radius_generic"));
  EXPECT_THAT(spheres, HasSubstr("s6_l,toes_l,"));
  EXPECT_EQ(std::count(spheres.begin(), spheres.end(), '\n'), 13);
  const std::string csv = read_file(fs::path(out) / "tracking.csv");
  EXPECT_THAT(csv, HasSubstr("angle_knee_angle_r_tracked,angle_knee_angle_r_simulated"));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 11);
  // The activations are compared with EMG, which is not tracked (before, their sheet said
  // "tracked data" and each plot's y axis "-").
  const std::string script = read_file(fs::path(out) / "plots" / "tracking.gp");
  const std::string activations = script.substr(script.find("set output 'activations.png'"));
  EXPECT_THAT(activations, HasSubstr("gaitopt muscle activations (red) vs EMG envelopes"));
  EXPECT_THAT(activations.substr(0, activations.find("unset multiplot")),
              AllOf(HasSubstr("not tracked"), ::testing::Not(HasSubstr("tracked trial")),
                    HasSubstr("set ylabel \"activation (0–1)\""), ::testing::Not(HasSubstr("set ylabel \"-\""))));
  EXPECT_THAT(script, HasSubstr("set title \"knee moment (right)  R² = "));
  const std::string summary = read_file(fs::path(out) / "summary.md");
  EXPECT_THAT(summary, HasSubstr("## Tracking"));
  EXPECT_THAT(summary, HasSubstr("## Contact spheres"));
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    for (const char* f : {"angles.png", "torques.svg", "ground_reactions.png", "feet.png"}) {
      EXPECT_TRUE(fs::exists(fs::path(out) / "plots" / f)) << f;
    }
  }
}

TEST(Tracking3dCli, CheckDerivativesPassesOnTheTrackingKernel) {
  const testing::CliRun r = testing::gaitopt(
      "check-derivatives " + testing::source_dir() +
      "/specs/tracking3d/track.yaml --set transcription.intervals=7 --points 0" + compiler_setting());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("tracking3d_interval"));
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr("OUT OF TOLERANCE")));
}

TEST(Tracking3dCli, SpecErrorsNameTheKeyAndTheChoices) {
  const std::string dir = (fs::temp_directory_path() / "gaitopt_tracking3d_cli").string();
  fs::create_directories(dir);
  const std::string bad = dir + "/bad.yaml";
  std::ofstream(bad) << "problem: tracking3d\nocp:\n  calibration:\n    free: [x, radios]\n";
  testing::CliRun r = testing::gaitopt("validate " + bad);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.output, HasSubstr("bad.yaml:4"));
  EXPECT_THAT(r.output, HasSubstr("ocp.calibration.free: got 'radios'; valid choices: x, z, radius"));
  std::ofstream(bad) << "problem: tracking3d\nmodel:\n  contact:\n    spheres:\n"
                        "      - {name: s1, body: calcn_l, location: [0, 0, 0]}\n";
  EXPECT_THAT(testing::gaitopt("validate " + bad).output,
              HasSubstr("model.contact.spheres[0].body: 'calcn_l': spheres are given on the right foot"));
  std::ofstream(bad) << "problem: tracking3d\nmodel:\n  contact:\n    spheres:\n"
                        "      - {name: s1, body: heel_r, location: [0, 0, 0]}\n";
  EXPECT_THAT(testing::gaitopt("validate " + bad).output, HasSubstr("the model has no body 'heel_r'; bodies: pelvis"));
  std::ofstream(bad) << "problem: tracking3d\ntracking:\n  window: [3.0, 4.0]\n";
  EXPECT_THAT(testing::gaitopt("validate " + bad).output, HasSubstr("is not inside the data's"));
  std::ofstream(bad) << "problem: tracking3d\ntracking:\n  untracked: [pelvis_tyy]\n";
  EXPECT_THAT(testing::gaitopt("validate " + bad).output,
              HasSubstr("tracking.untracked: 'pelvis_tyy' is not a degree of freedom of the model"));
  std::ofstream(bad) << "problem: tracking3d\ninitial_guess:\n  number: 2\n  muscles:\n    activation: a.csv\n";
  EXPECT_THAT(testing::gaitopt("validate " + bad).output, HasSubstr("only initial guess 3 reads muscle states"));
}

// The shipped trial with its rotations converted to radians and the header left at
// inDegrees=yes: before, it was tracked as angles of about 1°, without a word.
TEST(Tracking3dCli, AnIkFileInRadiansThatSaysDegreesIsFlagged) {
  const std::string dir = (fs::temp_directory_path() / "gaitopt_tracking3d_cli").string();
  fs::create_directories(dir);
  std::istringstream shipped(read_file(testing::source_dir() + "/data/tracking3d/ik_gait_1.mot"));
  std::ostringstream radians;
  std::vector<std::string> columns;
  bool in_data = false;
  for (std::string line; std::getline(shipped, line);) {
    if (!in_data) {
      radians << line << '\n';
      if (line.rfind("time", 0) == 0) {
        std::istringstream names(line);
        for (std::string c; names >> c;) columns.push_back(c);
        in_data = true;
      }
      continue;
    }
    std::istringstream values(line);
    double v = 0;
    for (std::size_t k = 0; values >> v; ++k) {
      const bool translation = k == 0 || columns[k].ends_with("_tx") || columns[k].ends_with("_ty") ||
                               columns[k].ends_with("_tz");
      radians << (k ? "\t" : "") << (translation ? v : v * M_PI / 180);
    }
    radians << '\n';
  }
  const std::string file = dir + "/ik_radians.mot";
  std::ofstream(file) << radians.str();
  const std::string spec = testing::source_dir() + "/specs/tracking3d/track.yaml";
  const testing::CliRun r = testing::gaitopt("validate " + spec + " --set tracking.ik=" + file);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("gaitopt: warning: " + file + ":5: inDegrees=yes, but its values look like radians"));
  EXPECT_THAT(r.output, HasSubstr("write inDegrees=no in its header"));
  EXPECT_THAT(testing::gaitopt("validate " + spec).output, ::testing::Not(HasSubstr("warning")));
}

}  // namespace
}  // namespace gaitopt
