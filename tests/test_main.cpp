// The main of every test executable: each test process (ctest runs one test per process)
// gets a temporary folder of its own as TMPDIR — std::filesystem::temp_directory_path() and
// the gaitopt processes a test starts use it — removed when the process ends. So two ctest
// runs on one machine never share files, and a stale file of an earlier run can never
// satisfy a check. GAITOPT_KEEP_TEST_FILES=1 keeps the folder (its path is printed).

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  const char* base = std::getenv("TMPDIR");
  std::string pattern = std::string(base && *base ? base : "/tmp") + "/gaitopt-test-XXXXXX";
  const char* dir = mkdtemp(pattern.data());
  if (dir == nullptr) {
    std::perror("gaitopt tests: cannot create a temporary folder");
    return 2;
  }
  setenv("TMPDIR", dir, 1);
  const int result = RUN_ALL_TESTS();
  const char* keep = std::getenv("GAITOPT_KEEP_TEST_FILES");
  if (keep && std::string(keep) == "1") {
    std::printf("test files kept in %s\n", dir);
  } else {
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
  }
  return result;
}
