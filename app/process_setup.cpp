#include "app/process_setup.hpp"

#include <malloc.h>
#include <unistd.h>

#include <cstdlib>
#include <limits>

#include "core/solve/blas_choice.hpp"

namespace gaitopt_app {
namespace {

// Marks a process that was restarted for its BLAS, so that it never restarts twice.
constexpr const char* kRestartedVariable = "GAITOPT_BLAS_RESTARTED";

// MUMPS allocates its factor workspace anew at every factorization. glibc serves large blocks
// with fresh mmap pages that the kernel zero-fills and faults in each time, and unmaps them on
// free: on the 2D walking problem that was half of the solve's wall time (page faults and
// clearing; measured 8.0–8.9 s → 4.1 s for 60 iterations). Serving every block from the heap
// and never trimming it lets each factorization reuse the previous one's memory. (Raising the
// mmap threshold is not enough: glibc caps it at 32 MiB, below MUMPS's workspace.)
// GAITOPT_REUSE_FREED_MEMORY=0 keeps glibc's defaults (for comparisons).
void keep_freed_memory_for_reuse() {
  const char* env = std::getenv("GAITOPT_REUSE_FREED_MEMORY");
  if (env != nullptr && std::string(env) == "0") return;
  mallopt(M_MMAP_MAX, 0);  // no block is served by mmap
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
}

// MUMPS orders the KKT matrix with SCOTCH (Debian's MUMPS has no METIS), and SCOTCH 7 splits
// the ordering over threads, which makes the ordering — and from a few iterations on, the
// whole solve — differ from run to run (185–235 iterations from one guess, or a different
// outcome). One SCOTCH thread gives identical runs at the same speed. A value the user set is
// kept.
void make_orderings_reproducible() { setenv("SCOTCH_PTHREAD_NUMBER", "1", /*overwrite=*/0); }

}  // namespace

void prepare_process_for_solving() {
  keep_freed_memory_for_reuse();
  make_orderings_reproducible();
}

void restart_on_blas(gaitopt::BlasChoice choice, char** argv, const std::string& where) {
  if (gaitopt::blas_choice_met(choice, gaitopt::loaded_blas())) return;
  const std::vector<std::string> folders = gaitopt::blas_folders(choice, where);
  if (std::getenv(kRestartedVariable) != nullptr) return;  // tried once; the report says
  std::string path;
  for (const std::string& f : folders) path += f + ":";
  if (const char* old = std::getenv("LD_LIBRARY_PATH")) path += old;
  if (!path.empty() && path.back() == ':') path.pop_back();
  setenv("LD_LIBRARY_PATH", path.c_str(), 1);
  setenv(kRestartedVariable, std::string(gaitopt::enum_name(choice)).c_str(), 1);
  execv("/proc/self/exe", argv);
  // exec failed: carry on with the loaded library (the report names it)
}

}  // namespace gaitopt_app
