#include "app/cli.hpp"

#include <sys/resource.h>

#include <cstdio>
#include <exception>
#include <new>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "app/compare_command.hpp"
#include "app/exit_codes.hpp"
#include "app/model_commands.hpp"
#include "app/spec_commands.hpp"
#include "app/sweep_command.hpp"
#include "core/common/error.hpp"
#include "core/problems/registry.hpp"
#include "core/run/memory_estimate.hpp"

namespace gaitopt_app {
namespace {

std::string top_footer() {
  std::string text = "\nProblems (the spec's `problem:`):\n";
  for (const gaitopt::ProblemType& t : gaitopt::problem_types()) {
    text += fmt::format("  {:<13} {}\n", t.name, t.summary);
  }
  return text +
         "\nEach command's --help has its examples and exit codes, e.g. gaitopt solve --help.\n"
         "Start with:\n"
         "  gaitopt solve specs/predictive2d/walk.yaml      # the seed paper's 2D walk\n"
         "  gaitopt sweep specs/sweeps/quick.yaml -j 2      # eight pendulum runs, one table\n\n"
         "Exit codes (every command):\n"
         "  0  done: solved, valid, within tolerance\n"
         "  1  not converged, interrupted, or a check failed (a solve's report is still written)\n"
         "  2  bad input: spec, data file, option or missing solver library (nothing solved);\n"
         "     not enough memory for the problem\n" +
         kInternalErrorLine;
}

// What an allocation that failed says: the limits this process runs under.
std::string out_of_memory_message() {
  const std::optional<double> available = gaitopt::available_memory_bytes();
  struct rlimit as {};
  const bool limited = ::getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY;
  return fmt::format(
      "out of memory: an allocation failed{}{}; use fewer intervals or more memory (ulimit -v, "
      "Slurm --mem)",
      limited ? fmt::format(" under an address-space limit of {} (ulimit -v)",
                            gaitopt::memory_text(static_cast<double>(as.rlim_cur)))
              : "",
      available ? fmt::format("; {} is available now", gaitopt::memory_text(*available)) : "");
}

}  // namespace

int run_cli(int argc, char** argv, const gaitopt::SolveHooks& hooks) {
  CLI::App app{
      "gaitopt — trajectory optimization of human movement by direct collocation and IPOPT.\n"
      "A YAML spec describes the problem, its transcription, derivatives and solver "
      "(docs/spec.md); each solve writes a report folder (docs/reports.md).",
      "gaitopt"};
  app.set_version_flag("--version", std::string("gaitopt ") + GAITOPT_VERSION);
  app.footer(top_footer());
  app.require_subcommand(1);

  SpecCommands& spec = add_spec_commands(app);
  ModelCommands& model = add_model_commands(app);
  SweepCommand& sweep = add_sweep_command(app);
  CompareCommand& compare = add_compare_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kSolved : kBadInput;
  }

  try {
    if (const int code = run_spec_command(spec, argv, hooks); code >= 0) return code;
    if (const int code = run_model_command(model); code >= 0) return code;
    if (sweep.command->parsed()) return run_sweep_command(sweep);
    if (compare.command->parsed()) return run_compare_command(compare);
  } catch (const gaitopt::Error& e) {
    std::fprintf(stderr, "gaitopt: error: %s\n", e.what());
    return kBadInput;
  } catch (const std::bad_alloc&) {
    // The problem is too large for the memory this process may use, not a bug.
    std::fprintf(stderr, "gaitopt: error: %s\n", out_of_memory_message().c_str());
    return kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gaitopt: internal error: %s\n", e.what());
    return kInternalError;
  }
  return kInternalError;
}

}  // namespace gaitopt_app
