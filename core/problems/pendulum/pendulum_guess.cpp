#include "core/problems/pendulum/pendulum_guess.hpp"

#include <array>
#include <random>

#include "core/common/error.hpp"
#include "core/common/numeric_table.hpp"
#include "core/ocp/radau.hpp"

namespace gaitopt {
namespace {

std::vector<double> grid_times(int intervals, double duration) {
  const RadauScheme& rs = radau3();
  std::vector<double> t;
  const double h = duration / intervals;
  for (int k = 0; k < intervals; ++k) {
    for (int r = 0; r < RadauScheme::kNodes; ++r) t.push_back((k + rs.tau[r]) * h);
  }
  t.push_back(duration);
  return t;
}

JointTrajectories sized(int points, int dofs) {
  JointTrajectories j;
  j.q.assign(points, std::vector<double>(dofs, 0.0));
  j.qdot = j.q;
  j.qddot = j.q;
  return j;
}

}  // namespace

JointTrajectories zero_trajectories(int dofs, int intervals) {
  return sized(4 * intervals + 1, dofs);
}

JointTrajectories random_spline_trajectories(int dofs, int intervals, double duration,
                                             std::uint32_t seed, double amplitude_rad) {
  const std::vector<double> t = grid_times(intervals, duration);
  JointTrajectories j = sized(static_cast<int>(t.size()), dofs);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> draw(-amplitude_rad, amplitude_rad);
  const std::array<double, 4> knots_t{0.0, duration / 3, 2 * duration / 3, duration};
  for (int dof = 0; dof < dofs; ++dof) {
    std::array<double, 4> y{};
    for (double& v : y) v = draw(rng);
    // Lagrange form of the interpolating cubic: value, first and second derivative.
    for (std::size_t p = 0; p < t.size(); ++p) {
      double value = 0, first = 0, second = 0;
      for (int m = 0; m < 4; ++m) {
        double denom = 1;
        std::array<double, 3> roots{};
        int r = 0;
        for (int o = 0; o < 4; ++o) {
          if (o == m) continue;
          denom *= knots_t[m] - knots_t[o];
          roots[r++] = knots_t[o];
        }
        const double a = t[p] - roots[0], b = t[p] - roots[1], c = t[p] - roots[2];
        value += y[m] * a * b * c / denom;
        first += y[m] * (a * b + a * c + b * c) / denom;
        second += y[m] * 2 * (a + b + c) / denom;
      }
      j.q[p][dof] = value;
      j.qdot[p][dof] = first;
      j.qddot[p][dof] = second;
    }
  }
  return j;
}

JointTrajectories read_guess_table(const std::string& path, int dofs, int intervals,
                                   int number) {
  const NumericTable table = read_numeric_table(path);
  const int points = 4 * intervals + 1;
  const std::size_t columns = 2 + 3 * static_cast<std::size_t>(dofs);
  if (table.rows.empty() || table.rows.front().size() != columns) {
    throw Error(fmt::format(
        "{0}: expected {1} columns (ig, point, q1..q{3}, qdot1..qdot{3}, qddot1..qddot{3}) for a "
        "{3}-DOF pendulum, found {2}",
        path, columns, table.rows.empty() ? 0 : table.rows.front().size(), dofs));
  }
  JointTrajectories j = sized(points, dofs);
  int found = 0;
  for (const auto& row : table.rows) {
    if (static_cast<int>(row[0]) != number) continue;
    const int p = static_cast<int>(row[1]);
    if (p < 0 || p >= points) {
      throw Error(fmt::format("{}: guess {} has grid point {}, but {} intervals give points "
                              "0..{} (is the file for another mesh?)",
                              path, number, p, intervals, points - 1));
    }
    for (int i = 0; i < dofs; ++i) {
      j.q[p][i] = row[2 + i];
      j.qdot[p][i] = row[2 + dofs + i];
      j.qddot[p][i] = row[2 + 2 * dofs + i];
    }
    ++found;
  }
  if (found != points) {
    throw Error(fmt::format("{}: guess {} has {} grid points, expected {} for {} intervals",
                            path, number, found, points, intervals));
  }
  return j;
}

OcpGuess pendulum_guess(const PendulumProblem& problem, const JointTrajectories& traj) {
  const int n = problem.options().dofs;
  const int points = static_cast<int>(traj.q.size());
  const int intervals = (points - 1) / 4;
  OcpGuess g;
  for (int p = 0; p < points; ++p) {
    std::vector<double> x(2 * n);
    if (problem.options().scaling == PendulumScaling::kPaper) {
      for (int j = 0; j < 2 * n; ++j) x[j] = j < n ? traj.q[p][j] : traj.qdot[p][j - n];
    } else {
      for (int i = 0; i < n; ++i) {
        x[2 * i] = traj.q[p][i];
        x[2 * i + 1] = traj.qdot[p][i];
      }
    }
    g.states.push_back(std::move(x));
  }
  for (int k = 0; k < intervals; ++k) {
    std::vector<double> u(2 * n, 0.0);
    for (int i = 0; i < n; ++i) u[n + i] = traj.qddot[4 * k][i];
    g.controls.push_back(std::move(u));
  }
  return g;
}

}  // namespace gaitopt
