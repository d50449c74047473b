// The generic transcription on a problem with a closed-form optimum that exercises what the
// pendulum does not: a free final time, a static parameter and an active inequality path
// constraint.
//
// Minimum-time transfer of a double integrator ẍ = g·u, |u| ≤ 1, gain g ∈ [0.5, 1] (a static
// parameter), from rest at 0 to rest at 1 with speed ≤ 0.5 (a path inequality). The optimum
// is g = 1 and bang–cruise–bang: accelerate 0.5 s, cruise 1.5 s, brake 0.5 s, T* = 2.5 s.
// The switches fall at 0.2·T and 0.8·T, on the mesh for N = 10; with piecewise-constant
// controls the speed is piecewise linear, so bounding it at mesh points bounds it everywhere
// and the discrete optimum equals the continuous one.

#include <gtest/gtest.h>

#include "core/ocp/radau_transcription.hpp"
#include "core/solve/fd_backend.hpp"
#include "core/solve/ipopt_solver.hpp"
#include "core/solve/nlp_evaluator.hpp"

namespace gaitopt {
namespace {

class MinimumTimeTransfer {
 public:
  MinimumTimeTransfer() {
    d_.nx = 2;
    d_.nu = 1;
    d_.n_path = 1;
    d_.n_boundary = 4;
    d_.n_parameters = 1;
    d_.duration = 4.0;  // the guess
    d_.free_final_time = true;
    d_.final_time_lower = 0.5;
    d_.final_time_upper = 10.0;
    d_.final_time_scale = 2.0;
    d_.x_scale = {1.0, 0.5};
    d_.u_scale = {1.0};
    d_.p_scale = {1.0};
    d_.x_bounds = {{-5, -5}, {5, 5}};
    d_.u_bounds = {{-1}, {1}};
    d_.p_bounds = {{0.5}, {1.0}};
    d_.path_bounds = {{-1e20}, {0.5}};
    d_.boundary_bounds = {{0, 0, 1, 0}, {0, 0, 1, 0}};
    d_.state_names = {"x", "v"};
    d_.state_units = {"m", "m/s"};
    d_.control_names = {"u"};
    d_.control_units = {"m/s^2"};
  }
  std::string name() const { return "transfer"; }
  const OcpDescription& description() const { return d_; }

  template <class S>
  void dynamics(const S* x, const S* u, const S* p, const S*, S* xdot) const {
    xdot[0] = x[1];
    xdot[1] = p[0] * u[0];
  }
  template <class S>
  void path(const S* x, const S*, const S*, const S*, S* c) const {
    c[0] = x[1];
  }
  template <class S>
  S lagrange(const S*, const S*, const S*, const S*) const {
    return S(1.0);  // ∫ 1 dt = T
  }
  template <class S>
  void boundary(const S* x0, const S* xN, const S*, const S&, S* c) const {
    c[0] = x0[0];
    c[1] = x0[1];
    c[2] = xN[0];
    c[3] = xN[1];
  }
  std::vector<double> interval_data(int, double) const { return {}; }

 protected:
  OcpDescription d_;
};

/// The same transfer with the dynamics imposed implicitly at the collocation points, as the
/// 3D predictive problem does (docs/formulation.md §6.1): the acceleration w is a per-point
/// ("slack") control, ẍ = w, and each collocation point constrains w − g·u = 0, with u still
/// constant over the interval. The optimum is the same.
class ImplicitTransfer : public MinimumTimeTransfer {
 public:
  ImplicitTransfer() {
    d_.nu = 2;
    d_.nu_point = 1;
    d_.n_point_path = 1;
    d_.u_scale = {1.0, 2.0};
    d_.u_bounds = {{-1, -5}, {1, 5}};
    d_.point_path_bounds = {{0}, {0}};
    d_.control_names = {"u", "w"};
    d_.control_units = {"m/s^2", "m/s^2"};
  }
  template <class S>
  void dynamics(const S* x, const S* u, const S*, const S*, S* xdot) const {
    xdot[0] = x[1];
    xdot[1] = u[1];
  }
  template <class S>
  S point_path_and_lagrange(const S*, const S* u, const S* p, const S*, S* c) const {
    c[0] = u[1] - p[0] * u[0];
    return S(1.0);
  }
};

/// A straight-line start: x from 0 to 1 at speed 0.25 on the 4N + 1 points, controls 0, g = 0.75.
OcpGuess straight_guess(int N, int controls) {
  OcpGuess guess;
  for (int p = 0; p <= 4 * N; ++p) guess.states.push_back({static_cast<double>(p) / (4 * N), 0.25});
  guess.controls.assign(N, std::vector<double>(controls, 0.0));
  guess.parameters = {0.75};
  return guess;
}

/// IPOPT with finite differences to tol 1e-9.
SolveResult solve_tightly(const Nlp& nlp) {
  FiniteDifferenceBackend backend;
  NlpEvaluator evaluator(nlp, backend);
  SolverOptions options;
  options.tol = 1e-9;
  return solve_with_ipopt(evaluator, options, "", {});
}

TEST(FreeFinalTime, MinimumTimeTransferReachesTheClosedForm) {
  const int N = 10;
  const MinimumTimeTransfer problem;
  const OcpGuess guess = straight_guess(N, 1);
  const Nlp nlp = transcribe_radau(problem, N, guess);
  EXPECT_EQ(nlp.n_variables(), 2 + N * (1 + 8) + 1 + 1);
  EXPECT_EQ(nlp.n_inequality_constraints(), N);
  EXPECT_EQ(nlp.n_equality_constraints(), 4 + N * 8);

  const SolveResult r = solve_tightly(nlp);
  ASSERT_TRUE(r.success) << r.status;
  EXPECT_NEAR(r.objective, 2.5, 1e-6);

  const Trajectory t = extract_radau_trajectory(problem.description(), N, r.x);
  EXPECT_NEAR(t.final_time, 2.5, 1e-6);
  ASSERT_EQ(t.parameters.size(), 1u);
  EXPECT_NEAR(t.parameters[0], 1.0, 1e-6);
  EXPECT_NEAR(t.time.back(), 2.5, 1e-6);
  // Bang–cruise–bang: u = +1 on the first two intervals, 0 while cruising, −1 on the last two.
  for (int k = 0; k < N; ++k) {
    const double expected = k < 2 ? 1.0 : (k >= N - 2 ? -1.0 : 0.0);
    EXPECT_NEAR(t.controls[1 + 3 * k][0], expected, 1e-4) << "interval " << k;
  }
  double top_speed = 0;
  for (const auto& s : t.states) top_speed = std::max(top_speed, s[1]);
  EXPECT_NEAR(top_speed, 0.5, 1e-6);
}

TEST(FreeFinalTime, PerPointControlsWithCollocationPointConstraintsReachTheSameOptimum) {
  const int N = 10;
  const ImplicitTransfer problem;
  OcpGuess guess = straight_guess(N, 2);
  for (int r = 0; r < 3 * N; ++r) guess.point_controls.push_back({0.01 * r});
  const Nlp nlp = transcribe_radau(problem, N, guess);
  // Per interval: u, three w, three collocation states and the next mesh state.
  EXPECT_EQ(nlp.n_variables(), 2 + N * (1 + 3 + 8) + 1 + 1);
  EXPECT_EQ(nlp.n_inequality_constraints(), N);
  EXPECT_EQ(nlp.n_equality_constraints(), 4 + N * (8 + 3));
  // The guess's per-point controls land at their collocation points (scaled by 2).
  const RadauLayout layout(problem.description(), N);
  EXPECT_DOUBLE_EQ(nlp.x_start()[layout.point_control(4, 3)], 0.01 * 14 / 2.0);

  const SolveResult r = solve_tightly(nlp);
  ASSERT_TRUE(r.success) << r.status;
  EXPECT_NEAR(r.objective, 2.5, 1e-6);

  const Trajectory t = extract_radau_trajectory(problem.description(), N, r.x);
  EXPECT_NEAR(t.final_time, 2.5, 1e-6);
  for (int k = 0; k < N; ++k) {
    const double expected = k < 2 ? 1.0 : (k >= N - 2 ? -1.0 : 0.0);
    for (int j = 1; j <= 3; ++j) {
      EXPECT_NEAR(t.controls[3 * k + j][0], expected, 1e-4) << "interval " << k;
      EXPECT_NEAR(t.controls[3 * k + j][1], expected, 1e-4) << "interval " << k << " point " << j;
    }
  }
}

}  // namespace
}  // namespace gaitopt
