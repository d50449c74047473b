#include "core/problems/tracking3d/tracked_trial.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"
#include "core/common/signal.hpp"

namespace gaitopt {
namespace {

std::vector<double> column_values(const MotionTable& t, int c) {
  std::vector<double> v;
  v.reserve(t.rows.size());
  for (const auto& row : t.rows) v.push_back(row[c]);
  return v;
}

int require_column(const MotionTable& t, const std::vector<std::string>& names, const char* what) {
  for (const std::string& n : names) {
    const int c = t.column(n);
    if (c >= 0) return c;
  }
  throw Error(fmt::format("{}: no column for {} (looked for {})", t.file, what,
                          fmt::join(names, ", ")));
}

std::vector<double> times_of(const MotionTable& t) {
  std::vector<double> time = column_values(t, require_column(t, {"time"}, "the time"));
  for (std::size_t i = 1; i < time.size(); ++i) {
    if (!(time[i] > time[i - 1])) {
      throw Error(fmt::format("{}: times must increase (row {} has {} after {})", t.file, i + 1,
                              time[i], time[i - 1]));
    }
  }
  if (time.size() < 7) {
    throw Error(fmt::format("{}: {} rows; the trial needs at least 7 samples", t.file, time.size()));
  }
  return time;
}

void require_window(const MotionTable& t, const std::vector<double>& time, double from, double to) {
  constexpr double kSlack = 1e-9;
  if (from < time.front() - kSlack || to > time.back() + kSlack) {
    throw Error(fmt::format("{}: the tracking window [{}, {}] s is not inside the data's [{}, {}] s",
                            t.file, from, to, time.front(), time.back()));
  }
}

double round4(double t) { return std::round(t * 1e4) / 1e4; }

constexpr double kHeelStrikeForce = 20.0;  // N, FORMULATION §4.1–4.2

/// The other side's name (x_l ↔ x_r), or "" when the name has no side.
std::string twin_of(const std::string& name) {
  if (name.size() < 3) return "";
  const std::string stem = name.substr(0, name.size() - 2);
  if (name.ends_with("_l")) return stem + "_r";
  if (name.ends_with("_r")) return stem + "_l";
  return "";
}

/// [min, max] widened by its own width on both sides.
std::pair<double, double> widened(double lo, double hi) {
  const double range = std::abs(hi - lo);
  return {lo - range, hi + range};
}

}  // namespace

double interpolate_linear(const std::vector<double>& t, const std::vector<double>& y, double at) {
  GAITOPT_ASSERT(!t.empty() && t.size() == y.size(), "interpolation table");
  if (at <= t.front()) return y.front();
  if (at >= t.back()) return y.back();
  const std::size_t i = std::upper_bound(t.begin(), t.end(), at) - t.begin();
  const double w = (at - t[i - 1]) / (t[i] - t[i - 1]);
  return (1 - w) * y[i - 1] + w * y[i];
}

std::array<double, 3> moment_about_origin(const std::array<double, 3>& f,
                                          const std::array<double, 3>& p, double free_torque_y) {
  return {p[1] * f[2] - p[2] * f[1], p[2] * f[0] - p[0] * f[2] + free_torque_y,
          p[0] * f[1] - p[1] * f[0]};
}

TrackedTrial process_trial(const MotionTable& ik, const MotionTable& id, const MotionTable& grf,
                           const std::vector<std::string>& coordinates,
                           const std::vector<bool>& rotational, int samples,
                           const TrialProcessing& o) {
  GAITOPT_ASSERT(coordinates.size() == rotational.size(), "one rotational flag per coordinate");
  if (samples < 2) throw Error(fmt::format("tracking needs at least 2 samples, got {}", samples));
  if (!(o.window_end > o.window_start)) {
    throw Error(fmt::format("the tracking window [{}, {}] s is empty", o.window_start, o.window_end));
  }
  const int n = static_cast<int>(coordinates.size());
  TrackedTrial t;
  t.coordinates = coordinates;
  t.rotational = rotational;
  t.window_start = o.window_start;
  t.window_end = o.window_end;
  const double span = o.window_end - o.window_start;
  const double step = o.sampling == TrackingSampling::kPaper ? span / (samples - 1) : span / samples;
  for (int k = 0; k < samples; ++k) t.time.push_back(o.window_start + k * step);

  // IK: radians, filtered over the whole trial; q̇, q̈ from the not-a-knot spline through it.
  const std::vector<double> ik_time = times_of(ik);
  require_window(ik, ik_time, o.window_start, o.window_end);
  // OpenSim writes IK in degrees; only a header saying inDegrees=no means radians.
  const double to_rad = ik.degrees_declared && !ik.in_degrees ? 1.0 : M_PI / 180.0;
  const double ik_rate = (ik_time.size() - 1) / (ik_time.back() - ik_time.front());
  const Biquad ik_filter = butterworth2_lowpass(o.ik_cutoff_hz, ik_rate);
  const Biquad acc_filter = butterworth2_lowpass(o.acceleration_cutoff_hz, ik_rate);
  t.trial_time = ik_time;
  t.trial_q.assign(ik_time.size(), std::vector<double>(n));
  std::vector<std::vector<double>> qdot(n), qddot(n), qf(n);
  for (int c = 0; c < n; ++c) {
    std::vector<double> y = column_values(ik, require_column(ik, {coordinates[c]}, coordinates[c].c_str()));
    if (rotational[c]) {
      for (double& v : y) v *= to_rad;
    }
    qf[c] = filtfilt(ik_filter, y);
    const NotAKnotSpline spline(ik_time, qf[c]);
    for (std::size_t r = 0; r < ik_time.size(); ++r) {
      t.trial_q[r][c] = qf[c][r];
      qdot[c].push_back(spline.derivative(ik_time[r]));
      qddot[c].push_back(spline.second_derivative(ik_time[r]));
    }
    qddot[c] = filtfilt(acc_filter, qddot[c]);
  }
  t.q.assign(samples, std::vector<double>(n));
  for (int k = 0; k < samples; ++k) {
    for (int c = 0; c < n; ++c) t.q[k][c] = interpolate_linear(ik_time, qf[c], t.time[k]);
  }

  // Bounds: min/max over the trial (both sides for bilateral coordinates), widened.
  t.bounds.resize(n);
  auto range_of = [&](const std::vector<std::vector<double>>& series, int c) {
    const auto [lo, hi] = std::minmax_element(series[c].begin(), series[c].end());
    std::pair<double, double> r{*lo, *hi};
    const std::string twin = twin_of(coordinates[c]);
    const auto it = std::find(coordinates.begin(), coordinates.end(), twin);
    if (!twin.empty() && it != coordinates.end()) {
      const auto [tlo, thi] = std::minmax_element(series[it - coordinates.begin()].begin(),
                                                  series[it - coordinates.begin()].end());
      r = {std::min(r.first, *tlo), std::max(r.second, *thi)};
    }
    return widened(r.first, r.second);
  };
  for (int c = 0; c < n; ++c) {
    TrackedCoordinateBounds& b = t.bounds[c];
    std::tie(b.q_lower, b.q_upper) = range_of(qf, c);
    std::tie(b.qdot_lower, b.qdot_upper) = range_of(qdot, c);
    std::tie(b.qddot_lower, b.qddot_upper) = range_of(qddot, c);
    b.q_scale = std::max(std::abs(b.q_lower), std::abs(b.q_upper));
    b.qdot_scale = std::max(std::abs(b.qdot_lower), std::abs(b.qdot_upper));
    b.qddot_scale = std::max(std::abs(b.qddot_lower), std::abs(b.qddot_upper));
  }

  // ID: unfiltered, linear.
  const std::vector<double> id_time = times_of(id);
  require_window(id, id_time, o.window_start, o.window_end);
  t.generalized_force.assign(samples, std::vector<double>(n));
  for (int c = 0; c < n; ++c) {
    const std::string& name = coordinates[c];
    const int col = require_column(
        id, {name + (rotational[c] ? "_moment" : "_force"), name},
        fmt::format("the generalized force of '{}'", name).c_str());
    const std::vector<double> y = column_values(id, col);
    for (int k = 0; k < samples; ++k) t.generalized_force[k][c] = interpolate_linear(id_time, y, t.time[k]);
  }

  // GRF: per foot force, centre of pressure, free torque; GRM about the ground origin; times
  // rounded to 0.1 ms as the paper's code does.
  const std::vector<double> grf_time_raw = times_of(grf);
  require_window(grf, grf_time_raw, o.window_start, o.window_end);
  std::vector<double> grf_time;
  for (double v : grf_time_raw) grf_time.push_back(round4(v));
  const std::string prefixes[2] = {o.grf_prefix_right, o.grf_prefix_left};
  const char* axes[3] = {"x", "y", "z"};
  std::array<std::vector<double>, 6> force, moment;
  for (int side = 0; side < 2; ++side) {
    std::array<std::vector<double>, 3> f, p;
    std::vector<double> ty;
    for (int a = 0; a < 3; ++a) {
      f[a] = column_values(grf, require_column(grf, {prefixes[side] + "force_v" + axes[a]}, "a ground reaction force"));
      p[a] = column_values(grf, require_column(grf, {prefixes[side] + "force_p" + axes[a]}, "a centre of pressure"));
    }
    ty = column_values(grf, require_column(grf, {prefixes[side] + "torque_y"}, "a free torque"));
    for (int a = 0; a < 3; ++a) {
      force[3 * side + a] = f[a];
      moment[3 * side + a].resize(f[a].size());
    }
    for (std::size_t r = 0; r < ty.size(); ++r) {
      const auto m = moment_about_origin({f[0][r], f[1][r], f[2][r]}, {p[0][r], p[1][r], p[2][r]}, ty[r]);
      for (int a = 0; a < 3; ++a) moment[3 * side + a][r] = m[a];
    }
  }
  for (int side = 0; side < 2; ++side) {
    const std::vector<double>& fy = force[3 * side + 1];
    for (std::size_t r = 1; r < fy.size(); ++r) {
      if (fy[r - 1] < kHeelStrikeForce && fy[r] >= kHeelStrikeForce) {
        const double w = (kHeelStrikeForce - fy[r - 1]) / (fy[r] - fy[r - 1]);
        t.heel_strikes[side].push_back(grf_time[r - 1] + w * (grf_time[r] - grf_time[r - 1]));
      }
    }
  }
  t.grf.resize(samples);
  t.grm.resize(samples);
  for (int k = 0; k < samples; ++k) {
    const double at = round4(t.time[k]);
    for (int i = 0; i < 6; ++i) {
      t.grf[k][i] = interpolate_linear(grf_time, force[i], at);
      t.grm[k][i] = interpolate_linear(grf_time, moment[i], at);
    }
  }
  for (int i = 0; i < 6; ++i) {
    const auto [flo, fhi] = std::minmax_element(force[i].begin(), force[i].end());
    const auto fw = widened(*flo, *fhi);
    t.grf_scale[i] = std::max(std::abs(fw.first), std::abs(fw.second));
    double mlo = INFINITY, mhi = -INFINITY;
    for (int k = 0; k < samples; ++k) {
      mlo = std::min(mlo, t.grm[k][i]);
      mhi = std::max(mhi, t.grm[k][i]);
    }
    const auto mw = widened(mlo, mhi);
    t.grm_scale[i] = std::max(std::abs(mw.first), std::abs(mw.second));
  }
  return t;
}

}  // namespace gaitopt
