#include "core/solve/solver_options.hpp"

#include <dlfcn.h>

#include "core/common/error.hpp"

namespace gaitopt {

void FinishOptions::visit(OptionVisitor& v) {
  v.option("hessian", hessian, "the Hessian of the last stretch of an L-BFGS solve");
  v.option("mu", mu, "switch once IPOPT's barrier parameter is at most this ...",
           {.min = 0, .max = 1e10});
  v.option("error", error, "... and its scaled optimality error at most this",
           {.min = 0, .max = 1e10});
  v.option("tol", tol, "IPOPT's tol for the exact-Hessian stage",
           {.min = 1e-16, .max = 1e3, .default_text = "solver.tol / 100"});
}

void SolverOptions::visit(OptionVisitor& v) {
  v.option("linear_solver", linear_solver,
           "the sparse solver of IPOPT's KKT systems; HSL and Pardiso load at run time");
  v.option("hessian", hessian, "what IPOPT's Newton steps use for the Lagrangian's Hessian");
  v.option("tol", tol, "IPOPT's convergence tolerance on the scaled NLP error",
           {.min = 1e-16, .max = 1e3});
  // The seed paper ran IPOPT's default 3000 for the pendulums and 10000 for walking: the
  // problem says (ProblemSection::default_max_iter).
  v.option("max_iter", max_iter, "IPOPT's iteration limit",
           {.min = 0, .max = 100000000,
            .default_text = "the problem's: 3000 for pendulum, 10000 otherwise"});
  v.option("mu_strategy", mu_strategy, "IPOPT's barrier-parameter update");
  v.option("ordering", ordering, "fill-reducing ordering of the KKT matrix for MUMPS");
  v.option("blas", blas,
           "the BLAS that runs MUMPS's dense kernels; gaitopt solve restarts itself on it");
  v.option("lbfgs_system", lbfgs_system,
           "how the L-BFGS Hessian enters the KKT system (IPOPT's limited_memory_aug_solver)");
  v.option("print_level", print_level, "detail of ipopt.log", {.min = 0, .max = 12});
  v.option("threads", threads, "threads evaluating the kernel instances",
           {.min = 1, .max = 64});
  v.check(ordering == KktOrdering::kAutomatic || linear_solver == LinearSolver::kMumps,
          "ordering", [&] {
            return fmt::format("'{}' is an ordering for MUMPS; linear_solver: {} orders the "
                               "matrix itself (use automatic)",
                               enum_name(ordering), enum_name(linear_solver));
          });
  v.default_from(finish.tol, tol / 100);
  // Absent from the effective spec when off, so that reports from before it keep their hashes.
  v.section("finish", finish,
            "the exact-Hessian finish of an L-BFGS solve (docs/design.md, \"walking settings\")",
            {.flow = true, .in_effective_spec = finish.enabled()});
  v.check(!finish.enabled() || hessian == HessianMode::kLimitedMemory, "finish.hessian", [&] {
    return fmt::format("a finish with the exact Hessian follows an L-BFGS solve; solver.hessian "
                       "is already '{}' (use hessian: none here, or solver.hessian: "
                       "limited-memory)",
                       enum_name(hessian));
  });
  v.pass_through("ipopt", extra, "other IPOPT options by name, e.g. {alpha_for_y: bound-mult}",
                 ipopt_options_with_own_keys());
}

const std::vector<std::pair<std::string, std::string>>& ipopt_options_with_own_keys() {
  static const std::vector<std::pair<std::string, std::string>> reserved{
      {"linear_solver", "solver.linear_solver"},
      {"hessian_approximation", "solver.hessian"},
      {"tol", "solver.tol"},
      {"max_iter", "solver.max_iter"},
      {"mu_strategy", "solver.mu_strategy"},
      {"file_print_level", "solver.print_level"},
      {"limited_memory_aug_solver", "solver.lbfgs_system"},
      {"print_level", "solver.print_level (the console shows gaitopt's progress)"},
      {"output_file", "gaitopt solve -o (the log is OUT_DIR/ipopt.log)"},
      {"option_file_name", "solver.ipopt (gaitopt never reads ipopt.opt)"}};
  return reserved;
}

std::string linear_solver_library(LinearSolver linear_solver) {
  switch (linear_solver) {
    case LinearSolver::kMumps:
      return "";
    case LinearSolver::kPardiso:
      return "libpardiso.so";
    case LinearSolver::kMa27:
    case LinearSolver::kMa57:
    case LinearSolver::kMa77:
    case LinearSolver::kMa86:
    case LinearSolver::kMa97:
      return "libhsl.so";
  }
  throw InternalError("internal error: unknown linear solver");
}

void require_linear_solver_available(LinearSolver linear_solver, const std::string& where) {
  const std::string library = linear_solver_library(linear_solver);
  if (library.empty()) return;
  void* handle = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle != nullptr) {
    dlclose(handle);
    return;
  }
  const char* reason = dlerror();
  const std::string source = linear_solver == LinearSolver::kPardiso
                                 ? "Pardiso (panua.ch) as libpardiso.so"
                                 : "the HSL solvers (licence from hsl.rl.ac.uk; build "
                                   "ThirdParty-HSL or coinhsl) as libhsl.so";
  throw Error(fmt::format(
      "{}: linear solver '{}' needs {} at run time, and it could not be loaded ({}).\n"
      "  IPOPT 3.11 looks for {} on the loader path: install {} and put its folder on "
      "LD_LIBRARY_PATH (e.g. LD_LIBRARY_PATH=/opt/hsl/lib gaitopt solve ...).\n"
      "  Available without extra libraries: mumps.",
      where, enum_name(linear_solver), library, reason ? reason : "not found", library,
      source));
}

}  // namespace gaitopt
