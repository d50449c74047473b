#include "core/problems/tracking3d/tracked_trial.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"
#include "core/common/signal.hpp"
#include "core/problems/musculoskeletal/gait_cycle.hpp"

namespace gaitopt {
namespace {

// A column's values; a NaN or an infinity is an error naming the file, row and column.
std::vector<double> column_values(const MotionTable& t, int c) {
  std::vector<double> v;
  v.reserve(t.rows.size());
  for (const auto& row : t.rows) {
    if (!std::isfinite(row[c])) {
      throw Error(fmt::format("{}: row {} of column '{}' is {}; every value a problem uses must be "
                              "a finite number", t.file, v.size() + 1, t.columns[c], row[c]));
    }
    v.push_back(row[c]);
  }
  return v;
}

// The IK column of a coordinate: its name, or the column TrialProcessing::columns maps it to.
std::string ik_column(const std::string& coordinate, const TrialProcessing& o) {
  const auto it = o.columns.find(coordinate);
  return it == o.columns.end() ? coordinate : it->second;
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

/// [min, max] widened by its own width on both sides.
std::pair<double, double> widened(double lo, double hi) {
  const double range = std::abs(hi - lo);
  return {lo - range, hi + range};
}

}  // namespace

std::array<double, 3> moment_about_origin(const std::array<double, 3>& f,
                                          const std::array<double, 3>& p, double free_torque_y) {
  return {p[1] * f[2] - p[2] * f[1], p[2] * f[0] - p[0] * f[2] + free_torque_y,
          p[0] * f[1] - p[1] * f[0]};
}

namespace {

// The IK over the whole trial, per coordinate: filtered (radians, m), and the not-a-knot
// spline's q̇ and its q̈ filtered again.
struct FilteredIk {
  std::vector<double> time;
  std::vector<std::vector<double>> q, qdot, qddot;  ///< per coordinate, per trial row
};

FilteredIk filter_ik(const MotionTable& ik, const std::vector<std::string>& coordinates,
                     const std::vector<bool>& rotational, const TrialProcessing& o) {
  const int n = static_cast<int>(coordinates.size());
  FilteredIk f;
  f.time = times_of(ik);
  require_window(ik, f.time, o.window_start, o.window_end);
  // OpenSim writes IK in degrees; only a header saying inDegrees=no means radians.
  const double to_rad = ik.degrees_declared && !ik.in_degrees ? 1.0 : M_PI / 180.0;
  const double rate = (f.time.size() - 1) / (f.time.back() - f.time.front());
  const Biquad ik_filter = butterworth2_lowpass(o.ik_cutoff_hz, rate);
  const Biquad acc_filter = butterworth2_lowpass(o.acceleration_cutoff_hz, rate);
  f.q.resize(n);
  f.qdot.resize(n);
  f.qddot.resize(n);
  for (int c = 0; c < n; ++c) {
    const std::string column = ik_column(coordinates[c], o);
    std::vector<double> y = column_values(ik, require_column(ik, {column}, coordinates[c].c_str()));
    if (rotational[c]) {
      for (double& v : y) v *= to_rad;
    }
    f.q[c] = filtfilt(ik_filter, y);
    const NotAKnotSpline spline(f.time, f.q[c]);
    for (double at : f.time) {
      f.qdot[c].push_back(spline.derivative(at));
      f.qddot[c].push_back(spline.second_derivative(at));
    }
    f.qddot[c] = filtfilt(acc_filter, f.qddot[c]);
  }
  return f;
}

// §3.7: min/max over the trial (both sides for bilateral coordinates), widened by the range's
// own width; scale = max(|lower|, |upper|).
std::vector<TrackedCoordinateBounds> coordinate_bounds(const FilteredIk& ik,
                                                       const std::vector<std::string>& coordinates,
                                                       const std::vector<bool>& rotational,
                                                       std::vector<std::string>& notes) {
  auto range_of = [&](const std::vector<std::vector<double>>& series, int c) {
    const auto [lo, hi] = std::minmax_element(series[c].begin(), series[c].end());
    std::pair<double, double> r{*lo, *hi};
    const auto twin = std::find(coordinates.begin(), coordinates.end(), side_twin(coordinates[c]));
    if (twin != coordinates.end()) {
      const auto& other = series[twin - coordinates.begin()];
      const auto [tlo, thi] = std::minmax_element(other.begin(), other.end());
      r = {std::min(r.first, *tlo), std::max(r.second, *thi)};
    }
    return widened(r.first, r.second);
  };
  std::vector<TrackedCoordinateBounds> bounds(coordinates.size());
  for (std::size_t c = 0; c < coordinates.size(); ++c) {
    TrackedCoordinateBounds& b = bounds[c];
    std::tie(b.q_lower, b.q_upper) = range_of(ik.q, static_cast<int>(c));
    std::tie(b.qdot_lower, b.qdot_upper) = range_of(ik.qdot, static_cast<int>(c));
    std::tie(b.qddot_lower, b.qddot_upper) = range_of(ik.qddot, static_cast<int>(c));
    const ConstantCoordinateRule& rule = rotational[c] ? kConstantRotation : kConstantTranslation;
    // The range before widening (both sides of a bilateral coordinate): near-constant when
    // neither side moves.
    auto unwidened = [](double lower, double upper) {
      const double width = (upper - lower) / 3;
      return std::pair<double, double>{lower + width, upper - width};
    };
    const auto [lo, hi] = unwidened(b.q_lower, b.q_upper);
    if (hi - lo < rule.below) {
      const auto [dlo, dhi] = unwidened(b.qdot_lower, b.qdot_upper);
      const auto [alo, ahi] = unwidened(b.qddot_lower, b.qddot_upper);
      b.q_lower = lo - rule.q;
      b.q_upper = hi + rule.q;
      b.qdot_lower = dlo - rule.qdot;
      b.qdot_upper = dhi + rule.qdot;
      b.qddot_lower = alo - rule.qddot;
      b.qddot_upper = ahi + rule.qddot;
      const double show = rotational[c] ? 180 / M_PI : 1.0;
      const char* unit = rotational[c] ? "°" : " m";
      notes.push_back(fmt::format(
          "{} is near-constant in the IK ({:.4g}{} to {:.4g}{}): bounds from its value ± {:.4g}{}, "
          "q̇ ± {:.4g} {}, q̈ ± {:.4g} {} (a range widened by its own width would be empty)",
          coordinates[c], lo * show, unit, hi * show, unit, rule.q * show, unit, rule.qdot,
          rotational[c] ? "rad/s" : "m/s", rule.qddot, rotational[c] ? "rad/s²" : "m/s²"));
    }
    b.q_scale = std::max(std::abs(b.q_lower), std::abs(b.q_upper));
    b.qdot_scale = std::max(std::abs(b.qdot_lower), std::abs(b.qdot_upper));
    b.qddot_scale = std::max(std::abs(b.qddot_lower), std::abs(b.qddot_upper));
  }
  return bounds;
}

// The inverse dynamics at the samples: unfiltered, linearly interpolated.
std::vector<std::vector<double>> generalized_forces(const MotionTable& id,
                                                    const std::vector<std::string>& coordinates,
                                                    const std::vector<bool>& rotational,
                                                    const std::vector<double>& at,
                                                    const TrialProcessing& o) {
  const std::vector<double> id_time = times_of(id);
  require_window(id, id_time, o.window_start, o.window_end);
  std::vector<std::vector<double>> forces(at.size(), std::vector<double>(coordinates.size()));
  for (std::size_t c = 0; c < coordinates.size(); ++c) {
    const std::string& name = coordinates[c];
    const std::string column = ik_column(name, o);
    const int col = require_column(id, {column + (rotational[c] ? "_moment" : "_force"), column},
                                   fmt::format("the generalized force of '{}'", name).c_str());
    const std::vector<double> y = column_values(id, col);
    for (std::size_t k = 0; k < at.size(); ++k) forces[k][c] = interpolate_linear(id_time, y, at[k]);
  }
  return forces;
}

// The ground reactions: per foot force, centre of pressure and free torque; GRM about the
// ground origin; at the samples, with times rounded to 0.1 ms as the paper's code does; the
// measured heel strikes; the scales (force from the whole file, moment from the samples).
void process_ground_reactions(const MotionTable& grf, const TrialProcessing& o, TrackedTrial& t) {
  const std::vector<double> grf_time_raw = times_of(grf);
  require_window(grf, grf_time_raw, o.window_start, o.window_end);
  std::vector<double> grf_time;
  for (double v : grf_time_raw) grf_time.push_back(round4(v));
  const std::string prefixes[2] = {o.grf_prefix_right, o.grf_prefix_left};
  const char* axes[3] = {"x", "y", "z"};
  std::array<std::vector<double>, 6> force, moment;
  for (int side = 0; side < 2; ++side) {
    std::array<std::vector<double>, 3> f, p;
    for (int a = 0; a < 3; ++a) {
      f[a] = column_values(grf, require_column(grf, {prefixes[side] + "force_v" + axes[a]}, "a ground reaction force"));
      p[a] = column_values(grf, require_column(grf, {prefixes[side] + "force_p" + axes[a]}, "a centre of pressure"));
    }
    const std::vector<double> ty =
        column_values(grf, require_column(grf, {prefixes[side] + "torque_y"}, "a free torque"));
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
      if (fy[r - 1] < kContactThreshold && fy[r] >= kContactThreshold) {
        const double w = (kContactThreshold - fy[r - 1]) / (fy[r] - fy[r - 1]);
        t.heel_strikes[side].push_back(grf_time[r - 1] + w * (grf_time[r] - grf_time[r - 1]));
      }
    }
  }
  const std::size_t samples = t.time.size();
  t.grf.resize(samples);
  t.grm.resize(samples);
  for (std::size_t k = 0; k < samples; ++k) {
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
    for (std::size_t k = 0; k < samples; ++k) {
      mlo = std::min(mlo, t.grm[k][i]);
      mhi = std::max(mhi, t.grm[k][i]);
    }
    const auto mw = widened(mlo, mhi);
    t.grm_scale[i] = std::max(std::abs(mw.first), std::abs(mw.second));
  }
}

}  // namespace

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

  const FilteredIk filtered = filter_ik(ik, coordinates, rotational, o);
  t.trial_time = filtered.time;
  t.trial_q.assign(filtered.time.size(), std::vector<double>(n));
  for (std::size_t r = 0; r < filtered.time.size(); ++r) {
    for (int c = 0; c < n; ++c) t.trial_q[r][c] = filtered.q[c][r];
  }
  t.q.assign(samples, std::vector<double>(n));
  for (int k = 0; k < samples; ++k) {
    for (int c = 0; c < n; ++c) t.q[k][c] = interpolate_linear(filtered.time, filtered.q[c], t.time[k]);
  }
  t.bounds = coordinate_bounds(filtered, coordinates, rotational, t.notes);
  t.generalized_force = generalized_forces(id, coordinates, rotational, t.time, o);
  process_ground_reactions(grf, o, t);
  return t;
}

}  // namespace gaitopt
