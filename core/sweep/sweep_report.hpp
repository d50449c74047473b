#pragma once
// A sweep's results across runs: runs.csv, sweep.json, summary.md (tables per setting and the
// paper-style ratio tables of docs/formulation.md §4.3–4.4) and plots/.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/common/statistics.hpp"
#include "core/sweep/sweep_runner.hpp"
#include "core/sweep/sweep_definition.hpp"

namespace gaitopt {

/// One run's row: what runs.csv holds.
struct SweepRow {
  const SweepRun* run = nullptr;
  RunState state;
  bool has_report = false;
  std::string status;
  bool success = false;
  std::map<std::string, double> metrics;  ///< sweep_metric_names() plus sizes and results.*
};

/// Reads every run's metrics.json (missing reports give rows without metrics).
std::vector<SweepRow> collect_rows(const std::vector<SweepRun>& runs, const std::vector<RunState>& states,
                                   const std::string& out_dir);

/// Mean ± sample SD (n − 1) of the finite ratios of a group (core/common/statistics.hpp).
using RatioStats = MeanSd;

/// One group of the comparison: the runs sharing every setting but the compared axis and the
/// `per` axis. For each compared value: per-`per` ratios of each metric to the reference.
struct ComparisonGroup {
  std::string label;  ///< e.g. "pendulum2" or "pendulum2, solver.hessian=exact"
  std::vector<std::string> per_values;
  std::map<std::string, double> best_objective;  ///< per compared value
  /// per compared value (not the reference) and metric: the ratio per `per` value (NaN when
  /// either run failed or was excluded)
  std::map<std::string, std::map<std::string, std::vector<double>>> ratios;
  std::vector<std::string> excluded;  ///< "id: objective 0.0203 > 1.01 × best 0.0196"
  std::vector<std::string> warnings;  ///< best objectives of two settings > 1 % apart
};

/// The comparison of docs/formulation.md §4.3–4.4: repeats reduced to their median first; a run
/// is excluded when its objective exceeds exclusion × the best of its setting in its group;
/// failed runs count as missing.
std::vector<ComparisonGroup> compare_runs(const SweepSpec& sweep, const std::vector<SweepRow>& rows);

/// Writes runs.csv, sweep.json, summary.md and plots/ into out_dir; returns notes (plots).
std::vector<std::string> write_sweep_report(const SweepSpec& sweep, const std::vector<SweepRow>& rows,
                                            const std::string& out_dir);

}  // namespace gaitopt
