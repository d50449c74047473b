// Fuzz harness: report metrics as `gaitopt compare` reads them. The input is a metrics.json,
// compared with itself and with a shipped baseline; both comparisons and their Markdown and
// JSON documents are written, as the command does.

#include "core/report/compare_reports.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gaitopt::fuzz;
  const std::string file = write_input(data, size, "report/metrics.json");
  static const std::string baseline =
      source_dir() + "/tests/baselines/regression/runs/pendulum2__initial_guess.number=2__r1/metrics.json";
  return read_or_reject([&] {
    for (const std::string& other : {file, baseline}) {
      const gaitopt::Comparison c = gaitopt::compare_reports(file, other);
      (void)c.markdown();
      (void)c.json();
    }
  });
}
