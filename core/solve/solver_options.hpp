#pragma once
// IPOPT settings as gaitopt exposes them, and the checks that turn IPOPT's raw complaints
// into messages a user can act on.

#include <string>
#include <vector>

namespace gaitopt {

/// An IPOPT option passed through from the spec (`solver.ipopt: {name: value}`).
struct IpoptOption {
  std::string name;
  std::string text;      ///< the value as written
  std::string location;  ///< where it was written, for error messages
};

/// The Newton finish of an L-BFGS solve (`solver.finish`, docs/design.md "The walking solve"):
/// once IPOPT's barrier parameter is at most `mu` and its scaled optimality error at most
/// `error`, the L-BFGS solve stops and IPOPT restarts from that primal–dual point with the
/// exact Hessian, whose few Newton steps replace L-BFGS's long tail.
struct FinishOptions {
  std::string hessian = "none";  ///< none | exact
  double mu = 1e-7;              ///< switch when the barrier parameter is at most this ...
  double error = 1e-2;           ///< ... and IPOPT's scaled optimality error at most this
  /// The exact-Hessian stage's IPOPT tol: it meets IPOPT's scaled test much earlier in the
  /// objective's digits than L-BFGS does (whose noisy dual infeasibility holds it until μ is
  /// at its floor), so it is tighter than solver.tol by default (spec: tol / 100).
  double tol = 1e-8;
  bool enabled() const { return hessian != "none"; }
};

struct SolverOptions {
  std::string linear_solver = "mumps";
  std::string hessian = "limited-memory";  ///< limited-memory | exact | objective
  double tol = 1e-6;
  int max_iter = 3000;                     ///< IPOPT's default, as the paper's pendulum runs
  std::string mu_strategy = "adaptive";
  /// How the L-BFGS Hessian enters IPOPT's linear system (IPOPT's limited_memory_aug_solver):
  /// "extended" appends its low-rank columns to the KKT matrix, "sherman-morrison" (IPOPT's
  /// default, the seed paper's) corrects a factorization without them by extra back-solves.
  std::string lbfgs_system = "extended";
  /// Fill-reducing ordering of the KKT matrix for MUMPS (core/solve/mumps_hook.hpp):
  /// "automatic" (MUMPS's choice, SCOTCH) or "metis".
  std::string ordering = "automatic";
  /// BLAS/LAPACK for MUMPS (core/solve/blas_choice.hpp): reference | openblas | system.
  std::string blas = "reference";
  int print_level = 5;                     ///< detail of ipopt.log (0–12)
  int threads = 1;                         ///< threads evaluating the kernel instances
  std::vector<IpoptOption> extra;
  FinishOptions finish;
};

/// Linear solvers IPOPT 3.11 can use, in the order shown to users.
const std::vector<std::string>& linear_solver_names();
const std::vector<std::string>& hessian_mode_names();
/// Whether a Hessian mode hands IPOPT second derivatives (exact or objective-only).
bool hessian_needs_second_derivatives(const std::string& hessian);
const std::vector<std::string>& mu_strategy_names();
const std::vector<std::string>& lbfgs_system_names();
const std::vector<std::string>& finish_hessian_names();

/// Shared library an IPOPT linear solver is loaded from at run time ("" if built in).
std::string linear_solver_library(const std::string& linear_solver);

/// Throws gaitopt::Error when the linear solver's library cannot be loaded, saying which
/// library is missing and how to provide it. `where` names the spec key for the message.
void require_linear_solver_available(const std::string& linear_solver, const std::string& where);

}  // namespace gaitopt
