// Running out of memory is a memory error that says so, with the figure, never a
// non-convergence or an internal error: MUMPS's failed allocations, a mesh too large for an
// address-space limit, an allocation that fails in gaitopt itself (exit 2 each).
//
// Under AddressSanitizer these are skipped: its shadow memory needs far more address space
// than any limit here allows, so the program would not start.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "tests/app/cli_support.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::CliRun;

std::string source(const std::string& relative) { return testing::source_dir() + "/" + relative; }
std::string tmp(const std::string& name) { return (fs::temp_directory_path() / "gaitopt_memory_cli_test" / name).string(); }

// `gaitopt ARGS` with an address-space limit of `kib` KiB.
CliRun with_address_space(long kib, const std::string& args) {
  fs::create_directories(tmp(""));
  return testing::run_shell_script(fmt::format("ulimit -v {}; {} {}", kib, GAITOPT_BINARY, args), tmp("script.sh"));
}

#if defined(__SANITIZE_ADDRESS__)
#define GAITOPT_SKIP_UNDER_ASAN() GTEST_SKIP() << "an address-space limit leaves AddressSanitizer no room"
#else
#define GAITOPT_SKIP_UNDER_ASAN() (void)0
#endif

TEST(MemoryCli, MumpsOutOfMemoryIsAMemoryErrorWithTheFigure) {
  // Before: "Restoration_Failed after 1 iterations", exit 1. MUMPS's workspace is its
  // estimate × (1 + mumps_mem_percent/100): here far beyond a 3 GiB address space.
  GAITOPT_SKIP_UNDER_ASAN();
  const std::string out = tmp("mumps");
  fs::remove_all(out);
  const CliRun r = with_address_space(
      3000000, fmt::format("solve {} -q -o {} --set solver.ipopt.mumps_mem_percent=100000000",
                           source("specs/pendulum/pendulum10.yaml"), out));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("error: out of memory: MUMPS could not allocate a workspace of the KKT factorization"));
  EXPECT_THAT(r.output, HasSubstr("INFO(1) = -13, INFO(2) = -"));
  EXPECT_THAT(r.output, HasSubstr("is available"));
  EXPECT_EQ(testing::metrics(out)["solver"]["status"], "Insufficient_Memory") << "the report is still written";
}

TEST(MemoryCli, AMeshTooLargeForTheAddressSpaceLimitIsRefusedBeforeItIsBuilt) {
  // Before: the limit was not counted, the mesh was built and the solve ended after 17 s in
  // Restoration_Failed (exit 1).
  GAITOPT_SKIP_UNDER_ASAN();
  const CliRun r = with_address_space(
      1500000, fmt::format("solve {} -q -o {} --set transcription.intervals=2000",
                           source("specs/predictive2d/walk.yaml"), tmp("large_mesh")));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("2000 intervals make"));
  EXPECT_THAT(r.output, ::testing::ContainsRegex("the solve would need about [0-9.]+ GiB of memory and (1\\.[0-4] GiB|[0-9]+ MiB) is available"));
}

TEST(MemoryCli, AnAllocationThatFailsAnywhereIsAMemoryError) {
  // Before, at the tightest of these limits: "internal error: std::bad_alloc", exit 3. Where
  // the allocation fails depends on the limit and on the kernel cache: the compiler of a first
  // run, gaitopt's set-up, IPOPT, MUMPS's analysis. Each is a memory error.
  GAITOPT_SKIP_UNDER_ASAN();
  const std::string cache = tmp("tight_cache");
  fs::remove_all(cache);
  const std::string walk = fmt::format("solve {} -q -o {} --overwrite --set transcription.intervals=200 "
                                       "--set codegen.cache_dir={}",
                                       source("specs/predictive2d/walk.yaml"), tmp("tight"), cache);
  const CliRun cold = with_address_space(100000, walk);
  EXPECT_EQ(cold.code, 2) << cold.output;
  EXPECT_THAT(cold.output, HasSubstr("error: out of memory: the C compiler could not allocate"));
  ASSERT_EQ(testing::gaitopt(walk + " --set solver.max_iter=1").code, 1) << "the kernels compiled";
  for (long kib : {60000L, 80000L, 100000L}) {
    const CliRun r = with_address_space(kib, walk);
    EXPECT_EQ(r.code, 2) << kib << " KiB\n" << r.output;
    EXPECT_THAT(r.output, HasSubstr("error: out of memory")) << kib << " KiB";
  }
}

}  // namespace
}  // namespace gaitopt
