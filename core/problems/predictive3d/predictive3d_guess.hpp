#pragma once
// The initial guess of the 3D predictive problem (docs/formulation.md §6.14): coordinates from a
// measured gait cycle (core/problems/musculoskeletal/motion_guess.hpp), muscles and actuators at
// constant values, the final mesh point the first one mirrored.

#include "core/ocp/ocp.hpp"
#include "core/problems/musculoskeletal/motion_guess.hpp"
#include "core/problems/predictive3d/predictive3d_problem.hpp"

namespace gaitopt {

/// Row k for mesh point k and the collocation points of interval k; a = F̃_T = 0.1,
/// ȧ = dF̃_T/dt = 0.01/s, actuator activation and excitation 0.1; the final mesh state = row 0
/// mirrored (twins swapped, lateral coordinates negated) with the forward position one step
/// beyond the last row.
OcpGuess predictive3d_guess(const Predictive3dProblem& problem, const CoordinateGuess& coords);

}  // namespace gaitopt
