// Running programs: from an argument vector, never through a shell, so that no value a user
// gave (a spec's codegen.flags, a sweep's name) is ever read as shell syntax.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/common/subprocess.hpp"

namespace gaitopt {
namespace {
namespace fs = std::filesystem;

TEST(Subprocess, ArgumentsReachTheProgramAsTheyAreWithoutAShell) {
  const fs::path marker = fs::temp_directory_path() / "touched_by_a_shell";
  const fs::path log = fs::temp_directory_path() / "echo.log";
  fs::remove(marker);
  const CommandResult r =
      run_command({"echo", "$(touch " + marker.string() + ")", "a;b", "`id`"}, log.string(), false);
  ASSERT_TRUE(r.started);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_FALSE(fs::exists(marker)) << "a shell read the arguments";
  std::ifstream in(log);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "$(touch " + marker.string() + ") a;b `id`");
}

TEST(Subprocess, AMissingProgramDoesNotStartAndAFailingOneSaysSo) {
  EXPECT_FALSE(run_command({"/no/such/program"}, "", false).started);
  EXPECT_FALSE(run_command({"no-such-program-on-path"}, "", false).started);
  const CommandResult f = run_command({"false"}, "", false);
  EXPECT_TRUE(f.started);
  EXPECT_EQ(f.exit_code, 1);
}

TEST(Subprocess, RunsInTheFolderItIsGiven) {
  const fs::path dir = fs::temp_directory_path() / "elsewhere";
  fs::create_directories(dir);
  const fs::path log = fs::temp_directory_path() / "pwd.log";
  ASSERT_EQ(run_command({"pwd"}, log.string(), false, dir.string()).exit_code, 0);
  std::ifstream in(log);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(fs::canonical(line), fs::canonical(dir));
}

}  // namespace
}  // namespace gaitopt
