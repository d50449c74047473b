#include "core/solve/solver_options.hpp"

#include <dlfcn.h>

#include "core/common/error.hpp"

namespace gaitopt {

const std::vector<std::string>& linear_solver_names() {
  static const std::vector<std::string> names{"mumps", "ma27", "ma57", "ma77",
                                              "ma86",  "ma97", "pardiso"};
  return names;
}

const std::vector<std::string>& hessian_mode_names() {
  static const std::vector<std::string> names{"limited-memory", "exact", "objective"};
  return names;
}

bool hessian_needs_second_derivatives(const std::string& hessian) {
  return hessian == "exact" || hessian == "objective";
}

const std::vector<std::string>& mu_strategy_names() {
  static const std::vector<std::string> names{"adaptive", "monotone"};
  return names;
}

const std::vector<std::string>& finish_hessian_names() {
  static const std::vector<std::string> names{"none", "exact"};
  return names;
}

const std::vector<std::string>& lbfgs_system_names() {
  static const std::vector<std::string> names{"extended", "sherman-morrison"};
  return names;
}

std::string linear_solver_library(const std::string& linear_solver) {
  if (linear_solver == "mumps") return "";
  if (linear_solver == "pardiso") return "libpardiso.so";
  return "libhsl.so";  // ma27, ma57, ma77, ma86, ma97
}

void require_linear_solver_available(const std::string& linear_solver, const std::string& where) {
  const std::string library = linear_solver_library(linear_solver);
  if (library.empty()) return;
  void* handle = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle != nullptr) {
    dlclose(handle);
    return;
  }
  const char* reason = dlerror();
  const std::string source = linear_solver == "pardiso"
                                 ? "Pardiso (panua.ch) as libpardiso.so"
                                 : "the HSL solvers (licence from hsl.rl.ac.uk; build "
                                   "ThirdParty-HSL or coinhsl) as libhsl.so";
  throw Error(fmt::format(
      "{}: linear solver '{}' needs {} at run time, and it could not be loaded ({}).\n"
      "  IPOPT 3.11 looks for {} on the loader path: install {} and put its folder on "
      "LD_LIBRARY_PATH (e.g. LD_LIBRARY_PATH=/opt/hsl/lib gaitopt solve ...).\n"
      "  Available without extra libraries: mumps.",
      where, linear_solver, library, reason ? reason : "not found", library, source));
}

}  // namespace gaitopt
