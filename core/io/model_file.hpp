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

/// What is doubtful about a model's gravity [m/s², in ground] for gaitopt's problems, whose
/// ground is the plane y = 0 with y up (the contact spheres press on it, the base's vertical
/// translation is along y). `error`: a direction more than 45° from −y, on which no model
/// stands on that ground (a planar walking model with gravity along x, an OpenSim model written
/// z-up). `warning`: a direction tilted from −y by more than 0.1° (the ground then acts as a
/// slope), or a magnitude outside 9.7–9.9 m/s² (Earth's surface gravity is 9.78 at the equator
/// to 9.83 at the poles; a study of reduced gravity means it, 981 cm/s² or 1 g do not). Each
/// is a sentence or "".
struct GravityCheck {
  std::string error, warning;
};
GravityCheck check_gravity(const Vec3<double>& gravity);

/// Writes the model (and muscles) as YAML; `origin` goes into the header comment.
void write_model_yaml(const ModelFile& model, const std::string& path, const std::string& origin);
std::string model_yaml(const ModelFile& model, const std::string& origin);

/// Reads a model file; throws gaitopt::Error with file, line, key path and expectation.
ModelFile read_model_file(const std::string& path);
inline MultibodyModel read_model_yaml(const std::string& path) { return read_model_file(path).model; }

/// A model from gaitopt's YAML or, for a .osim file, imported from OpenSim; either's gravity
/// checked by check_gravity (an error thrown, a warning printed once).
ModelFile load_model(const std::string& path);

}  // namespace gaitopt
