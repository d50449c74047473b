#pragma once
// The commands that take a problem spec: `solve`, `validate`, `check-derivatives`, and
// `options`, which lists the keys every spec shares.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/solve/solve_result.hpp"

namespace gaitopt_app {

struct SpecCommands {
  CLI::App *solve = nullptr, *validate = nullptr, *check = nullptr, *options = nullptr;
  std::string spec_file, out_dir;
  std::vector<std::string> sets;
  bool quiet = false, overwrite = false;
  int points = 3;
  unsigned seed = 1;
};

/// Adds the four subcommands to `app`; the returned object receives the parsed options.
SpecCommands& add_spec_commands(CLI::App& app);

/// Runs the one that was parsed (exit code), or returns -1 when none was. `argv` restarts the
/// process on another BLAS (solver.blas); `hooks` reach the solve (tests only).
int run_spec_command(const SpecCommands& c, char** argv, const gaitopt::SolveHooks& hooks);

}  // namespace gaitopt_app
