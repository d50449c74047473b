// Running programs: from an argument vector, never through a shell, so that no value a user
// gave (a spec's codegen.flags, a sweep's name) is ever read as shell syntax.

#include <gtest/gtest.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include "core/common/subprocess.hpp"
#include "tests/test_support.hpp"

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

// Before, the children of a sweep killed with SIGKILL (each in a process group of its own) ran
// on, and a resume solved the same runs a second time into the same folders.
TEST(Subprocess, AChildDiesWithTheProcessThatStartedIt) {
  int pipe_fds[2];
  ASSERT_EQ(pipe(pipe_fds), 0);
  const pid_t starter = fork();
  if (starter == 0) {  // starts a long child, says its pid, and waits to be killed
    const pid_t child = spawn_in_own_group({"sleep", "60"}, "", false);
    [[maybe_unused]] const ssize_t n = write(pipe_fds[1], &child, sizeof child);
    pause();
    _exit(0);
  }
  pid_t child = -1;
  ASSERT_EQ(read(pipe_fds[0], &child, sizeof child), static_cast<ssize_t>(sizeof child));
  ASSERT_GT(child, 0);
  EXPECT_FALSE(testing::process_has_ended(child));
  kill(starter, SIGKILL);
  waitpid(starter, nullptr, 0);
  bool ended = false;
  for (int i = 0; i < 200 && !ended; ++i) {
    ended = testing::process_has_ended(child);
    if (!ended) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(ended) << "the child outlived the process that started it";
  if (!ended) kill(child, SIGKILL);
  close(pipe_fds[0]);
  close(pipe_fds[1]);
}

TEST(Subprocess, AProgramThatCannotBeExecutedDoesNotStart) {
  const fs::path script = fs::temp_directory_path() / "not_executable.sh";
  std::ofstream(script) << "#!/bin/sh\nexit 0\n";
  fs::permissions(script, fs::perms::owner_read | fs::perms::owner_write);
  errno = 0;
  EXPECT_LT(spawn_in_own_group({script.string()}, "", false), 0);
  EXPECT_EQ(errno, EACCES);
}

}  // namespace
}  // namespace gaitopt
