#pragma once
// Initial guesses of the 2D predictive problem (docs/formulation.md §2.12): coordinates from a
// "quasi-random" straight-line walk or from a measured half gait cycle (filtered, splined,
// differentiated), muscles and trunk at constant values.

#include <map>
#include <string>
#include <vector>

#include "core/io/motion_file.hpp"
#include "core/ocp/ocp.hpp"
#include "core/problems/musculoskeletal/motion_guess.hpp"
#include "core/problems/predictive2d/predictive2d_problem.hpp"

namespace gaitopt {

/// IG 1: everything 0 except the forward position (0 → duration·speed, N rows) and speed, and
/// the pelvis height.
CoordinateGuess quasi_random_guess(const Predictive2dProblem& problem, int intervals,
                                   double pelvis_height = 0.9385);

/// The full starting point: row k for mesh point k and the collocation points of interval k,
/// the final mesh state = row 0 with the legs swapped and the forward position extrapolated;
/// a = 0.1, ȧ = 0.01/s, F̃_T = 0.1, dF̃_T/dt = 0.01/s, trunk activation and excitation 0.1.
OcpGuess predictive2d_guess(const Predictive2dProblem& problem, const CoordinateGuess& coords);

}  // namespace gaitopt
