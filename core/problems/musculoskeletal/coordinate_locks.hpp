#pragma once
// `model.lock` in a spec: coordinates a problem holds fixed although the model file leaves them
// free (a generic model's mtp joints when the trial has no toe angle, a lumbar rotation set to
// zero). A locked coordinate is not a degree of freedom: it has no state, no tracking term and
// no moment arm, and the muscle-path surrogates are evaluated on the slice at its value.

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/io/model_file.hpp"
#include "core/io/yaml_reader.hpp"

namespace gaitopt {

struct CoordinateLock {
  std::string name;
  double value = 0;        ///< model units [rad, m]
  bool rotational = true;  ///< for writing it back in degrees
  bool at_default = true;  ///< given as a name alone: the model's default value
};

/// Reads `lock` of the spec's `model:` map: a list of names (each held at the model's default
/// value) or a map name → value (degrees for rotations, metres for translations). A name that
/// is not an unlocked coordinate of `model`, a coordinate of the floating base or a value
/// outside the coordinate's range is a located error.
std::vector<CoordinateLock> read_coordinate_locks(MapReader& model_map, const ModelFile& model);

/// `model` with the locks applied (the coordinates locked at their values).
ModelFile with_coordinate_locks(ModelFile model, const std::vector<CoordinateLock>& locks);

/// The `lock` key as the effective spec writes it (a map, values in degrees or metres); nothing
/// when there are no locks.
void emit_coordinate_locks(YAML::Emitter& e, const std::vector<CoordinateLock>& locks);

/// "locked by the spec: mtp_angle_r at 0°, …" for the report's notes ("" without locks).
std::string coordinate_locks_note(const std::vector<CoordinateLock>& locks);

}  // namespace gaitopt
