// Fuzz harness: gaitopt's model YAML (bodies, joints, coordinates, muscles, contact, actuators).

#include "core/io/model_file.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gaitopt::fuzz;
  const std::string file = write_input(data, size, "model.yaml");
  return read_or_reject([&] { (void)gaitopt::read_model_file(file); });
}
