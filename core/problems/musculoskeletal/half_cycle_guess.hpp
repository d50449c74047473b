#pragma once
// The starting point of a half-gait-cycle problem with left–right symmetry (the 2D and 3D
// predictive problems, docs/formulation.md §2.12, §6.14): the coordinates of a guess, muscles
// and actuators at constant values, and a final mesh state that is the first one mirrored.

#include "core/ocp/ocp.hpp"
#include "core/problems/musculoskeletal/gait_cycle.hpp"
#include "core/problems/musculoskeletal/motion_guess.hpp"
#include "core/problems/musculoskeletal/muscle_driven_layout.hpp"

namespace gaitopt {

/// Row k for mesh point k and the collocation points of interval k; a = F̃_T = 0.1,
/// ȧ = dF̃_T/dt = 0.01/s, actuator activation and excitation 0.1; the final mesh state = row 0
/// mirrored by `symmetry` (twins swapped, dof_sign applied) with the forward position one step
/// beyond the last row.
OcpGuess half_cycle_guess(const MuscleDrivenLayout& layout, const BilateralSymmetry& symmetry,
                          const CoordinateGuess& coords);

}  // namespace gaitopt
