#include "core/problems/musculoskeletal/half_cycle_guess.hpp"

namespace gaitopt {

OcpGuess half_cycle_guess(const MuscleDrivenLayout& p, const BilateralSymmetry& s,
                          const CoordinateGuess& coords) {
  const int N = static_cast<int>(coords.q.size());
  const int n_muscle = static_cast<int>(s.muscle_twin.size());
  const int n_dof = static_cast<int>(s.dof_twin.size());
  MuscleDrivenRows rows{coords.q, coords.qdot, coords.qddot, {}, {}, {}, {}, 0.1, 0.1};
  rows.set_muscles(n_muscle, 0.1, 0.01);
  OcpGuess g = p.guess_intervals(rows);
  const std::vector<double> first = p.guess_state(rows, 0);
  std::vector<double> last = first;
  for (int m = 0; m < n_muscle; ++m) {
    last[p.x_activation(m)] = first[p.x_activation(s.muscle_twin[m])];
    last[p.x_tendon_force(m)] = first[p.x_tendon_force(s.muscle_twin[m])];
  }
  for (int k = 0; k < n_dof; ++k) {
    const double sign = s.dof_sign.empty() ? 1.0 : s.dof_sign[k];
    last[p.x_q(k)] = sign * first[p.x_q(s.dof_twin[k])];
    last[p.x_qdot(k)] = sign * first[p.x_qdot(s.dof_twin[k])];
  }
  for (std::size_t j = 0; j < s.actuator_twin.size(); ++j) {
    last[p.x_actuator(static_cast<int>(j))] = first[p.x_actuator(s.actuator_twin[j])];
  }
  const int fwd = s.forward_dof;
  const double step = N > 1 ? coords.q[N - 1][fwd] - coords.q[N - 2][fwd] : 0.0;
  last[p.x_q(fwd)] = coords.q[N - 1][fwd] + step;
  g.states.push_back(last);
  return g;
}

}  // namespace gaitopt
