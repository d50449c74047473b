#pragma once
// Trajectories as CSV (every state and control, units in the header) and as OpenSim
// motion files (.mot, angles in degrees).

#include <string>
#include <vector>

#include "core/ocp/ocp.hpp"

namespace gaitopt {

void write_solution_csv(const std::string& path, const OcpDescription& d, const Trajectory& t);

/// A column of an OpenSim .mot file: its name and its values (one per time).
struct MotColumn {
  std::string name;
  std::vector<double> values;
};

/// Writes an OpenSim storage file (version 1, tab-separated). `in_degrees` sets the header
/// flag OpenSim uses to interpret rotational coordinates.
void write_mot(const std::string& path, const std::string& title, const std::vector<double>& time,
               const std::vector<MotColumn>& columns, bool in_degrees);

}  // namespace gaitopt
