#pragma once
// Running a sweep's runs: each an ordinary `gaitopt solve` in a child process writing its
// report under DIR/runs/<run id>/, several at a time, resumable, stoppable.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/sweep/sweep_definition.hpp"

namespace gaitopt {

struct SweepOptions {
  std::string out_dir;
  std::string gaitopt_binary;  ///< the executable that solves one run
  int jobs = 1;                ///< runs at a time
  bool force = false;          ///< re-solve complete runs too
  double run_timeout_s = 0;    ///< 0 = none; then SIGTERM, and SIGKILL 30 s later
  std::optional<int> only;     ///< run just this run (0-based index in expand_runs order)
  std::function<void(const std::string&)> message;  ///< progress lines
};

/// What the sweep did with one run (also written to DIR/state/<id>.json).
struct RunState {
  std::string id;
  std::string state;  ///< solved, reused, failed (exit 2/3), crashed, timed_out, interrupted, not_run
  int exit_code = -1;
  double wall_s = 0;
  int concurrent_runs = 1;  ///< the most runs of this sweep that ran at once during it
  std::string note;  ///< why a run failed: gaitopt's error line from its log
};

std::string run_dir(const std::string& out_dir, const SweepRun& run);

/// Whether the run's report is complete and was solved from the run's effective spec as it
/// is now (its metrics.json's spec_hash); `why` says why not.
bool run_is_complete(const SweepRun& run, const std::string& out_dir, std::string* why = nullptr);

/// Solves the pending runs (all with force). Stops cleanly on a stop request: no new runs,
/// the running ones get SIGTERM (they stop after their iteration and write their reports).
std::vector<RunState> run_sweep(const std::vector<SweepRun>& runs, const SweepOptions& options);

/// The states written by earlier sweeps (runs without one: not_run, or reused when complete).
std::vector<RunState> read_run_states(const std::vector<SweepRun>& runs, const std::string& out_dir);

/// Signal handling for a sweep: the first SIGINT/SIGTERM requests a stop, a second kills
/// every running child and exits.
void install_sweep_signal_handlers();

}  // namespace gaitopt
