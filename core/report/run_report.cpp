#include "core/report/run_report.hpp"

#include <sstream>

#include "core/common/atomic_file.hpp"

#include <fstream>

#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "core/common/error.hpp"

namespace gaitopt {

void write_metrics_json(const std::string& path, const RunRecord& r) {
  const SolveResult& s = r.result;
  const CallbackTimes& t = s.times;
  nlohmann::ordered_json j;
  j["problem"] = {{"name", r.problem_name},
                  {"variables", r.variables},
                  {"fixed_variables", r.fixed_variables},
                  {"ipopt_variables", r.variables - r.fixed_variables},
                  {"equality_constraints", r.equality_constraints},
                  {"inequality_constraints", r.inequality_constraints},
                  {"jacobian_nonzeros", r.jacobian_nonzeros}};
  j["solver"] = {{"status", s.status},         {"success", s.success},
                 {"iterations", s.iterations}, {"objective", s.objective},
                 {"inf_pr", s.inf_pr},         {"inf_du", s.inf_du},
                 {"linear_solver", enum_name(r.solver.linear_solver)},
                 {"hessian", enum_name(r.solver.hessian)}};
  if (r.solver.hessian == HessianMode::kLimitedMemory) {
    j["solver"]["lbfgs_system"] = enum_name(r.solver.lbfgs_system);
  }
  j["solver"]["ordering"] = enum_name(r.solver.ordering);
  j["solver"]["blas"] = {{"requested", enum_name(r.solver.blas)},
                         {"family", r.blas.family},
                         {"name", r.blas.name},
                         {"library", r.blas.path},
                         {"threads", r.blas.threads}};
  if (s.finish.requested) {
    const FinishRecord& f = s.finish;
    nlohmann::ordered_json fj = {{"hessian", enum_name(r.solver.finish.hessian)}, {"ran", f.ran}};
    if (f.ran) {
      fj["switch_iteration"] = f.switch_iteration;
      fj["switch_mu"] = f.switch_mu;
      fj["switch_error"] = f.switch_error;
      fj["switch_objective"] = f.switch_objective;
      fj["iterations"] = f.iterations;
      fj["status"] = f.status;
      fj["cpu_s"] = f.cpu;
      fj["resumed_lbfgs"] = f.resumed_lbfgs;
      if (f.resumed_lbfgs) fj["resumed_iterations"] = f.resumed_iterations;
      if (!f.error.empty()) fj["error"] = f.error;
    }
    j["solver"]["finish"] = fj;
  }
  if (!r.solver.extra.empty()) {
    nlohmann::ordered_json options = nlohmann::ordered_json::object();
    for (const IpoptOption& o : r.solver.extra) options[o.name] = o.text;
    j["solver"]["ipopt_options"] = options;
  }
  j["derivatives"] = {{"backend", r.backend}};
  if (!r.options.is_null()) j["options"] = r.options;
  j["timing_s"] = {{"total", s.cpu_total},
                   {"ipopt_other", s.cpu_total - t.sum()},
                   {"nlp_f", t.nlp_f},
                   {"nlp_g", t.nlp_g},
                   {"grad_f", t.grad_f},
                   {"jac_g", t.jac_g},
                   {"hess_l", t.hess_l},
                   {"setup", r.setup_seconds},
                   {"wall", s.wall_total}};
  if (s.mumps.hooked) {
    const MumpsActivity& m = s.mumps;
    j["linear_system"] = {
        {"ordering", m.ordering_used},
        {"analyses", m.analyses},
        {"factorizations", m.factorizations},
        {"factorizations_per_iteration",
         s.iterations > 0 ? static_cast<double>(m.factorizations) / s.iterations : 0.0},
        {"solves", m.solves},
        {"analysis_cpu_s", m.analysis_cpu},
        {"ordering_cpu_s", m.ordering_cpu},
        {"factorization_cpu_s", m.factorization_cpu},
        {"solve_cpu_s", m.solve_cpu},
        {"factor_entries", m.factor_entries},
        {"max_front", m.max_front},
        {"delayed_pivots", m.delayed_pivots},
        {"factor_flops", m.factor_flops}};
  }
  j["calls"] = {{"nlp_f", t.n_f},
                {"nlp_g", t.n_g},
                {"grad_f", t.n_grad_f},
                {"jac_g", t.n_jac_g},
                {"hess_l", t.n_hess_l}};
  if (!r.results.is_null()) j["results"] = r.results;
  j["spec"] = r.spec_file;
  // Identifies the effective spec (every default filled in) the run solved: a sweep re-solves
  // a run only when it changed.
  j["spec_hash"] = r.spec_hash;
  j["notes"] = r.notes;
  if (!s.callback_error.empty()) j["error"] = s.callback_error;
  if (!s.non_finite.empty()) j["non_finite"] = s.non_finite;
  write_file_atomically(path, j.dump(2) + "\n");
}

namespace {

std::string finish_summary(const FinishRecord& f) {
  if (!f.ran) return "exact Hessian asked for; the L-BFGS solve ended before its switch point";
  std::string text = fmt::format(
      "exact Hessian from iteration {} (barrier parameter {:.3g}, scaled error {:.3g}, "
      "objective {:.8g}): {} iterations, {}, {:.2f} s CPU",
      f.switch_iteration, f.switch_mu, f.switch_error, f.switch_objective, f.iterations,
      f.status, f.cpu);
  if (!f.error.empty()) text += fmt::format(" ({})", f.error);
  if (f.resumed_lbfgs) {
    text += fmt::format("; L-BFGS then went on from the switch point for {} iterations",
                        f.resumed_iterations);
  }
  return text;
}

}  // namespace

void write_summary_md(const std::string& path, const RunRecord& r) {
  const SolveResult& s = r.result;
  const CallbackTimes& t = s.times;
  std::ostringstream out;
  out << fmt::format("# {} — {}\n\n", r.problem_name, s.success ? "solved" : "NOT solved");
  out << fmt::format("Spec: `{}`\n\n", r.spec_file);
  if (!s.callback_error.empty()) out << fmt::format("**Error:** {}\n\n", s.callback_error);
  if (!s.non_finite.empty()) out << fmt::format("**Non-finite value:** {}\n\n", s.non_finite);
  for (const auto& n : r.notes) out << "- Note: " << n << '\n';
  if (!r.notes.empty()) out << '\n';

  out << "## Result\n\n| | |\n|---|---|\n";
  out << fmt::format("| status | {} |\n| iterations | {} |\n| objective | {:.10g} |\n", s.status,
                     s.iterations, s.objective);
  out << fmt::format("| primal / dual infeasibility | {:.3g} / {:.3g} |\n", s.inf_pr, s.inf_du);
  out << fmt::format("| derivatives | {} |\n| linear solver | {} |\n| Hessian | {} |\n",
                     r.backend, enum_name(r.solver.linear_solver),
                     r.solver.hessian == HessianMode::kLimitedMemory
                         ? fmt::format("limited-memory (L-BFGS, {} KKT system)",
                                       enum_name(r.solver.lbfgs_system))
                         : std::string(enum_name(r.solver.hessian)));
  if (s.finish.requested) out << fmt::format("| finish (solver.finish) | {} |\n", finish_summary(s.finish));
  out << fmt::format("| KKT ordering | {} |\n", enum_name(r.solver.ordering));
  out << fmt::format("| BLAS | {}, {} thread{} (`{}`; solver.blas: {}) |\n", r.blas.name,
                     r.blas.threads, r.blas.threads == 1 ? "" : "s", r.blas.path,
                     enum_name(r.solver.blas));
  if (!r.solver.extra.empty()) {
    std::vector<std::string> set;
    for (const IpoptOption& o : r.solver.extra) set.push_back(fmt::format("`{}: {}`", o.name, o.text));
    out << fmt::format("| other IPOPT options (solver.ipopt) | {} |\n", fmt::join(set, ", "));
  }
  out << '\n';

  for (const auto& section : r.sections) out << section << "\n";

  out << "## Problem size\n\n| | |\n|---|---|\n";
  out << fmt::format("| variables | {} declared; {} after IPOPT removes the {} fixed by equal bounds |\n",
                     r.variables, r.variables - r.fixed_variables, r.fixed_variables);
  out << fmt::format("| equality constraints | {} |\n| inequality constraints | {} |\n",
                     r.equality_constraints, r.inequality_constraints);
  out << fmt::format("| constraint Jacobian nonzeros | {} |\n\n", r.jacobian_nonzeros);

  out << "## CPU time\n\n"
         "| part | seconds | calls | share |\n|---|---:|---:|---:|\n";
  const double total = s.cpu_total > 0 ? s.cpu_total : 1.0;
  auto row = [&](const char* name, double sec, int calls) {
    out << fmt::format("| {} | {:.4f} | {} | {:.1f} % |\n", name, sec,
                       calls < 0 ? "" : std::to_string(calls), 100 * sec / total);
  };
  row("IPOPT and linear solver (all but callbacks)", s.cpu_total - t.sum(), -1);
  if (s.mumps.hooked) {
    const MumpsActivity& m = s.mumps;
    row("  of which MUMPS analysis (ordering)", m.analysis_cpu, m.analyses);
    row("  of which MUMPS factorizations", m.factorization_cpu, m.factorizations);
    row("  of which MUMPS solves", m.solve_cpu, m.solves);
  }
  row("nlp_f (objective)", t.nlp_f, t.n_f);
  row("nlp_g (constraints)", t.nlp_g, t.n_g);
  row("grad_f (objective gradient)", t.grad_f, t.n_grad_f);
  row("jac_g (constraint Jacobian)", t.jac_g, t.n_jac_g);
  row("hess_l (Hessian of the Lagrangian)", t.hess_l, t.n_hess_l);
  out << fmt::format("| **total (solve)** | **{:.4f}** | | |\n", s.cpu_total);
  out << fmt::format("\nDerivative set-up (structure, tracing, code generation, compilation; before the solve): {:.4f} s wall. "
                     "Wall time of the solve: {:.3f} s.\n\n",
                     r.setup_seconds, s.wall_total);
  if (s.mumps.hooked && s.iterations > 0) {
    const MumpsActivity& m = s.mumps;
    out << fmt::format(
        "KKT factorizations: {:.2f} per iteration ({} in {} iterations; more than one when "
        "IPOPT corrects the inertia, tries second-order corrections or restores feasibility). "
        "Ordering: {}; the last factorization had {} factor entries, {:.3g} flops, largest front {}, {} delayed pivots.\n\n",
        static_cast<double>(m.factorizations) / s.iterations, m.factorizations, s.iterations,
        m.ordering_used, m.factor_entries, m.factor_flops, m.max_front, m.delayed_pivots);
  }

  if (!r.files.empty()) {
    out << "## Files\n\n";
    for (const auto& f : r.files) out << "- " << f << '\n';
    out << '\n';
  }
  out << "## Effective spec\n\n```yaml\n" << r.spec_yaml << "\n```\n";
  write_file_atomically(path, out.str());
}

}  // namespace gaitopt
