// Compiles with the io layer's include path: its own headers and those of the layers below it.
#include "core/ad/sym.hpp"
#include "core/common/options.hpp"
#include "core/dynamics/multibody_model.hpp"
#include "core/io/yaml_reader.hpp"
#include "core/muscle/surrogate.hpp"

int layer_probe_allowed() { return 0; }
