#include "core/run/solve.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fstream>

#include "core/common/cpu_timer.hpp"
#include "core/common/stop_request.hpp"
#include "core/ocp/radau_transcription.hpp"
#include "core/report/option_listing.hpp"
#include "core/run/memory_estimate.hpp"

#include "core/solve/derivative_backend.hpp"
#include "core/solve/blas_choice.hpp"
#include "core/solve/nlp_evaluator.hpp"

namespace gaitopt {
namespace fs = std::filesystem;

BackendOptions backend_options(const Spec& spec) {
  BackendOptions o;
  o.exact_hessian = needs_second_derivatives(spec.solver.hessian) || spec.solver.finish.enabled();
  o.codegen = spec.codegen;
  return o;
}

void check_solvable(const Spec& spec) {
  require_linear_solver_available(spec.solver.linear_solver,
                                  fmt::format("{}: solver.linear_solver", spec.file));
  check_ipopt_options(spec.solver);
  check_linear_system_available(spec.solver, spec.file);
  blas_folders(spec.solver.blas, fmt::format("{}: solver.blas", spec.file));  // installed?
  refuse_if_too_large(spec);
}

namespace {

// The files of a report, relative to its folder, one per line: what the next solve into the
// same folder removes first, so that no file of an earlier run is taken for this run's.
constexpr const char* kReportManifest = ".gaitopt-report";

// Refuses to write a report into a folder of other files (a data folder given as -o by
// mistake): one is acceptable when empty or when it holds a gaitopt report (its manifest, or
// the metrics.json of a report written before manifests existed).
void refuse_foreign_folder(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec) || fs::is_empty(dir, ec)) return;
  if (fs::exists(dir / kReportManifest) || fs::exists(dir / "metrics.json")) return;
  std::string example;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    example = e.path().filename().string();
    break;
  }
  throw Error(fmt::format("{}: the folder holds files that are not a gaitopt report (e.g. '{}'); "
                          "choose another output folder (-o) or pass --overwrite to write the "
                          "report beside them",
                          dir.string(), example));
}

void remove_previous_report(const fs::path& dir) {
  std::ifstream in(dir / kReportManifest);
  std::error_code ec;
  // metrics.json first: a run killed while removing leaves no earlier report looking complete.
  fs::remove(dir / "metrics.json", ec);
  for (std::string line; std::getline(in, line);) {
    const fs::path relative(line);
    if (line.empty() || relative.is_absolute() || line.find("..") != std::string::npos) continue;
    fs::remove(dir / relative, ec);
    // Folders the report made (plots/data, plots) go when they are empty.
    for (fs::path p = relative.parent_path(); !p.empty(); p = p.parent_path()) {
      if (!fs::is_empty(dir / p, ec) || !fs::remove(dir / p, ec)) break;
    }
  }
  fs::remove(dir / kReportManifest, ec);
}

// Lists the files written into `dir` since `start` (this run's report).
void write_report_manifest(const fs::path& dir, fs::file_time_type start) {
  std::vector<std::string> files;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (ec) break;
    if (!it->is_regular_file(ec) || it->path().filename() == kReportManifest) continue;
    if (it->last_write_time(ec) > start) files.push_back(fs::relative(it->path(), dir).generic_string());
  }
  if (std::find(files.begin(), files.end(), "metrics.json") == files.end()) files.push_back("metrics.json");
  std::ofstream out(dir / kReportManifest);
  for (const std::string& f : files) out << f << "\n";
}

void write_report(const std::string& output_dir, RunRecord& record, fs::file_time_type start) {
  // metrics.json last: sweeps take a report with it for complete (each file is written
  // under a temporary name and renamed, so a killed run leaves none that looks complete).
  record.files.push_back("metrics.json — machine-readable results (keys in docs/reports.md)");
  write_summary_md((fs::path(output_dir) / "summary.md").string(), record);
  write_report_manifest(output_dir, start);
  write_metrics_json((fs::path(output_dir) / "metrics.json").string(), record);
}

}  // namespace

RunOutcome solve_spec(const Spec& spec, const std::string& output_dir,
                      const SolveObservers& observers, bool overwrite) {
  check_solvable(spec);
  if (!overwrite) refuse_foreign_folder(output_dir);
  RunOutcome outcome;
  RunRecord& record = outcome.record;
  outcome.output_dir = output_dir;
  record.spec_file = spec.file;
  record.spec_yaml = effective_spec_yaml(spec);
  record.solver = spec.solver;
  SharedOptions shared = spec;  // visiting needs a mutable object; the copy is not changed
  record.options = options_json([&](OptionVisitor& v) { shared.visit_all(v); });
  record.blas = loaded_blas();

  std::error_code ec;
  fs::create_directories(output_dir, ec);
  if (ec) throw Error(fmt::format("{}: cannot create the output folder: {}", output_dir, ec.message()));
  remove_previous_report(output_dir);
  // The start as a file time (the kernel stamps files with a coarser clock than now()): the
  // manifest, written now and rewritten at the end, marks it.
  std::ofstream(fs::path(output_dir) / kReportManifest).close();
  const fs::file_time_type report_start = fs::last_write_time(fs::path(output_dir) / kReportManifest, ec);

  // Set-up: the problem, its data and the derivative kernels (tracing, compiling). A stop
  // request here ends it with a report that says where it stopped.
  const double setup_start = wall_seconds();
  std::unique_ptr<ProblemSession> session;
  std::unique_ptr<DerivativeBackend> backend;
  std::unique_ptr<NlpEvaluator> evaluator;
  try {
    throw_if_stop_requested("reading the problem");
    session = make_session(spec);
    record.problem_name = session->name();
    record.notes = session->notes();
    BackendOptions options = backend_options(spec);
    options.on_progress = observers.message;
    backend = make_derivative_backend(spec.derivatives, options);
    record.backend = backend->name();
    evaluator = std::make_unique<NlpEvaluator>(session->nlp(), *backend, spec.solver.threads);
  } catch (const Interrupted& stop) {
    if (backend) {
      for (const auto& note : backend->notes()) record.notes.push_back(note);
    }
    record.setup_seconds = wall_seconds() - setup_start;
    record.result.status = "Interrupted_During_Setup";
    record.notes.push_back(fmt::format("{} after {:.1f} s of set-up: nothing was solved",
                                       stop.what(), record.setup_seconds));
    write_report(output_dir, record, report_start);
    return outcome;
  }
  const Nlp& nlp = session->nlp();
  for (const auto& note : backend->notes()) record.notes.push_back(note);
  if (!blas_choice_met(spec.solver.blas, record.blas)) {
    record.notes.push_back(fmt::format(
        "solver.blas: {} was asked for, and {} ran ({}): only the gaitopt command restarts "
        "itself on another BLAS",
        enum_name(spec.solver.blas), record.blas.name, record.blas.path));
  }
  if (evaluator->threads() < spec.solver.threads) {
    record.notes.push_back(fmt::format("solver.threads: {} requested, {} used ({} kernels cannot "
                                       "be evaluated concurrently)",
                                       spec.solver.threads, evaluator->threads(), backend->name()));
  } else if (evaluator->threads() > 1) {
    record.notes.push_back(fmt::format("kernel instances evaluated on {} threads (CPU times "
                                       "sum over threads)", evaluator->threads()));
  }

  record.variables = nlp.n_variables();
  for (int i = 0; i < nlp.n_variables(); ++i) {
    record.fixed_variables += nlp.x_lower()[i] == nlp.x_upper()[i];
  }
  record.equality_constraints = nlp.n_equality_constraints();
  record.inequality_constraints = nlp.n_inequality_constraints();
  record.jacobian_nonzeros = evaluator->jacobian_sparsity().nnz();
  record.setup_seconds = evaluator->setup_seconds();

  record.result = solve_with_ipopt(*evaluator, spec.solver,
                                   (fs::path(output_dir) / "ipopt.log").string(),
                                   observers.progress, observers.hooks);
  record.files.push_back("ipopt.log — IPOPT's own output");
  if (record.result.finish.ran) {
    record.files.push_back("ipopt_finish.log — IPOPT's output for the exact-Hessian finish");
  }
  if (record.result.finish.resumed_lbfgs) {
    record.files.push_back("ipopt_resumed.log — IPOPT's output for L-BFGS after the failed finish");
  }
  if (!record.result.non_finite_x.empty()) {
    const auto found = evaluator->find_non_finite(record.result.non_finite_x.data());
    record.result.non_finite =
        found ? fmt::format("the {} held a NaN or infinity first: {}", record.result.non_finite_callback,
                            evaluator->describe(*found, record.result.non_finite_x.data()))
              : fmt::format("the {} held a NaN or infinity, which did not recur when the kernel "
                            "instances were evaluated one by one", record.result.non_finite_callback);
  }
  if (record.result.x_is_start) {
    record.notes.push_back(fmt::format("IPOPT returned no final point ({}): the result files "
                                       "show the initial guess; the objective is the last "
                                       "iterate's", record.result.status));
  }
  try {
    session->write_results(output_dir, record.result.x, record);
  } catch (const Error& e) {
    // The report still says how the solve went.
    record.notes.push_back(fmt::format("the result files could not be written: {}", e.what()));
  }
  write_report(output_dir, record, report_start);
  return outcome;
}

}  // namespace gaitopt
