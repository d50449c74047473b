#pragma once
// Which BLAS/LAPACK runs MUMPS's dense kernels, and choosing one (solver.blas).
//
// Debian selects libblas.so.3 and liblapack.so.3 system-wide through update-alternatives.
// gaitopt can run on a chosen one instead: the `gaitopt solve` command restarts itself once
// with the library's folder first on LD_LIBRARY_PATH (app/process_setup.hpp) before anything
// is built. The reference BLAS takes the same round-off path on every x86-64 machine; OpenBLAS
// picks its kernels by CPU, is faster on the walking KKT factorization and may take another
// path to (or to another) optimum. docs/design.md has the measurements.

#include <string>
#include <vector>

#include "core/solve/solver_options.hpp"

namespace gaitopt {

/// The BLAS this process has loaded.
struct BlasLibrary {
  std::string family;   ///< "reference", "openblas", "blis", "unknown"
  std::string name;     ///< for people, e.g. "OpenBLAS 0.3.21 (serial)"
  std::string path;     ///< the resolved library file
  int threads = 1;      ///< threads it may use (OpenBLAS: openblas_get_num_threads)
};

BlasLibrary loaded_blas();

/// True when `choice` is satisfied by the loaded library.
bool blas_choice_met(BlasChoice choice, const BlasLibrary& loaded);

/// Folders to put first on LD_LIBRARY_PATH for `choice` (BLAS and LAPACK), or throws
/// gaitopt::Error naming `where` and the Debian package to install when they are absent.
std::vector<std::string> blas_folders(BlasChoice choice, const std::string& where);


}  // namespace gaitopt
