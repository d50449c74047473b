#pragma once
// Initial guesses from a measured motion (docs/formulation.md §2.12, §6.14): each coordinate of
// an OpenSim .mot filtered, splined (not-a-knot) and differentiated, then sampled at one row
// per mesh interval.

#include <map>
#include <string>
#include <vector>

#include "core/io/motion_file.hpp"
#include "core/problems/musculoskeletal/musculoskeletal_dynamics.hpp"

namespace gaitopt {

/// Coordinates, speeds and accelerations at N rows (one per mesh interval), per DOF.
struct CoordinateGuess {
  std::vector<std::vector<double>> q, qdot, qddot;  ///< N × n_dof, physical units
};

struct MotionGuessOptions {
  double cutoff_hz = 6.0;  ///< 2nd-order Butterworth, forward–backward
  /// Model coordinate → column of the motion file, where the names differ.
  std::map<std::string, std::string> columns{{"lumbar", "lumbar_extension"}};
  /// Rotations in the file are degrees (used when the header does not say; OpenSim IK writes
  /// degrees).
  bool degrees_if_undeclared = true;
  /// The share of the file's rows the guess spans, after filtering the whole file: 1 = all;
  /// 0.5 = the first half of a full gait cycle for a half-cycle problem (PredSim, §6.14).
  double fraction = 1.0;
};

/// The motion's coordinates of `dynamics`'s DOFs, each filtered, splined and differentiated,
/// then sampled at N equally spaced times spanning the kept rows (options.fraction); the
/// forward position (DOF `forward_dof`) shifted to start at 0. `notes` receives what was
/// assumed.
CoordinateGuess motion_guess(const MusculoskeletalDynamics& dynamics, int forward_dof,
                             const MotionTable& motion, int intervals,
                             const MotionGuessOptions& options, std::vector<std::string>& notes);

/// The same for a problem with dynamics_model() and forward_dof().
template <class Problem>
CoordinateGuess motion_guess(const Problem& problem, const MotionTable& motion, int intervals,
                             const MotionGuessOptions& options, std::vector<std::string>& notes) {
  return motion_guess(problem.dynamics_model(), problem.forward_dof(), motion, intervals, options, notes);
}

}  // namespace gaitopt
