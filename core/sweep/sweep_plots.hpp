#pragma once
// The sweep report's plots (core/sweep/plots/*.gp): CPU time and iterations per run, and the
// first compared metric's ratios as bars with ± SD.

#include <string>
#include <vector>

#include "core/sweep/sweep_report.hpp"

namespace gaitopt {

/// Writes plots_dir/{runs.dat, ratios.dat, plots.gp} and runs gnuplot there; false (and a
/// note) when gnuplot is missing or fails.
bool write_sweep_plots(const SweepSpec& sweep, const std::vector<SweepRow>& rows,
                       const std::vector<ComparisonGroup>& groups, const std::string& plots_dir,
                       std::vector<std::string>& notes);

}  // namespace gaitopt
