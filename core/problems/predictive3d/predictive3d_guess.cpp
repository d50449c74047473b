#include "core/problems/predictive3d/predictive3d_guess.hpp"

namespace gaitopt {

OcpGuess predictive3d_guess(const Predictive3dProblem& p, const CoordinateGuess& coords) {
  const int N = static_cast<int>(coords.q.size());
  MuscleDrivenRows rows{coords.q, coords.qdot, coords.qddot, {}, {}, {}, {}, 0.1, 0.1};
  rows.set_muscles(p.n_muscle(), 0.1, 0.01);
  OcpGuess g = p.guess_intervals(rows);
  const std::vector<double> first = p.guess_state(rows, 0);
  std::vector<double> last = first;
  for (int m = 0; m < p.n_muscle(); ++m) {
    last[p.x_activation(m)] = first[p.x_activation(p.mirror_muscle(m))];
    last[p.x_tendon_force(m)] = first[p.x_tendon_force(p.mirror_muscle(m))];
  }
  for (int k = 0; k < p.n_dof(); ++k) {
    last[p.x_q(k)] = p.mirror_sign(k) * first[p.x_q(p.mirror_dof(k))];
    last[p.x_qdot(k)] = p.mirror_sign(k) * first[p.x_qdot(p.mirror_dof(k))];
  }
  for (int j = 0; j < p.n_actuator(); ++j) last[p.x_actuator(j)] = first[p.x_actuator(p.mirror_actuator(j))];
  const int fwd = p.forward_dof();
  const double step = N > 1 ? coords.q[N - 1][fwd] - coords.q[N - 2][fwd] : 0.0;
  last[p.x_q(fwd)] = coords.q[N - 1][fwd] + step;
  g.states.push_back(last);
  return g;
}

}  // namespace gaitopt
