#pragma once
// The spec's `solver:` section (docs/spec.md): IPOPT's settings as gaitopt exposes them, each
// declared once in SolverOptions::visit, and the checks that turn IPOPT's raw complaints into
// messages a user can act on.

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "core/common/options.hpp"

namespace gaitopt {

/// The sparse symmetric indefinite solver of IPOPT's KKT systems.
enum class LinearSolver { kMumps, kMa27, kMa57, kMa77, kMa86, kMa97, kPardiso };
template <>
struct EnumTable<LinearSolver> {
  static constexpr std::array<EnumValue<LinearSolver>, 7> values{{
      {LinearSolver::kMumps, "mumps", "MUMPS 5, built into Debian's IPOPT"},
      {LinearSolver::kMa27, "ma27", "HSL MA27 (libhsl.so at run time)"},
      {LinearSolver::kMa57, "ma57", "HSL MA57 (libhsl.so at run time)"},
      {LinearSolver::kMa77, "ma77", "HSL MA77 (libhsl.so at run time)"},
      {LinearSolver::kMa86, "ma86", "HSL MA86 (libhsl.so at run time)"},
      {LinearSolver::kMa97, "ma97", "HSL MA97 (libhsl.so at run time)"},
      {LinearSolver::kPardiso, "pardiso", "Pardiso (libpardiso.so at run time)"},
  }};
};

/// What IPOPT's Newton steps use for the Hessian of the Lagrangian.
enum class HessianMode { kLimitedMemory, kExact, kObjective };
template <>
struct EnumTable<HessianMode> {
  static constexpr std::array<EnumValue<HessianMode>, 3> values{{
      {HessianMode::kLimitedMemory, "limited-memory",
       "IPOPT's L-BFGS approximation (first derivatives only)"},
      {HessianMode::kExact, "exact", "the exact Hessian of the Lagrangian"},
      {HessianMode::kObjective, "objective",
       "the objective's exact Hessian without the constraints' curvature"},
  }};
};

/// Whether a Hessian mode hands IPOPT second derivatives (exact or objective-only).
inline bool needs_second_derivatives(HessianMode h) { return h != HessianMode::kLimitedMemory; }

/// IPOPT's barrier-parameter update.
enum class MuStrategy { kAdaptive, kMonotone };
template <>
struct EnumTable<MuStrategy> {
  static constexpr std::array<EnumValue<MuStrategy>, 2> values{{
      {MuStrategy::kAdaptive, "adaptive", "IPOPT's adaptive update (quality function)"},
      {MuStrategy::kMonotone, "monotone", "Fiacco–McCormick: decrease when a barrier problem is solved"},
  }};
};

/// How the L-BFGS Hessian enters IPOPT's linear system (IPOPT's limited_memory_aug_solver).
enum class LbfgsSystem { kExtended, kShermanMorrison };
template <>
struct EnumTable<LbfgsSystem> {
  static constexpr std::array<EnumValue<LbfgsSystem>, 2> values{{
      {LbfgsSystem::kExtended, "extended",
       "the low-rank columns appended to the KKT matrix (no extra back-solves)"},
      {LbfgsSystem::kShermanMorrison, "sherman-morrison",
       "IPOPT's default, the seed paper's: a factorization without them, corrected by "
       "2·history back-solves"},
  }};
};

/// Fill-reducing ordering of the KKT matrix for MUMPS.
enum class KktOrdering { kAutomatic, kMetis };
template <>
struct EnumTable<KktOrdering> {
  static constexpr std::array<EnumValue<KktOrdering>, 2> values{{
      {KktOrdering::kAutomatic, "automatic", "MUMPS's own choice (SCOTCH in Debian's build)"},
      {KktOrdering::kMetis, "metis",
       "METIS nested dissection of the matrix's pattern, handed to MUMPS as its ordering"},
  }};
};

/// The BLAS/LAPACK that runs MUMPS's dense kernels (core/solve/blas_choice.hpp).
enum class BlasChoice { kReference, kOpenblas, kSystem };
template <>
struct EnumTable<BlasChoice> {
  static constexpr std::array<EnumValue<BlasChoice>, 3> values{{
      {BlasChoice::kReference, "reference",
       "Debian's reference BLAS: the same round-off path on every x86-64 machine"},
      {BlasChoice::kOpenblas, "openblas",
       "OpenBLAS (serial): faster, CPU-specific kernels (package libopenblas0-serial)"},
      {BlasChoice::kSystem, "system", "whatever the system's alternatives select (no restart)"},
  }};
};

/// The Hessian of an L-BFGS solve's last stretch (solver.finish).
enum class FinishHessian { kNone, kExact };
template <>
struct EnumTable<FinishHessian> {
  static constexpr std::array<EnumValue<FinishHessian>, 2> values{{
      {FinishHessian::kNone, "none", "no finish: L-BFGS to the end"},
      {FinishHessian::kExact, "exact", "restart with the exact Hessian at the switch point"},
  }};
};

/// An IPOPT option passed through from the spec (`solver.ipopt: {name: value}`).
using IpoptOption = NamedText;

/// The Newton finish of an L-BFGS solve (`solver.finish`, docs/design.md, "walking settings"):
/// once IPOPT's barrier parameter is at most `mu` and its scaled optimality error at most
/// `error`, the L-BFGS solve stops and IPOPT restarts from that primal–dual point with the
/// exact Hessian, whose few Newton steps replace L-BFGS's long tail.
struct FinishOptions {
  FinishHessian hessian = FinishHessian::kNone;
  double mu = 1e-7;     ///< switch when the barrier parameter is at most this ...
  double error = 1e-2;  ///< ... and IPOPT's scaled optimality error at most this
  /// The exact-Hessian stage's IPOPT tol: it meets IPOPT's scaled test much earlier in the
  /// objective's digits than L-BFGS does (whose noisy dual infeasibility holds it until μ is
  /// at its floor), so it is tighter than solver.tol by default (solver.tol / 100).
  double tol = 1e-8;
  bool enabled() const { return hessian != FinishHessian::kNone; }
  void visit(OptionVisitor& v);
};

struct SolverOptions {
  LinearSolver linear_solver = LinearSolver::kMumps;
  HessianMode hessian = HessianMode::kLimitedMemory;
  double tol = 1e-6;
  int max_iter = 3000;  ///< IPOPT's default; the problem sets the spec's default
  MuStrategy mu_strategy = MuStrategy::kAdaptive;
  KktOrdering ordering = KktOrdering::kAutomatic;
  /// The reference BLAS follows the same round-off path on every x86-64 machine (a spec gives
  /// the same iterates anywhere); OpenBLAS is faster and CPU-specific (docs/design.md).
  BlasChoice blas = BlasChoice::kReference;
  /// With L-BFGS, IPOPT's default (Sherman–Morrison) pays 2·history extra back-solves per
  /// factorization; on the walking KKT system those were half of MUMPS's time, and putting
  /// the low-rank columns into the matrix is faster overall (docs/design.md). The paper's
  /// specs pin IPOPT's default.
  LbfgsSystem lbfgs_system = LbfgsSystem::kExtended;
  int print_level = 5;  ///< detail of ipopt.log (0–12)
  int threads = 1;      ///< threads evaluating the kernel instances
  FinishOptions finish;
  std::vector<IpoptOption> extra;  ///< solver.ipopt

  /// The declarations of the keys above, in the effective spec's order.
  void visit(OptionVisitor& v);
};

/// IPOPT options that gaitopt sets itself, with the spec key to use instead: solver.ipopt
/// refuses them.
const std::vector<std::pair<std::string, std::string>>& ipopt_options_with_own_keys();

/// Shared library an IPOPT linear solver is loaded from at run time ("" if built in).
std::string linear_solver_library(LinearSolver linear_solver);

/// Throws gaitopt::Error when the linear solver's library cannot be loaded, saying which
/// library is missing and how to provide it. `where` names the spec key for the message.
void require_linear_solver_available(LinearSolver linear_solver, const std::string& where);

}  // namespace gaitopt
