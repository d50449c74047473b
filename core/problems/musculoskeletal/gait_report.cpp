#include "core/problems/musculoskeletal/gait_report.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace gaitopt {

double peak_vertical_grf(const GaitCycle& cycle) {
  double peak = 0;
  for (const auto& feet : cycle.samples.feet) peak = std::max(peak, feet[0].force.y);
  return peak;
}

std::string gait_table(const GaitCycle& cycle, const std::string& energy_note) {
  std::string gait = "## Gait\n\n| | |\n|---|---|\n";
  gait += fmt::format("| speed | {:.4f} m/s |\n", cycle.speed);
  gait += fmt::format("| stride length | {:.4f} m |\n", cycle.stride_length);
  gait += fmt::format("| stride time | {:.4f} s |\n", cycle.stride_time);
  gait += fmt::format("| cadence | {:.1f} steps/min |\n", cycle.cadence);
  gait += fmt::format("| stance (right foot, vertical GRF > {} N) | {:.1f} % |\n",
                      kContactThreshold, 100 * cycle.stance_fraction);
  const double bw = cycle.body_mass * 9.81;
  gait += fmt::format("| peak vertical GRF (right) | {:.1f} %BW |\n", 100 * peak_vertical_grf(cycle) / bw);
  if (cycle.cost_of_transport >= 0) {
    gait += fmt::format("| metabolic cost of transport ({}) | {:.3f} J/(kg·m) |\n", energy_note,
                        cycle.cost_of_transport);
  }
  gait += fmt::format("| heel strike | {} |\n\n",
                      cycle.heel_strike_found
                          ? fmt::format("mesh point {} of the half cycle{}", cycle.heel_strike_index,
                                        cycle.from_left ? " (left, mirrored)" : "")
                          : std::string("not found"));
  return gait;
}

void add_gait_metrics(const GaitCycle& cycle, double half_cycle_duration, double distance,
                      nlohmann::ordered_json& j) {
  j["speed_m_per_s"] = cycle.speed;
  j["stride_length_m"] = cycle.stride_length;
  j["stride_time_s"] = cycle.stride_time;
  j["cadence_steps_per_min"] = cycle.cadence;
  j["stance_fraction"] = cycle.stance_fraction;
  j["peak_vertical_grf_bw"] = peak_vertical_grf(cycle) / (cycle.body_mass * 9.81);
  j["heel_strike_found"] = cycle.heel_strike_found;
  j["heel_strike_index"] = cycle.heel_strike_index;
  j["half_cycle_duration_s"] = half_cycle_duration;
  j["distance_m"] = distance;
  if (cycle.cost_of_transport >= 0) j["cost_of_transport_J_per_kg_m"] = cycle.cost_of_transport;
}

}  // namespace gaitopt
