#include "core/problems/tracking3d/tracking3d_guess.hpp"

#include <fstream>
#include <numeric>
#include <sstream>

#include "core/common/error.hpp"
#include "core/common/numeric_table.hpp"
#include "core/common/signal.hpp"
#include "core/problems/tracking3d/tracked_trial.hpp"

namespace gaitopt {
namespace {

/// Coordinates, speeds and accelerations per sample row (N × n_dof).
struct JointRows {
  std::vector<std::vector<double>> q, qdot, qddot;
};

JointRows quasi_random_rows(const Tracking3dProblem& p, const Tracking3dGuessOptions& o) {
  const TrackedTrial& t = p.trial();
  const int N = static_cast<int>(t.time.size()), n = p.n_dof();
  JointRows r;
  r.q.assign(N, std::vector<double>(n, 0.0));
  r.qdot = r.qddot = r.q;
  auto dof = [&](const std::string& name) {
    for (int k = 0; k < n; ++k) {
      if (t.coordinates[k] == name) return k;
    }
    return -1;
  };
  const int tx = dof("pelvis_tx"), ty = dof("pelvis_ty"), tz = dof("pelvis_tz");
  if (tx < 0 || ty < 0 || tz < 0) {
    throw Error("tracking3d: initial guess 1 (quasi-random) moves pelvis_tx, pelvis_ty and "
                "pelvis_tz; the model lacks one of them (use initial guess 2)");
  }
  const double speed = (t.q[N - 1][tx] - t.q[0][tx]) / (t.time[N - 1] - t.time[0]);
  double mean_tz = 0;
  for (const auto& row : t.q) mean_tz += row[tz] / N;
  for (int k = 0; k < N; ++k) {
    r.q[k][tx] = t.q[0][tx] + speed * (t.time[k] - t.time[0]);
    r.q[k][ty] = o.pelvis_height;
    r.q[k][tz] = mean_tz;
    r.qdot[k][tx] = speed;
  }
  return r;
}

JointRows data_rows(const Tracking3dProblem& p, const Tracking3dGuessOptions& o,
                    std::vector<std::string>& notes) {
  const TrackedTrial& t = p.trial();
  const int N = static_cast<int>(t.time.size()), n = p.n_dof();
  if (N < 7) {
    throw Error(fmt::format("tracking3d: the data-informed guesses filter {} samples; they need "
                            "at least 7 mesh intervals", N));
  }
  JointRows r;
  r.q = t.q;
  r.qdot.assign(N, std::vector<double>(n));
  r.qddot = r.qdot;
  const double rate = (N - 1) / (t.time[N - 1] - t.time[0]);
  // A coarse mesh samples below twice the cutoff: nothing to filter away.
  const bool filter_acc = o.acceleration_cutoff_hz < 0.5 * rate;
  if (!filter_acc) {
    notes.push_back(fmt::format("initial guess: the {} Hz low-pass of the accelerations is above "
                                "the samples' Nyquist frequency ({:.1f} Hz); q̈ unfiltered",
                                o.acceleration_cutoff_hz, 0.5 * rate));
  }
  const Biquad filter = butterworth2_lowpass(std::min(o.acceleration_cutoff_hz, 0.25 * rate), rate);
  for (int k = 0; k < n; ++k) {
    std::vector<double> y(N), acc(N);
    for (int i = 0; i < N; ++i) y[i] = t.q[i][k];
    const NotAKnotSpline spline(t.time, y);
    for (int i = 0; i < N; ++i) {
      r.qdot[i][k] = spline.derivative(t.time[i]);
      acc[i] = spline.second_derivative(t.time[i]);
    }
    if (filter_acc) acc = filtfilt(filter, acc);
    for (int i = 0; i < N; ++i) r.qddot[i][k] = acc[i];
  }
  return r;
}

/// A muscle quantity at the sample times for every model muscle, matched by name.
std::vector<std::vector<double>> muscle_rows(const Tracking3dProblem& p, const MuscleGuessTable& table) {
  const TrackedTrial& t = p.trial();
  const auto& muscles = p.model().muscles;
  std::vector<std::vector<double>> rows(t.time.size(), std::vector<double>(muscles.size()));
  for (std::size_t m = 0; m < muscles.size(); ++m) {
    const auto it = table.columns.find(muscles[m].name);
    if (it == table.columns.end()) {
      throw Error(fmt::format("{}: no column for muscle '{}'", table.file, muscles[m].name));
    }
    for (std::size_t k = 0; k < t.time.size(); ++k) {
      if (t.time[k] < table.time.front() - 1e-9 || t.time[k] > table.time.back() + 1e-9) {
        throw Error(fmt::format("{}: covers {}–{} s, the tracking samples {}–{} s", table.file,
                                table.time.front(), table.time.back(), t.time.front(), t.time.back()));
      }
      rows[k][m] = interpolate_linear(table.time, it->second, t.time[k]);
    }
  }
  return rows;
}

}  // namespace

MuscleGuessTable read_muscle_guess_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(fmt::format("{}: cannot open the file (does it exist?)", path));
  MuscleGuessTable t;
  t.file = path;
  std::vector<std::string> header;
  std::vector<std::vector<double>*> target;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    // A header may also be written as a comment, '# time,...'.
    if (header.empty() && line.rfind("# time,", 0) == 0) line = line.substr(2);
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const std::vector<std::string> cells = split_table_line(line);
    if (header.empty()) {
      header = cells;
      if (header.empty() || header[0] != "time") {
        throw Error(fmt::format("{}:{}: expected a header 'time,<muscle>,...'", path, line_no));
      }
      target.push_back(&t.time);
      for (std::size_t c = 1; c < header.size(); ++c) target.push_back(&t.columns[header[c]]);
      continue;
    }
    if (cells.size() != header.size()) {
      throw Error(fmt::format("{}:{}: expected {} values like the header, found {}", path, line_no,
                              header.size(), cells.size()));
    }
    for (std::size_t c = 0; c < cells.size(); ++c) {
      target[c]->push_back(parse_table_cell(cells[c], path, line_no, static_cast<int>(c) + 1, header[c]));
    }
  }
  if (t.time.size() < 2) throw Error(fmt::format("{}: fewer than two rows", path));
  for (std::size_t i = 1; i < t.time.size(); ++i) {
    if (!(t.time[i] > t.time[i - 1])) {
      throw Error(fmt::format("{}: times must increase (row {})", path, i + 1));
    }
  }
  return t;
}

OcpGuess tracking3d_guess(const Tracking3dProblem& p, int intervals,
                          const Tracking3dGuessOptions& o, const MuscleRedundancyGuess* muscles,
                          std::vector<std::string>& notes) {
  const int N = intervals;
  GAITOPT_ASSERT(static_cast<int>(p.trial().time.size()) == N, "one tracking sample per interval");
  if (o.number < 1 || o.number > 3) {
    throw Error(fmt::format("tracking3d: initial guess {} does not exist (1, 2 or 3)", o.number));
  }
  const JointRows joints = o.number == 1 ? quasi_random_rows(p, o) : data_rows(p, o, notes);
  const int nm = p.n_muscle();
  std::vector<std::vector<double>> a(N, std::vector<double>(nm, o.muscle_value)), ft = a;
  std::vector<std::vector<double>> da(N, std::vector<double>(nm, o.muscle_rate)), dft = da;
  if (o.number == 3) {
    GAITOPT_ASSERT(muscles != nullptr, "guess 3 needs the muscle-redundancy solution");
    a = muscle_rows(p, muscles->activation);
    ft = muscle_rows(p, muscles->tendon_force);
    da = muscle_rows(p, muscles->activation_rate);
    dft = muscle_rows(p, muscles->tendon_force_rate);
    notes.push_back(fmt::format("initial guess 3: coordinates from the tracked data, muscle "
                                "states from {}", muscles->activation.file));
  } else if (o.number == 2) {
    notes.push_back("initial guess 2: coordinates, speeds and accelerations from the tracked "
                    "data (not-a-knot spline), muscles at constant values");
  } else {
    notes.push_back("initial guess 1: quasi-random (standing straight, moving forward at the "
                    "trial's mean speed)");
  }

  const MuscleDrivenRows rows{joints.q, joints.qdot, joints.qddot, a, ft, da, dft,
                              o.actuator_value, o.actuator_value};
  OcpGuess g = p.guess_intervals(rows);
  g.states.push_back(p.guess_state(rows, N - 1));
  g.parameters = p.generic_parameters();
  return g;
}

}  // namespace gaitopt
