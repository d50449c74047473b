#include "core/problems/musculoskeletal/gait_keys.hpp"

namespace gaitopt {

void read_half_cycle_timing(MapReader& ocp, const HalfCycleTiming& t) {
  t.speed = ocp.number("speed", t.speed, 0.05, 10.0);
  MapReader duration = ocp.map("duration");
  t.duration_guess = duration.number("guess", t.duration_guess, 0.01, 10.0);
  t.duration_lower = duration.number("lower", t.duration_lower, 0.001, 10.0);
  t.duration_upper = duration.number("upper", t.duration_upper, 0.001, 10.0);
  if (t.duration_lower >= t.duration_upper) {
    duration.fail("upper", fmt::format("must exceed ocp.duration.lower ({})", t.duration_lower));
  }
  duration.finish();
}

void emit_half_cycle_timing(YAML::Emitter& e, double speed, double guess, double lower, double upper) {
  e << YAML::Key << "speed" << YAML::Value << speed;
  e << YAML::Key << "duration" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
    << "guess" << YAML::Value << guess << YAML::Key << "lower" << YAML::Value << lower
    << YAML::Key << "upper" << YAML::Value << upper << YAML::EndMap;
}

}  // namespace gaitopt
