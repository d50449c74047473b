#pragma once
// Example 1 of the seed paper: balance of an n-link inverted pendulum whose base of support
// is perturbed (docs/formulation.md §1). States are interleaved [q1, q̇1, q2, q̇2, …] (OpenSim
// order); controls are [joint torques (n), joint accelerations (n)]: the dynamics are implicit,
// q̈ is a control and the torque equals the inverse dynamics at the mesh points.

#include <string>
#include <vector>

#include "core/common/scratch.hpp"
#include "core/dynamics/planar_chain.hpp"
#include "core/ocp/ocp.hpp"

namespace gaitopt {

/// How scale factors are applied to the interleaved state (docs/formulation.md §1.5).
enum class PendulumScaling {
  kPaper,     ///< the paper's code: [s_q ×n, s_v ×n] applied to [q1, v1, q2, v2, …] (quirk 1)
  kIntended,  ///< s_q on every angle, s_v on every velocity
};

struct PendulumOptions {
  int dofs = 2;
  std::vector<PlanarLink> links;  ///< dim dofs
  double duration = 1.0;          ///< [s]
  PendulumScaling scaling = PendulumScaling::kPaper;
  // Bounds, physical units; under kPaper they become the paper's effective bounds.
  double q_max = 1.5707963267948966;  ///< [rad]
  double qdot_max = 20.0;             ///< [rad/s]
  double qddot_max = 500.0;           ///< [rad/s²]
  double torque_max = 1000.0;         ///< [N·m]
  // Scale factors, paper Table 1: s_q = 3, s_t = 0.2 s ⇒ s_v = 15, s_a = 75; s_T = 500.
  double q_scale = 3.0, qdot_scale = 15.0, qddot_scale = 75.0, torque_scale = 500.0;
  double acceleration_weight = 0.1;  ///< w in J = ∫ ‖T/s_T‖² + w‖q̈/s_a‖² dt
  /// The base perturbation p(t) (units of g, +x), tabulated; linear in between, held
  /// constant beyond the last sample.
  std::vector<double> perturbation_time, perturbation_value;
};

/// Link parameters of docs/formulation.md §1.1 (the paper's Pendulum_<n>dofs.cpp).
std::vector<PlanarLink> paper_pendulum_links(int dofs);

class PendulumProblem {
 public:
  static constexpr double kGravity = 9.81;  ///< [m/s²], along −y

  explicit PendulumProblem(PendulumOptions options);

  std::string name() const { return "pendulum" + std::to_string(n_); }
  const OcpDescription& description() const { return description_; }
  const PendulumOptions& options() const { return options_; }

  /// Joint torques from q, q̇, q̈ and the perturbation p (gravity plus −9.81·m·p along x on
  /// every link COM), docs/formulation.md §1.2.
  template <class S>
  void inverse_dynamics(const S* q, const S* qdot, const S* qddot, const S& p, S* tau) const {
    const S force_per_mass[2] = {S(-kGravity) * p, S(-kGravity)};
    planar_chain_inverse_dynamics(options_.links, q, qdot, qddot, force_per_mass, tau);
  }

  template <class S>
  void dynamics(const S* x, const S* u, const S*, const S*, S* xdot) const {
    for (int i = 0; i < n_; ++i) {
      xdot[2 * i] = x[2 * i + 1];
      xdot[2 * i + 1] = u[n_ + i];
    }
  }

  /// (T − τ(q, q̇, q̈, p)) / s_T = 0 at the mesh point starting each interval.
  template <class S>
  void path(const S* x, const S* u, const S*, const S* data, S* c) const {
    Scratch<S> scratch;
    S* q = scratch.take(n_);
    S* qdot = scratch.take(n_);
    S* tau = scratch.take(n_);
    for (int i = 0; i < n_; ++i) {
      q[i] = x[2 * i];
      qdot[i] = x[2 * i + 1];
    }
    inverse_dynamics(q, qdot, u + n_, data[0], tau);
    for (int i = 0; i < n_; ++i) c[i] = (u[i] - tau[i]) / options_.torque_scale;
  }

  template <class S>
  S lagrange(const S*, const S* u, const S*, const S*) const {
    S torque_term(0.0), acceleration_term(0.0);
    for (int i = 0; i < n_; ++i) {
      const S t = u[i] / options_.torque_scale;
      const S a = u[n_ + i] / options_.qddot_scale;
      torque_term += t * t;
      acceleration_term += a * a;
    }
    return torque_term + options_.acceleration_weight * acceleration_term;
  }

  /// Start and end upright at rest: X_0 = 0 and X_N = 0, in scaled units.
  template <class S>
  void boundary(const S* x0, const S* xN, const S*, const S&, S* c) const {
    for (int i = 0; i < description_.nx; ++i) {
      c[i] = x0[i] / description_.x_scale[i];
      c[description_.nx + i] = xN[i] / description_.x_scale[i];
    }
  }

  std::vector<double> interval_data(int, double t_k) const { return {perturbation(t_k)}; }

  /// p(t) interpolated from the table.
  double perturbation(double t) const;

 private:
  PendulumOptions options_;
  int n_;
  OcpDescription description_;
};

}  // namespace gaitopt
