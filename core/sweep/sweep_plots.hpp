#pragma once
// The sweep report's plots (core/sweep/plots/*.gp): CPU time and iterations per run, and the
// first compared metric's ratios as bars with ± SD.

#include <string>
#include <vector>

#include "core/sweep/sweep_report.hpp"

namespace gaitopt {

/// The gnuplot script of plots/runs.png (core/sweep/plots/runs.gp filled in): one row per run,
/// its height growing with the runs, the margin fitting the longest run id.
std::string sweep_runs_plot_script(const SweepSpec& sweep, const std::vector<SweepRow>& rows);

/// Writes plots_dir/{runs.dat, ratios.dat, plots.gp} and runs gnuplot there; false (and a
/// note) when gnuplot is missing or fails.
bool write_sweep_plots(const SweepSpec& sweep, const std::vector<SweepRow>& rows,
                       const std::vector<ComparisonGroup>& groups, const std::string& plots_dir,
                       std::vector<std::string>& notes);

}  // namespace gaitopt
