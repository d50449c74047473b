#pragma once
// Running a sweep on a Slurm cluster: one array task per pending run, each executing exactly
// one run (`gaitopt sweep SWEEP -o DIR --only K`), and a dependent job that collects the
// results (`--collect`) when the array has ended, however its tasks ended.

#include <string>
#include <vector>

#include "core/sweep/sweep_definition.hpp"

namespace gaitopt {

struct SlurmOptions {
  std::string partition;  ///< empty: the cluster's default
  std::string time = "02:00:00";
  int cpus_per_task = 1;
  std::string memory = "4G";
  int throttle = 0;  ///< at most this many tasks at once (%K); 0 = no limit
};

/// The array job's script for the runs with the given indices (in expand_runs order).
std::string slurm_array_script(const SweepSpec& sweep, const std::vector<int>& run_indices,
                               const std::string& out_dir, const std::string& gaitopt_binary,
                               const SlurmOptions& options);

/// The collecting job's script (DIR/sweep_collect.sbatch).
std::string slurm_collect_script(const SweepSpec& sweep, const std::string& out_dir,
                                 const std::string& gaitopt_binary, const SlurmOptions& options);

/// Submits DIR/sweep.sbatch and the collecting job (DIR/sweep_collect.sbatch, written here),
/// each as sbatch's argument vector, no shell; returns the two job ids. Throws gaitopt::Error
/// with sbatch's message when a submission fails, and for a Slurm option that is not one word
/// (a newline in --partition would end the #SBATCH line).
std::pair<std::string, std::string> submit_to_slurm(const SweepSpec& sweep, const std::string& out_dir,
                                                    const std::string& gaitopt_binary,
                                                    const SlurmOptions& options);

}  // namespace gaitopt
