#include "core/problems/predictive2d/gait_cycle.hpp"

#include <cmath>

#include "core/common/error.hpp"

namespace gaitopt {
namespace {

bool is_right(const std::string& body) { return body.size() > 2 && body.ends_with("_r"); }

/// Row r of `from` appended to `to`, optionally with the sides swapped and shifted forward.
void append_row(const Predictive2dProblem& p, const GaitSamples& from, std::size_t r, bool swap,
                double forward_shift, double time_shift, GaitSamples& to) {
  auto dofs = [&](const std::vector<double>& v) {
    if (!swap) return v;
    std::vector<double> out(v.size());
    for (std::size_t k = 0; k < v.size(); ++k) out[k] = v[p.mirror_dof(static_cast<int>(k))];
    return out;
  };
  auto muscles = [&](const std::vector<double>& v) {
    if (!swap) return v;
    std::vector<double> out(v.size());
    for (std::size_t m = 0; m < v.size(); ++m) out[m] = v[p.mirror_muscle(static_cast<int>(m))];
    return out;
  };
  to.time.push_back(from.time[r] + time_shift);
  std::vector<double> q = dofs(from.q[r]);
  q[p.forward_dof()] += forward_shift;
  to.q.push_back(std::move(q));
  to.qdot.push_back(dofs(from.qdot[r]));
  to.qddot.push_back(dofs(from.qddot[r]));
  to.torque.push_back(dofs(from.torque[r]));
  const auto& g = from.grf[r];
  to.grf.push_back(swap ? std::array<double, 4>{g[2], g[3], g[0], g[1]} : g);
  auto pair = [&](const std::array<double, 2>& v, double shift) {
    return swap ? std::array<double, 2>{v[1] + shift, v[0] + shift}
                : std::array<double, 2>{v[0] + shift, v[1] + shift};
  };
  to.cop.push_back(pair(from.cop[r], forward_shift));
  to.free_moment.push_back(pair(from.free_moment[r], 0.0));
  to.activation.push_back(muscles(from.activation[r]));
  to.excitation.push_back(muscles(from.excitation[r]));
  to.tendon_force.push_back(muscles(from.tendon_force[r]));
  to.actuator_activation.push_back(from.actuator_activation[r]);
  to.actuator_excitation.push_back(from.actuator_excitation[r]);
  if (!from.metabolic_rate.empty()) to.metabolic_rate.push_back(from.metabolic_rate[r]);
}

/// FORMULATION §4.1: the last index with Fy below the threshold, plus one; when that is past
/// the end, the first crossing from below. −1 when the foot never leaves or never touches.
int heel_strike(const GaitSamples& s, int column) {
  const int n = static_cast<int>(s.size());
  int last_below = -1;
  for (int k = 0; k < n; ++k) {
    if (s.grf[k][column] < kContactThreshold) last_below = k;
  }
  if (last_below < 0) return -1;
  if (last_below + 1 < n) return last_below + 1;
  for (int k = 1; k < n; ++k) {
    if (s.grf[k][column] >= kContactThreshold && s.grf[k - 1][column] < kContactThreshold) return k;
  }
  return -1;
}

}  // namespace

GaitSamples evaluate_mesh_points(const Predictive2dProblem& p, const Trajectory& mesh) {
  const MusculoskeletalDynamics& dyn = p.dynamics_model();
  const ModelFile& model = dyn.model();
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
    std::array<double, 4> grf{};
    std::array<double, 2> cop{}, moment{};
    for (int side = 0; side < 2; ++side) {
      double fx = 0, fy = 0, weighted_x = 0;
      for (std::size_t c = 0; c < model.contacts.size(); ++c) {
        if (is_right(model.model.bodies[model.contacts[c].body].name) != (side == 0)) continue;
        const ContactForce<double>& f = details.contacts[c];
        fx += f.force_G[0];
        fy += f.force_G[1];
        weighted_x += f.force_G[1] * f.point_G[0];
      }
      grf[2 * side] = fx;
      grf[2 * side + 1] = fy;
      cop[side] = fy > 1e-6 ? weighted_x / fy : 0.0;
      // z moment of the side's forces about its centre of pressure on the ground (y = 0).
      double mz = 0;
      for (std::size_t c = 0; c < model.contacts.size(); ++c) {
        if (is_right(model.model.bodies[model.contacts[c].body].name) != (side == 0)) continue;
        const ContactForce<double>& f = details.contacts[c];
        mz += (f.point_G[0] - cop[side]) * f.force_G[1] - f.point_G[1] * f.force_G[0];
      }
      moment[side] = mz;
    }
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
    s.grf.push_back(grf);
    s.cop.push_back(cop);
    s.free_moment.push_back(moment);
    s.activation.push_back(a);
    s.excitation.push_back(e);
    s.tendon_force.push_back(ft);
    s.actuator_activation.push_back(aa);
    s.actuator_excitation.push_back(ae);
  }
  return s;
}

GaitCycle reconstruct_gait_cycle(const Predictive2dProblem& p, const GaitSamples& half,
                                 double distance, double duration) {
  GaitCycle c;
  const int N = static_cast<int>(half.size());
  GAITOPT_ASSERT(N >= 2, "gait cycle from {} samples", N);
  int ic = heel_strike(half, 1);
  if (ic < 0) {
    ic = heel_strike(half, 3);
    c.from_left = ic >= 0;
  }
  c.heel_strike_found = ic >= 0;
  if (ic < 0) ic = 0;
  c.heel_strike_index = ic;
  GaitSamples& s = c.samples;
  for (int r = ic; r < N; ++r) append_row(p, half, r, false, 0.0, 0.0, s);
  for (int r = 0; r < N; ++r) append_row(p, half, r, true, distance, duration, s);
  for (int r = 0; r < ic; ++r) append_row(p, half, r, false, 2 * distance, 2 * duration, s);
  if (c.from_left) {
    GaitSamples swapped;
    for (std::size_t r = 0; r < s.size(); ++r) append_row(p, s, r, true, 0.0, 0.0, swapped);
    s = std::move(swapped);
  }
  const double x0 = s.q[0][p.forward_dof()], t0 = s.time[0];
  for (std::size_t r = 0; r < s.size(); ++r) {
    s.q[r][p.forward_dof()] -= x0;
    s.cop[r][0] -= x0;
    s.cop[r][1] -= x0;
    s.time[r] -= t0;
    c.percent.push_back(100.0 * r / s.size());
  }
  for (const Body& b : p.dynamics_model().model().model.bodies) c.body_mass += b.mass;
  c.stride_length = 2 * distance;
  c.stride_time = 2 * duration;
  c.speed = distance / duration;
  c.cadence = 60.0 / duration;  // two steps per stride
  int stance = 0;
  for (const auto& g : s.grf) stance += g[1] > kContactThreshold;
  c.stance_fraction = static_cast<double>(stance) / s.size();
  if (!half.metabolic_rate.empty()) {
    double energy = 0;
    for (double rate : half.metabolic_rate) energy += rate * duration / N;
    c.cost_of_transport = energy / (c.body_mass * distance);
  }
  return c;
}

}  // namespace gaitopt
