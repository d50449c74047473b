// Fuzz harness: problem specs. The input is a spec's text; the lines after a line `#%set`
// are `--set key=value` overrides. The spec sits in <work>/specs/fuzz/ beside a link to
// gaitopt's data/ folder, so the shipped specs' relative paths (../../data/…) resolve.

#include <sstream>
#include <string>
#include <vector>

#include "core/run/spec.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gaitopt::fuzz;
  static const bool data_linked = [] {
    std::error_code ignored;
    std::filesystem::create_directory_symlink(source_dir() + "/data", work_dir() / "data", ignored);
    return true;
  }();
  (void)data_linked;

  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string spec_text = text;
  std::vector<std::string> overrides;
  const std::size_t marker = text.find("\n#%set\n");
  if (marker != std::string::npos) {
    spec_text = text.substr(0, marker + 1);
    std::istringstream lines(text.substr(marker + 7));
    for (std::string line; std::getline(lines, line);) overrides.push_back(line);
  }
  const std::string file = write_input(reinterpret_cast<const std::uint8_t*>(spec_text.data()),
                                       spec_text.size(), "specs/fuzz/spec.yaml");
  return read_or_reject([&] {
    const gaitopt::Spec spec = gaitopt::load_spec(file, overrides);
    (void)gaitopt::effective_spec_yaml(spec);
    (void)gaitopt::spec_hash(spec);  // reads every data file the spec names
  });
}
