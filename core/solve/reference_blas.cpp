#include "core/solve/reference_blas.hpp"

#include <cstdlib>
#include <cstring>

#include "core/solve/blas_choice.hpp"

namespace gaitopt::reference_blas {

bool fast_path_enabled() {
  static const bool enabled = [] {
    const char* env = std::getenv("GAITOPT_REFERENCE_BLAS");
    if (env != nullptr && std::strcmp(env, "library") == 0) return false;
    __builtin_cpu_init();
    if (!__builtin_cpu_supports("avx2")) return false;
    return loaded_blas().family == "reference";
  }();
  return enabled;
}

}  // namespace gaitopt::reference_blas
