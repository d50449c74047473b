#pragma once
// `gaitopt sweep`: its options and what it does (docs/sweeps.md).

#include <string>

#include <CLI/CLI.hpp>

#include "core/sweep/slurm.hpp"

namespace gaitopt_app {

struct SweepCommand {
  CLI::App* command = nullptr;
  std::string file, out_dir;
  int jobs = 0;
  bool force = false, dry_run = false, collect = false, slurm = false, overwrite = false;
  int only = -1;
  double run_timeout_s = -1;
  gaitopt::SlurmOptions slurm_options;
};

/// Adds the subcommand to `app`; the returned object receives the parsed options.
SweepCommand& add_sweep_command(CLI::App& app);

/// Runs it: 0 when every run converged, 1 when one did not (or failed, crashed, timed out,
/// was not run), gaitopt::Error for bad input.
int run_sweep_command(const SweepCommand& c);

}  // namespace gaitopt_app
