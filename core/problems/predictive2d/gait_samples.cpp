#include "core/problems/predictive2d/gait_samples.hpp"

#include "core/common/error.hpp"

namespace gaitopt {

GaitSamples evaluate_mesh_points(const Predictive2dProblem& p, const Trajectory& mesh) {
  const MusculoskeletalDynamics& dyn = p.dynamics_model();
  const int N = static_cast<int>(mesh.time.size()) - 1;
  const int nd = p.n_dof(), nm = p.n_muscle();
  const bool metabolic = !p.options().metabolics.empty();
  GaitSamples s;
  for (int k = 0; k < N; ++k) {
    const std::vector<double>& x = mesh.states[k];
    const std::vector<double>& u = mesh.controls[k];
    std::vector<double> q(nd), qd(nd), qdd(nd), residual(nd), hill(nm);
    for (int i = 0; i < nd; ++i) {
      q[i] = x[p.x_q(i)];
      qd[i] = x[p.x_qdot(i)];
      qdd[i] = u[p.u_qddot(i)];
    }
    MusculoskeletalDetails<double> details;
    dyn.evaluate(q.data(), qd.data(), qdd.data(), &x[p.x_activation(0)], &x[p.x_tendon_force(0)],
                 &u[p.u_tendon_force_rate(0)], residual.data(), hill.data(), &details);
    std::vector<double> torque(nd);
    for (int i = 0; i < nd; ++i) torque[i] = residual[i] + details.muscle_torques[i];
    std::vector<FootLoad> loads = foot_loads(p.feet(), details.contacts);
    std::vector<double> a(nm), e(nm), ft(nm);
    for (int m = 0; m < nm; ++m) {
      a[m] = x[p.x_activation(m)];
      e[m] = p.options().muscle_variables.activation.excitation(a[m], u[p.u_activation_rate(m)]);
      ft[m] = details.hill[m].tendon_force;
    }
    std::vector<double> aa, ae;
    for (int j = 0; j < p.n_actuator(); ++j) {
      aa.push_back(x[p.x_actuator(j)]);
      ae.push_back(u[p.u_excitation(j)]);
    }
    if (metabolic) {
      std::vector<MetabolicRate<double>> rates(nm);
      p.metabolic_rates(x.data(), u.data(), rates.data());
      double total = 0;
      for (const auto& r : rates) total += r.total;
      s.metabolic_rate.push_back(total);
    }
    s.time.push_back(mesh.time[k]);
    s.q.push_back(q);
    s.qdot.push_back(qd);
    s.qddot.push_back(qdd);
    s.torque.push_back(torque);
    s.feet.push_back(std::move(loads));
    s.activation.push_back(a);
    s.excitation.push_back(e);
    s.tendon_force.push_back(ft);
    s.actuator_activation.push_back(aa);
    s.actuator_excitation.push_back(ae);
  }
  return s;
}

}  // namespace gaitopt
