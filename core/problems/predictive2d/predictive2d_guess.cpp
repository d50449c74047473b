#include "core/problems/predictive2d/predictive2d_guess.hpp"

#include <cmath>

#include "core/common/error.hpp"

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
  const int N = static_cast<int>(coords.q.size());
  MuscleDrivenRows rows{coords.q, coords.qdot, coords.qddot, {}, {}, {}, {}, 0.1, 0.1};
  rows.set_muscles(p.n_muscle(), 0.1, 0.01);
  OcpGuess g = p.guess_intervals(rows);
  // Final mesh state: the first row with the sides swapped, one step further forward.
  const std::vector<double> first = p.guess_state(rows, 0);
  std::vector<double> last = first;
  for (int m = 0; m < p.n_muscle(); ++m) {
    last[p.x_activation(m)] = first[p.x_activation(p.mirror_muscle(m))];
    last[p.x_tendon_force(m)] = first[p.x_tendon_force(p.mirror_muscle(m))];
  }
  for (int k = 0; k < p.n_dof(); ++k) {
    last[p.x_q(k)] = first[p.x_q(p.mirror_dof(k))];
    last[p.x_qdot(k)] = first[p.x_qdot(p.mirror_dof(k))];
  }
  const int fwd = p.forward_dof();
  const double step = N > 1 ? coords.q[N - 1][fwd] - coords.q[N - 2][fwd] : 0.0;
  last[p.x_q(fwd)] = coords.q[N - 1][fwd] + step;
  g.states.push_back(last);
  return g;
}

}  // namespace gaitopt
