#pragma once
// What a process that solves sets up for itself before anything is built: effects on the whole
// process (the allocator, the environment MUMPS's ordering reads, the BLAS it runs on), kept
// out of the library so that embedding gaitopt never changes its host process unasked.

#include <string>

#include "core/solve/solver_options.hpp"

namespace gaitopt_app {

/// The allocator keeps freed memory for reuse and SCOTCH orders on one thread (below).
void prepare_process_for_solving();

/// When the loaded BLAS does not meet `choice`, restarts the process (argv as given) with the
/// chosen library first on LD_LIBRARY_PATH. Returns when no restart is needed, or after a
/// restart that did not help (the report then names the library that ran). Throws
/// gaitopt::Error naming `where` when the chosen library is not installed.
void restart_on_blas(gaitopt::BlasChoice choice, char** argv, const std::string& where);

}  // namespace gaitopt_app
