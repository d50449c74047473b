// Fuzz harness: OpenSim .osim import (XML, both the 3.x and the 4.x layouts), then the check
// and YAML writing an imported model goes through in `gaitopt import-osim`.

#include "core/io/model_file.hpp"
#include "core/io/osim_import.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gaitopt::fuzz;
  const std::string file = write_input(data, size, "model.osim");
  return read_or_reject([&] { (void)gaitopt::load_model(file); });
}
