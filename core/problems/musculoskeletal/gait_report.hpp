#pragma once
// What the walking problems report of a gait cycle: the Markdown table of its metrics and the
// same metrics in metrics.json (results.stride_length_m, …), under the same keys for every
// problem.

#include <string>

#include <nlohmann/json.hpp>

#include "core/problems/musculoskeletal/gait_cycle.hpp"

namespace gaitopt {

/// "## Gait" and its table: speed, stride length and time, cadence, stance, the right foot's
/// peak vertical GRF, the cost of transport (when known; `energy_note` says of which model),
/// the heel strike.
std::string gait_table(const GaitCycle& cycle, const std::string& energy_note);

/// The peak vertical GRF of the right foot [N].
double peak_vertical_grf(const GaitCycle& cycle);

/// The metrics into `results`: speed_m_per_s, stride_length_m, stride_time_s,
/// cadence_steps_per_min, stance_fraction, peak_vertical_grf_bw, heel_strike_found,
/// heel_strike_index, half_cycle_duration_s, distance_m, cost_of_transport_J_per_kg_m (when
/// known).
void add_gait_metrics(const GaitCycle& cycle, double half_cycle_duration, double distance,
                      nlohmann::ordered_json& results);

}  // namespace gaitopt
