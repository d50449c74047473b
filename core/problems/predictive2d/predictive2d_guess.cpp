#include "core/problems/predictive2d/predictive2d_guess.hpp"

#include <cmath>

#include "core/common/error.hpp"
#include "core/problems/musculoskeletal/half_cycle_guess.hpp"

namespace gaitopt {
namespace {

CoordinateGuess zero_guess(int n_dof, int intervals) {
  CoordinateGuess g;
  g.q.assign(intervals, std::vector<double>(n_dof, 0.0));
  g.qdot = g.qddot = g.q;
  return g;
}

}  // namespace

CoordinateGuess quasi_random_guess(const Predictive2dProblem& problem, int intervals,
                                   double pelvis_height) {
  const MultibodyModel& model = problem.dynamics_model().model().model;
  const int n = problem.n_dof();
  CoordinateGuess g = zero_guess(n, intervals);
  const double distance = problem.options().duration_guess * problem.options().speed;
  const int fwd = problem.forward_dof();
  for (int r = 0; r < intervals; ++r) {
    g.q[r][fwd] = intervals > 1 ? distance * r / (intervals - 1) : 0.0;
    g.qdot[r][fwd] = problem.options().speed;
    for (int k = 0; k < n; ++k) {
      if (problem.options().role_of(model.coordinates[problem.dynamics_model().dofs()[k]].name) == "pelvis_ty") {
        g.q[r][k] = pelvis_height;
      }
    }
  }
  return g;
}

OcpGuess predictive2d_guess(const Predictive2dProblem& p, const CoordinateGuess& coords) {
  return half_cycle_guess(p, p.symmetry(), coords);
}

}  // namespace gaitopt
