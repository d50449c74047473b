#include "app/compare_command.hpp"

#include <cstdio>

#include "app/exit_codes.hpp"
#include "core/report/compare_reports.hpp"

namespace gaitopt_app {

CompareCommand& add_compare_command(CLI::App& app) {
  static CompareCommand c;
  c.command = app.add_subcommand(
      "compare",
      "Compare two reports or two sweeps by their metrics.json: print the metrics that differ "
      "(A, B, relative change, tolerance, verdict) and one line per run (docs/compare.md)");
  c.command
      ->add_option("A", c.a,
                   "The reference: a report folder, a metrics.json file or a sweep folder "
                   "(runs/<run id>/ report folders)")
      ->type_name("PATH")
      ->required();
  c.command
      ->add_option("B", c.b,
                   "The run(s) to check, of A's kind; sweeps are matched by run id: a run "
                   "missing from B regresses, a run only in B is noted")
      ->type_name("PATH")
      ->required();
  c.command
      ->add_option("--tolerance", c.tolerances,
                   "KEY one of objective (relative change, either direction; default 1e-4), "
                   "iterations (relative increase; default 0.1), r2 (ABSOLUTE drop of an R² "
                   "under results; default 0.01) (repeatable)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  c.command
      ->add_option("--timing", c.timing,
                   "Also compare timings: regression when B's timing_s.total > FACTOR × A's "
                   "(default: timings are not compared)")
      ->type_name("FACTOR")
      ->check(CLI::PositiveNumber);
  c.command->add_option("--format", c.format, "md: Markdown table; json: a JSON document")
      ->check(CLI::IsMember({"md", "json"}))
      ->capture_default_str();
  c.command->footer(
      std::string(
          "Regressions:\n"
          "  solver.success true -> false, or solver.status changed from a success status\n"
          "  problem.variables, equality_constraints, inequality_constraints, jacobian_nonzeros: "
          "any change\n"
          "  solver.objective: relative change beyond the objective tolerance, either direction\n"
          "  solver.iterations: relative increase beyond the iterations tolerance (fewer never "
          "regress)\n"
          "  an R² under results (keys r2, r2_mean, the r2 maps; not r2_sd): a drop beyond the r2\n"
          "    tolerance, which is absolute\n"
          "  timing_s.total, with --timing only: B > FACTOR x A\n"
          "Other results numbers and context (backend, linear solver, spec_hash) are shown when "
          "they\ndiffer and never regress.\n\n"
          "Examples:\n"
          "  gaitopt compare reports/pendulum2 reports/pendulum2_new\n"
          "  gaitopt compare sweeps/before sweeps/after --tolerance objective=1e-6 --timing 1.5\n\n"
          "Exit codes:\n"
          "  0  every metric within tolerance\n"
          "  1  a metric regressed, or a run of A is missing from B\n"
          "  2  bad input: a missing path, invalid JSON, a folder that is neither a report nor a "
          "sweep,\n"
          "     a report compared with a sweep, an unknown tolerance key\n") +
      kInternalErrorLine);
  return c;
}

int run_compare_command(const CompareCommand& c) {
  gaitopt::CompareOptions options;
  for (const std::string& t : c.tolerances) gaitopt::set_compare_tolerance(options, t);
  if (c.timing > 0) options.timing = c.timing;
  const gaitopt::Comparison comparison = gaitopt::compare_reports(c.a, c.b, options);
  std::fputs((c.format == "json" ? comparison.json() : comparison.markdown()).c_str(), stdout);
  return comparison.regressed() ? kNotConverged : kSolved;
}

}  // namespace gaitopt_app
