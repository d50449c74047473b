#pragma once
// Initial guesses of the 2D predictive problem (docs/formulation.md §2.12): coordinates from a
// "quasi-random" straight-line walk or from a measured half gait cycle (filtered, splined,
// differentiated), muscles and trunk at constant values.

#include <map>
#include <string>
#include <vector>

#include "core/io/motion_file.hpp"
#include "core/ocp/ocp.hpp"
#include "core/problems/predictive2d/predictive2d_problem.hpp"

namespace gaitopt {

/// Coordinates, speeds and accelerations at N rows (one per mesh interval), per DOF.
struct CoordinateGuess {
  std::vector<std::vector<double>> q, qdot, qddot;  ///< N × n_dof, physical units
};

/// IG 1: everything 0 except the forward position (0 → duration·speed, N rows) and speed, and
/// the pelvis height.
CoordinateGuess quasi_random_guess(const Predictive2dProblem& problem, int intervals,
                                   double pelvis_height = 0.9385);

struct MotionGuessOptions {
  double cutoff_hz = 6.0;  ///< 2nd-order Butterworth, forward–backward
  /// Model coordinate → column of the motion file, where the names differ.
  std::map<std::string, std::string> columns{{"lumbar", "lumbar_extension"}};
  /// Rotations in the file are degrees (used when the header does not say; OpenSim IK writes
  /// degrees).
  bool degrees_if_undeclared = true;
};

/// IG 2/3: a measured half gait cycle (OpenSim .mot): each coordinate filtered, splined (not-a-
/// knot) and differentiated, then sampled at N equally spaced times spanning the file; the
/// forward position shifted to start at 0. `notes` receives what was assumed.
CoordinateGuess motion_guess(const Predictive2dProblem& problem, const MotionTable& motion,
                             int intervals, const MotionGuessOptions& options,
                             std::vector<std::string>& notes);

/// The full starting point: row k for mesh point k and the collocation points of interval k,
/// the final mesh state = row 0 with the legs swapped and the forward position extrapolated;
/// a = 0.1, ȧ = 0.01/s, F̃_T = 0.1, dF̃_T/dt = 0.01/s, trunk activation and excitation 0.1.
OcpGuess predictive2d_guess(const Predictive2dProblem& problem, const CoordinateGuess& coords);

}  // namespace gaitopt
