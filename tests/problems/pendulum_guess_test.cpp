// Initial guesses: the spline recipe, the paper's table format and the quirky placement.

#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/common/numeric_table.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

TEST(PendulumGuess, RegeneratedSplinesAreCubicsWithinTheAmplitude) {
  const int n = 3, N = 25;
  const double amp = 20 * M_PI / 180;
  const JointTrajectories a = random_spline_trajectories(n, N, 1.0, 5, amp);
  const JointTrajectories b = random_spline_trajectories(n, N, 1.0, 5, amp);
  const JointTrajectories c = random_spline_trajectories(n, N, 1.0, 6, amp);
  ASSERT_EQ(a.q.size(), static_cast<std::size_t>(4 * N + 1));
  EXPECT_EQ(a.q, b.q) << "same seed, same guess";
  EXPECT_NE(a.q, c.q);
  // Knots at t = 0 and t = 1 (the first and last grid points) lie within ±amplitude.
  for (int i = 0; i < n; ++i) {
    EXPECT_LE(std::abs(a.q.front()[i]), amp);
    EXPECT_LE(std::abs(a.q.back()[i]), amp);
  }
  // q̇ and q̈ are the derivatives of q: compare with differences over a short grid step
  // (points 1 and 2 are τ1·h and τ2·h apart within interval 0).
  const double h = 1.0 / N;
  const double dt = (0.644948974278318 - 0.155051025721682) * h;
  for (int i = 0; i < n; ++i) {
    const double mid_rate = (a.q[2][i] - a.q[1][i]) / dt;
    EXPECT_NEAR(mid_rate, 0.5 * (a.qdot[1][i] + a.qdot[2][i]), 1e-3 * std::max(1.0, std::abs(mid_rate)));
    const double accel = (a.qdot[2][i] - a.qdot[1][i]) / dt;
    EXPECT_NEAR(accel, 0.5 * (a.qddot[1][i] + a.qddot[2][i]), 1e-6 * std::max(1.0, std::abs(accel)));
  }
}

TEST(PendulumGuess, PaperPlacementQuirk) {
  // Quirk 2: interleaved element j receives element j of [q1..qn, q̇1..q̇n].
  const PendulumProblem paper(testing::pendulum_options(2, PendulumScaling::kPaper));
  const PendulumProblem intended(testing::pendulum_options(2, PendulumScaling::kIntended));
  JointTrajectories t = zero_trajectories(2, 1);
  for (auto& row : t.q) row = {0.1, 0.2};
  for (auto& row : t.qdot) row = {0.3, 0.4};
  for (auto& row : t.qddot) row = {5, 6};
  const OcpGuess gp = pendulum_guess(paper, t), gi = pendulum_guess(intended, t);
  EXPECT_EQ(gp.states[0], (std::vector<double>{0.1, 0.2, 0.3, 0.4}));
  EXPECT_EQ(gi.states[0], (std::vector<double>{0.1, 0.3, 0.2, 0.4}));
  EXPECT_EQ(gp.controls[0], (std::vector<double>{0, 0, 5, 6}));
}

TEST(PendulumGuess, ReadsThePapersTable) {
  const std::string file = testing::shared_data() + "/pendulum/initial_guesses/Pendulum_2dofs_IG.csv";
  GAITOPT_REQUIRE_SHARED(file);
  const JointTrajectories zero = read_guess_table(file, 2, 25, 1);
  for (const auto& row : zero.q) EXPECT_EQ(row, (std::vector<double>{0, 0}));
  // Guess 2 holds the table's numbers at every grid point: the rows read back as plain numbers.
  const JointTrajectories g2 = read_guess_table(file, 2, 25, 2);
  ASSERT_EQ(g2.q.size(), 101u);
  int rows = 0;
  for (const std::vector<double>& v : read_numeric_table(file).rows) {
    ASSERT_EQ(v.size(), 8u);
    if (v[0] != 2) continue;
    const auto p = static_cast<std::size_t>(v[1]);
    EXPECT_EQ(g2.q[p], (std::vector<double>{v[2], v[3]})) << "point " << p;
    EXPECT_EQ(g2.qdot[p], (std::vector<double>{v[4], v[5]})) << "point " << p;
    EXPECT_EQ(g2.qddot[p], (std::vector<double>{v[6], v[7]})) << "point " << p;
    ++rows;
  }
  EXPECT_EQ(rows, 101);
  // Wrong mesh or size: clear errors.
  EXPECT_THROW(read_guess_table(file, 2, 50, 2), Error);
  EXPECT_THROW(read_guess_table(file, 3, 25, 2), Error);
}

}  // namespace
}  // namespace gaitopt
