// `gaitopt sweep` end to end on small pendulum sweeps: reports per run and across runs,
// resuming (a run whose report is incomplete or whose spec changed is solved again, the
// others are not), a Ctrl-C that stops the running solves cleanly, timeouts that never stop
// the sweep, and the Slurm batch script with one task per pending run.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/app/cli_support.hpp"
#include "tests/test_support.hpp"

namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using gaitopt::testing::CliRun;
using gaitopt::testing::gaitopt;
using gaitopt::testing::gaitopt_with_test_hooks;
using gaitopt::testing::read_text;

std::string tmp(const std::string& name) { return (fs::temp_directory_path() / name).string(); }

// pendulum2 and pendulum3 × codegen × guesses 1 and 2, compared across guesses' specs.
std::string small_sweep(const std::string& name, const std::string& extra = "") {
  const std::string src = gaitopt::testing::source_dir();
  const std::string path = tmp(name + ".yaml");
  std::ofstream(path) << "name: " << name << "\nspecs: [" << src << "/specs/pendulum/pendulum2.yaml, " << src
                      << "/specs/pendulum/pendulum3.yaml]\n"
                         "grid:\n  initial_guess.number: [1, 2]\n"
                      << extra;
  return path;
}

using gaitopt::testing::metrics;

CliRun shell(const std::string& script) { return gaitopt::testing::run_shell_script(script, tmp("script.sh")); }

TEST(SweepCli, EveryShippedSweepLoadsEachOfItsRuns) {
  // --dry-run loads every run's spec with its overrides: a spec option that a sweep's axis
  // contradicts (walk.yaml's exact-Hessian finish under derivatives: fd) fails here.
  int sweeps = 0;
  for (const auto& entry : fs::directory_iterator(gaitopt::testing::source_dir() + "/specs/sweeps")) {
    if (entry.path().extension() != ".yaml") continue;
    ++sweeps;
    const CliRun r = gaitopt("sweep " + entry.path().string() + " -o " +
                             tmp("dry_" + entry.path().stem().string()) + " --dry-run");
    EXPECT_EQ(r.code, 0) << entry.path() << "\n" << r.output;
  }
  EXPECT_GE(sweeps, 8);
}

TEST(SweepCli, SolvesEveryRunAndWritesTheTables) {
  const std::string out = tmp("sweep_tables");
  const CliRun r = gaitopt("sweep " + small_sweep("tables") + " -o " + out + " -j 2");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("sweep: 4 runs, 4 to solve (0 complete), 2 at a time"));
  EXPECT_THAT(r.output, HasSubstr("4/4 done (0 not solved)"));
  for (const char* id : {"pendulum2__initial_guess.number=1__r1", "pendulum3__initial_guess.number=2__r1"}) {
    EXPECT_EQ(metrics(out + "/runs/" + id)["solver"]["status"], "Solve_Succeeded") << id;
  }
  const std::string csv = read_text(out + "/runs.csv");
  EXPECT_THAT(csv, HasSubstr("id,spec,initial_guess.number,repeat,state,status,success,total,"));
  EXPECT_THAT(csv, HasSubstr("pendulum3__initial_guess.number=2__r1,pendulum3,2,1,solved,Solve_Succeeded,true,"));
  // Both pendulum optima (docs/formulation.md §1.8: J* = 0.00513 for n = 2, 0.01746 for n = 3).
  EXPECT_THAT(csv, HasSubstr(",0.00513092,"));
  EXPECT_THAT(csv, HasSubstr(",0.0174566,"));
  const nlohmann::json sweep = nlohmann::json::parse(read_text(out + "/sweep.json"));
  EXPECT_EQ(sweep["runs"].size(), 4u);
  EXPECT_THAT(read_text(out + "/summary.md"), HasSubstr("4 solved now, 0 reused from earlier, 0 not solved; 4 converged"));
}

TEST(SweepCli, ResumesOnlyIncompleteOrChangedRuns) {
  const std::string out = tmp("sweep_resume");
  const std::string file = small_sweep("resume");
  ASSERT_EQ(gaitopt("sweep " + file + " -o " + out + " -j 2").code, 0);
  // A run killed before its report was complete has no metrics.json (written last).
  fs::remove(out + "/runs/pendulum2__initial_guess.number=2__r1/metrics.json");
  const CliRun again = gaitopt("sweep " + file + " -o " + out + " -j 2");
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_THAT(again.output, HasSubstr("4 runs, 1 to solve (3 complete)"));
  EXPECT_THAT(again.output, HasSubstr("[pendulum2__initial_guess.number=2__r1: solved"));
  EXPECT_THAT(read_text(out + "/summary.md"), HasSubstr("1 solved now, 3 reused from earlier"));
  // A changed setting for every run changes every effective spec.
  const CliRun changed =
      gaitopt("sweep " + small_sweep("resume_changed", "set: {solver.tol: 1e-7}\n") + " -o " + out);
  EXPECT_THAT(changed.output, HasSubstr("4 runs, 4 to solve (0 complete)"));
  EXPECT_THAT(gaitopt("sweep " + file + " -o " + out + " --dry-run").output,
              HasSubstr("pending: its spec or a data file it names changed"));
  EXPECT_THAT(gaitopt("sweep " + file + " -o " + out + " --force").output, HasSubstr("4 to solve"));
}

// Before, spec_hash covered the spec's text only: with the perturbation's CSV changed the
// sweep said "complete" and reported the old optimum.
TEST(SweepCli, AChangedDataFileMakesItsRunsPending) {
  const std::string out = tmp("sweep_data_changed");
  fs::remove_all(out);
  const std::string csv = tmp("sweep_perturbation.csv");
  fs::copy_file(gaitopt::testing::source_dir() + "/data/pendulum/perturbation.csv", csv,
                fs::copy_options::overwrite_existing);
  const std::string file = tmp("data_changed.yaml");
  std::ofstream(file) << "specs: [" << gaitopt::testing::source_dir() << "/specs/pendulum/pendulum2.yaml]\n"
                      << "set: {model.perturbation: " << csv << "}\n";
  ASSERT_EQ(gaitopt("sweep " + file + " -o " + out).code, 0);
  EXPECT_THAT(gaitopt("sweep " + file + " -o " + out + " --dry-run").output, HasSubstr("pendulum2__r1"));
  EXPECT_THAT(gaitopt("sweep " + file + " -o " + out + " --dry-run").output, HasSubstr("complete"));
  std::string text = read_text(csv);
  text.replace(text.rfind('\n', text.size() - 2) + 1, std::string::npos, "");  // one row fewer
  std::ofstream(csv, std::ios::trunc) << text;
  const CliRun dry = gaitopt("sweep " + file + " -o " + out + " --dry-run");
  EXPECT_THAT(dry.output, HasSubstr("pending: its spec or a data file it names changed")) << dry.output;
}

TEST(SweepCli, InterruptStopsTheRunningSolvesCleanlyAndTheirRunsResume) {
  const std::string out = tmp("sweep_interrupt");
  const std::string log = tmp("sweep_interrupt.log");
  // Every solve holds at iteration 3 until it is stopped; the sweep forwards its SIGTERM.
  const CliRun r = shell("GAITOPT_TEST_HOLD_AT_ITERATION=3 " + std::string(GAITOPT_HOOKED_BINARY) + " sweep " +
                         small_sweep("interrupt") + " -o " + out + " -j 2 > " + log + " 2>&1 & pid=$!; " +
                         "for i in $(seq 600); do [ $(grep -l 'holding at iteration 3' " + out +
                         "/logs/*.log 2>/dev/null | wc -l) -ge 2 ] && break; sleep 0.05; done; kill -TERM $pid; "
                         "wait $pid; code=$?; cat " + log + "; exit $code");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("interrupted"));
  const nlohmann::json first = metrics(out + "/runs/pendulum2__initial_guess.number=1__r1");
  ASSERT_FALSE(first.empty()) << r.output;
  EXPECT_EQ(first["solver"]["status"], "User_Requested_Stop");
  EXPECT_EQ(first["solver"]["iterations"], 3);
  EXPECT_THAT(read_text(out + "/runs.csv"), HasSubstr(",not_run,"));  // never started
  const CliRun resumed = gaitopt("sweep " + small_sweep("interrupt") + " -o " + out + " -j 2");
  EXPECT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_THAT(resumed.output, HasSubstr("4 runs, 4 to solve (0 complete)"));
}

// Before, a sweep killed with SIGKILL left its solves running (each in a process group of its
// own) and a second sweep into the same folder started the same runs again beside them.
TEST(SweepCli, AKilledSweepTakesItsSolvesWithItAndASecondSweepIsRefused) {
  const std::string out = tmp("sweep_killed");
  fs::remove_all(out);
  const std::string file = small_sweep("killed");
  const CliRun r = shell("GAITOPT_TEST_HOLD_AT_ITERATION=3 " + std::string(GAITOPT_HOOKED_BINARY) + " sweep " +
                         file + " -o " + out + " -j 2 > /dev/null 2>&1 & pid=$!; " +
                         "for i in $(seq 600); do [ $(grep -l 'holding at iteration 3' " + out +
                         "/logs/*.log 2>/dev/null | wc -l) -ge 2 ] && break; sleep 0.05; done; " +
                         GAITOPT_BINARY + " sweep " + file + " -o " + out + "; echo \"second sweep exit $?\"; "
                         "cat " + out + "/runs/*/.gaitopt-lock; kill -KILL $pid; wait $pid");
  EXPECT_THAT(r.output, HasSubstr("second sweep exit 2")) << r.output;
  EXPECT_THAT(r.output, HasSubstr(out + ": another gaitopt sweep (pid "));
  std::vector<long> solves;
  std::istringstream pids(r.output.substr(r.output.find("second sweep exit")));
  std::string line;
  std::getline(pids, line);
  for (long pid; pids >> pid;) solves.push_back(pid);
  ASSERT_EQ(solves.size(), 2u) << r.output;
  for (long pid : solves) {
    bool ended = false;
    for (int i = 0; i < 300 && !ended; ++i) {
      ended = gaitopt::testing::process_has_ended(pid);
      if (!ended) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    EXPECT_TRUE(ended) << "solve " << pid << " outlived its sweep";
    if (!ended) kill(static_cast<pid_t>(pid), SIGKILL);
  }
  // What the killed sweep left is removed by the next one, which solves every run once.
  const std::string gone = std::to_string(gaitopt::testing::ended_process_id());
  std::ofstream(out + "/runs.csv." + gone + ".tmp") << "id";
  std::ofstream(out + "/state/x." + gone + ".tmp") << "{";
  const CliRun resumed = gaitopt("sweep " + file + " -o " + out + " -j 2");
  EXPECT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_THAT(resumed.output, HasSubstr("4 runs, 4 to solve (0 complete)"));
  EXPECT_FALSE(fs::exists(out + "/runs.csv." + gone + ".tmp"));
  EXPECT_FALSE(fs::exists(out + "/state/x." + gone + ".tmp"));
}

// Before, the sweep wrote its summary.md, runs.csv and plots over the user's files.
TEST(SweepCli, AFolderOfOtherFilesIsRefusedUnlessOverwrite) {
  const std::string out = tmp("sweep_foreign");
  fs::remove_all(out);
  fs::create_directories(out);
  std::ofstream(out + "/summary.md") << "mine";
  const CliRun refused = gaitopt("sweep " + small_sweep("foreign") + " -o " + out);
  EXPECT_EQ(refused.code, 2) << refused.output;
  EXPECT_THAT(refused.output, HasSubstr(out + ": the folder holds files that are not a gaitopt sweep's (e.g. 'summary.md')"));
  EXPECT_EQ(read_text(out + "/summary.md"), "mine");
  EXPECT_FALSE(fs::exists(out + "/runs"));
  const CliRun forced = gaitopt("sweep " + small_sweep("foreign") + " -o " + out + " --overwrite -j 2");
  EXPECT_EQ(forced.code, 0) << forced.output;
  EXPECT_EQ(gaitopt("sweep " + small_sweep("foreign") + " -o " + out + " -j 2").code, 0)
      << "its own folder is no obstacle";
}

TEST(SweepCli, ATimedOutRunIsReportedAndTheSweepGoesOn) {
  const std::string out = tmp("sweep_timeout");
  const CliRun r = gaitopt_with_test_hooks(
      "sweep " + small_sweep("timeout") + " -o " + out + " -j 2 --run-timeout 1",
      "GAITOPT_TEST_HOLD_AT_ITERATION=3");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("4/4 done (4 not solved)"));
  // Stopped at iteration 3 (User_Requested_Stop) or, on a slow build, while still setting up.
  const std::string csv = read_text(out + "/runs.csv");
  EXPECT_THAT(csv, ::testing::ContainsRegex(",timed_out,(User_Requested_Stop|Interrupted_During_Setup),false,"));
  EXPECT_THAT(csv, ::testing::Not(HasSubstr(",solved,")));
}

TEST(SweepCli, SlurmScriptHasOneTaskPerPendingRunAndEachTaskSolvesOne) {
  const std::string out = tmp("sweep_slurm");
  const std::string file = small_sweep("slurm");
  ASSERT_EQ(gaitopt("sweep " + file + " -o " + out + " --only 2").code, 0);
  EXPECT_EQ(metrics(out + "/runs/pendulum3__initial_guess.number=1__r1")["solver"]["status"], "Solve_Succeeded");
  EXPECT_FALSE(fs::exists(out + "/runs/pendulum2__initial_guess.number=1__r1"));
  const CliRun dry = gaitopt("sweep " + file + " -o " + out + " --slurm --dry-run --throttle 2 --mem 2G");
  ASSERT_EQ(dry.code, 0) << dry.output;
  EXPECT_THAT(dry.output, HasSubstr("3 runs pending"));
  const std::string script = read_text(out + "/sweep.sbatch");
  EXPECT_THAT(script, HasSubstr("#SBATCH --array=0,1,3%2\n"));
  EXPECT_THAT(script, HasSubstr("#SBATCH --mem=2G\n"));
  EXPECT_THAT(script, HasSubstr("--only \"$SLURM_ARRAY_TASK_ID\""));
  EXPECT_EQ(gaitopt("sweep " + file + " -o " + out + " --only 4").code, 2);  // runs are 0..3
}

}  // namespace

namespace {

// The committed regression baseline holds for this build, and a real change of the problem
// (a torque bound that binds: the optimum rises 3 %) is caught by `gaitopt compare`.
TEST(RegressionBaseline, HoldsAndCatchesAChangedProblem) {
  const std::string baseline =
      gaitopt::testing::source_dir() + "/tests/baselines/regression/runs/pendulum2__initial_guess.number=2__r1";
  ASSERT_TRUE(fs::exists(baseline + "/metrics.json")) << baseline;
  const std::string spec = gaitopt::testing::source_dir() + "/specs/pendulum/pendulum2.yaml";
  const std::string same = tmp("regression_same"), changed = tmp("regression_changed");
  ASSERT_EQ(gaitopt("solve " + spec + " -q -o " + same + " --set initial_guess.number=2").code, 0);
  const CliRun held = gaitopt("compare " + baseline + " " + same);
  EXPECT_EQ(held.code, 0) << held.output;
  ASSERT_EQ(gaitopt("solve " + spec + " -q -o " + changed + " --set initial_guess.number=2 --set ocp.bounds.torque=60").code, 0);
  const CliRun caught = gaitopt("compare " + baseline + " " + changed);
  EXPECT_EQ(caught.code, 1) << caught.output;
  EXPECT_THAT(caught.output, HasSubstr("solver.objective"));
}

}  // namespace
