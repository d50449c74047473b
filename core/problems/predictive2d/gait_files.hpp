#pragma once
// Result files of the 2D walking simulation: the full gait cycle as CSV and its curves against
// measured gait (R², RMSE); the OpenSim files are core/problems/musculoskeletal's.

#include <string>
#include <vector>

#include "core/problems/musculoskeletal/gait_cycle.hpp"
#include "core/problems/predictive2d/predictive2d_problem.hpp"
#include "core/report/curves.hpp"

namespace gaitopt {

/// The right leg's hip, knee and ankle angles (deg) and torques (N·m/kg), the right foot's
/// GRFs (%BW), and the right leg's activations, compared with the measured means in
/// `experimental_dir` (Qs, Torques, GRFs, EMG _mean_std.csv over 100 % of the cycle from right
/// heel strike). A missing directory or file leaves the curves without measurements and adds
/// a note.
std::vector<GaitCurve> gait_curves(const Predictive2dProblem& problem, const GaitCycle& cycle,
                                   const std::string& experimental_dir,
                                   std::vector<std::string>& notes);

/// gait_cycle.csv: percent, time, coordinates (deg, m), speeds, generalized forces (per kg),
/// GRFs (%BW), activations, excitations, tendon forces (N), actuator signals.
void write_gait_cycle_csv(const std::string& path, const Predictive2dProblem& problem,
                          const GaitCycle& cycle);

}  // namespace gaitopt
