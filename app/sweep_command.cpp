#include "app/sweep_command.hpp"

#include <cstdio>
#include <filesystem>
#include <thread>

#include <fmt/format.h>

#include "app/exit_codes.hpp"
#include "core/common/atomic_file.hpp"
#include "core/common/error.hpp"
#include "core/sweep/sweep_report.hpp"
#include "core/sweep/sweep_runner.hpp"
#include "core/sweep/sweep_definition.hpp"
#include "core/sweep/sweep_folder.hpp"

namespace gaitopt_app {
namespace fs = std::filesystem;

SweepCommand& add_sweep_command(CLI::App& app) {
  static SweepCommand c;
  c.command = app.add_subcommand(
      "sweep",
      "Solve a grid of runs (specs × --set values × repeats, docs/sweeps.md), each an ordinary "
      "solve in its own process with its report in DIR/runs/<run id>/, and compare them: "
      "DIR/runs.csv, sweep.json, summary.md (ratio tables as the seed paper's, mean ± SD over "
      "guesses, runs on another optimum excluded) and plots/. Resumable: complete runs whose "
      "effective spec is unchanged are reused. Ctrl-C stops the running solves after their "
      "iteration (their reports are written) and starts no more");
  c.command->add_option("SWEEP", c.file, "Sweep spec (YAML)")->required()->check(CLI::ExistingFile);
  c.command->add_option("-o,--output", c.out_dir, "Sweep folder (default: reports/sweeps/<name>)");
  c.command->add_option("-j,--jobs", c.jobs, "Runs at a time (default: one per core)")->check(CLI::Range(1, 256));
  c.command->add_flag("--force", c.force, "Solve every run again, complete or not");
  c.command->add_flag("--dry-run", c.dry_run,
                      "List the runs and which are complete; with --slurm write the batch script "
                      "without submitting it");
  c.command->add_flag("--collect", c.collect, "Only gather the runs' reports into the sweep's tables");
  c.command->add_flag("--overwrite", c.overwrite,
                      "Write the sweep into a folder that holds other files (refused otherwise)");
  c.command->add_option("--only", c.only, "Solve just run K (0-based, as --dry-run lists them; Slurm tasks)")
      ->check(CLI::NonNegativeNumber);
  c.command->add_option("--run-timeout", c.run_timeout_s,
                        "Seconds a run may take (default: the sweep's run_timeout, else none); "
                        "then it is stopped after its iteration and marked timed_out");
  c.command->add_flag("--slurm", c.slurm,
                      "Submit an array job (one task per pending run) and a dependent --collect "
                      "job with sbatch; DIR/sweep.sbatch is the script");
  c.command->add_option("--partition", c.slurm_options.partition, "Slurm partition (default: the cluster's)");
  c.command->add_option("--time", c.slurm_options.time, "Slurm time limit per run")->capture_default_str();
  c.command->add_option("--cpus", c.slurm_options.cpus_per_task, "CPUs per run")->capture_default_str();
  c.command->add_option("--mem", c.slurm_options.memory, "Memory per run")->capture_default_str();
  c.command->add_option("--throttle", c.slurm_options.throttle, "At most K runs at once on Slurm (%K)")
      ->check(CLI::NonNegativeNumber);
  c.command->footer(std::string("Examples:\n"
                                "  gaitopt sweep specs/sweeps/quick.yaml -j 2\n"
                                "  gaitopt sweep specs/sweeps/derivatives.yaml --dry-run\n"
                                "  gaitopt sweep specs/sweeps/walking_guesses.yaml --slurm --time "
                                "00:30:00 --mem 4G\n\n"
                                "Exit codes:\n"
                                "  0  every run converged (or, --slurm, the jobs were submitted)\n"
                                "  1  a run did not converge, failed, crashed, timed out or was "
                                "not run\n"
                                "  2  bad input: the sweep spec, a spec it names, an option; a "
                                "folder of other files\n     (without --overwrite) or one another "
                                "sweep is running in\n") +
                    kInternalErrorLine);
  return c;
}

int run_sweep_command(const SweepCommand& c) {
  const gaitopt::SweepSpec sweep = gaitopt::load_sweep_spec(c.file);
  const std::vector<gaitopt::SweepRun> runs = gaitopt::expand_runs(sweep);
  const std::string out = c.out_dir.empty() ? (fs::path("reports") / "sweeps" / sweep.name).string() : c.out_dir;
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  if (c.only >= static_cast<int>(runs.size())) {
    throw gaitopt::Error(fmt::format("--only {}: the sweep has runs 0 to {}", c.only, runs.size() - 1));
  }

  if (c.dry_run && !c.slurm) {
    for (std::size_t i = 0; i < runs.size(); ++i) {
      std::string why;
      const bool complete = gaitopt::run_is_complete(runs[i], out, &why);
      std::printf("%3zu  %-70s %s\n", i, runs[i].id.c_str(), complete ? "complete" : ("pending: " + why).c_str());
    }
    return 0;
  }
  // One sweep at a time per folder; a Slurm array's tasks share it.
  const gaitopt::SweepFolder folder(out, c.only >= 0 ? gaitopt::SweepFolder::Use::kWithOtherTasks
                                                     : gaitopt::SweepFolder::Use::kAlone,
                                    c.overwrite);

  if (c.slurm) {
    std::vector<int> pending;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      if (c.force || !gaitopt::run_is_complete(runs[i], out)) pending.push_back(static_cast<int>(i));
    }
    if (pending.empty()) {
      std::printf("%s: every run is complete; nothing to submit (gaitopt sweep --collect writes the tables)\n",
                  sweep.name.c_str());
      return 0;
    }
    const std::string script = (fs::path(out) / "sweep.sbatch").string();
    gaitopt::write_file_atomically(script, gaitopt::slurm_array_script(sweep, pending, out, self,
                                                                        c.slurm_options));
    if (c.dry_run) {
      std::printf("%s: %zu runs pending; batch script %s (not submitted)\n", sweep.name.c_str(), pending.size(),
                  script.c_str());
      return 0;
    }
    const auto [array_id, collect_id] = gaitopt::submit_to_slurm(sweep, out, self, c.slurm_options);
    std::printf("%s: submitted array job %s (%zu runs) and collecting job %s; results in %s\n",
                sweep.name.c_str(), array_id.c_str(), pending.size(), collect_id.c_str(), out.c_str());
    return 0;
  }

  std::vector<gaitopt::RunState> states;
  if (c.collect) {
    states = gaitopt::read_run_states(runs, out);
    for (std::size_t i = 0; i < runs.size(); ++i) {
      if (states[i].state == "not_run" && gaitopt::run_is_complete(runs[i], out)) states[i].state = "reused";
    }
  } else {
    gaitopt::install_sweep_signal_handlers();
    gaitopt::SweepOptions o;
    o.out_dir = out;
    o.gaitopt_binary = self;
    o.jobs = c.jobs > 0 ? c.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    o.force = c.force;
    o.run_timeout_s = c.run_timeout_s >= 0 ? c.run_timeout_s : sweep.run_timeout_s;
    if (c.only >= 0) o.only = c.only;
    o.message = [](const std::string& m) { std::fprintf(stderr, "%s\n", m.c_str()); };
    states = gaitopt::run_sweep(runs, o);
    if (c.only >= 0) {
      const auto& s = states[static_cast<std::size_t>(c.only)];
      std::printf("%s: %s\n", runs[static_cast<std::size_t>(c.only)].id.c_str(), s.state.c_str());
      return s.state == "solved" || s.state == "reused" ? 0 : 1;
    }
  }
  const auto rows = gaitopt::collect_rows(runs, states, out);
  gaitopt::write_sweep_report(sweep, rows, out);
  int converged = 0;
  for (const auto& r : rows) converged += r.success;
  std::printf("%s: %d of %zu runs converged; %s/summary.md, runs.csv, sweep.json\n", sweep.name.c_str(), converged,
              rows.size(), out.c_str());
  return converged == static_cast<int>(rows.size()) ? 0 : 1;
}

}  // namespace gaitopt_app
