#pragma once
// The spec keys the walking problems share: `ocp.speed` and `ocp.duration` of a half gait cycle.

#include <yaml-cpp/yaml.h>

#include "core/io/yaml_reader.hpp"

namespace gaitopt {

/// The average forward speed [m/s] and the half cycle's duration [s]: its guess and bounds.
struct HalfCycleTiming {
  double& speed;
  double& duration_guess;
  double& duration_lower;
  double& duration_upper;
};

/// Reads `speed` and `duration: {guess, lower, upper}` of `ocp` into `t`, whose values are the
/// defaults.
void read_half_cycle_timing(MapReader& ocp, const HalfCycleTiming& t);
void emit_half_cycle_timing(YAML::Emitter& e, double speed, double guess, double lower, double upper);

}  // namespace gaitopt
