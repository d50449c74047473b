#include "app/spec_commands.hpp"

#include <algorithm>

#include <csignal>
#include <cstdio>
#include <functional>

#include <unistd.h>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "app/exit_codes.hpp"
#include "app/process_setup.hpp"
#include "core/common/cpu_timer.hpp"
#include "core/common/stop_request.hpp"
#include "core/report/option_listing.hpp"
#include "core/run/check_derivatives.hpp"
#include "core/run/memory_estimate.hpp"
#include "core/run/solve.hpp"

namespace gaitopt_app {
namespace {

// Prints one line per IPOPT iteration, at most every 0.5 s (always the first).
class ProgressPrinter {
 public:
  explicit ProgressPrinter(bool quiet) : quiet_(quiet) {}
  void operator()(const gaitopt::IterationInfo& it) {
    if (quiet_) return;
    if (it.finish && !in_finish_) {
      std::fprintf(stderr, "  ----- from here IPOPT has the exact Hessian (solver.finish) -----\n");
      in_finish_ = true;
      printed_ = false;  // the finish's first iteration is always shown
    }
    const double now = gaitopt::wall_seconds();
    if (printed_ && now - last_ < 0.5) return;
    if (!printed_) std::fprintf(stderr, "  %5s  %-14s  %-9s  %-9s\n", "iter", "objective",
                                "inf_pr", "inf_du");
    std::fprintf(stderr, "  %5d%s %-14.8e  %-9.2e  %-9.2e\n", it.iteration,
                 it.restoration ? "r" : " ", it.objective, it.inf_pr, it.inf_du);
    printed_ = true;
    last_ = now;
  }

 private:
  bool quiet_;
  bool printed_ = false;
  bool in_finish_ = false;
  double last_ = 0;
};

// First Ctrl-C or SIGTERM: stop (the set-up at once, ending a running compiler; a solve after
// its current iteration) and write the report. Second: quit now.
extern "C" void on_interrupt(int signal_number) {
  gaitopt::request_stop();
  std::signal(signal_number, SIG_DFL);
  const char msg[] = "\ngaitopt: interrupted; stopping (a solve after its current iteration) and "
                     "writing the report (press Ctrl-C again to quit at once)\n";
  [[maybe_unused]] auto n = write(2, msg, sizeof msg - 1);
}

int run_solve(const SpecCommands& c, char** argv, const gaitopt::SolveHooks& hooks) {
  const gaitopt::Spec spec = gaitopt::load_spec(c.spec_file, c.sets);
  restart_on_blas(spec.solver.blas, argv, fmt::format("{}: solver.blas", spec.file));
  prepare_process_for_solving();
  const std::string dir = c.out_dir.empty() ? spec.output.dir : c.out_dir;
  if (!c.quiet) {
    fmt::print(stderr, "gaitopt: solving {} ({}, {} intervals, derivatives {}, {}, {})\n",
               c.spec_file, spec.problem, spec.transcription.intervals,
               gaitopt::enum_name(spec.derivatives), gaitopt::enum_name(spec.solver.linear_solver),
               gaitopt::enum_name(spec.solver.hessian));
  }
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  gaitopt::SolveObservers observers;
  observers.progress = ProgressPrinter(c.quiet);
  observers.message = [quiet = c.quiet](const std::string& text) {
    if (!quiet) std::fprintf(stderr, "gaitopt: %s\n", text.c_str());
  };
  observers.hooks = hooks;
  const auto outcome = gaitopt::solve_spec(spec, dir, observers, c.overwrite);
  const auto& r = outcome.record.result;
  if (!r.callback_error.empty()) std::fprintf(stderr, "gaitopt: %s\n", r.callback_error.c_str());
  if (r.status == "Interrupted_During_Setup") {
    std::printf("%s: %s; report in %s\n", spec.name.c_str(), outcome.record.notes.back().c_str(),
                dir.c_str());
    return kNotConverged;
  }
  std::printf("%s: %s after %d iterations, objective %.10g, %.3f s CPU; report in %s\n",
              spec.name.c_str(), r.status.c_str(), r.iterations, r.objective, r.cpu_total,
              dir.c_str());
  if (r.status == "Insufficient_Memory") {  // MUMPS's or IPOPT's own allocation failed
    const auto& notes = outcome.record.notes;
    const auto said = std::find_if(notes.begin(), notes.end(),
                                   [](const std::string& n) { return n.rfind("out of memory", 0) == 0; });
    std::fprintf(stderr, "gaitopt: error: %s\n",
                 said != notes.end() ? said->c_str() : "out of memory during the solve (IPOPT: Insufficient_Memory)");
    return kBadInput;
  }
  return r.success ? kSolved : kNotConverged;
}

int run_validate(const SpecCommands& c) {
  const gaitopt::Spec spec = gaitopt::load_spec(c.spec_file, c.sets);
  gaitopt::check_solvable(spec);
  const gaitopt::MemoryEstimate memory = gaitopt::estimate_solve_memory(spec);
  std::printf("%s: valid (%lld variables, %lld constraints; a solve needs about %.2f GiB of "
              "memory)\n%s\n",
              c.spec_file.c_str(), static_cast<long long>(memory.variables),
              static_cast<long long>(memory.constraints), memory.bytes / (1024.0 * 1024 * 1024),
              gaitopt::effective_spec_yaml(spec).c_str());
  return kSolved;
}

int run_check_derivatives(const SpecCommands& c) {
  const gaitopt::Spec spec = gaitopt::load_spec(c.spec_file, c.sets);
  const gaitopt::DerivativeCheck check = gaitopt::check_derivatives(spec, c.points, c.seed);
  std::printf("%s: derivatives of %s against %s\n\n%s\n%s\n", c.spec_file.c_str(),
              fmt::format("{}", fmt::join(check.backends, ", ")).c_str(), check.reference.c_str(),
              check.table().c_str(), check.ok() ? "all within tolerance" : "OUT OF TOLERANCE");
  return check.ok() ? kSolved : kNotConverged;
}

int run_options() {
  gaitopt::SharedOptions defaults;
  std::fputs(gaitopt::options_markdown([&](gaitopt::OptionVisitor& v) { defaults.visit_all(v); })
                 .c_str(),
             stdout);
  return kSolved;
}

void add_set_option(CLI::App* command, std::vector<std::string>& sets, const char* text) {
  command->add_option("--set", sets, text)->type_name("KEY.PATH=VALUE")->allow_extra_args(false);
}

}  // namespace

SpecCommands& add_spec_commands(CLI::App& app) {
  static SpecCommands c;
  c.solve = app.add_subcommand("solve", "Solve the problem of a spec and write its report");
  c.solve->add_option("SPEC", c.spec_file, "YAML problem spec")->required();
  c.solve->add_option("-o,--output", c.out_dir, "Report folder (default: the spec's output.dir)");
  add_set_option(c.solve, c.sets,
                 "Override a spec key, e.g. --set solver.tol=1e-8 or --set "
                 "initial_guess.number=3 (repeatable)");
  c.solve->add_flag("-q,--quiet", c.quiet, "No progress lines, only the final result line");
  c.solve->add_flag("--overwrite", c.overwrite,
                    "Write the report into a folder that holds other files (refused otherwise; "
                    "the files of an earlier gaitopt report there are always replaced)");
  c.solve->footer(std::string(
      "Progress: one line per IPOPT iteration, at most every 0.5 s (-q: none). Ctrl-C or "
      "SIGTERM stops\nafter the current iteration and writes the report; a second one quits at "
      "once.\n\n"
      "Report: written into OUT/.gaitopt-staging/ (IPOPT's log is there while it solves) and\n"
      "moved into OUT when every file is written, metrics.json last; until then OUT keeps its\n"
      "previous report. One solve at a time per folder: a second is refused, naming the first.\n\n"
      "Examples:\n"
      "  gaitopt solve specs/predictive2d/walk.yaml\n"
      "  gaitopt solve specs/pendulum/pendulum3.yaml -o reports/p3_ig4 --set initial_guess.number=4\n"
      "  gaitopt solve specs/tracking3d/track_ig2.yaml --set codegen.compiler=libtcc\n"
      "  gaitopt solve specs/predictive2d/walk.yaml --set solver.blas=openblas -q\n\n"
      "Exit codes:\n"
      "  0  solved (IPOPT converged)\n"
      "  1  not converged or interrupted (the report is still written, with IPOPT's status)\n"
      "  2  bad input: spec, data file, option, missing solver library, mesh too large; an\n"
      "     output folder that cannot be written or is in use; a report file that could not be\n"
      "     written (disk full, file-size limit: the previous report is kept)\n") +
      kInternalErrorLine);

  c.validate = app.add_subcommand(
      "validate",
      "Check a spec (and the solver it names) without solving; print the problem's size, the "
      "memory a solve needs and the effective spec with every default filled in");
  c.validate->add_option("SPEC", c.spec_file, "YAML problem spec")->required();
  add_set_option(c.validate, c.sets, "Override a spec key (as for solve)");
  c.validate->footer(std::string("Examples:\n"
                                 "  gaitopt validate specs/pendulum/pendulum10.yaml\n"
                                 "  gaitopt validate specs/tracking3d/track.yaml --set "
                                 "transcription.intervals=100\n\n"
                                 "Exit codes:\n"
                                 "  0  valid\n"
                                 "  2  not: the message names the file, line, key and the valid "
                                 "choices\n") +
                     kInternalErrorLine);

  c.check = app.add_subcommand(
      "check-derivatives",
      "Compare every derivative backend with the interpreter (vm) on the spec's kernels: values, "
      "gradient, Jacobian and Hessian at the initial guess and at random points within bounds");
  c.check->add_option("SPEC", c.spec_file, "YAML problem spec")->required();
  c.check->add_option("--points", c.points, "Random points besides the initial guess")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  c.check->add_option("--seed", c.seed, "Seed of the random points")->capture_default_str();
  add_set_option(c.check, c.sets, "Override a spec key (as for solve)");
  c.check->footer(std::string("Tolerance: normwise relative 1e-9 (fd: 1e-5).\n\n"
                              "Example:\n"
                              "  gaitopt check-derivatives specs/predictive2d/walk.yaml --points 5\n\n"
                              "Exit codes:\n"
                              "  0  every backend agrees within tolerance\n"
                              "  1  a block is out of tolerance (the table says which)\n"
                              "  2  bad input\n") +
                  kInternalErrorLine);

  c.options = app.add_subcommand(
      "options",
      "List every key a spec shares whatever its problem (transcription, derivatives, codegen, "
      "solver, output): type, default, valid values and meaning, as a Markdown table (the one in "
      "docs/spec.md); the problems' own keys are in docs/spec.md");
  c.options->footer("Example:\n  gaitopt options | less\n");
  return c;
}

int run_spec_command(const SpecCommands& c, char** argv, const gaitopt::SolveHooks& hooks) {
  if (c.solve->parsed()) return run_solve(c, argv, hooks);
  if (c.validate->parsed()) return run_validate(c);
  if (c.check->parsed()) return run_check_derivatives(c);
  if (c.options->parsed()) return run_options();
  return -1;
}

}  // namespace gaitopt_app
