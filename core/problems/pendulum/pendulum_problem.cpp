#include "core/problems/pendulum/pendulum_problem.hpp"

#include <algorithm>

#include "core/common/error.hpp"

namespace gaitopt {

std::vector<PlanarLink> paper_pendulum_links(int dofs) {
  std::vector<PlanarLink> links;
  links.push_back({26.0, 0.55, 1.4, 0.853});  // "lower body"
  if (dofs >= 2) links.push_back({46.0, 0.365, 2.9, 0.6});  // "upper body"
  while (static_cast<int>(links.size()) < dofs) links.push_back({30.0, 0.5, 3.0, 1.0});
  return links;
}

PendulumProblem::PendulumProblem(PendulumOptions options)
    : options_(std::move(options)), n_(options_.dofs) {
  GAITOPT_ASSERT(static_cast<int>(options_.links.size()) == n_, "links for {} dofs", n_);
  GAITOPT_ASSERT(!options_.perturbation_time.empty() &&
                     options_.perturbation_time.size() == options_.perturbation_value.size(),
                 "perturbation table");
  const int nx = 2 * n_;
  description_.nx = nx;
  description_.nu = 2 * n_;
  description_.n_path = n_;
  description_.n_boundary = 2 * nx;
  description_.n_data = 1;
  description_.duration = options_.duration;
  description_.continuity_in_scaled_units = false;  // the paper's pendulum imposes it in physical units

  const double sq = options_.q_scale, sv = options_.qdot_scale;
  for (int j = 0; j < nx; ++j) {
    const bool is_angle = j % 2 == 0;
    double scale = is_angle ? sq : sv;
    // Quirk 1: the vector [s_q ×n, s_v ×n] is applied element-wise to the interleaved state.
    if (options_.scaling == PendulumScaling::kPaper) scale = j < n_ ? sq : sv;
    description_.x_scale.push_back(scale);
    // Bounds are stated in scaled units as [q_max/s_q, v_max/s_v] repeated, so the physical
    // bound is that times the scale actually applied (equal to q_max, v_max when intended).
    const double bound = (is_angle ? options_.q_max / sq : options_.qdot_max / sv) * scale;
    description_.x_bounds.lower.push_back(-bound);
    description_.x_bounds.upper.push_back(bound);
    const int i = j / 2 + 1;
    description_.state_names.push_back(is_angle ? "q" + std::to_string(i) : "qdot" + std::to_string(i));
    description_.state_units.push_back(is_angle ? "rad" : "rad/s");
  }
  for (int i = 0; i < n_; ++i) {
    description_.u_scale.push_back(options_.torque_scale);
    description_.u_bounds.lower.push_back(-options_.torque_max);
    description_.u_bounds.upper.push_back(options_.torque_max);
    description_.control_names.push_back("torque" + std::to_string(i + 1));
    description_.control_units.push_back("N*m");
  }
  for (int i = 0; i < n_; ++i) {
    description_.u_scale.push_back(options_.qddot_scale);
    description_.u_bounds.lower.push_back(-options_.qddot_max);
    description_.u_bounds.upper.push_back(options_.qddot_max);
    description_.control_names.push_back("qddot" + std::to_string(i + 1));
    description_.control_units.push_back("rad/s^2");
  }
  for (int i = 0; i < n_; ++i) description_.path_names.push_back("torque_balance joint " + std::to_string(i + 1));
  description_.path_bounds.lower.assign(n_, 0.0);
  description_.path_bounds.upper.assign(n_, 0.0);
  description_.boundary_bounds.lower.assign(description_.n_boundary, 0.0);
  description_.boundary_bounds.upper.assign(description_.n_boundary, 0.0);
}

double PendulumProblem::perturbation(double t) const {
  const auto& ts = options_.perturbation_time;
  const auto& ps = options_.perturbation_value;
  if (t <= ts.front()) return ps.front();
  if (t >= ts.back()) return ps.back();
  const auto it = std::upper_bound(ts.begin(), ts.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - ts.begin());
  const double w = (t - ts[i - 1]) / (ts[i] - ts[i - 1]);
  return (1.0 - w) * ps[i - 1] + w * ps[i];
}

}  // namespace gaitopt
