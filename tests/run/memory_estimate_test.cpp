// The memory check before a solve: sizes extrapolated from two small meshes must be the sizes
// the problem really has, and a mesh far beyond the machine is refused before it is built.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/run/spec.hpp"
#include "core/run/memory_estimate.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

std::string spec_path(const std::string& name) { return testing::source_dir() + "/specs/" + name; }

TEST(MemoryEstimate, ExtrapolatedSizesAreTheBuiltProblemsSizes) {
  for (const char* name : {"predictive2d/walk.yaml", "pendulum/pendulum4.yaml", "tracking3d/track.yaml"}) {
    SCOPED_TRACE(name);
    const Spec spec = load_spec(spec_path(name), {"transcription.intervals=57"});
    const MemoryEstimate e = estimate_solve_memory(spec);
    const auto session = make_session(spec);
    EXPECT_EQ(e.variables, session->nlp().n_variables());
    EXPECT_EQ(e.constraints, session->nlp().n_constraints());
    EXPECT_GT(e.bytes, 100e6);
  }
}

TEST(MemoryEstimate, AvailableMemoryIsAtMostTheMachines) {
  const auto available = available_memory_bytes();
  ASSERT_TRUE(available.has_value()) << "neither /proc/meminfo nor a cgroup limit was readable";
  EXPECT_GT(*available, 0);
  EXPECT_LT(*available, 64.0 * 1024 * 1024 * 1024 * 1024);
}

TEST(MemoryEstimate, AMeshTooLargeForTheMachineIsRefusedWithTheEstimate) {
  const Spec spec = load_spec(spec_path("tracking3d/track.yaml"), {"transcription.intervals=100000"});
  const MemoryEstimate e = estimate_solve_memory(spec);
  // 3D tracking has 1 221 variables per interval (61 318 at 50): 122 million at 100 000.
  EXPECT_GT(e.variables, 120'000'000);
  const auto available = available_memory_bytes();
  if (!available || *available > e.bytes) GTEST_SKIP() << "this machine has the memory for it";
  try {
    refuse_if_too_large(spec);
    FAIL() << "not refused";
  } catch (const Error& error) {
    EXPECT_THAT(error.what(), ::testing::HasSubstr("transcription.intervals: 100000 intervals"));
    EXPECT_THAT(error.what(), ::testing::HasSubstr("GiB of memory and"));
    EXPECT_THAT(error.what(), ::testing::HasSubstr("the problem's default is 50"));
  }
}

}  // namespace
}  // namespace gaitopt
