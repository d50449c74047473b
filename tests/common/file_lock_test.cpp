// Folder locks, atomic writes that say why they failed, and the temporary files a killed writer
// leaves behind.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <csignal>
#include <fstream>

#include <sys/resource.h>
#include <unistd.h>

#include "core/common/atomic_file.hpp"
#include "core/common/file_lock.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path fresh_folder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "gaitopt_file_lock_test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(FileLock, OneHolderAtATimeAndTheOthersLearnItsProcess) {
  const fs::path dir = fresh_folder("lock");
  std::error_code ec;
  FileLock first = FileLock::open(dir / "lock", ec);
  ASSERT_TRUE(first.valid()) << ec.message();
  ASSERT_TRUE(first.try_acquire());
  // flock locks belong to the open file, so a second open in the same process is refused too.
  FileLock second = FileLock::open(dir / "lock", ec);
  ASSERT_TRUE(second.valid());
  EXPECT_FALSE(second.try_acquire());
  EXPECT_EQ(second.holder(), static_cast<long>(getpid()));
  first = FileLock();  // released
  EXPECT_TRUE(second.try_acquire());
}

TEST(FileLock, ALinkInPlaceOfTheLockFileIsNotFollowed) {
  const fs::path dir = fresh_folder("lock_link");
  std::ofstream(dir / "elsewhere") << "x";
  fs::create_symlink(dir / "elsewhere", dir / "lock");
  std::error_code ec;
  EXPECT_FALSE(FileLock::open(dir / "lock", ec).valid());
  EXPECT_TRUE(ec);
}

TEST(AtomicFile, AWriteOverTheFileSizeLimitSaysSoAndKeepsThePreviousFile) {
  const fs::path dir = fresh_folder("too_large");
  const std::string path = (dir / "table.csv").string();
  write_file_atomically(path, "previous\n");
  struct rlimit saved {};
  getrlimit(RLIMIT_FSIZE, &saved);
  struct rlimit small = saved;
  small.rlim_cur = 4096;
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string message;
  try {
    write_file_atomically(path, std::string(10000, 'x'));
  } catch (const FileWriteError& e) {
    message = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_THAT(message, HasSubstr(path + ": cannot write the file: File too large"));
  EXPECT_EQ(testing::read_text(path), "previous\n");
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename(), "table.csv");
}

TEST(AtomicFile, StaleTemporariesOfEndedWritersAreRemovedAndNoOthers) {
  const fs::path dir = fresh_folder("stale");
  const long ended = testing::ended_process_id();
  const std::string gone = std::to_string(ended), alive = std::to_string(getpid());
  for (const std::string& name : {"metrics.json." + gone + ".tmp", "kernel_1." + gone + ".o",
                                 "summary.md." + alive + ".tmp", "notes." + gone + ".txt",
                                 std::string("data.tmp"), std::string("metrics.json.12ab.tmp"),
                                 "user." + gone + ".tmp"}) {
    std::ofstream(dir / name) << "x";
  }
  EXPECT_EQ(remove_stale_temporaries(dir, {"tmp", "o"}, {"metrics.json", "kernel_1"}), 2);
  EXPECT_FALSE(fs::exists(dir / ("metrics.json." + gone + ".tmp")));
  EXPECT_FALSE(fs::exists(dir / ("kernel_1." + gone + ".o")));
  EXPECT_TRUE(fs::exists(dir / ("summary.md." + alive + ".tmp"))) << "its writer still runs";
  EXPECT_TRUE(fs::exists(dir / ("notes." + gone + ".txt"))) << "not an extension asked for";
  EXPECT_TRUE(fs::exists(dir / "data.tmp")) << "no process id in its name";
  EXPECT_TRUE(fs::exists(dir / "metrics.json.12ab.tmp"));
  EXPECT_TRUE(fs::exists(dir / ("user." + gone + ".tmp"))) << "not one of the names asked for";
  EXPECT_EQ(remove_stale_temporaries(dir), 1) << "without names, any <name>.<pid>.tmp";
  EXPECT_FALSE(fs::exists(dir / ("user." + gone + ".tmp")));
}

}  // namespace
}  // namespace gaitopt
