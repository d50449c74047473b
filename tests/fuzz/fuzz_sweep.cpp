// Fuzz harness: sweep specs. The input sits in <work>/specs/sweeps/ beside links to the
// shipped problem specs' folders and gaitopt's data/, so the shipped sweeps' relative paths
// resolve; every run's spec is loaded as `gaitopt sweep` does before solving.

#include "core/sweep/sweep_definition.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gaitopt::fuzz;
  static const bool linked = [] {
    std::error_code ignored;
    std::filesystem::create_directories(work_dir() / "specs", ignored);
    std::filesystem::create_directory_symlink(source_dir() + "/data", work_dir() / "data", ignored);
    for (const char* folder : {"pendulum", "predictive2d", "tracking3d"}) {
      std::filesystem::create_directory_symlink(source_dir() + "/specs/" + folder,
                                                work_dir() / "specs" / folder, ignored);
    }
    return true;
  }();
  (void)linked;
  const std::string file = write_input(data, size, "specs/sweeps/sweep.yaml");
  return read_or_reject([&] {
    const gaitopt::SweepSpec sweep = gaitopt::load_sweep_spec(file);
    (void)gaitopt::expand_runs(sweep);
  });
}
