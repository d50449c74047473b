#pragma once
// gaitopt's own model format (YAML, documented in docs/models.md): what `gaitopt import-osim`
// writes and the problems read.

#include <string>

#include "core/dynamics/multibody_model.hpp"

namespace gaitopt {

/// Writes `model` as YAML; `origin` goes into the header comment (e.g. the source .osim).
void write_model_yaml(const MultibodyModel& model, const std::string& path, const std::string& origin);
std::string model_yaml(const MultibodyModel& model, const std::string& origin);

/// Reads a model file; throws gaitopt::Error with file, line, key path and expectation.
MultibodyModel read_model_yaml(const std::string& path);

}  // namespace gaitopt
