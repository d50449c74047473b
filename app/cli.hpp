#pragma once
// The gaitopt command line: every subcommand, parsed and run, outcomes mapped to exit codes
// (app/exit_codes.hpp). main() is one call of run_cli; the test build's command passes hooks.

#include "core/solve/solve_result.hpp"

namespace gaitopt_app {

/// Parses `argv` and runs the subcommand it names. `hooks` reach every solve (tests only).
int run_cli(int argc, char** argv, const gaitopt::SolveHooks& hooks = {});

}  // namespace gaitopt_app
