#include "core/problems/musculoskeletal/motion_guess.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"
#include "core/common/signal.hpp"
#include "core/common/spline.hpp"

namespace gaitopt {
namespace {

double linear_at(const std::vector<double>& t, const std::vector<double>& y, double at) {
  if (at <= t.front()) return y.front();
  if (at >= t.back()) return y.back();
  const std::size_t i = std::upper_bound(t.begin(), t.end(), at) - t.begin();
  const double w = (at - t[i - 1]) / (t[i] - t[i - 1]);
  return (1 - w) * y[i - 1] + w * y[i];
}

}  // namespace

CoordinateGuess motion_guess(const MusculoskeletalDynamics& dynamics, int forward_dof,
                             const MotionTable& motion, int intervals,
                             const MotionGuessOptions& options, std::vector<std::string>& notes) {
  const MultibodyModel& model = dynamics.model().model;
  const int n = dynamics.n_dof();
  const int time_col = motion.column("time");
  if (time_col < 0) throw Error(fmt::format("{}: no 'time' column", motion.file));
  if (motion.rows.size() < 7) {
    throw Error(fmt::format("{}: {} rows; a guess needs at least 7 samples", motion.file,
                            motion.rows.size()));
  }
  std::vector<double> time;
  for (const auto& row : motion.rows) time.push_back(row[time_col]);
  const double rate = (motion.rows.size() - 1) / (time.back() - time.front());
  // The kept rows: the first round(fraction·rows), filtered with the whole file.
  const int kept = std::max(2, static_cast<int>(std::lround(options.fraction * motion.rows.size())));
  const std::vector<double> kept_time(time.begin(), time.begin() + kept);
  const double span = kept_time.back() - kept_time.front();
  const bool degrees = motion.degrees_declared ? motion.in_degrees : options.degrees_if_undeclared;
  if (!motion.degrees_declared) {
    notes.push_back(fmt::format("{} does not declare inDegrees; rotations read as {}",
                                motion.file, degrees ? "degrees" : "radians"));
  }
  const Biquad filter = butterworth2_lowpass(options.cutoff_hz, rate);
  CoordinateGuess g;
  g.q.assign(intervals, std::vector<double>(n, 0.0));
  g.qdot = g.qddot = g.q;
  std::vector<std::string> rotational_columns;
  for (int k = 0; k < n; ++k) {
    const Coordinate& c = model.coordinates[dynamics.dofs()[k]];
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
    std::vector<double> filtered = filtfilt(filter, y);
    filtered.resize(kept);
    const NotAKnotSpline spline(kept_time, filtered);
    // Samples of the splined data, then linear interpolation at the mesh rows.
    std::vector<double> q, qd, qdd;
    for (double t : kept_time) {
      q.push_back(spline.value(t));
      qd.push_back(spline.derivative(t));
      qdd.push_back(spline.second_derivative(t));
    }
    for (int r = 0; r < intervals; ++r) {
      const double at = time.front() + (intervals > 1 ? span * r / (intervals - 1) : 0.0);
      g.q[r][k] = linear_at(kept_time, q, at);
      g.qdot[r][k] = linear_at(kept_time, qd, at);
      g.qddot[r][k] = linear_at(kept_time, qdd, at);
    }
  }
  if (degrees) warn_if_radians_read_as_degrees(motion, rotational_columns, &notes);
  const double start = g.q[0][forward_dof];
  for (auto& row : g.q) row[forward_dof] -= start;
  notes.push_back(fmt::format("initial guess from {} ({} samples at {:.1f} Hz, Butterworth 2nd "
                              "order {} Hz forward–backward, not-a-knot spline{})",
                              motion.file, motion.rows.size(), rate, options.cutoff_hz,
                              kept < static_cast<int>(motion.rows.size())
                                  ? fmt::format("; the first {} samples", kept) : std::string()));
  return g;
}

}  // namespace gaitopt
