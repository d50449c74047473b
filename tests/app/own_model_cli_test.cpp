// Your own model and trial, as docs/own-model.md walks through it: an OpenSim model imported
// (import-osim), its muscle paths fitted (fit-surrogates), then tracked on an OpenSim-format
// trial at N = 10 with no edit of a model file: gait2392 with its mtp joints locked by the spec
// and the seed paper's spheres chosen by name, the Falisse 2022 model with its own spheres and
// an IK whose mtp angles are constant. And the located refusals on the way, and a report's
// spec.yaml run again from another folder.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/ad/compiler.hpp"
#include "tests/app/cli_support.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path work_dir() {
  const fs::path d = fs::temp_directory_path() / "gaitopt_own_model_cli";
  fs::create_directories(d);
  return d;
}

std::string compiler_setting() {
  return ad::libtcc_available() ? " --set codegen.compiler=libtcc" : "";
}

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
}

/// `model`.osim of the shared data imported and its surrogates fitted over the trial's ranges,
/// once per test run: {model YAML, surrogates}.
std::pair<std::string, std::string> imported(const std::string& model) {
  const fs::path yaml = work_dir() / (model + ".yaml"), fit = work_dir() / (model + "_surrogates.yaml");
  if (!fs::exists(fit)) {
    const testing::CliRun i = testing::gaitopt("import-osim " + testing::shared_data() + "/models/" +
                                               model + ".osim -o " + yaml.string());
    EXPECT_EQ(i.code, 0) << i.output;
    const testing::CliRun f = testing::gaitopt("fit-surrogates " + yaml.string() + " -o " + fit.string() +
                                               " --ranges " + testing::source_dir() +
                                               "/data/tracking3d/ik_gait_1.mot");
    EXPECT_EQ(f.code, 0) << f.output;
  }
  return {yaml.string(), fit.string()};
}

/// A copy of an OpenSim table with constant columns added (`suffix` after each name).
std::string with_constant_columns(const std::string& table, const std::vector<std::string>& names,
                                  const std::string& suffix, const fs::path& out) {
  std::ifstream in(table);
  std::ofstream o(out);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (header && line.rfind("nColumns=", 0) == 0) {
      line = "nColumns=" + std::to_string(std::stoi(line.substr(9)) + names.size());
    } else if (!header && !line.empty()) {
      for (std::size_t k = 0; k < names.size(); ++k) line += "\t0";
    } else if (header && line.rfind("time", 0) == 0) {
      for (const std::string& n : names) line += "\t" + n + suffix;
      header = false;
    }
    o << line << "\n";
  }
  return out.string();
}

std::string validate(const std::string& spec_text, const std::string& name) {
  const fs::path spec = work_dir() / (name + ".yaml");
  write_text(spec, spec_text);
  return testing::gaitopt("validate " + spec.string()).output;
}

// gait2392: its mtp coordinates have no IK column; model.lock holds them at 0 and the surrogate
// fit (which spans them) is evaluated on that slice; the paper's spheres by name, as the model
// has none. Measured: 612 iterations, R² 0.943 ± 0.165 (the paper's subject on its own model:
// 0.95 ± 0.17), so 0.85 leaves room for IPOPT's path and still fails a wrong model or trial.
TEST(OwnModel, Gait2392TracksWithItsMtpLockedAndThePaperSpheres) {
  GAITOPT_REQUIRE_SHARED(testing::shared_data() + "/models/gait2392_thelen2003muscle.osim");
  const auto [model, fit] = imported("gait2392_thelen2003muscle");
  const fs::path spec = work_dir() / "gait2392.yaml";
  write_text(spec, "problem: tracking3d\nmodel:\n  file: " + model + "\n  surrogates: " + fit +
                       "\n  lock: [mtp_angle_r, mtp_angle_l]\n  contact: {spheres: paper_subject1}\n"
                       "transcription: {intervals: 10}\n");
  const std::string out = (work_dir() / "gait2392_report").string();
  fs::remove_all(out);
  const testing::CliRun r = testing::gaitopt("solve " + spec.string() + " -o " + out + " -q" + compiler_setting());
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json m = testing::metrics(out);
  EXPECT_EQ(m["solver"]["status"], "Solve_Succeeded");
  EXPECT_GT(m["results"]["tracking"]["r2_mean"].get<double>(), 0.85);
  EXPECT_FALSE(m["results"]["tracking"]["r2"].contains("mtp_angle_r"));
  const std::string summary = testing::read_text(fs::path(out) / "summary.md");
  EXPECT_THAT(summary, HasSubstr("contact spheres: the seed paper's 6 per foot for its subject1"));
  EXPECT_THAT(summary, HasSubstr("mtp_angle_r at 0°"));
  EXPECT_THAT(summary, Not(HasSubstr("the paper: 0.95")));  // not the paper's subject
  EXPECT_THAT(summary, HasSubstr("no EMG file"));
  EXPECT_THAT(summary, HasSubstr("passive joint torques (the seed paper's"));
}

// Falisse et al. 2022: 31 DOF with mtp joints and arm actuators of its own, 12 contact spheres;
// the trial's IK holds mtp at 0 (a constant column), which gets bounds from its value ± 10°.
// Measured: 481 iterations, R² 0.823 (left-foot GRF the weakest); with the toes' inertia
// flattened by hand instead of by the importer, another optimum at R² 0.907. 0.8 is below
// both and far above the guess (R² 0.333: its coordinates are the data, nothing else fits).
TEST(OwnModel, Falisse2022TracksWithItsOwnSpheresAndAConstantMtp) {
  GAITOPT_REQUIRE_SHARED(testing::shared_data() + "/models/Falisse_et_al_2022.osim");
  const auto [model, fit] = imported("Falisse_et_al_2022");
  const std::string data = testing::source_dir() + "/data/tracking3d/";
  const std::string ik = with_constant_columns(data + "ik_gait_1.mot", {"mtp_angle_r", "mtp_angle_l"}, "",
                                               work_dir() / "ik_mtp.mot");
  const std::string id = with_constant_columns(data + "id_gait_1.sto", {"mtp_angle_r", "mtp_angle_l"},
                                               "_moment", work_dir() / "id_mtp.sto");
  const fs::path spec = work_dir() / "falisse.yaml";
  write_text(spec, "problem: tracking3d\nmodel:\n  file: " + model + "\n  surrogates: " + fit +
                       "\ntracking:\n  ik: " + ik + "\n  id: " + id + "\ntranscription: {intervals: 10}\n");
  const testing::CliRun v = testing::gaitopt("validate " + spec.string());
  ASSERT_EQ(v.code, 0) << v.output;
  // The model's own spheres, as it places them (s1 at y = −10 mm; the paper's subject: −21.859).
  EXPECT_THAT(v.output, HasSubstr("{name: s1, body: calcn_r, location: [0.001901157884, -0.01,"));
  const std::string out = (work_dir() / "falisse_report").string();
  fs::remove_all(out);
  const testing::CliRun r = testing::gaitopt("solve " + spec.string() + " -o " + out + " -q" + compiler_setting());
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json m = testing::metrics(out);
  EXPECT_EQ(m["solver"]["status"], "Solve_Succeeded");
  EXPECT_GT(m["results"]["tracking"]["r2_mean"].get<double>(), 0.8);
  const std::string summary = testing::read_text(fs::path(out) / "summary.md");
  EXPECT_THAT(summary, HasSubstr("contact spheres: the model's own (6 per foot"));
  EXPECT_THAT(summary, HasSubstr("mtp_angle_r is near-constant in the IK"));
  EXPECT_THAT(summary, HasSubstr("torque actuators (the model's"));
}

// The refusals a user meets on the way, each located at its key with what to do.
TEST(OwnModel, ACoordinateWithoutAColumnSaysHowToLockOrMapIt) {
  GAITOPT_REQUIRE_SHARED(testing::shared_data() + "/models/gait2392_thelen2003muscle.osim");
  const auto [model, fit] = imported("gait2392_thelen2003muscle");
  const std::string head = "problem: tracking3d\nmodel:\n  file: " + model + "\n  surrogates: " + fit + "\n";
  EXPECT_THAT(validate(head + "  contact: {spheres: paper_subject1}\n", "nolock"),
              AllOf(HasSubstr("tracking.ik"), HasSubstr("no column 'mtp_angle_r'"),
                    HasSubstr("model.lock: [mtp_angle_r]"), HasSubstr("tracking.columns")));
  EXPECT_THAT(validate(head + "  lock: [mtp_angle_r, mtp_angle_l]\n", "nospheres"),
              AllOf(HasSubstr("model.contact.spheres"), HasSubstr("has no contact spheres"),
                    HasSubstr("paper_subject1")));
  EXPECT_THAT(validate(head + "  lock: [mtp_angle_r, mtp_angle_l]\n  contact: {spheres: paper_subject1}\n"
                       "tracking:\n  columns: {mtp_angle_r: toe_r}\n", "badmap"),
              AllOf(HasSubstr("tracking.columns.mtp_angle_r"), HasSubstr("not a degree of freedom")));
  EXPECT_THAT(validate(head + "  lock: [mtp_angle_r, mtp_angle_l]\n  contact: {spheres: paper_subject1}\n"
                       "tracking:\n  columns: {knee_angle_r: knee_flexion_r}\n", "missingmap"),
              AllOf(HasSubstr("tracking.columns"), HasSubstr("no column 'knee_flexion_r'")));
}

TEST(OwnModel, ALockIsCheckedAgainstTheModel) {
  const std::string head = "problem: tracking3d\nmodel:\n  file: " + testing::source_dir() +
                           "/data/models/subject1_3d.yaml\n";
  EXPECT_THAT(validate(head + "  lock: [knee_angle]\n", "lock_unknown"),
              AllOf(HasSubstr("model.lock"), HasSubstr("'knee_angle' is not an unlocked coordinate"),
                    HasSubstr("knee_angle_r")));
  EXPECT_THAT(validate(head + "  lock: [pelvis_tx]\n", "lock_base"),
              AllOf(HasSubstr("model.lock"), HasSubstr("moves the floating base")));
  EXPECT_THAT(validate(head + "  lock: {knee_angle_r: 500}\n", "lock_range"),
              AllOf(HasSubstr("model.lock"), HasSubstr("held at 500 deg is outside its range")));
  // Held at a value: the effective spec writes it in degrees, the arm is then no DOF.
  const std::string ok = validate(head + "  lock: {elbow_flex_r: 20}\n", "lock_ok");
  EXPECT_THAT(ok, HasSubstr("lock: {elbow_flex_r: 20}"));
  EXPECT_THAT(ok, HasSubstr("valid ("));
}

TEST(OwnModel, ADofWithNeitherAMuscleNorAnActuatorIsRefused) {
  // The paper's subject without its arm actuators: the arms are spanned by no muscle.
  std::ifstream in(testing::source_dir() + "/data/models/subject1_3d.yaml");
  std::string text, line;
  while (std::getline(in, line)) {
    if (line.find("{name: actuator_") == std::string::npos && line != "actuators:") text += line + "\n";
  }
  const fs::path model = work_dir() / "subject1_no_actuators.yaml";
  write_text(model, text);
  EXPECT_THAT(validate("problem: tracking3d\nmodel:\n  file: " + model.string() + "\n", "noactuators"),
              AllOf(HasSubstr("model.file"), HasSubstr("'arm_flex_r' has neither a muscle"),
                    HasSubstr("CoordinateActuator"), HasSubstr("model.lock")));
}

TEST(OwnModel, ANotANumberInTheTrialIsALocatedErrorInValidate) {
  const std::string data = testing::source_dir() + "/data/tracking3d/";
  std::ifstream in(data + "ik_gait_1.mot");
  std::string text, line;
  int row = -1;
  while (std::getline(in, line)) {
    if (row >= 0 && ++row == 3) line = std::regex_replace(line, std::regex("^([^\t]*\t[^\t]*)\t[^\t]*"), "$1\tnan");
    if (line.rfind("time", 0) == 0) row = 0;
    text += line + "\n";
  }
  const fs::path ik = work_dir() / "ik_nan.mot";
  write_text(ik, text);
  EXPECT_THAT(validate("problem: tracking3d\ntracking:\n  ik: " + ik.string() + "\n", "nan"),
              AllOf(HasSubstr("tracking.ik"), HasSubstr("ik_nan.mot:10:3 (pelvis_list): 'nan' is not a finite number")));
}

// A report's spec.yaml is the effective spec with absolute paths: solved again from another
// folder, it gives the same solve. Before, its paths were relative to the first run's folder.
TEST(OwnModel, AReportsSpecRunsAgainFromAnotherFolder) {
  const fs::path first = work_dir() / "rerun_first", second = work_dir() / "rerun_second";
  fs::remove_all(first);
  fs::remove_all(second);
  const fs::path folder = work_dir() / "specs_here";
  fs::create_directories(folder / "models");
  fs::copy_file(testing::source_dir() + "/data/models/gait2d.yaml", folder / "models" / "m.yaml",
                fs::copy_options::overwrite_existing);
  write_text(folder / "walk.yaml", "problem: predictive2d\nmodel:\n  file: models/m.yaml\n"
                                   "transcription: {intervals: 10}\nsolver: {max_iter: 15}\n");
  const testing::CliRun a = testing::gaitopt("solve walk.yaml -o " + first.string() + " -q",
                                             "cd " + folder.string() + " &&");
  ASSERT_THAT(a.code, ::testing::AnyOf(0, 1)) << a.output;
  const std::string spec = testing::read_text(first / "spec.yaml");
  EXPECT_THAT(spec, HasSubstr("file: " + (folder / "models" / "m.yaml").string()));
  const testing::CliRun b = testing::gaitopt("solve " + (first / "spec.yaml").string() + " -o " +
                                             second.string() + " -q", "cd / &&");
  ASSERT_EQ(b.code, a.code) << b.output;
  const nlohmann::json ma = testing::metrics(first.string()), mb = testing::metrics(second.string());
  EXPECT_EQ(ma["solver"]["iterations"], mb["solver"]["iterations"]);
  EXPECT_EQ(ma["solver"]["objective"], mb["solver"]["objective"]);
  EXPECT_EQ(ma["spec_hash"], mb["spec_hash"]);
}

}  // namespace
}  // namespace gaitopt

namespace gaitopt {
namespace {

std::vector<std::vector<double>> solution_rows(const fs::path& report) {
  std::ifstream in(report / "solution.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

// initial_guess.from: a report's solution is the next solve's starting point — on the same
// mesh the very point (IPOPT stopped at iteration 0 returns it), on a mesh twice as fine the
// same states at the mesh points both have (interpolation at the report's own points).
TEST(WarmStart, AReportSeedsTheSameMeshAndAFinerOne) {
  const fs::path first = work_dir() / "warm_first", same = work_dir() / "warm_same", fine = work_dir() / "warm_fine";
  for (const fs::path& p : {first, same, fine}) fs::remove_all(p);
  const std::string spec = testing::source_dir() + "/specs/pendulum/pendulum3.yaml";
  ASSERT_EQ(testing::gaitopt("solve " + spec + " --set transcription.intervals=25 -q -o " + first.string()).code, 0);
  // The same NLP: IPOPT resumes at the report's point with its multipliers, converged already.
  const testing::CliRun a = testing::gaitopt("solve " + spec + " --set transcription.intervals=25 --set initial_guess.from=" +
                                             first.string() + " -q -o " + same.string());
  ASSERT_EQ(a.code, 0) << a.output;
  EXPECT_EQ(testing::metrics(same.string())["solver"]["iterations"], 0);
  EXPECT_THAT(testing::read_text(same / "summary.md"),
              HasSubstr("the same problem on the same mesh, so IPOPT resumes at the report's point with its multipliers"));
  const auto x0 = solution_rows(first), x1 = solution_rows(same);
  ASSERT_EQ(x0.size(), 76u);
  ASSERT_EQ(x1.size(), x0.size());
  for (std::size_t r = 0; r < x0.size(); ++r) {
    for (std::size_t c = 0; c < x0[r].size(); ++c) EXPECT_NEAR(x1[r][c], x0[r][c], 1e-9 * (1 + std::abs(x0[r][c])));
  }
  const testing::CliRun b = testing::gaitopt("solve " + spec + " --set transcription.intervals=50 --set initial_guess.from=" +
                                             first.string() + " --set solver.max_iter=0 -q -o " + fine.string());
  ASSERT_EQ(b.code, 1) << b.output;  // Maximum_Iterations_Exceeded: the starting point is the result
  EXPECT_THAT(testing::read_text(fine / "summary.md"),
              HasSubstr("initial guess from " + (first / "solution.csv").string() + " (76 time points): 6 states, 6 controls"));
  const auto x2 = solution_rows(fine);
  ASSERT_EQ(x2.size(), 151u);
  for (int k = 0; k <= 25; ++k) {  // mesh point 2k of the fine mesh is mesh point k of the report
    for (int c = 1; c <= 6; ++c) EXPECT_NEAR(x2[6 * k][c], x0[3 * k][c], 1e-9) << "mesh point " << k << " column " << c;
  }
}

// An interrupted solve goes on: stopped after 5 iterations, resumed from its report, it ends at
// the optimum of an uninterrupted solve.
TEST(WarmStart, AnInterruptedSolveGoesOnToTheSameOptimum) {
  const fs::path whole = work_dir() / "warm_whole", cut = work_dir() / "warm_cut", rest = work_dir() / "warm_rest";
  for (const fs::path& p : {whole, cut, rest}) fs::remove_all(p);
  const std::string spec = testing::source_dir() + "/specs/pendulum/pendulum4.yaml";
  ASSERT_EQ(testing::gaitopt("solve " + spec + " -q -o " + whole.string()).code, 0);
  ASSERT_EQ(testing::gaitopt("solve " + spec + " --set solver.max_iter=5 -q -o " + cut.string()).code, 1);
  const testing::CliRun r = testing::gaitopt("solve " + spec + " --set initial_guess.from=" + cut.string() +
                                             " -q -o " + rest.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const double a = testing::metrics(whole.string())["solver"]["objective"];
  const double b = testing::metrics(rest.string())["solver"]["objective"];
  EXPECT_NEAR(b, a, 1e-6 * std::abs(a));
  EXPECT_THAT(testing::read_text(rest / "summary.md"), HasSubstr("resumes at the report's point"));
}

TEST(WarmStart, AMissingReportOrAnotherProblemsIsRefused) {
  const std::string spec = testing::source_dir() + "/specs/pendulum/pendulum3.yaml";
  EXPECT_THAT(testing::gaitopt("validate " + spec + " --set initial_guess.from=/nonexistent/report").output,
              AllOf(HasSubstr("initial_guess.from"), HasSubstr("neither a report folder with a solution.csv")));
  const fs::path other = work_dir() / "warm_other";
  fs::create_directories(other);
  write_text(other / "solution.csv", "time [s],a_soleus_r [-]\n0,0.1\n0.5,0.2\n");
  const testing::CliRun r = testing::gaitopt("solve " + spec + " --set initial_guess.from=" + other.string() +
                                             " -q -o " + (work_dir() / "warm_refused").string());
  EXPECT_NE(r.code, 0);
  EXPECT_THAT(r.output, HasSubstr("none of its columns is a state or control of this problem"));
}

}  // namespace
}  // namespace gaitopt

namespace gaitopt {
namespace {

const char* kGait10Feet =
    "  contact:\n    stiffness: 3067776\n    spheres:\n"
    "      - {name: heel, body: calcn_r, location: [0.03425614672, 0.01141871557, 0], radius: 0.035}\n"
    "      - {name: front, body: calcn_r, location: [0.1941181647, -0.01712807336, 0.005709357787], radius: 0.015}\n";

// OpenSim's gait10dof18musc as imported has neither contact nor a lumbar actuator: the spec
// gives 2D_gait's two spheres per foot (scaled to this foot, data/README.md) and the actuator,
// and the walk needs no model edit. Measured at N = 20: 298 iterations, a heel strike, stride
// 1.27 m, 126 steps/min; the checks are a walking gait's ranges, which a model without
// working contact (no heel strike, the "600 steps/min" of a shuffle) fails.
TEST(OwnModel, Gait10dof18muscWalksFromItsSpecAlone) {
  GAITOPT_REQUIRE_SHARED(testing::shared_data() + "/models/gait10dof18musc.osim");
  const fs::path yaml = work_dir() / "g10.yaml", fit = work_dir() / "g10_surrogates.yaml";
  ASSERT_EQ(testing::gaitopt("import-osim " + testing::shared_data() + "/models/gait10dof18musc.osim -o " +
                             yaml.string()).code, 0);
  const testing::CliRun f = testing::gaitopt("fit-surrogates " + yaml.string() + " -o " + fit.string() +
                                             " --ranges " + testing::source_dir() +
                                             "/data/predictive2d/ik_walking_half_cycle.mot");
  ASSERT_EQ(f.code, 0) << f.output;
  const std::string head = "problem: predictive2d\nmodel:\n  file: " + yaml.string() + "\n  surrogates: " + fit.string() + "\n";
  const std::string actuator = "  actuators:\n    - {coordinate: lumbar_extension, optimal_force: 150}\n";
  EXPECT_THAT(validate(head + actuator, "g10_nocontact"),
              AllOf(HasSubstr("model.file"), HasSubstr("has no contact spheres"), HasSubstr("model.contact.spheres")));
  EXPECT_THAT(validate(head + kGait10Feet, "g10_noactuator"),
              AllOf(HasSubstr("'lumbar_extension' has neither a muscle"), HasSubstr("model.actuators")));
  const fs::path spec = work_dir() / "g10_walk.yaml";
  write_text(spec, head + kGait10Feet + actuator + "transcription: {intervals: 20}\n");
  const std::string out = (work_dir() / "g10_report").string();
  fs::remove_all(out);
  const testing::CliRun r = testing::gaitopt("solve " + spec.string() + " -o " + out + " -q" + compiler_setting());
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json m = testing::metrics(out);
  EXPECT_EQ(m["solver"]["status"], "Solve_Succeeded");
  EXPECT_TRUE(m["results"]["heel_strike_found"].get<bool>());
  EXPECT_GT(m["results"]["cadence_steps_per_min"].get<double>(), 80);
  EXPECT_LT(m["results"]["cadence_steps_per_min"].get<double>(), 160);
  EXPECT_GT(m["results"]["stride_length_m"].get<double>(), 0.8);
  EXPECT_LT(m["results"]["stride_length_m"].get<double>(), 1.8);
  EXPECT_THAT(testing::read_text(fs::path(out) / "summary.md"),
              AllOf(HasSubstr("contact spheres: the 2 per foot listed in the spec"),
                    HasSubstr("torque actuator from the spec (model.actuators) on lumbar_extension")));
}

// A 3D model is not a 2D walker: predictive2d says which coordinate leaves the plane.
TEST(OwnModel, A3dModelIsRefusedByPredictive2dWithTheReason) {
  EXPECT_THAT(validate("problem: predictive2d\nmodel:\n  file: " + testing::source_dir() +
                       "/data/models/subject1_3d.yaml\n  surrogates: " + testing::source_dir() +
                       "/data/surrogates/subject1_3d.yaml\n", "planar"),
              AllOf(HasSubstr("model.file"), HasSubstr("not planar: moving 'pelvis_list'"),
                    HasSubstr("tracking3d")));
}

}  // namespace
}  // namespace gaitopt

namespace gaitopt {
namespace {

// A filter cutoff the trial's sampling cannot carry names its key (before: "Butterworth
// filter: the cutoff 80 Hz must lie in (0, 50 Hz)", from no key, at solve time).
TEST(OwnModel, AFilterCutoffAboveTheTrialsNyquistNamesItsKey) {
  const std::string spec = testing::source_dir() + "/specs/tracking3d/track.yaml";
  EXPECT_THAT(testing::gaitopt("validate " + spec + " --set tracking.ik_cutoff_hz=80").output,
              AllOf(HasSubstr("tracking.ik_cutoff_hz"), HasSubstr("80 Hz is at or above half the sampling rate")));
  EXPECT_THAT(testing::gaitopt("validate " + spec + " --set tracking.acceleration_cutoff_hz=50").output,
              HasSubstr("tracking.acceleration_cutoff_hz"));
  EXPECT_EQ(testing::gaitopt("validate " + spec + " --set tracking.ik_cutoff_hz=12").code, 0);
}

// The spec's gravity is checked as a model file's is.
TEST(OwnModel, TheSpecsGravityIsCheckedLikeAModels) {
  const std::string spec = testing::source_dir() + "/specs/tracking3d/track.yaml";
  EXPECT_THAT(testing::gaitopt("validate " + spec + " --set 'model.gravity=[9.81, 0, 0]'").output,
              AllOf(HasSubstr("model.gravity"), HasSubstr("90° from -y")));
}

}  // namespace
}  // namespace gaitopt

namespace gaitopt {
namespace {

std::string renamed(const std::string& file, const fs::path& out) {
  std::string text = testing::read_text(file);
  for (const char* side : {"_r", "_l"}) {
    const std::string from = std::string("knee_angle") + side, to = std::string("knee_flex") + side;
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
      text.replace(at, from.size(), to);
    }
  }
  write_text(out, text);
  return out.string();
}

// A planar model whose coordinates are named otherwise: model.roles says which 2D gait
// coordinate each one is, and the problem is the same NLP as with the usual names.
TEST(OwnModel, Predictive2dRolesMapCoordinatesNamedOtherwise) {
  const std::string data = testing::source_dir() + "/data/";
  const std::string model = renamed(data + "models/gait2d.yaml", work_dir() / "gait2d_renamed.yaml");
  const std::string fit = renamed(data + "surrogates/gait2d.yaml", work_dir() / "gait2d_renamed_surrogates.yaml");
  const std::string head = "problem: predictive2d\nmodel:\n  file: " + model + "\n  surrogates: " + fit + "\n";
  const std::string tail = "transcription: {intervals: 10}\nsolver: {max_iter: 3}\ninitial_guess: {number: 1}\n";
  EXPECT_THAT(validate(head + tail, "roles_missing"),
              AllOf(HasSubstr("model.roles"), HasSubstr("'knee_flex_l' has no role"), HasSubstr("knee_angle_l")));
  const fs::path spec = work_dir() / "roles.yaml";
  write_text(spec, head + "  roles: {knee_flex_r: knee_angle_r, knee_flex_l: knee_angle_l}\n" + tail);
  const fs::path a = work_dir() / "roles_renamed", b = work_dir() / "roles_usual";
  fs::remove_all(a);
  fs::remove_all(b);
  const testing::CliRun r = testing::gaitopt("solve " + spec.string() + " -q -o " + a.string());
  ASSERT_EQ(r.code, 1) << r.output;  // 3 iterations: Maximum_Iterations_Exceeded
  fs::path usual = work_dir() / "roles_usual.yaml";
  write_text(usual, "problem: predictive2d\n" + tail);
  ASSERT_EQ(testing::gaitopt("solve " + usual.string() + " -q -o " + b.string()).code, 1);
  const nlohmann::json ma = testing::metrics(a.string()), mb = testing::metrics(b.string());
  EXPECT_EQ(ma["problem"]["variables"], mb["problem"]["variables"]);
  EXPECT_DOUBLE_EQ(ma["solver"]["objective"].get<double>(), mb["solver"]["objective"].get<double>());
}

}  // namespace
}  // namespace gaitopt

namespace gaitopt {
namespace {

// A muscle the metabolic table does not know needs a row only when the metabolic term is on.
TEST(OwnModel, MetabolicRowsAreNeededOnlyWithTheMetabolicTerm) {
  const std::string data = testing::source_dir() + "/data/";
  auto rename_soleus = [](const std::string& file, const fs::path& out) {
    std::string text = testing::read_text(file);
    for (std::size_t at = text.find("soleus"); at != std::string::npos; at = text.find("soleus", at + 13)) {
      text.replace(at, 6, "plantarflexor");
    }
    write_text(out, text);
    return out.string();
  };
  const std::string spec = "problem: predictive2d\nmodel:\n  file: " +
                           rename_soleus(data + "models/gait2d.yaml", work_dir() / "gait2d_plantarflexor.yaml") +
                           "\n  surrogates: " +
                           rename_soleus(data + "surrogates/gait2d.yaml", work_dir() / "gait2d_plantarflexor_surrogates.yaml") +
                           "\n";
  EXPECT_THAT(validate(spec, "metabolics_off"), HasSubstr("valid ("));
  EXPECT_THAT(validate(spec + "ocp:\n  metabolics: {enabled: true}\n", "metabolics_on"),
              AllOf(HasSubstr("ocp.metabolics.parameters"), HasSubstr("no row for muscle 'plantarflexor_r'")));
}

}  // namespace
}  // namespace gaitopt
