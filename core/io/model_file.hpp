#pragma once
// gaitopt's own model format (YAML, documented in docs/models.md): what `gaitopt import-osim`
// writes and the problems read.

#include <string>

#include "core/dynamics/multibody_model.hpp"
#include "core/io/osim_import.hpp"
#include "core/muscle/geometry_path.hpp"

namespace gaitopt {

/// A model with its muscles.
struct ModelFile {
  MultibodyModel model;
  std::vector<Muscle> muscles;
  std::vector<ContactSphere> contacts;
  std::vector<CoordinateActuatorSpec> actuators;
};

/// The names of a joint's six axis slots, in TransformAxis order (the model YAML's `slot`).
inline constexpr const char* kAxisSlots[6] = {"rotation1",    "rotation2",    "rotation3",
                                              "translation1", "translation2", "translation3"};

/// Writes the model (and muscles) as YAML; `origin` goes into the header comment.
void write_model_yaml(const ModelFile& model, const std::string& path, const std::string& origin);
std::string model_yaml(const ModelFile& model, const std::string& origin);

/// Reads a model file; throws gaitopt::Error with file, line, key path and expectation.
ModelFile read_model_file(const std::string& path);
inline MultibodyModel read_model_yaml(const std::string& path) { return read_model_file(path).model; }

/// A model from gaitopt's YAML or, for a .osim file, imported from OpenSim.
ModelFile load_model(const std::string& path);

}  // namespace gaitopt
