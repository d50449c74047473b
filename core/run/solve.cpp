#include "core/run/solve.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/common/atomic_file.hpp"
#include "core/common/cpu_timer.hpp"
#include "core/common/stop_request.hpp"
#include "core/ocp/radau_transcription.hpp"
#include "core/report/option_listing.hpp"
#include "core/report/report_folder.hpp"
#include "core/run/warm_start.hpp"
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

// A file of the report that cannot be written ends the run: a report without it would look
// complete. Nothing was put in place, so the folder's previous report stays as it was.
[[noreturn]] void report_not_written(const FileWriteError& e, const ReportFolder& folder) {
  throw FileWriteError(fmt::format("{}; the report was not written ({} keeps its previous "
                                   "report, if it had one)",
                                   e.what(), folder.folder().string()));
}

// A MUMPS that cannot allocate its workspace makes IPOPT end in Restoration_Failed or
// Error_In_Step_Computation, which read as non-convergence: it is a memory failure, with the
// figure (the MUMPS user guide's INFO(2): entries of the matrix's type, negative in millions).
void report_memory_failure(RunRecord& record) {
  const MumpsActivity& m = record.result.mumps;
  if (m.out_of_memory == 0 || record.result.success) return;
  const double entries = m.memory_asked < 0 ? -1e6 * static_cast<double>(m.memory_asked)
                                            : static_cast<double>(m.memory_asked);
  const std::optional<double> available = available_memory_bytes();
  record.notes.push_back(fmt::format(
      "out of memory: MUMPS could not allocate a workspace of the KKT factorization, {:.3g} "
      "million entries ({} of doubles; INFO(1) = {}, INFO(2) = {}; IPOPT ended in {}){}. "
      "Use fewer intervals, a smaller solver.ipopt.mumps_mem_percent (IPOPT's default is 1000) "
      "or more memory",
      entries / 1e6, memory_text(entries * 8), m.memory_error, m.memory_asked, record.result.status,
      available ? fmt::format("; {} is available", memory_text(*available)) : ""));
  record.result.status = "Insufficient_Memory";
}

// What a later solve needs beyond solution.csv to start from this one (core/run/warm_start):
// the mesh, the final time and the static parameters in physical units.
nlohmann::ordered_json solution_summary(const ProblemSession& session, const std::vector<double>& x) {
  const OcpDescription& d = session.description();
  const Trajectory t = extract_radau_trajectory(d, session.intervals(), x, true);
  nlohmann::ordered_json parameters = nlohmann::ordered_json::object();
  for (int i = 0; i < d.n_parameters; ++i) parameters[d.parameter_names[i]] = t.parameters[i];
  return {{"intervals", session.intervals()}, {"final_time", t.final_time}, {"parameters", parameters}};
}

void write_report(ReportFolder& folder, RunRecord& record) {
  record.files.push_back("metrics.json — machine-readable results (keys in docs/reports.md)");
  record.files.push_back("spec.yaml — the effective spec, every default filled in and every path "
                         "absolute: `gaitopt solve spec.yaml` runs it again");
  try {
    write_file_atomically((folder.staging() / "spec.yaml").string(),
                          "# The effective spec of this report (gaitopt solve " +
                              std::filesystem::path(record.spec_file).filename().string() +
                              "), re-runnable as it stands.\n" + record.spec_yaml + "\n");
    write_summary_md((folder.staging() / "summary.md").string(), record);
    write_metrics_json((folder.staging() / "metrics.json").string(), record);
  } catch (const FileWriteError& e) {
    report_not_written(e, folder);
  }
  folder.publish();
}

}  // namespace

RunOutcome solve_spec(const Spec& spec, const std::string& output_dir,
                      const SolveObservers& observers, bool overwrite) {
  check_solvable(spec);
  // Before anything is built: an output folder that cannot be written, or that another run
  // holds, is an error now, not after the solve.
  ReportFolder folder(output_dir, overwrite);
  const std::string staging = folder.staging().string();
  RunOutcome outcome;
  RunRecord& record = outcome.record;
  outcome.output_dir = output_dir;
  record.spec_file = std::filesystem::absolute(spec.file).lexically_normal().string();
  record.spec_yaml = effective_spec_yaml(spec);
  record.spec_hash = spec_hash(spec);
  record.solver = spec.solver;
  SharedOptions shared = spec;  // visiting needs a mutable object; the copy is not changed
  record.options = options_json([&](OptionVisitor& v) { shared.visit_all(v); });
  record.blas = loaded_blas();

  // Set-up: the problem, its data and the derivative kernels (tracing, compiling). A stop
  // request here ends it with a report that says where it stopped.
  const double setup_start = wall_seconds();
  std::unique_ptr<ProblemSession> session;
  std::unique_ptr<DerivativeBackend> backend;
  std::unique_ptr<NlpEvaluator> evaluator;
  std::optional<PrimalDualStart> restart;  // a warm start on the same NLP, with multipliers
  try {
    throw_if_stop_requested("reading the problem");
    session = make_session(spec);
    record.problem_name = session->name();
    record.notes = session->notes();
    if (!spec.problem_section->guess_from.empty()) {
      WarmStartSummary w = warm_start(spec.problem_section->guess_from, session->description(),
                                      session->intervals(), session->nlp_to_start());
      record.notes.push_back(w.note());
      restart = std::move(w.restart);
    }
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
    write_report(folder, record);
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

  if (observers.message) {
    observers.message(fmt::format("IPOPT's log while it solves: {} (moved into {} with the report)",
                                  (folder.staging() / "ipopt.log").string(), output_dir));
  }
  record.result = solve_with_ipopt(*evaluator, spec.solver,
                                   (folder.staging() / "ipopt.log").string(),
                                   observers.progress, observers.hooks,
                                   restart ? &*restart : nullptr);
  report_memory_failure(record);
  try {
    write_restart_point((folder.staging() / kRestartPointFile).string(), record.result);
    if (!record.result.x_is_start) {
      record.files.push_back(std::string(kRestartPointFile) + " — IPOPT's last point with its "
                             "multipliers: initial_guess.from resumes there on the same mesh");
    }
  } catch (const FileWriteError& e) {
    report_not_written(e, folder);
  }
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
    record.results["solution"] = solution_summary(*session, record.result.x);
    session->write_results(staging, record.result.x, record);
  } catch (const FileWriteError& e) {
    report_not_written(e, folder);
  } catch (const Error& e) {
    // Results that cannot be evaluated: the report still says how the solve went.
    record.notes.push_back(fmt::format("the result files could not be written: {}", e.what()));
  }
  write_report(folder, record);
  return outcome;
}

}  // namespace gaitopt
