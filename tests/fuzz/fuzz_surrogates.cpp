// Fuzz harness: surrogate coefficient files, read against the bundled 2D model (their
// coordinate and muscle names must exist in it).

#include "core/io/model_file.hpp"
#include "core/io/surrogate_file.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gaitopt::fuzz;
  static const gaitopt::ModelFile model =
      gaitopt::read_model_file(source_dir() + "/data/models/gait2d.yaml");
  const std::string file = write_input(data, size, "surrogates.yaml");
  return read_or_reject([&] { (void)gaitopt::read_surrogates_yaml(file, model.model, model.muscles); });
}
