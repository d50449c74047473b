// A solve's report folder from the command line: a user's files in it are kept, a second solve
// into it is refused, a write that fails leaves the previous report, an unwritable folder is
// refused before anything is built (core/report/report_folder.hpp).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <regex>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "tests/app/cli_support.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::CliRun;
using testing::gaitopt;
using testing::metrics;
using testing::read_text;

std::string spec(int n) { return testing::source_dir() + "/specs/pendulum/pendulum" + std::to_string(n) + ".yaml"; }
std::string tmp(const std::string& name) { return (fs::temp_directory_path() / "gaitopt_report_cli_test" / name).string(); }

CliRun run_shell(const std::string& script) {
  const std::string file = tmp("script.sh");
  fs::create_directories(fs::path(file).parent_path());
  return testing::run_shell_script(script, file);
}

// A script that starts a solve of the 10-DOF pendulum into `out` held at iteration 2 (the test
// build's hook), runs `meanwhile` once the solve holds, then interrupts it (the report is
// written) and waits for it. $held is the held solve's process id.
std::string while_a_solve_holds(const std::string& out, const std::string& meanwhile) {
  const std::string log = out + ".log";
  return fmt::format(
      "GAITOPT_TEST_HOLD_AT_ITERATION=2 {} solve {} -o {} > {} 2>&1 & held=$!\n"
      "for i in $(seq 1200); do grep -q 'holding at iteration 2' {} && break; sleep 0.05; done\n"
      "{}\n"
      "kill -INT $held; wait $held; echo \"held solve exit $?\"",
      GAITOPT_HOOKED_BINARY, spec(10), out, log, log, meanwhile);
}

TEST(ReportCli, FilesAUserWritesIntoTheFolderDuringASolveAreKept) {
  // Before, the report listed every file changed during the run, and the next solve removed
  // the user's notes and the report beneath the folder.
  const std::string out = tmp("notes");
  fs::remove_all(out);
  const CliRun r = run_shell(while_a_solve_holds(
      out, fmt::format("echo mine > {0}/notes.md; {1} solve {2} -q -o {0}/nested", out, GAITOPT_BINARY, spec(2))));
  ASSERT_THAT(r.output, HasSubstr("held solve exit 1")) << r.output;
  EXPECT_EQ(metrics(out)["solver"]["status"], "User_Requested_Stop");
  EXPECT_THAT(read_text(fs::path(out) / ".gaitopt-report"), Not(HasSubstr("notes.md")));
  EXPECT_THAT(read_text(fs::path(out) / ".gaitopt-report"), Not(HasSubstr("nested")));
  ASSERT_EQ(gaitopt("solve " + spec(2) + " -q -o " + out).code, 0);
  EXPECT_EQ(read_text(fs::path(out) / "notes.md"), "mine\n");
  EXPECT_EQ(metrics(out + "/nested")["solver"]["status"], "Solve_Succeeded");
}

TEST(ReportCli, ASecondSolveIntoAFolderInUseIsRefusedAndNamesTheFirst) {
  // Before, both solves exited 0: one report was lost and ipopt.log held both solves.
  const std::string out = tmp("in_use");
  fs::remove_all(out);
  const CliRun r = run_shell(while_a_solve_holds(
      out, fmt::format("{} solve {} -q -o {}; echo \"second exit $? (first $held)\"", GAITOPT_BINARY, spec(2), out)));
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex("second exit (\\d+) \\(first (\\d+)\\)"))) << r.output;
  EXPECT_EQ(m[1], "2");
  EXPECT_THAT(r.output, HasSubstr(fmt::format("{}: another gaitopt process (pid {}) is writing a report "
                                              "into this folder", out, m[2].str())));
  EXPECT_THAT(r.output, HasSubstr("held solve exit 1"));
  const nlohmann::json report = metrics(out);
  EXPECT_EQ(report["solver"]["status"], "User_Requested_Stop");
  EXPECT_EQ(report["problem"]["variables"].get<int>(), metrics(out)["problem"]["variables"].get<int>());
  const std::string log = read_text(fs::path(out) / "ipopt.log");
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n') > 0, true);
  EXPECT_EQ(log.find("Number of nonzeros in equality constraint Jacobian"),
            log.rfind("Number of nonzeros in equality constraint Jacobian"))
      << "one solve's log";
}

// `gaitopt solve ARGS` under a file-size limit of `kib` KiB, SIGXFSZ ignored: writes past the
// limit fail with EFBIG, as on a full disk they fail with ENOSPC.
CliRun solve_with_file_size_limit(int kib, const std::string& args) {
  return run_shell(fmt::format("trap '' XFSZ; ulimit -f {}; {} solve {}", kib, GAITOPT_BINARY, args));
}

TEST(ReportCli, AFileThatCannotBeWrittenEndsTheRunAndLeavesThePreviousReport) {
  // solution.csv (190 KiB) and ipopt_point.txt (written first) pass the limit, the other files
  // do not. Before, the solve exited 0
  // with solution.csv cut mid-row beside a complete-looking metrics.json; and when summary.md
  // failed, the previous metrics.json was gone and the message read "(Success)".
  const std::string out = tmp("limited");
  fs::remove_all(out);
  ASSERT_EQ(gaitopt("solve " + spec(10) + " -q -o " + out).code, 0);  // also warms the cache
  std::map<std::string, std::string> before;
  for (const char* f : {"metrics.json", "summary.md", "solution.csv", "coordinates.mot", ".gaitopt-report"}) {
    before[f] = read_text(fs::path(out) / f);
  }
  const CliRun r = solve_with_file_size_limit(64, spec(10) + " -q --set initial_guess.number=2 -o " + out);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("ipopt_point.txt: cannot write the file: File too large"));
  EXPECT_THAT(r.output, HasSubstr("the report was not written (" + out + " keeps its previous report"));
  for (const auto& [f, text] : before) EXPECT_EQ(read_text(fs::path(out) / f), text) << f;
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
    EXPECT_NE(e.path().filename(), ".gaitopt-staging");
  }
  // Into a new folder: no report at all rather than one with a cut file.
  const std::string fresh = tmp("limited_fresh");
  fs::remove_all(fresh);
  EXPECT_EQ(solve_with_file_size_limit(64, spec(10) + " -q -o " + fresh).code, 2);
  EXPECT_FALSE(fs::exists(fs::path(fresh) / "metrics.json"));
  EXPECT_FALSE(fs::exists(fs::path(fresh) / "solution.csv"));
}

TEST(ReportCli, AnOutputFolderThatCannotBeWrittenIsRefusedBeforeAnythingIsBuilt) {
  // Before: exit 3, "IPOPT failed to initialize", after the set-up. Root may write anywhere,
  // so as root the solve runs as the unprivileged user nobody, for whom the folder is read-only.
  const std::string out = tmp("read_only");
  fs::remove_all(out);
  fs::create_directories(out);
  // The folders above it may be entered by anyone (the test's own temporary folders).
  for (fs::path p = fs::path(out).parent_path(); p != fs::temp_directory_path().parent_path(); p = p.parent_path()) {
    fs::permissions(p, fs::perms::others_exec | fs::perms::group_exec, fs::perm_options::add);
  }
  std::string as_user;
  if (geteuid() == 0) {
    as_user = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
    if (run_shell(as_user + "true").code != 0) GTEST_SKIP() << "setpriv cannot run as nobody here";
  } else {
    fs::permissions(out, fs::perms::owner_read | fs::perms::owner_exec);
  }
  const CliRun r = run_shell(fmt::format("{}{} solve {} -o {}", as_user, GAITOPT_BINARY, spec(2), out));
  fs::permissions(out, fs::perms::owner_all);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(out + ": cannot write into the output folder: Permission denied"));
  EXPECT_THAT(r.output, Not(HasSubstr("compil"))) << "refused before the kernels were built";
  EXPECT_TRUE(fs::is_empty(out));
}

TEST(ReportCli, WhatAKilledSolveLeftIsRemovedByTheNextSolve) {
  // Before, temporary files of killed runs stayed for ever.
  const std::string out = tmp("leftovers");
  fs::remove_all(out);
  run_shell(fmt::format("{} solve {} -q -o {} > /dev/null 2>&1 & pid=$!; "
                        "for i in $(seq 600); do test -e {}/.gaitopt-staging/ipopt.log && break; sleep 0.01; done; "
                        "kill -KILL $pid; wait $pid",
                        GAITOPT_BINARY, spec(10), out, out));
  ASSERT_TRUE(fs::exists(fs::path(out) / ".gaitopt-staging" / "ipopt.log")) << "killed during the solve";
  EXPECT_FALSE(fs::exists(fs::path(out) / "metrics.json"));
  const std::string gone = std::to_string(testing::ended_process_id());
  std::ofstream(fs::path(out) / ("metrics.json." + gone + ".tmp")) << "{";
  ASSERT_EQ(gaitopt("solve " + spec(2) + " -q -o " + out).code, 0);
  EXPECT_FALSE(fs::exists(fs::path(out) / ("metrics.json." + gone + ".tmp")));
  EXPECT_FALSE(fs::exists(fs::path(out) / ".gaitopt-staging"));
  EXPECT_EQ(metrics(out)["solver"]["status"], "Solve_Succeeded");
}

}  // namespace
}  // namespace gaitopt
