#include "core/problems/musculoskeletal/gait_cycle.hpp"

#include <cmath>

#include "core/common/error.hpp"

namespace gaitopt {
namespace {

std::vector<double> permuted(const std::vector<double>& v, const std::vector<int>& twin,
                             const std::vector<double>* sign = nullptr) {
  if (twin.empty()) return v;
  std::vector<double> out(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) {
    out[k] = v[twin[k]];
    if (sign != nullptr && !sign->empty()) out[k] *= (*sign)[k];
  }
  return out;
}

/// Row r of `from` appended to `to`, optionally mirrored and shifted forward.
void append_row(const BilateralSymmetry& sym, const GaitSamples& from, std::size_t r, bool mirror,
                double forward_shift, double time_shift, GaitSamples& to) {
  const std::vector<int> none;
  const std::vector<int>& dofs = mirror ? sym.dof_twin : none;
  const std::vector<int>& muscles = mirror ? sym.muscle_twin : none;
  to.time.push_back(from.time[r] + time_shift);
  std::vector<double> q = permuted(from.q[r], dofs, &sym.dof_sign);
  q[sym.forward_dof] += forward_shift;
  to.q.push_back(std::move(q));
  to.qdot.push_back(permuted(from.qdot[r], dofs, &sym.dof_sign));
  to.qddot.push_back(permuted(from.qddot[r], dofs, &sym.dof_sign));
  to.torque.push_back(permuted(from.torque[r], dofs, &sym.dof_sign));
  std::vector<FootLoad> feet(from.feet[r].size());
  for (std::size_t f = 0; f < feet.size(); ++f) {
    FootLoad l = from.feet[r][mirror ? sym.foot_twin[f] : f];
    if (mirror && sym.sagittal_mirror) l = mirrored_sagittally(l);
    l.cop.x += forward_shift;  // the load moves with the body: same force and free torque
    feet[f] = l;
  }
  to.feet.push_back(std::move(feet));
  to.activation.push_back(permuted(from.activation[r], muscles));
  to.excitation.push_back(permuted(from.excitation[r], muscles));
  to.tendon_force.push_back(permuted(from.tendon_force[r], muscles));
  const std::vector<int>& actuators = mirror ? sym.actuator_twin : none;
  to.actuator_activation.push_back(permuted(from.actuator_activation[r], actuators));
  to.actuator_excitation.push_back(permuted(from.actuator_excitation[r], actuators));
  if (!from.metabolic_rate.empty()) to.metabolic_rate.push_back(from.metabolic_rate[r]);
}

}  // namespace

std::string side_twin(const std::string& name) {
  if (name.size() >= 2 && name.ends_with("_l")) return name.substr(0, name.size() - 2) + "_r";
  if (name.size() >= 2 && name.ends_with("_r")) return name.substr(0, name.size() - 2) + "_l";
  return name;
}

std::vector<int> twin_indices(const std::vector<std::string>& names, const std::string& what,
                              const std::string& problem) {
  std::vector<int> twin(names.size(), -1);
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string wanted = side_twin(names[i]);
    for (std::size_t j = 0; j < names.size(); ++j) {
      if (names[j] == wanted) twin[i] = static_cast<int>(j);
    }
    if (twin[i] < 0) {
      throw Error(fmt::format("{}: {} '{}' has no twin '{}' on the other side (the half-cycle "
                              "periodicity swaps left and right)",
                              problem, what, names[i], wanted));
    }
  }
  return twin;
}

int heel_strike(const GaitSamples& s, int foot) {
  const int n = static_cast<int>(s.size());
  auto vertical = [&](int k) { return s.feet[k][foot].force.y; };
  int last_below = -1;
  for (int k = 0; k < n; ++k) {
    if (vertical(k) < kContactThreshold) last_below = k;
  }
  if (last_below < 0) return -1;
  if (last_below + 1 < n) return last_below + 1;
  for (int k = 1; k < n; ++k) {
    if (vertical(k) >= kContactThreshold && vertical(k - 1) < kContactThreshold) return k;
  }
  return -1;
}

GaitCycle reconstruct_gait_cycle(const BilateralSymmetry& sym, const GaitSamples& half,
                                 double distance, double duration, double body_mass) {
  GaitCycle c;
  const int N = static_cast<int>(half.size());
  GAITOPT_ASSERT(N >= 2, "gait cycle from {} samples", N);
  const int right = 0, left = 1;
  int ic = heel_strike(half, right);
  if (ic < 0 && half.feet[0].size() > 1) {
    ic = heel_strike(half, left);
    c.from_left = ic >= 0;
  }
  c.heel_strike_found = ic >= 0;
  if (ic < 0) ic = 0;
  c.heel_strike_index = ic;
  GaitSamples& s = c.samples;
  for (int r = ic; r < N; ++r) append_row(sym, half, r, false, 0.0, 0.0, s);
  for (int r = 0; r < N; ++r) append_row(sym, half, r, true, distance, duration, s);
  for (int r = 0; r < ic; ++r) append_row(sym, half, r, false, 2 * distance, 2 * duration, s);
  if (c.from_left) {
    GaitSamples swapped;
    for (std::size_t r = 0; r < s.size(); ++r) append_row(sym, s, r, true, 0.0, 0.0, swapped);
    s = std::move(swapped);
  }
  const double x0 = s.q[0][sym.forward_dof], t0 = s.time[0];
  for (std::size_t r = 0; r < s.size(); ++r) {
    s.q[r][sym.forward_dof] -= x0;
    for (FootLoad& l : s.feet[r]) l.cop.x -= x0;
    s.time[r] -= t0;
    c.percent.push_back(100.0 * r / s.size());
  }
  c.body_mass = body_mass;
  c.stride_length = 2 * distance;
  c.stride_time = 2 * duration;
  c.speed = distance / duration;
  c.cadence = 60.0 / duration;  // two steps per stride
  int stance = 0;
  for (const auto& feet : s.feet) stance += feet[right].force.y > kContactThreshold;
  c.stance_fraction = static_cast<double>(stance) / s.size();
  if (!half.metabolic_rate.empty()) {
    double energy = 0;
    for (double rate : half.metabolic_rate) energy += rate * duration / N;
    c.cost_of_transport = energy / (c.body_mass * distance);
  }
  return c;
}

double periodic_at(const std::vector<double>& y, double percent) {
  const int n = static_cast<int>(y.size());
  const double pos = percent / 100.0 * n;
  const int i = static_cast<int>(std::floor(pos));
  const double w = pos - i;
  return (1 - w) * y[((i % n) + n) % n] + w * y[(((i + 1) % n) + n) % n];
}

}  // namespace gaitopt
