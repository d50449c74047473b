#pragma once
// Initial guesses of the pendulum problem (docs/formulation.md §1.7).

#include <cstdint>
#include <string>
#include <vector>

#include "core/ocp/ocp.hpp"
#include "core/problems/pendulum/pendulum_problem.hpp"

namespace gaitopt {

/// Joint trajectories q, q̇, q̈ (each (4N+1) × n) on the transcription grid.
struct JointTrajectories {
  std::vector<std::vector<double>> q, qdot, qddot;
};

/// The paper's recipe: per joint, 4 knots drawn uniformly in [−amplitude, +amplitude] at
/// t = 0, T/3, 2T/3, T; the not-a-knot cubic spline through 4 knots is the interpolating
/// cubic, differentiated analytically. Deterministic for a given seed.
JointTrajectories random_spline_trajectories(int dofs, int intervals, double duration,
                                             std::uint32_t seed, double amplitude_rad);

/// Guess `number` (1-based) from a table in the paper's export format
/// (columns ig, point, q1..qn, qdot1..qdotn, qddot1..qddotn; points 0..4N).
JointTrajectories read_guess_table(const std::string& path, int dofs, int intervals, int number);

/// All zeros (the paper's guess 1).
JointTrajectories zero_trajectories(int dofs, int intervals);

/// Places joint trajectories into the OCP guess: torques 0, accelerations q̈ at the mesh
/// points. With PendulumScaling::kPaper the states are placed as the paper's code did
/// (quirk 2: interleaved element j receives element j of [q1..qn, q̇1..q̇n]).
OcpGuess pendulum_guess(const PendulumProblem& problem, const JointTrajectories& traj);

}  // namespace gaitopt
