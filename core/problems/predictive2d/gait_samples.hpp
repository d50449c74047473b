#pragma once
// The 2D walking solution at its mesh points, as a gait analysis takes it
// (core/problems/musculoskeletal/gait_cycle.hpp).

#include "core/ocp/ocp.hpp"
#include "core/problems/musculoskeletal/gait_cycle.hpp"
#include "core/problems/predictive2d/predictive2d_problem.hpp"

namespace gaitopt {

/// Evaluates the model at the mesh points k = 0..N−1 of `mesh` (extract_radau_trajectory with
/// mesh_points_only: N + 1 points).
GaitSamples evaluate_mesh_points(const Predictive2dProblem& problem, const Trajectory& mesh);

}  // namespace gaitopt
