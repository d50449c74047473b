#pragma once
// Initial guesses of the 3D tracking problem (docs/formulation.md §3.10): 1 quasi-random (standing,
// moving forward at the trial's mean speed), 2 data-informed (the tracked coordinates, their
// spline derivatives), 3 data-informed with the muscle states of a muscle-redundancy solution.

#include <map>
#include <string>
#include <vector>

#include "core/ocp/ocp.hpp"
#include "core/problems/tracking3d/tracking3d_problem.hpp"

namespace gaitopt {

/// Samples of one muscle quantity over time, one column per muscle (by name).
struct MuscleGuessTable {
  std::string file;
  std::vector<double> time;
  std::map<std::string, std::vector<double>> columns;
};

/// Reads a CSV table with a header line `time,<muscle>,...` (also written as a comment,
/// `# time,...`); other '#' comment lines are skipped. Throws gaitopt::Error naming the file
/// and line.
MuscleGuessTable read_muscle_guess_table(const std::string& path);

/// A muscle-redundancy solution: activations, normalized tendon forces and their rates [1/s].
struct MuscleRedundancyGuess {
  MuscleGuessTable activation, tendon_force, activation_rate, tendon_force_rate;
};

struct Tracking3dGuessOptions {
  int number = 2;                        ///< 1, 2 or 3 (as above)
  double acceleration_cutoff_hz = 10.0;  ///< low-pass of the spline's q̈ (guesses 2 and 3)
  double pelvis_height = 0.9385;         ///< guess 1's pelvis_ty [m]
  double muscle_value = 0.1;             ///< a and F̃_T of guesses 1 and 2
  double muscle_rate = 0.01;             ///< ȧ and dF̃_T/dt of guesses 1 and 2 [1/s]
  double actuator_value = 0.1;           ///< arm activations and excitations
};

/// The starting point on the transcription grid: row k of the samples for mesh point k and the
/// collocation points of interval k, the final mesh point from the last row; the contact
/// parameters at their generic values. Guess 3 needs `muscles`; its muscles are matched by
/// name and linearly interpolated at the tracking samples. `notes` receives what was assumed.
OcpGuess tracking3d_guess(const Tracking3dProblem& problem, int intervals,
                          const Tracking3dGuessOptions& options,
                          const MuscleRedundancyGuess* muscles, std::vector<std::string>& notes);

}  // namespace gaitopt
