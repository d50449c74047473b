#pragma once
// For gaitopt's own definitions of library functions (dmumps_c, dgemm_): the library's
// definition behind them, found once.

#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>

namespace gaitopt {

/// The next definition of `symbol` after gaitopt's in the loader's search order, as F.
/// Aborts when there is none: the caller was reached through the library that defines it,
/// so that cannot happen.
template <class F>
F next_definition(const char* symbol) {
  void* sym = dlsym(RTLD_NEXT, symbol);
  if (sym == nullptr) {
    std::fprintf(stderr, "gaitopt: the library's %s not found behind gaitopt's (%s)\n", symbol,
                 dlerror());
    std::abort();
  }
  return reinterpret_cast<F>(sym);
}

}  // namespace gaitopt
