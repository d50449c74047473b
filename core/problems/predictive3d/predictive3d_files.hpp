#pragma once
// The 3D walking solution's curves over the gait cycle: every coordinate, the right foot's
// ground reactions and the right leg's and trunk's activations, against a reference motion
// (an OpenSim .mot of one gait cycle from right heel strike, e.g. PredSim's reference solve)
// where the spec gives one: R² and RMSE per curve (docs/formulation.md §4.2, §6.17).

#include <string>
#include <vector>

#include "core/problems/musculoskeletal/gait_cycle.hpp"
#include "core/problems/predictive3d/predictive3d_problem.hpp"
#include "core/report/curves.hpp"

namespace gaitopt {

/// A reference gait cycle: its columns over % gait cycle (100·i/rows), rotations in degrees.
struct ReferenceCycle {
  std::string file, label;
  std::vector<double> percent;
  std::map<std::string, std::vector<double>> columns;  ///< by .mot column name
};

/// Reads an OpenSim .mot of one gait cycle from right heel strike (rotations converted to
/// degrees when the file says inDegrees=no).
ReferenceCycle read_reference_cycle(const std::string& file, const std::string& label,
                                    const Predictive3dProblem& problem);

/// The curves of `cycle`; with `reference` (not null) each curve it has a column for carries it
/// as the measurement (sd 0) on the reference's grid.
std::vector<GaitCurve> predictive3d_curves(const Predictive3dProblem& problem, const GaitCycle& cycle,
                                           const ReferenceCycle* reference);

}  // namespace gaitopt
