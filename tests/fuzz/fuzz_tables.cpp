// Fuzz harness: tables of data — OpenSim storage/motion files (.mot/.sto, also with a CSV
// header) and gaitopt's numeric CSV tables (guesses, perturbations, muscle parameters).

#include "core/common/numeric_table.hpp"
#include "core/io/motion_file.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gaitopt::fuzz;
  const std::string motion = write_input(data, size, "table.mot");
  read_or_reject([&] { (void)gaitopt::read_motion_table(motion); });
  const std::string csv = write_input(data, size, "table.csv");
  read_or_reject([&] { (void)gaitopt::read_motion_table(csv); });
  return read_or_reject([&] { (void)gaitopt::read_numeric_table(csv); });
}
