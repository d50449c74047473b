// Must not compile with the io layer's include path: core/run is above core/io.
#include "core/io/yaml_reader.hpp"
#include "core/run/spec.hpp"

int layer_probe_violation() { return 0; }
