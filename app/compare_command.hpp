#pragma once
// `gaitopt compare`: two reports or two sweeps by their metrics (docs/compare.md).

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace gaitopt_app {

struct CompareCommand {
  CLI::App* command = nullptr;
  std::string a, b, format = "md";
  std::vector<std::string> tolerances;
  double timing = 0;
};

/// Adds the subcommand to `app`; the returned object receives the parsed options.
CompareCommand& add_compare_command(CLI::App& app);

/// 0 when every metric is within tolerance, 1 on a regression; gaitopt::Error for bad input.
int run_compare_command(const CompareCommand& c);

}  // namespace gaitopt_app
