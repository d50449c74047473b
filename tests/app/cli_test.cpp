// The gaitopt executable: exit codes, messages and the report of a run that did not converge.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <dlfcn.h>
#include <sys/wait.h>
#include <csignal>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/io/model_file.hpp"
#include "core/io/motion_file.hpp"
#include "tests/app/cli_support.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

using testing::CliRun;
using testing::gaitopt;
using testing::gaitopt_with_test_hooks;

std::string spec(int n) { return testing::source_dir() + "/specs/pendulum/pendulum" + std::to_string(n) + ".yaml"; }
using testing::read_text;
std::string tmp(const std::string& name) { return (fs::temp_directory_path() / "gaitopt_cli_test" / name).string(); }

TEST(Cli, VersionAndHelp) {
  EXPECT_THAT(gaitopt("--version").output, HasSubstr("gaitopt 0."));
  const CliRun help = gaitopt("solve --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_THAT(help.output, HasSubstr("--set"));
  EXPECT_THAT(help.output, HasSubstr("1  not converged or interrupted"));
  // Every command's help has its own examples and exit codes, none another's.
  for (const std::string command : {"validate", "check-derivatives", "options", "import-osim",
                                    "fit-surrogates", "eval-paths", "sweep", "compare"}) {
    const CliRun r = gaitopt(command + " --help");
    EXPECT_EQ(r.code, 0) << command;
    EXPECT_THAT(r.output, HasSubstr("gaitopt " + command + " ")) << command << " has no example";
    EXPECT_THAT(r.output, Not(HasSubstr("gaitopt solve specs/"))) << command << " shows solve's";
  }
  EXPECT_THAT(gaitopt("--help").output, HasSubstr("sweep"));
}

TEST(Cli, SolveWritesTheReportAndExitsZero) {
  const std::string out = tmp("solved");
  const CliRun r = gaitopt("solve " + spec(2) + " -o " + out + " -q");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("Solve_Succeeded"));
  for (const char* f : {"summary.md", "metrics.json", "solution.csv", "coordinates.mot", "ipopt.log"}) {
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  }
  std::ifstream mot(fs::path(out) / "coordinates.mot");
  std::stringstream text;
  text << mot.rdbuf();
  EXPECT_THAT(text.str(), HasSubstr("inDegrees=yes"));
  EXPECT_THAT(text.str(), HasSubstr("endheader\ntime\tq1\tq2\n"));
  // The OpenSim model beside it names the same coordinates.
  std::ifstream osim(fs::path(out) / "model.osim");
  std::stringstream model;
  model << osim.rdbuf();
  EXPECT_THAT(model.str(), HasSubstr("<Coordinate name=\"q1\">"));
  EXPECT_THAT(model.str(), HasSubstr("<Coordinate name=\"q2\">"));
  EXPECT_THAT(model.str(), HasSubstr("<mass>46</mass>"));
}

TEST(Cli, SetMayComeBeforeTheSpec) {
  const CliRun r = gaitopt("validate --set transcription.intervals=7 --set solver.tol=1e-7 " + spec(2));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("intervals: 7"));
}

TEST(Cli, ProgressLinesUnlessQuiet) {
  const CliRun r = gaitopt("solve " + spec(2) + " -o " + tmp("progress"));
  EXPECT_EQ(r.code, 0);
  EXPECT_THAT(r.output, HasSubstr("iter  objective"));
  const CliRun q = gaitopt("solve " + spec(2) + " -o " + tmp("progress") + " -q");
  EXPECT_THAT(q.output, ::testing::Not(HasSubstr("iter  objective")));
}

TEST(Cli, NotConvergedExitsOneAndStillReports) {
  const std::string out = tmp("maxiter");
  const CliRun r = gaitopt("solve " + spec(3) + " -o " + out + " -q --set solver.max_iter=3");
  EXPECT_EQ(r.code, 1) << r.output;
  std::ifstream in(fs::path(out) / "metrics.json");
  const nlohmann::json m = nlohmann::json::parse(in);
  EXPECT_EQ(m["solver"]["status"], "Maximum_Iterations_Exceeded");
  EXPECT_EQ(m["solver"]["success"], false);
  EXPECT_EQ(m["solver"]["iterations"], 3);
  EXPECT_TRUE(fs::exists(fs::path(out) / "summary.md"));
}

TEST(Cli, BothLbfgsSystemsReachIpoptAndTheSameOptimum) {
  // The extended KKT system and Sherman–Morrison solve the same quasi-Newton step in exact
  // arithmetic, so both must find the pendulum's optimum; the log proves IPOPT got the option.
  std::map<std::string, double> objective;
  for (const std::string system : {"extended", "sherman-morrison"}) {
    const std::string out = tmp("lbfgs_" + system);
    const CliRun r = gaitopt("solve " + spec(4) + " -o " + out + " -q --set solver.lbfgs_system=" +
                             system + " --set solver.ipopt.print_user_options=yes");
    ASSERT_EQ(r.code, 0) << r.output;
    std::ifstream in(fs::path(out) / "metrics.json");
    const nlohmann::json m = nlohmann::json::parse(in);
    EXPECT_EQ(m["solver"]["lbfgs_system"], system);
    // Options passed through solver.ipopt are part of the record of the run.
    EXPECT_EQ(m["solver"]["ipopt_options"]["print_user_options"], "yes");
    std::ifstream summary(fs::path(out) / "summary.md");
    const std::string md((std::istreambuf_iterator<char>(summary)), std::istreambuf_iterator<char>());
    EXPECT_THAT(md, HasSubstr("| other IPOPT options (solver.ipopt) | `print_user_options: yes` |"));
    objective[system] = m["solver"]["objective"];
    std::ifstream log(fs::path(out) / "ipopt.log");
    const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    EXPECT_THAT(text, HasSubstr("limited_memory_aug_solver = " + system));
  }
  EXPECT_NEAR(objective["extended"], objective["sherman-morrison"],
              1e-6 * std::abs(objective["sherman-morrison"]));
}

// Runs a bash script; its exit code and output (stdout and stderr).
CliRun run_shell(const std::string& script) {
  const std::string file = tmp("script.sh");
  fs::create_directories(fs::path(file).parent_path());
  return testing::run_shell_script(script, file);
}

// Runs `gaitopt solve ...` in the background with its output in `log`, waits until `ready`
// (a shell condition) holds, sends `signal` and returns the exit code and the output. The wait
// polls a condition the solve sets itself, so it never races the solver.
CliRun solve_and_signal(const std::string& binary, const std::string& args,
                        const std::string& env, const std::string& log, const std::string& ready,
                        const std::string& signal) {
  fs::create_directories(fs::path(log).parent_path());
  fs::remove(log);
  const std::string script =
      env + " " + binary + " solve " + args + " > " + log + " 2>&1 & pid=$!; " +
      "for i in $(seq 1200); do " + ready + " && break; sleep 0.05; done; kill -" + signal +
      " $pid; wait $pid; code=$?; cat " + log + "; exit $code";
  return run_shell(script);
}

using testing::metrics;

// solver.finish: L-BFGS until the switch point, then IPOPT restarted from that primal–dual
// point with the exact Hessian (its defaults: the barrier parameter at most 1e-7, the scaled
// error at most 1e-2).
const std::string kFinish = " --set solver.finish.hessian=exact";

// The objective of iteration 0 in an IPOPT log: the point the solve started from.
double first_objective_in_log(const std::string& log) {
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string iter, objective;
    if (words >> iter >> objective && iter == "0" && objective.find('e') != std::string::npos) {
      return std::stod(objective);
    }
  }
  return std::nan("");
}

TEST(Cli, ExactHessianFinishReachesThePapersOptimum) {
  const std::string out = tmp("finish");
  const CliRun r = gaitopt("solve " + spec(4) + " -o " + out + kFinish);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("from here IPOPT has the exact Hessian (solver.finish)"));
  const nlohmann::json m = metrics(out);
  EXPECT_NEAR(m["solver"]["objective"].get<double>(), 0.053808532, 1e-5 * 0.053808532);  // Table 1
  const auto& f = m["solver"]["finish"];
  ASSERT_TRUE(f["ran"].get<bool>()) << f.dump();
  EXPECT_EQ(f["status"], "Solve_Succeeded");
  EXPECT_FALSE(f["resumed_lbfgs"].get<bool>());
  EXPECT_LE(f["switch_mu"].get<double>(), 1e-7);
  EXPECT_LE(f["switch_error"].get<double>(), 1e-2);
  EXPECT_GT(f["switch_iteration"].get<int>(), 0);
  EXPECT_GT(f["iterations"].get<int>(), 0);
  EXPECT_EQ(m["solver"]["iterations"].get<int>(),
            f["switch_iteration"].get<int>() + f["iterations"].get<int>());
  EXPECT_GT(m["calls"]["hess_l"].get<int>(), 0);
  // The first stage had no second derivatives, the finish had them.
  EXPECT_THAT(read_text((fs::path(out) / "ipopt.log").string()),
              HasSubstr("Number of nonzeros in Lagrangian Hessian.............:        0\n"));
  const std::string finish_log = read_text((fs::path(out) / "ipopt_finish.log").string());
  EXPECT_THAT(finish_log, Not(HasSubstr("Number of nonzeros in Lagrangian Hessian.............:        0\n")));
  EXPECT_THAT(finish_log, HasSubstr("EXIT: Optimal Solution Found."));
  // It started from where L-BFGS stopped, not from the initial guess.
  EXPECT_NEAR(first_objective_in_log(finish_log), f["switch_objective"].get<double>(),
              1e-6 * f["switch_objective"].get<double>());
  EXPECT_THAT(read_text((fs::path(out) / "summary.md").string()),
              HasSubstr("| finish (solver.finish) | exact Hessian from iteration"));
}

TEST(Cli, AFailedFinishGoesOnWithLbfgsFromTheSwitchPoint) {
  const std::string out = tmp("finish_failed");
  const CliRun r = gaitopt_with_test_hooks("solve " + spec(4) + " -o " + out + " -q" + kFinish,
                                           "GAITOPT_TEST_FAIL_FINISH=1");
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json m = metrics(out);
  EXPECT_NEAR(m["solver"]["objective"].get<double>(), 0.053808532, 1e-5 * 0.053808532);
  const auto& f = m["solver"]["finish"];
  ASSERT_TRUE(f["ran"].get<bool>()) << f.dump();
  EXPECT_NE(f["status"], "Solve_Succeeded");
  ASSERT_TRUE(f["resumed_lbfgs"].get<bool>());
  EXPECT_GT(f["resumed_iterations"].get<int>(), 0);
  EXPECT_EQ(m["solver"]["iterations"].get<int>(), f["switch_iteration"].get<int>() +
                                                      f["iterations"].get<int>() +
                                                      f["resumed_iterations"].get<int>());
  EXPECT_FALSE(m.contains("error"));  // the finish's failure is the finish's, reported there
  EXPECT_TRUE(fs::exists(fs::path(out) / "ipopt_resumed.log"));
  EXPECT_THAT(read_text((fs::path(out) / "summary.md").string()),
              HasSubstr("L-BFGS then went on from the switch point"));
}

// The command users run has no test hooks: the same variables change nothing.
TEST(Cli, TheUsersCommandReadsNoTestHooks) {
  const std::string out = tmp("finish_unhooked");
  const CliRun r = gaitopt("solve " + spec(4) + " -o " + out + " -q" + kFinish,
                           "GAITOPT_TEST_FAIL_FINISH=1 GAITOPT_TEST_HOLD_AT_ITERATION=1");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, Not(HasSubstr("holding")));
  const nlohmann::json m = metrics(out);
  const auto& f = m["solver"]["finish"];
  ASSERT_TRUE(f["ran"].get<bool>()) << f.dump();
  EXPECT_EQ(f["status"], "Solve_Succeeded");
  EXPECT_FALSE(f["resumed_lbfgs"].get<bool>());
}

TEST(Cli, InterruptStopsTheSolveAfterTheIterationAndWritesTheReport) {
  for (const std::string signal : {"INT", "TERM"}) {
    const std::string out = tmp("interrupted_" + signal);
    fs::remove_all(out);
    const std::string log = out + ".log";
    const CliRun r = solve_and_signal(GAITOPT_HOOKED_BINARY, spec(10) + " -o " + out,
                                      "GAITOPT_TEST_HOLD_AT_ITERATION=3",
                                      log, "grep -q \"holding at iteration 3\" " + log, signal);
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_THAT(r.output, HasSubstr("interrupted; stopping"));
    EXPECT_THAT(r.output, HasSubstr("User_Requested_Stop after 3 iterations"));
    const nlohmann::json m = metrics(out);
    ASSERT_FALSE(m.empty()) << r.output;
    EXPECT_EQ(m["solver"]["status"], "User_Requested_Stop");
    EXPECT_EQ(m["solver"]["iterations"], 3);
    EXPECT_TRUE(fs::exists(fs::path(out) / "solution.csv"));
  }
}

// A compiler that blocks until it is ended, and says where it is: a first run's compile that
// takes long, interrupted at a known moment.
std::string blocking_compiler(const std::string& marker) {
  const std::string path = tmp("blocking_cc.sh");
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path) << "#!/bin/sh\n"
                         "case \"$1\" in --version) echo blocking-cc; exit 0;; esac\n"
                         "echo $$ > " << marker << ".tmp && mv " << marker << ".tmp " << marker << "\n"
                         "exec sleep 60\n";
  fs::permissions(path, fs::perms::owner_all);
  return path;
}

TEST(Cli, InterruptDuringTheCompileEndsTheCompilerAndWritesTheReport) {
  for (const std::string signal : {"INT", "TERM"}) {
    const std::string out = tmp("interrupted_compile_" + signal), cache = tmp("cold_cache_" + signal);
    const std::string marker = tmp("compiler_started");
    fs::remove_all(out);
    fs::remove_all(cache);
    fs::remove(marker);
    const std::string cc = blocking_compiler(marker);
    const CliRun r = solve_and_signal(GAITOPT_BINARY, spec(2) + " -o " + out + " --set codegen.compiler=" + cc +
                                          " --set codegen.cache_dir=" + cache,
                                      "", out + ".log", "test -f " + marker, signal);
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_THAT(r.output, HasSubstr("interrupted while compiling pendulum2_")) << r.output;
    const nlohmann::json m = metrics(out);
    ASSERT_FALSE(m.empty()) << r.output;
    EXPECT_EQ(m["solver"]["status"], "Interrupted_During_Setup");
    EXPECT_EQ(m["solver"]["iterations"], 0);
    // The compiler (the process the shell exec'd into) was ended with gaitopt.
    std::ifstream in(marker);
    int compiler_pid = 0;
    in >> compiler_pid;
    ASSERT_GT(compiler_pid, 0);
    int alive = 0;
    for (int i = 0; i < 100 && (alive = ::kill(compiler_pid, 0) == 0); ++i) usleep(20000);
    EXPECT_FALSE(alive) << "the compiler " << compiler_pid << " still runs";
    // Nothing half-built was left in the cache.
    for (const auto& e : fs::recursive_directory_iterator(cache)) {
      EXPECT_EQ(e.path().filename().string().find("kernel.so"), std::string::npos) << e.path();
    }
  }
}

TEST(Cli, CheckDerivativesPassesOnThePendulums) {
  for (int n : {2, 5}) {
    const CliRun r = gaitopt("check-derivatives " + spec(n) + " --points 2");
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("all within tolerance"));
    EXPECT_THAT(r.output, HasSubstr("| pendulum" + std::to_string(n) + "_interval | hess_l | codegen |"));
    EXPECT_THAT(r.output, HasSubstr("| pendulum" + std::to_string(n) + "_interval | jac_g | fd |"));
  }
}

TEST(Cli, CodegenWithoutACompilerFallsBackToTheVm) {
  const std::string out = tmp("nocompiler");
  const CliRun r = gaitopt("solve " + spec(2) + " -o " + out +
                           " -q --set codegen.compiler=/no/such/cc");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("C compiler '/no/such/cc' not found; derivatives: codegen falls back to vm"));
  std::ifstream in(fs::path(out) / "metrics.json");
  const nlohmann::json m = nlohmann::json::parse(in);
  EXPECT_EQ(m["derivatives"]["backend"], "vm");
}

TEST(Cli, ACompilerThatWritesNothingIsAClearError) {
  const std::string cc = tmp("silent_cc.sh"), cache = tmp("silent_cache");
  fs::create_directories(fs::path(cc).parent_path());
  fs::remove_all(cache);
  std::ofstream(cc) << "#!/bin/sh\nexit 0\n";
  fs::permissions(cc, fs::perms::owner_all);
  const CliRun r = gaitopt("solve " + spec(2) + " -q -o " + tmp("silent") +
                           " --set codegen.compiler=" + cc + " --set codegen.cache_dir=" + cache);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("the C compiler '" + cc + "' reported success but wrote no library"));
}

// codegen.flags are arguments of the compiler, never shell syntax: shell characters are refused
// where the spec says them, before anything is built (before: /bin/sh ran `touch`).
TEST(Cli, CompilerFlagsNeverReachAShell) {
  const std::string marker = tmp("flags_marker");
  fs::create_directories(fs::path(marker).parent_path());
  fs::remove(marker);
  const CliRun r = gaitopt("solve " + spec(2) + " -q -o " + tmp("flags") +
                           " --set 'codegen.flags=-O1 $(touch " + marker + ")'" +
                           " --set codegen.cache_dir=" + tmp("flags_cache"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("codegen.flags: got '-O1 $(touch"));
  EXPECT_THAT(r.output, HasSubstr("compiler flags are words of letters, digits"));
  EXPECT_FALSE(fs::exists(marker));
  // Flags made of flag characters still work, one argument each.
  const CliRun ok = gaitopt("solve " + spec(2) + " -q -o " + tmp("flags_ok") +
                            " --set 'codegen.flags=-O1 -fno-math-errno'" +
                            " --set codegen.cache_dir=" + tmp("flags_cache"));
  EXPECT_EQ(ok.code, 0) << ok.output;
}

// A cache folder others can write is not used; the private one is created for the run and gone
// after it (before: /tmp/gaitopt-cache-<pid>, predictable, followed links, never removed).
TEST(Cli, ThePrivateKernelCacheIsRemovedWhenTheRunEnds) {
  const std::string shared = tmp("shared_cache");
  fs::remove_all(shared);
  fs::create_directories(shared);
  fs::permissions(shared, fs::perms::all);
  const CliRun r = gaitopt("solve " + spec(2) + " -q -o " + tmp("private_cache") +
                           " --set codegen.cache_dir=" + shared);
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string marker = "compiling into the private cache ";
  const auto at = r.output.find(marker);
  ASSERT_NE(at, std::string::npos) << r.output;
  const std::string private_dir = r.output.substr(at + marker.size(), r.output.find(' ', at + marker.size()) - at - marker.size());
  EXPECT_THAT(private_dir, HasSubstr("gaitopt-cache-"));
  EXPECT_FALSE(fs::exists(private_dir)) << private_dir << " is left behind";
  EXPECT_FALSE(fs::exists(fs::path(shared) / "kernels"));
}

// A "library" the loader cannot read: the error says why (the loader's own message), exit 2.
TEST(Cli, AKernelThatDoesNotLoadSaysWhy) {
  const std::string cc = tmp("garbage_cc.sh"), cache = tmp("garbage_cache");
  fs::create_directories(fs::path(cc).parent_path());
  fs::remove_all(cache);
  std::ofstream(cc) << "#!/bin/sh\n"
                       "while [ $# -gt 0 ]; do [ \"$1\" = -o ] && echo 'not a library' > \"$2\"; shift; done\n";
  fs::permissions(cc, fs::perms::owner_all);
  const CliRun r = gaitopt("solve " + spec(2) + " -q -o " + tmp("garbage") +
                           " --set codegen.compiler=" + cc + " --set codegen.cache_dir=" + cache);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("the compiled kernel does not load: "));
  EXPECT_THAT(r.output, HasSubstr("kernel.so"));
}

TEST(Cli, ASolveRemovesTheEarlierReportsFilesAndKeepsOthers) {
  const std::string out = tmp("rewritten");
  fs::remove_all(out);
  ASSERT_EQ(gaitopt("solve " + spec(2) + " -q -o " + out).code, 0);
  const std::string manifest = read_text(fs::path(out) / ".gaitopt-report");
  for (const char* f : {"summary.md", "metrics.json", "solution.csv", "ipopt.log"}) {
    EXPECT_THAT(manifest, HasSubstr(std::string(f) + "\n"));
  }
  // A file an earlier report wrote (listed) and one the user put there (not listed).
  fs::create_directories(fs::path(out) / "plots");
  std::ofstream(fs::path(out) / "plots" / "stale.png") << "old";
  std::ofstream(fs::path(out) / ".gaitopt-report", std::ios::app) << "plots/stale.png\n";
  std::ofstream(fs::path(out) / "notes.txt") << "mine";
  ASSERT_EQ(gaitopt("solve " + spec(2) + " -q -o " + out).code, 0);
  EXPECT_FALSE(fs::exists(fs::path(out) / "plots")) << "the earlier report's file and its folder go";
  EXPECT_TRUE(fs::exists(fs::path(out) / "notes.txt"));
  EXPECT_TRUE(fs::exists(fs::path(out) / "metrics.json"));
  EXPECT_THAT(read_text(fs::path(out) / ".gaitopt-report"), ::testing::Not(HasSubstr("notes.txt")));
}

TEST(Cli, ConcurrentFirstRunsCompileEachKernelOnce) {
  // Four solves of one spec start together on an empty cache: one compiles each kernel, the
  // others wait for its lock and load it; all succeed.
  const std::string cache = tmp("shared_cache");
  fs::remove_all(cache);
  std::string script;
  for (int i = 0; i < 4; ++i) {
    script += std::string(GAITOPT_BINARY) + " solve " + spec(2) + " -q -o " + tmp("concurrent" + std::to_string(i)) +
              " --set codegen.cache_dir=" + cache + " > " + tmp("concurrent" + std::to_string(i) + ".log") + " 2>&1 & ";
  }
  script += "fail=0; for j in 1 2 3 4; do wait -n || fail=1; done; exit $fail";
  const CliRun r = run_shell(script);
  EXPECT_EQ(r.code, 0) << r.output;
  int compiled = 0, loaded = 0;
  for (int i = 0; i < 4; ++i) {
    const nlohmann::json m = metrics(tmp("concurrent" + std::to_string(i)));
    ASSERT_FALSE(m.empty()) << read_text(tmp("concurrent" + std::to_string(i) + ".log"));
    EXPECT_EQ(m["solver"]["status"], "Solve_Succeeded");
    const std::string summary = read_text(fs::path(tmp("concurrent" + std::to_string(i))) / "summary.md");
    for (std::size_t at = summary.find("compiled (cc"); at != std::string::npos; at = summary.find("compiled (cc", at + 1)) ++compiled;
    for (std::size_t at = summary.find("loaded from the cache"); at != std::string::npos; at = summary.find("loaded from the cache", at + 1)) ++loaded;
  }
  EXPECT_EQ(compiled, 2) << "the interval and boundary kernels, once each";
  EXPECT_EQ(loaded, 6);
}

TEST(Cli, AnUnwritableKernelCacheFallsBackToAPrivateOne) {
  // A cache folder that cannot be created (under a regular file: even root cannot).
  const std::string blocker = tmp("not_a_folder");
  fs::create_directories(fs::path(blocker).parent_path());
  std::ofstream(blocker) << "x";
  const CliRun r = gaitopt("solve " + spec(2) + " -q -o " + tmp("private_cache_run") +
                           " --set codegen.cache_dir=" + blocker + "/cache");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("not using the kernel cache " + blocker + "/cache (cannot write it"));
  EXPECT_THAT(r.output, HasSubstr("compiling into the private cache"));
}

TEST(Cli, SolveRefusesAFolderOfOtherFilesUnlessOverwrite) {
  const std::string out = tmp("user_data");
  fs::remove_all(out);
  fs::create_directories(out);
  std::ofstream(fs::path(out) / "trial.mot") << "mine";
  const CliRun refused = gaitopt("solve " + spec(2) + " -q -o " + out);
  EXPECT_EQ(refused.code, 2) << refused.output;
  EXPECT_THAT(refused.output, HasSubstr("the folder holds files that are not a gaitopt report (e.g. 'trial.mot')"));
  EXPECT_FALSE(fs::exists(fs::path(out) / "metrics.json"));
  const CliRun forced = gaitopt("solve " + spec(2) + " -q --overwrite -o " + out);
  EXPECT_EQ(forced.code, 0) << forced.output;
  EXPECT_EQ(read_text(fs::path(out) / "trial.mot"), "mine");
  // Its own earlier report is no obstacle.
  EXPECT_EQ(gaitopt("solve " + spec(2) + " -q -o " + out).code, 0);
}

TEST(Cli, AKilledSolveNeverLeavesAReportThatLooksComplete) {
  // SIGKILL at moments spread over set-up, solve and report writing, into a folder that held a
  // complete report. Afterwards metrics.json is absent, or it and summary.md are one complete
  // report: this run's, or the last complete one's when the kill came before this run touched
  // the folder — never a mixture, never an earlier report partly removed.
  std::mt19937 rng(3);
  const std::string out = tmp("killed");
  fs::remove_all(out);
  ASSERT_EQ(gaitopt("solve " + spec(10) + " -q -o " + out).code, 0);
  int last_complete = 1;
  auto guess_in = [](const std::string& summary) {
    const std::string key = "initial_guess:\n  number: ";
    const auto at = summary.find(key);
    return at == std::string::npos ? -1 : std::atoi(summary.c_str() + at + key.size());
  };
  for (int trial = 0; trial < 6; ++trial) {
    const int guess = 2 + trial;
    const double delay = std::uniform_real_distribution<double>(0.0, 2.5)(rng);
    run_shell(std::string(GAITOPT_BINARY) + " solve " + spec(10) + " -q -o " + out +
              " --set initial_guess.number=" + std::to_string(guess) + " > /dev/null 2>&1 & pid=$!; sleep " +
              std::to_string(delay) + "; kill -KILL $pid; wait $pid");
    for (const auto& e : fs::directory_iterator(out)) {
      EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
    }
    const fs::path metrics_file = fs::path(out) / "metrics.json";
    if (!fs::exists(metrics_file)) continue;
    const nlohmann::json m = nlohmann::json::parse(read_text(metrics_file));  // complete JSON
    ASSERT_TRUE(fs::exists(fs::path(out) / "summary.md")) << "killed after " << delay << " s";
    const std::string summary = read_text(fs::path(out) / "summary.md");
    const int g = guess_in(summary);
    EXPECT_TRUE(g == guess || g == last_complete) << "guess " << g << " after a kill at " << delay << " s";
    EXPECT_EQ(m["solver"]["status"], "Solve_Succeeded");
    EXPECT_THAT(summary, HasSubstr(fmt::format("| objective | {:.10g} |", m["solver"]["objective"].get<double>())))
        << "summary.md and metrics.json of different runs (killed after " << delay << " s)";
    last_complete = g;
  }
}

TEST(Cli, WarmCacheSkipsCompilation) {
  const std::string cache = tmp("warm_cache");
  fs::remove_all(cache);
  const std::string cmd = "solve " + spec(2) + " -q --set codegen.cache_dir=" + cache + " -o ";
  ASSERT_EQ(gaitopt(cmd + tmp("cold")).code, 0);
  ASSERT_EQ(gaitopt(cmd + tmp("warm")).code, 0);
  auto summary = [](const std::string& dir) { return read_text(fs::path(dir) / "summary.md"); };
  EXPECT_THAT(summary(tmp("cold")), HasSubstr("compiled (cc -O1)"));
  EXPECT_THAT(summary(tmp("warm")), HasSubstr("loaded from the cache"));
  EXPECT_THAT(summary(tmp("warm")), ::testing::Not(HasSubstr("compiled (cc")));
}

TEST(Cli, ImportOsimWritesTheModelAndListsWhatItSkipped) {
  const std::string osim = testing::shared_data() + "/models/2D_gait.osim";
  GAITOPT_REQUIRE_SHARED(osim);
  const std::string out = tmp("gait2d.yaml");
  const CliRun r = gaitopt("import-osim " + osim + " -o " + out);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("12 bodies, 12 joints, 10 coordinates (10 degrees of freedom), 18 muscles"));
  EXPECT_THAT(r.output, HasSubstr("4 contact spheres, 1 coordinate actuators"));
  EXPECT_TRUE(fs::exists(out));
  EXPECT_EQ(gaitopt("import-osim /no/such.osim -o " + out).code, 2);
}

// What import-osim writes loads: the model reader takes it and fit-surrogates fits it (on a
// small sample: this checks that the file loads, not the fit). The generic models import with
// one note per muscle class; the 2022 model's toes, whose inertias violate the triangle
// inequality, with the rigid body's inertia that replaces them.
TEST(Cli, ImportedStandardModelsLoadAndFit) {
  const std::map<std::string, std::string> sizes{
      {"2D_gait.osim", "12 bodies, 12 joints, 10 coordinates (10 degrees of freedom), 18 muscles"},
      {"gait10dof18musc.osim", "12 bodies, 12 joints, 10 coordinates (10 degrees of freedom), 18 muscles"},
      {"gait2392_thelen2003muscle.osim", "12 bodies, 12 joints, 23 coordinates (23 degrees of freedom), 92 muscles"},
      {"subject1_3d.osim", "20 bodies, 20 joints, 37 coordinates (29 degrees of freedom), 92 muscles"},
      {"Falisse_et_al_2022.osim", "12 contact spheres, 8 coordinate actuators (8 with activation dynamics)"}};
  for (const auto& [file, size] : sizes) {
    const std::string osim = testing::shared_data() + "/models/" + file;
    if (!testing::shared_file_present(osim)) continue;
    const std::string out = tmp(file + ".yaml");
    const CliRun r = gaitopt("import-osim " + osim + " -o " + out);
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr(size)) << file;
    if (file != "2D_gait.osim") {
      EXPECT_THAT(r.output, HasSubstr("muscle(s) imported as De Groote et al. 2016 muscles")) << file;
    }
    if (file == "Falisse_et_al_2022.osim") {
      EXPECT_THAT(r.output, HasSubstr("Body 'toes_r': inertia (Ixx Iyy Izz Ixy Ixz Iyz)"));
      EXPECT_THAT(r.output, HasSubstr("imported as the closest rigid body's"));
    }
    EXPECT_NO_THROW(read_model_file(out)) << file;
    const CliRun fit = gaitopt("fit-surrogates " + out + " -o " + tmp(file + ".surrogates.yaml") + " --samples 60");
    EXPECT_NE(fit.code, 2) << file << ": " << fit.output;
    EXPECT_THAT(fit.output, HasSubstr(size.find("92 muscles") != std::string::npos || file == "Falisse_et_al_2022.osim"
                                          ? "of 92 muscles within 3 mm RMS"
                                          : "of 18 muscles within 3 mm RMS"))
        << file;
  }
}

// fit-surrogates says which range each coordinate was sampled over, and when it exits 1 it
// names every muscle above 3 mm and by how much.
TEST(Cli, FitSurrogatesListsItsRangesAndNamesItsMisses) {
  const std::string osim = testing::shared_data() + "/models/gait10dof18musc.osim";
  GAITOPT_REQUIRE_SHARED(osim);
  const std::string out = tmp("g10.yaml");
  const CliRun r = gaitopt("fit-surrogates " + osim + " -o " + out);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("| hip_flexion_r | -50° | 50° | gait table |"));
  EXPECT_THAT(r.output, HasSubstr("| knee_angle_r | -90° | 0° | gait table |"));
  EXPECT_THAT(r.output, HasSubstr("| ankle_angle_r | -30° | 30° | gait table |"));
  EXPECT_THAT(r.output, HasSubstr("18 of 18 muscles within 3 mm RMS"));
  EXPECT_THAT(read_text(out + ".md"), HasSubstr("| lumbar_extension | -30° | 30° | gait table |"));

  const CliRun full = gaitopt("fit-surrogates " + osim + " -o " + tmp("g10_full.yaml") + " --model-ranges");
  EXPECT_EQ(full.code, 1) << full.output;
  EXPECT_THAT(full.output, HasSubstr("| hip_flexion_r | -120° | 120° | model's range |"));
  EXPECT_THAT(full.output, HasSubstr("Above 3 mm RMS (2 of 18 muscles):"));
  EXPECT_THAT(full.output, HasSubstr("- iliopsoas_r: l_MT 4."));
  EXPECT_THAT(full.output, HasSubstr("- iliopsoas_l: l_MT 4."));
  EXPECT_THAT(full.output, HasSubstr("16 of 18 muscles within 3 mm RMS"));

  const CliRun both = gaitopt("fit-surrogates " + osim + " --model-ranges --ranges " + osim);
  EXPECT_EQ(both.code, 2) << both.output;
  EXPECT_THAT(both.output, HasSubstr("excludes"));
}

TEST(Cli, EvalPathsFromGeometryAndSurrogatesAgree) {
  const std::string osim = testing::shared_data() + "/models/2D_gait.osim";
  GAITOPT_REQUIRE_SHARED(osim);
  const std::string q = tmp("q.csv");
  fs::create_directories(fs::path(q).parent_path());
  std::ofstream(q) << "hip_flexion_r,knee_angle_r,ankle_angle_r,hip_flexion_l\n0.3,-0.5,0.1,-0.2\n-0.2,-1.0,-0.2,0.6\n";
  const std::string geo = tmp("paths_geometry.csv"), sur = tmp("paths_surrogate.csv");
  ASSERT_EQ(gaitopt("eval-paths " + osim + " --coordinates " + q + " -o " + geo).code, 0);
  const CliRun r = gaitopt("eval-paths " + osim + " --coordinates " + q + " --surrogate " +
                           testing::source_dir() + "/data/surrogates/gait2d.yaml -o " + sur);
  ASSERT_EQ(r.code, 0) << r.output;
  auto read = [](const std::string& f) {
    std::ifstream in(f);
    std::string header, line;
    std::getline(in, header);
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
      std::vector<double> row;
      std::stringstream s(line);
      for (std::string c; std::getline(s, c, ',');) row.push_back(std::stod(c));
      rows.push_back(row);
    }
    return std::pair{header, rows};
  };
  const auto [hg, rg] = read(geo);
  const auto [hs, rs] = read(sur);
  EXPECT_EQ(hg, hs) << "the same columns from geometry and surrogate";
  EXPECT_THAT(hg, HasSubstr("lmt_soleus_r,ma_soleus_r_ankle_angle_r"));
  ASSERT_EQ(rg.size(), 2u);
  // The surrogates fit the geometry to 3 mm RMS (lengths and moment arms) over the walking
  // ranges: 4 mm at these two poses.
  for (std::size_t r2 = 0; r2 < rg.size(); ++r2) {
    for (std::size_t c = 0; c < rg[r2].size(); ++c) EXPECT_NEAR(rg[r2][c], rs[r2][c], 0.004) << c;
  }
}

TEST(Cli, EvalPathsMomentArmsAreMinusTheLengthDerivatives) {
  // From the geometry and from the surrogates: each ma_<muscle>_<coordinate> column against
  // central differences of the lmt_<muscle> column along that coordinate, relative 1e-4 of the
  // largest moment arm (a 5 % error is 500 times that).
  const std::string osim = testing::shared_data() + "/models/2D_gait.osim";
  GAITOPT_REQUIRE_SHARED(osim);
  const std::vector<std::string> coords{"hip_flexion_r", "knee_angle_r", "ankle_angle_r", "hip_flexion_l"};
  const std::vector<double> q0{0.3, -0.5, 0.1, -0.2};
  const double h = 1e-4;
  const std::string q = tmp("q_fd.csv");
  fs::create_directories(fs::path(q).parent_path());
  {
    std::ofstream out(q);
    out << "hip_flexion_r,knee_angle_r,ankle_angle_r,hip_flexion_l\n";
    auto row = [&](int i, double d) {
      for (std::size_t k = 0; k < q0.size(); ++k) {
        out << fmt::format("{:.17g}", q0[k] + (static_cast<int>(k) == i ? d : 0.0)) << (k + 1 < q0.size() ? "," : "\n");
      }
    };
    row(-1, 0);
    for (int i = 0; i < 4; ++i) {
      row(i, h);
      row(i, -h);
    }
  }
  for (const std::string route : {"geometry", "surrogate"}) {
    const std::string out = tmp("paths_fd_" + route + ".csv");
    const std::string surrogate =
        route == "surrogate" ? " --surrogate " + testing::source_dir() + "/data/surrogates/gait2d.yaml" : "";
    ASSERT_EQ(gaitopt("eval-paths " + osim + " --coordinates " + q + surrogate + " -o " + out).code, 0);
    const MotionTable table = read_motion_table(out);
    const std::vector<std::string>& names = table.columns;
    const std::vector<std::vector<double>>& rows = table.rows;
    ASSERT_EQ(rows.size(), 9u);
    int checked = 0;
    for (std::size_t c = 0; c < names.size(); ++c) {
      if (names[c].rfind("ma_", 0) != 0) continue;
      for (int i = 0; i < 4; ++i) {
        const std::string suffix = "_" + coords[i];
        if (names[c].size() <= suffix.size() || names[c].compare(names[c].size() - suffix.size(), suffix.size(), suffix) != 0) continue;
        const std::string muscle = names[c].substr(3, names[c].size() - 3 - suffix.size());
        const int l = table.column("lmt_" + muscle);
        ASSERT_GE(l, 0) << muscle;
        const double fd = -(rows[1 + 2 * i][l] - rows[2 + 2 * i][l]) / (2 * h);
        EXPECT_NEAR(rows[0][c], fd, 1e-4 * 0.06) << route << " " << names[c];
        ++checked;
      }
    }
    EXPECT_GE(checked, 15) << route;
  }
}

TEST(Cli, ANonFiniteValueIsTracedToItsKernelIntervalAndConstraint) {
  // The perturbation at t = 0.68 s overflows the inertial forces of mesh interval 17 of 25
  // (t_17 = 17/25 s) and of no other.
  const std::string text = read_text(testing::source_dir() + "/data/pendulum/perturbation.csv");
  const std::size_t row = text.find("\n0.68,");
  ASSERT_NE(row, std::string::npos);
  const std::string bad = tmp("overflowing_perturbation.csv");
  fs::create_directories(fs::path(bad).parent_path());
  std::ofstream(bad) << text.substr(0, row) + "\n0.68,1e308" + text.substr(text.find('\n', row + 1));
  const std::string out = tmp("non_finite");
  const CliRun r = gaitopt("solve " + spec(2) + " -o " + out + " -q --set model.perturbation=" + bad);
  EXPECT_EQ(r.code, 1) << r.output;
  std::ifstream in(fs::path(out) / "metrics.json");
  const nlohmann::json m = nlohmann::json::parse(in);
  EXPECT_EQ(m["solver"]["status"], "Invalid_Number_Detected");
  const std::string where = m.value("non_finite", "");
  EXPECT_THAT(where, HasSubstr("'torque_balance joint 1' = inf in kernel pendulum2_interval at mesh interval 17 of 25"));
  EXPECT_THAT(where, HasSubstr("its constant data has entry 1 = 1e+308"));
  EXPECT_THAT(read_text(fs::path(out) / "summary.md"), HasSubstr("**Non-finite value:** "));
}

TEST(Cli, BadInputExitsTwoWithTheLocation) {
  const CliRun r = gaitopt("solve " + spec(2) + " -q --set solver.linear_solver=foo");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.output, HasSubstr("solver.linear_solver: got 'foo'; valid choices: mumps"));
  const CliRun v = gaitopt("validate /no/such/spec.yaml");
  EXPECT_EQ(v.code, 2);
  EXPECT_THAT(v.output, HasSubstr("spec file not found"));
  EXPECT_EQ(gaitopt("solve").code, 2);  // missing SPEC argument
  EXPECT_EQ(gaitopt("frobnicate").code, 2);
}

TEST(Cli, UnknownIpoptOptionIsCaught) {
  const CliRun r = gaitopt("validate " + spec(2) + " --set solver.ipopt.no_such_option=1");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.output, HasSubstr("'no_such_option' is not an IPOPT 3.11 option"));
  const CliRun ok = gaitopt("validate " + spec(2) + " --set solver.ipopt.acceptable_tol=1e-4");
  EXPECT_EQ(ok.code, 0) << ok.output;
  const CliRun bad = gaitopt("validate " + spec(2) + " --set solver.ipopt.nlp_scaling_method=fancy");
  EXPECT_EQ(bad.code, 2);
  EXPECT_THAT(bad.output, HasSubstr("valid: none, user-scaling, gradient-based"));
}

TEST(Cli, CompareTwoSolvesOfTheSameSpecAndOneWithABindingTorqueBound) {
  const std::string a = tmp("compare_a"), b = tmp("compare_b"), bound = tmp("compare_bound");
  ASSERT_EQ(gaitopt("solve " + spec(2) + " -q -o " + a).code, 0);
  ASSERT_EQ(gaitopt("solve " + spec(2) + " -q -o " + b).code, 0);
  const CliRun same = gaitopt("compare " + a + " " + b);
  EXPECT_EQ(same.code, 0) << same.output;
  EXPECT_THAT(same.output, HasSubstr("Within tolerance"));

  // The unbounded optimum needs 79 N*m at joint 1: a bound of 60 binds and raises the objective
  // by 3 % (14 iterations either way, so the objective alone regresses).
  const CliRun solved = gaitopt("solve " + spec(2) + " -q -o " + bound + " --set ocp.bounds.torque=60");
  ASSERT_EQ(solved.code, 0) << solved.output;
  const double j_a = metrics(a)["solver"]["objective"], j_bound = metrics(bound)["solver"]["objective"];
  ASSERT_GT(std::abs(j_bound - j_a), 1e-3 * std::abs(j_a)) << "the bound does not change the optimum";

  const CliRun changed = gaitopt("compare " + a + " " + bound);
  EXPECT_EQ(changed.code, 1) << changed.output;
  EXPECT_THAT(changed.output, HasSubstr("| solver.objective |"));
  EXPECT_THAT(changed.output, HasSubstr("REGRESSED (solver.objective"));
  EXPECT_THAT(changed.output, HasSubstr("| spec_hash |"));  // context: the specs differ
  const CliRun as_json = gaitopt("compare " + a + "/metrics.json " + bound + " --format json");
  EXPECT_EQ(as_json.code, 1);
  const nlohmann::json j = nlohmann::json::parse(as_json.output);
  EXPECT_EQ(j["regressed"], true);
  EXPECT_EQ(j["metrics"][0]["key"], "solver.objective");
  // Tolerances wide enough for the bound's optimum and its iterations pass it.
  const CliRun loose = gaitopt("compare " + a + " " + bound + " --tolerance objective=10 --tolerance iterations=100");
  EXPECT_EQ(loose.code, 0) << loose.output;

  // The same reports as sweeps: the bound's run is missing from B.
  for (const auto& [sweep, runs] : std::map<std::string, std::map<std::string, std::string>>{
           {"sweep_a", {{"free", a}, {"bound", bound}}}, {"sweep_b", {{"free", b}}}}) {
    for (const auto& [id, from] : runs) {
      fs::create_directories(fs::path(tmp(sweep)) / "runs" / id);
      fs::copy(fs::path(from) / "metrics.json", fs::path(tmp(sweep)) / "runs" / id / "metrics.json",
               fs::copy_options::overwrite_existing);
    }
  }
  const CliRun sweeps = gaitopt("compare " + tmp("sweep_a") + " " + tmp("sweep_b"));
  EXPECT_EQ(sweeps.code, 1) << sweeps.output;
  EXPECT_THAT(sweeps.output, HasSubstr("- `bound`: REGRESSED: missing from B"));
  EXPECT_THAT(sweeps.output, HasSubstr("- `free`: ok, no metric differs"));
}

TEST(Cli, CompareBadInputExitsTwo) {
  const std::string a = tmp("compare_input");
  ASSERT_EQ(gaitopt("solve " + spec(2) + " -q -o " + a).code, 0);
  const CliRun missing = gaitopt("compare " + a + " " + tmp("no_such_report"));
  EXPECT_EQ(missing.code, 2);
  EXPECT_THAT(missing.output, HasSubstr(tmp("no_such_report") + ": no such file or folder"));
  fs::create_directories(tmp("not_a_report"));
  const CliRun neither = gaitopt("compare " + tmp("not_a_report") + " " + a);
  EXPECT_EQ(neither.code, 2);
  EXPECT_THAT(neither.output, HasSubstr(tmp("not_a_report") + ": neither a report folder"));
  std::ofstream(tmp("broken.json")) << "{ not json";
  const CliRun broken = gaitopt("compare " + a + " " + tmp("broken.json"));
  EXPECT_EQ(broken.code, 2);
  EXPECT_THAT(broken.output, HasSubstr(tmp("broken.json") + ": not valid JSON"));
  const CliRun key = gaitopt("compare " + a + " " + a + " --tolerance objectve=1");
  EXPECT_EQ(key.code, 2);
  EXPECT_THAT(key.output, HasSubstr("valid keys: objective, iterations, r2"));
  const CliRun value = gaitopt("compare " + a + " " + a + " --tolerance r2=tiny");
  EXPECT_EQ(value.code, 2);
  EXPECT_THAT(value.output, HasSubstr("'tiny' is not a number"));
  EXPECT_EQ(gaitopt("compare " + a + " " + a + " --format xml").code, 2);
  EXPECT_EQ(gaitopt("compare " + a + " " + a + " --timing -1").code, 2);

  const CliRun help = gaitopt("compare --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_THAT(help.output, HasSubstr("ABSOLUTE"));
  EXPECT_THAT(help.output, HasSubstr("1  a metric regressed"));
}

TEST(Cli, MissingHslLibrarySaysHowToProvideIt) {
  // Point the loader at an empty folder; the check must not find libhsl.so there.
  void* existing = dlopen("libhsl.so", RTLD_NOW);
  if (existing != nullptr) {
    dlclose(existing);
    GTEST_SKIP() << "libhsl.so is installed on this machine";
  }
  const CliRun r = gaitopt("solve " + spec(2) + " -q --set solver.linear_solver=ma57");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.output, HasSubstr("linear solver 'ma57' needs libhsl.so"));
  EXPECT_THAT(r.output, HasSubstr("LD_LIBRARY_PATH"));
  EXPECT_THAT(r.output, HasSubstr("Available without extra libraries: mumps"));
  const CliRun p = gaitopt("validate " + spec(2) + " --set solver.linear_solver=pardiso");
  EXPECT_EQ(p.code, 2);
  EXPECT_THAT(p.output, HasSubstr("libpardiso.so"));
}

}  // namespace
}  // namespace gaitopt
