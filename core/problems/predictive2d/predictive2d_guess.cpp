#include "core/problems/predictive2d/predictive2d_guess.hpp"

#include <cmath>

#include "core/common/error.hpp"
#include "core/common/signal.hpp"

namespace gaitopt {
namespace {

CoordinateGuess zero_guess(int n_dof, int intervals) {
  CoordinateGuess g;
  g.q.assign(intervals, std::vector<double>(n_dof, 0.0));
  g.qdot = g.qddot = g.q;
  return g;
}

double linear_at(const std::vector<double>& t, const std::vector<double>& y, double at) {
  if (at <= t.front()) return y.front();
  if (at >= t.back()) return y.back();
  const std::size_t i = std::upper_bound(t.begin(), t.end(), at) - t.begin();
  const double w = (at - t[i - 1]) / (t[i] - t[i - 1]);
  return (1 - w) * y[i - 1] + w * y[i];
}

}  // namespace

CoordinateGuess quasi_random_guess(const Predictive2dProblem& problem, int intervals,
                                   double pelvis_height) {
  const MultibodyModel& model = problem.dynamics_model().model().model;
  const int n = problem.n_dof();
  CoordinateGuess g = zero_guess(n, intervals);
  const double distance = problem.options().duration_guess * problem.options().speed;
  const int fwd = problem.forward_dof();
  for (int r = 0; r < intervals; ++r) {
    g.q[r][fwd] = intervals > 1 ? distance * r / (intervals - 1) : 0.0;
    g.qdot[r][fwd] = problem.options().speed;
    for (int k = 0; k < n; ++k) {
      if (problem.options().role_of(model.coordinates[problem.dynamics_model().dofs()[k]].name) == "pelvis_ty") {
        g.q[r][k] = pelvis_height;
      }
    }
  }
  return g;
}

CoordinateGuess motion_guess(const Predictive2dProblem& problem, const MotionTable& motion,
                             int intervals, const MotionGuessOptions& options,
                             std::vector<std::string>& notes) {
  const MultibodyModel& model = problem.dynamics_model().model().model;
  const int n = problem.n_dof();
  const int time_col = motion.column("time");
  if (time_col < 0) throw Error(fmt::format("{}: no 'time' column", motion.file));
  if (motion.rows.size() < 7) {
    throw Error(fmt::format("{}: {} rows; a guess needs at least 7 samples", motion.file,
                            motion.rows.size()));
  }
  std::vector<double> time;
  for (const auto& row : motion.rows) time.push_back(row[time_col]);
  const double span = time.back() - time.front();
  const double rate = (motion.rows.size() - 1) / span;
  const bool degrees = motion.degrees_declared ? motion.in_degrees : options.degrees_if_undeclared;
  if (!motion.degrees_declared) {
    notes.push_back(fmt::format("{} does not declare inDegrees; rotations read as {}",
                                motion.file, degrees ? "degrees" : "radians"));
  }
  const Biquad filter = butterworth2_lowpass(options.cutoff_hz, rate);
  CoordinateGuess g = zero_guess(n, intervals);
  std::vector<std::string> rotational_columns;
  for (int k = 0; k < n; ++k) {
    const Coordinate& c = model.coordinates[problem.dynamics_model().dofs()[k]];
    const auto alias = options.columns.find(c.name);
    const std::string column = alias != options.columns.end() ? alias->second : c.name;
    int col = motion.column(column);
    if (col < 0) col = motion.column(c.name);
    if (col < 0) {
      throw Error(fmt::format("{}: no column for coordinate '{}' (looked for '{}'); columns: {}",
                              motion.file, c.name, column, fmt::join(motion.columns, ", ")));
    }
    if (c.rotational) rotational_columns.push_back(motion.columns[col]);
    std::vector<double> y;
    const double unit = c.rotational && degrees ? M_PI / 180 : 1.0;
    for (const auto& row : motion.rows) y.push_back(row[col] * unit);
    const NotAKnotSpline spline(time, filtfilt(filter, y));
    // Samples of the splined data, then linear interpolation at the mesh rows.
    std::vector<double> q, qd, qdd;
    for (double t : time) {
      q.push_back(spline.value(t));
      qd.push_back(spline.derivative(t));
      qdd.push_back(spline.second_derivative(t));
    }
    for (int r = 0; r < intervals; ++r) {
      const double at = time.front() + (intervals > 1 ? span * r / (intervals - 1) : 0.0);
      g.q[r][k] = linear_at(time, q, at);
      g.qdot[r][k] = linear_at(time, qd, at);
      g.qddot[r][k] = linear_at(time, qdd, at);
    }
  }
  if (degrees) warn_if_radians_read_as_degrees(motion, rotational_columns, &notes);
  const int fwd = problem.forward_dof();
  const double start = g.q[0][fwd];
  for (auto& row : g.q) row[fwd] -= start;
  notes.push_back(fmt::format("initial guess from {} ({} samples at {:.1f} Hz, Butterworth 2nd "
                              "order {} Hz forward–backward, not-a-knot spline)",
                              motion.file, motion.rows.size(), rate, options.cutoff_hz));
  return g;
}

OcpGuess predictive2d_guess(const Predictive2dProblem& p, const CoordinateGuess& coords) {
  const int N = static_cast<int>(coords.q.size());
  MuscleDrivenRows rows{coords.q, coords.qdot, coords.qddot, {}, {}, {}, {}, 0.1, 0.1};
  rows.set_muscles(p.n_muscle(), 0.1, 0.01);
  OcpGuess g = p.guess_intervals(rows);
  // Final mesh state: the first row with the sides swapped, one step further forward.
  const std::vector<double> first = p.guess_state(rows, 0);
  std::vector<double> last = first;
  for (int m = 0; m < p.n_muscle(); ++m) {
    last[p.x_activation(m)] = first[p.x_activation(p.mirror_muscle(m))];
    last[p.x_tendon_force(m)] = first[p.x_tendon_force(p.mirror_muscle(m))];
  }
  for (int k = 0; k < p.n_dof(); ++k) {
    last[p.x_q(k)] = first[p.x_q(p.mirror_dof(k))];
    last[p.x_qdot(k)] = first[p.x_qdot(p.mirror_dof(k))];
  }
  const int fwd = p.forward_dof();
  const double step = N > 1 ? coords.q[N - 1][fwd] - coords.q[N - 2][fwd] : 0.0;
  last[p.x_q(fwd)] = coords.q[N - 1][fwd] + step;
  g.states.push_back(last);
  return g;
}

}  // namespace gaitopt
