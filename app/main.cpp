// gaitopt command line: parse arguments, call core, map outcomes to exit codes.

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "core/common/cpu_timer.hpp"
#include "core/common/error.hpp"
#include "core/problems/registry.hpp"
#include "core/io/model_file.hpp"
#include "core/io/motion_file.hpp"
#include "core/io/osim_import.hpp"
#include "core/io/surrogate_file.hpp"
#include "app/sweep_command.hpp"
#include "core/report/compare_reports.hpp"
#include "core/report/option_listing.hpp"
#include "core/run/check_derivatives.hpp"
#include "core/run/eval_paths.hpp"
#include "core/run/solve_spec.hpp"
#include "core/run/memory_estimate.hpp"
#include "core/solve/blas_choice.hpp"
#include "core/common/stop_request.hpp"

namespace {

char** g_argv = nullptr;  // for restarting on another BLAS (solver.blas)

constexpr int kSolved = 0;
constexpr int kNotConverged = 1;
constexpr int kBadInput = 2;
constexpr int kInternalError = 3;

const char* kExitCodes =
    "Exit codes:\n"
    "  0  solved (IPOPT converged)\n"
    "  1  the solver did not converge (the report is still written, with the status)\n"
    "  2  bad input: spec, data file, option or missing solver library (nothing solved)\n"
    "  3  internal error in gaitopt (please report it)\n";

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

int run_solve(const std::string& spec_file, const std::string& out_dir,
              const std::vector<std::string>& sets, bool quiet, bool overwrite) {
  const gaitopt::Spec spec = gaitopt::load_spec(spec_file, sets);
  gaitopt::reexec_for_blas(spec.solver.blas, g_argv,
                           fmt::format("{}: solver.blas", spec.file));
  const std::string dir = out_dir.empty() ? spec.output.dir : out_dir;
  if (!quiet) {
    fmt::print(stderr, "gaitopt: solving {} ({}, {} intervals, derivatives {}, {}, {})\n",
               spec_file, spec.problem, spec.transcription.intervals, enum_name(spec.derivatives),
               enum_name(spec.solver.linear_solver), enum_name(spec.solver.hessian));
  }
  ProgressPrinter printer(quiet);
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  const auto message = [quiet](const std::string& text) {
    if (!quiet) std::fprintf(stderr, "gaitopt: %s\n", text.c_str());
  };
  const auto outcome = gaitopt::solve_spec(spec, dir, std::ref(printer), message, overwrite);
  const auto& r = outcome.record.result;
  if (!r.callback_error.empty()) std::fprintf(stderr, "gaitopt: %s\n", r.callback_error.c_str());
  if (r.status == "Interrupted_During_Setup") {
    std::printf("%s: %s; report in %s\n", spec.name.c_str(),
                outcome.record.notes.back().c_str(), dir.c_str());
    return kNotConverged;
  }
  std::printf("%s: %s after %d iterations, objective %.10g, %.3f s CPU; report in %s\n",
              spec.name.c_str(), r.status.c_str(), r.iterations, r.objective, r.cpu_total,
              dir.c_str());
  return r.success ? kSolved : kNotConverged;
}

int run_check_derivatives(const std::string& spec_file, const std::vector<std::string>& sets,
                          int points, unsigned seed) {
  const gaitopt::Spec spec = gaitopt::load_spec(spec_file, sets);
  const gaitopt::DerivativeCheck check = gaitopt::check_derivatives(spec, points, seed);
  std::printf("%s: derivatives of %s against %s\n\n%s\n%s\n", spec_file.c_str(),
              fmt::format("{}", fmt::join(check.backends, ", ")).c_str(), check.reference.c_str(),
              check.table().c_str(), check.ok() ? "all within tolerance" : "OUT OF TOLERANCE");
  return check.ok() ? kSolved : kNotConverged;
}

int run_import_osim(const std::string& osim, const std::string& out) {
  const gaitopt::OsimImport imp = gaitopt::import_osim(osim);
  for (const auto& m : imp.messages) {
    const std::string who = m.component.empty() ? m.type : m.type + " '" + m.component + "'";
    std::fprintf(stderr, "%s:%d: %s: %s: %s\n", osim.c_str(), m.line,
                 m.severity == gaitopt::ImportMessage::Severity::kError ? "error" : "warning",
                 who.c_str(), m.what.c_str());
  }
  const gaitopt::ModelFile file{imp.model, imp.muscles, imp.contacts, imp.actuators};
  gaitopt::write_model_yaml(file, out, std::filesystem::path(osim).filename().string());
  const auto with_activation = std::count_if(imp.actuators.begin(), imp.actuators.end(),
                                             [](const auto& a) { return a.activation_dynamics; });
  const std::string activation =
      with_activation > 0 ? fmt::format(" ({} with activation dynamics)", with_activation) : "";
  std::printf("%s (OpenSim %s): %zu bodies, %zu joints, %zu coordinates (%zu degrees of freedom), "
              "%zu muscles, %zu contact spheres, %zu coordinate actuators%s -> %s\n",
              osim.c_str(), imp.format.c_str(), imp.model.bodies.size(), imp.model.joints.size(),
              imp.model.coordinates.size(), imp.model.dofs().size(), imp.muscles.size(),
              imp.contacts.size(), imp.actuators.size(), activation.c_str(), out.c_str());
  return 0;
}

int run_fit_surrogates(const std::string& osim, const std::string& out, int samples,
                       const std::string& ranges_file, double margin_deg) {
  const gaitopt::ModelFile imp = gaitopt::load_model(osim);
  // Candidates: every coordinate but those of the floating base (the joint on ground).
  std::vector<int> candidates;
  for (std::size_t i = 0; i < imp.model.coordinates.size(); ++i) {
    bool base = false;
    for (const auto& j : imp.model.joints) {
      if (j.parent >= 0) continue;
      for (const auto& ax : j.axes) base |= ax.function.coordinate == static_cast<int>(i);
    }
    if (!base && !imp.model.coordinates[i].locked) candidates.push_back(static_cast<int>(i));
  }
  gaitopt::SurrogateFitOptions options;
  options.samples = samples;
  if (!ranges_file.empty()) {
    // Sample where the motion goes: each coordinate's range in the file, widened by a margin,
    // within the model's range.
    const gaitopt::MotionTable motion = gaitopt::read_motion_table(ranges_file);
    for (std::size_t i = 0; i < imp.model.coordinates.size(); ++i) {
      const auto& co = imp.model.coordinates[i];
      const int col = motion.column(co.name);
      if (col < 0 || motion.rows.empty()) continue;
      const double to_model = co.rotational && motion.in_degrees ? M_PI / 180 : 1.0;
      double lo = 1e300, hi = -1e300;
      for (const auto& row : motion.rows) {
        lo = std::min(lo, row[col] * to_model);
        hi = std::max(hi, row[col] * to_model);
      }
      const double margin = co.rotational ? margin_deg * M_PI / 180 : 0.05;
      options.ranges[static_cast<int>(i)] = {std::max(co.range_min, lo - margin), std::min(co.range_max, hi + margin)};
    }
  }
  std::vector<gaitopt::MuscleSurrogate> fits;
  int within = 0;
  for (const auto& mu : imp.muscles) {
    fits.push_back(gaitopt::fit_surrogate(imp.model, mu, candidates, options));
    bool ok = fits.back().rms_length <= options.tolerance;
    for (double r : fits.back().rms_moment_arm) ok = ok && r <= options.tolerance;
    within += ok;
  }
  const std::string origin = std::filesystem::path(osim).filename().string();
  gaitopt::write_surrogates_yaml(out, origin, imp.model, fits);
  const std::string report = gaitopt::surrogate_fit_report(imp.model, fits);
  std::ofstream(out + ".md") << "# Surrogate fit of " << origin << "\n\n" << report;
  std::printf("%s%s: %d of %zu muscles within %.0f mm RMS -> %s (report %s.md)\n", report.c_str(),
              origin.c_str(), within, fits.size(), 1e3 * options.tolerance, out.c_str(), out.c_str());
  return within == static_cast<int>(fits.size()) ? 0 : 1;
}

int run_eval_paths(const std::string& osim, const std::string& coordinates,
                   const std::string& surrogate_file, const std::string& out) {
  const gaitopt::ModelFile imp = gaitopt::load_model(osim);
  const gaitopt::MotionTable input = gaitopt::read_motion_table(coordinates);
  std::vector<gaitopt::MuscleSurrogate> surrogates;
  if (!surrogate_file.empty()) surrogates = gaitopt::read_surrogates_yaml(surrogate_file, imp.model, imp.muscles);
  const gaitopt::PathTable t =
      gaitopt::evaluate_paths(imp, input, surrogate_file.empty() ? nullptr : &surrogates);
  gaitopt::write_path_table_csv(out, t);
  std::printf("%s: %zu rows x %zu columns (%s) -> %s\n", coordinates.c_str(), t.rows.size(),
              t.columns.size(), surrogate_file.empty() ? "path geometry" : "surrogates", out.c_str());
  return 0;
}

int run_validate(const std::string& spec_file, const std::vector<std::string>& sets) {
  const gaitopt::Spec spec = gaitopt::load_spec(spec_file, sets);
  gaitopt::check_solvable(spec);
  const gaitopt::MemoryEstimate memory = gaitopt::estimate_solve_memory(spec);
  std::printf("%s: valid (%lld variables, %lld constraints; a solve needs about %.2f GiB of memory)\n%s\n",
              spec_file.c_str(), static_cast<long long>(memory.variables),
              static_cast<long long>(memory.constraints), memory.bytes / (1024.0 * 1024 * 1024),
              gaitopt::effective_spec_yaml(spec).c_str());
  return 0;
}

int run_options() {
  gaitopt::SharedOptions defaults;
  std::fputs(gaitopt::options_markdown([&](gaitopt::OptionVisitor& v) { defaults.visit_all(v); })
                 .c_str(),
             stdout);
  return 0;
}

int run_compare(const std::string& a, const std::string& b, const std::vector<std::string>& tolerances,
                double timing, const std::string& format) {
  gaitopt::CompareOptions options;
  for (const std::string& t : tolerances) gaitopt::set_compare_tolerance(options, t);
  if (timing > 0) options.timing = timing;
  const gaitopt::Comparison c = gaitopt::compare_reports(a, b, options);
  std::fputs((format == "json" ? c.json() : c.markdown()).c_str(), stdout);
  return c.regressed() ? kNotConverged : kSolved;
}

}  // namespace

int main(int argc, char** argv) {
  g_argv = argv;
  CLI::App app{
      "gaitopt — trajectory optimization of human movement by direct collocation and IPOPT.\n"
      "A YAML spec describes the problem, its transcription, derivatives and solver "
      "(docs/spec.md); each solve writes a report folder (docs/reports.md).",
      "gaitopt"};
  app.set_version_flag("--version", std::string("gaitopt ") + GAITOPT_VERSION);
  std::string problems = "\nProblems (the spec's `problem:`):\n";
  for (const gaitopt::ProblemType& t : gaitopt::problem_types()) {
    problems += fmt::format("  {:<13} {}\n", t.name, t.summary);
  }
  app.footer(problems + std::string("\nExamples:\n"
                         "  gaitopt solve specs/pendulum/pendulum3.yaml\n"
                         "  gaitopt solve specs/pendulum/pendulum3.yaml -o reports/p3_ig4 "
                         "--set initial_guess.number=4\n"
                         "  gaitopt solve specs/predictive2d/walk.yaml\n"
                         "  gaitopt solve specs/tracking3d/track_ig2.yaml --set codegen.compiler=libtcc\n"
                         "  gaitopt validate specs/pendulum/pendulum10.yaml\n"
                         "  gaitopt sweep specs/sweeps/quick.yaml -j 2\n"
                         "  gaitopt compare reports/pendulum2 reports/pendulum2_new\n\n") +
             kExitCodes);
  app.require_subcommand(1);

  std::string spec_file, out_dir;
  std::vector<std::string> sets;
  bool quiet = false, overwrite = false;

  CLI::App* solve = app.add_subcommand("solve", "Solve the problem of a spec and write its report");
  solve->add_option("SPEC", spec_file, "YAML problem spec")->required();
  solve->add_option("-o,--output", out_dir, "Report folder (default: the spec's output.dir)");
  solve->add_option("--set", sets,
                    "Override a spec key, e.g. --set solver.tol=1e-8 or "
                    "--set initial_guess.number=3 (repeatable)")
      ->allow_extra_args(false);
  solve->add_flag("-q,--quiet", quiet, "No progress lines, only the final result line");
  solve->add_flag("--overwrite", overwrite,
                  "Write the report into a folder that holds other files (refused otherwise; the "
                  "files of an earlier gaitopt report there are always replaced)");
  solve->footer(kExitCodes);

  CLI::App* validate =
      app.add_subcommand("validate", "Check a spec (and the solver it names) without solving");
  validate->add_option("SPEC", spec_file, "YAML problem spec")->required();
  validate->add_option("--set", sets, "Override a spec key (as for solve)")->allow_extra_args(false);

  int points = 3;
  unsigned seed = 1;
  CLI::App* check = app.add_subcommand(
      "check-derivatives",
      "Compare every derivative backend with the interpreter (vm) on the spec's kernels: values, "
      "gradient, Jacobian and Hessian at the initial guess and at random points within bounds; "
      "exit 0 when all agree within tolerance (normwise relative 1e-9, fd 1e-5), 1 otherwise");
  check->add_option("SPEC", spec_file, "YAML problem spec")->required();
  check->add_option("--points", points, "Random points besides the initial guess")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  check->add_option("--seed", seed, "Seed of the random points")->capture_default_str();
  check->add_option("--set", sets, "Override a spec key (as for solve)")->allow_extra_args(false);

  std::string osim_file, model_out;
  CLI::App* import = app.add_subcommand(
      "import-osim",
      "Convert an OpenSim model (.osim, 3.x or 4.x) into gaitopt's model YAML (docs/models.md). "
      "Imports bodies, joints and coordinates; lists every component it did not import");
  import->add_option("MODEL", osim_file, "OpenSim model file")->required()->check(CLI::ExistingFile);
  import->add_option("-o,--output", model_out, "Model YAML to write")->required();

  std::string surrogate_out = "surrogates.yaml";
  int fit_samples = 1500;
  CLI::App* fit = app.add_subcommand(
      "fit-surrogates",
      "Fit polynomial muscle-path surrogates (FORMULATION §2.7) to an OpenSim model's muscle "
      "geometry: per muscle, the coordinates it spans, order raised from 3 to 9 until the RMS "
      "errors of length and every moment arm are within 3 mm; writes coefficients and a report. "
      "Exit 1 when some muscle stays above 3 mm");
  fit->add_option("MODEL", osim_file, "gaitopt model YAML or OpenSim .osim")->required()->check(CLI::ExistingFile);
  fit->add_option("-o,--output", surrogate_out, "Coefficient file (YAML)")->capture_default_str();
  fit->add_option("--samples", fit_samples, "Samples per muscle")->check(CLI::Range(50, 1000000))->capture_default_str();
  std::string ranges_file;
  double margin_deg = 10;
  fit->add_option("--ranges", ranges_file,
                  "Sample each coordinate over its range in this motion (.mot/.sto or CSV with a "
                  "header of coordinate names) widened by --margin, instead of its full range")
      ->check(CLI::ExistingFile);
  fit->add_option("--margin", margin_deg, "Margin around --ranges [deg]")->capture_default_str();

  std::string coordinates_file, path_out, surrogate_in;
  CLI::App* eval_paths = app.add_subcommand(
      "eval-paths",
      "Muscle-tendon lengths and moment arms at given coordinates, from the path geometry or a "
      "surrogate file: columns lmt_<muscle> and ma_<muscle>_<coordinate> [m], one row per input row");
  eval_paths->add_option("MODEL", osim_file, "gaitopt model YAML or OpenSim .osim")->required()->check(CLI::ExistingFile);
  eval_paths->add_option("--coordinates", coordinates_file,
                         "CSV with a header of coordinate names (radians; others at their "
                         "defaults) or an OpenSim .mot/.sto")
      ->required()->check(CLI::ExistingFile);
  eval_paths->add_option("--surrogate", surrogate_in, "Surrogate file from fit-surrogates")->check(CLI::ExistingFile);
  eval_paths->add_option("-o,--output", path_out, "CSV to write")->required();

  CLI::App* options = app.add_subcommand(
      "options",
      "List every key a spec shares whatever its problem (transcription, derivatives, codegen, "
      "solver, output): type, default, valid values and meaning, as a Markdown table (the one in "
      "docs/spec.md)");

  gaitopt_app::SweepCommand& sweep = gaitopt_app::add_sweep_command(app);
  std::string compare_a, compare_b, compare_format = "md";
  std::vector<std::string> tolerances;
  double timing_factor = 0;
  CLI::App* compare = app.add_subcommand(
      "compare",
      "Compare two reports or two sweeps by their metrics.json: print the metrics that differ "
      "(A, B, relative change, tolerance, verdict) and one line per run; exit 1 when any "
      "regressed (docs/compare.md)");
  compare->add_option("A", compare_a,
                      "The reference: a report folder, a metrics.json file or a sweep folder "
                      "(runs/<run id>/ report folders)")
      ->type_name("PATH")
      ->required();
  compare->add_option("B", compare_b,
                      "The run(s) to check, of A's kind; sweeps are matched by run id: a run "
                      "missing from B regresses, a run only in B is noted")
      ->type_name("PATH")
      ->required();
  compare->add_option("--tolerance", tolerances,
                      "KEY one of objective (relative change, either direction; "
                      "default 1e-4), iterations (relative increase; default 0.1), r2 (ABSOLUTE "
                      "drop of an R² under results; default 0.01) (repeatable)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  compare->add_option("--timing", timing_factor,
                      "Also compare timings: regression when B's timing_s.total > FACTOR × A's "
                      "(default: timings are not compared)")
      ->type_name("FACTOR")
      ->check(CLI::PositiveNumber);
  compare->add_option("--format", compare_format, "md: Markdown table; json: a JSON document")
      ->check(CLI::IsMember({"md", "json"}))
      ->capture_default_str();
  compare->footer(
      "Regressions:\n"
      "  solver.success true -> false, or solver.status changed from a success status\n"
      "  problem.variables, equality_constraints, inequality_constraints, jacobian_nonzeros: any change\n"
      "  solver.objective: relative change beyond the objective tolerance, either direction\n"
      "  solver.iterations: relative increase beyond the iterations tolerance (fewer never regress)\n"
      "  an R² under results (keys r2, r2_mean, the r2 maps; not r2_sd): a drop beyond the r2\n"
      "    tolerance, which is absolute\n"
      "  timing_s.total, with --timing only: B > FACTOR x A\n"
      "Other results numbers and context (backend, linear solver, spec_hash) are shown when they\n"
      "differ and never regress.\n\n"
      "Examples:\n"
      "  gaitopt compare reports/pendulum2 reports/pendulum2_new\n"
      "  gaitopt compare sweeps/before sweeps/after --tolerance objective=1e-6 --timing 1.5\n\n"
      "Exit codes:\n"
      "  0  every metric within tolerance\n"
      "  1  a metric regressed, or a run of A is missing from B\n"
      "  2  bad input: a missing path, invalid JSON, a folder that is neither a report nor a sweep,\n"
      "     a report compared with a sweep, an unknown tolerance key\n"
      "  3  internal error in gaitopt (please report it)\n");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kBadInput;
  }

  try {
    if (solve->parsed()) return run_solve(spec_file, out_dir, sets, quiet, overwrite);
    if (sweep.command->parsed()) return gaitopt_app::run_sweep_command(sweep);
    if (validate->parsed()) return run_validate(spec_file, sets);
    if (check->parsed()) return run_check_derivatives(spec_file, sets, points, seed);
    if (import->parsed()) return run_import_osim(osim_file, model_out);
    if (eval_paths->parsed()) return run_eval_paths(osim_file, coordinates_file, surrogate_in, path_out);
    if (options->parsed()) return run_options();
    if (compare->parsed()) return run_compare(compare_a, compare_b, tolerances, timing_factor, compare_format);
    if (fit->parsed()) return run_fit_surrogates(osim_file, surrogate_out, fit_samples, ranges_file, margin_deg);
  } catch (const gaitopt::Error& e) {
    std::fprintf(stderr, "gaitopt: error: %s\n", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gaitopt: internal error: %s\n", e.what());
    return kInternalError;
  }
  return kInternalError;
}
