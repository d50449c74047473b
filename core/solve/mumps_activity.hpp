#pragma once
// What a solve can learn of MUMPS's work, and hand it, when the program links gaitopt's MUMPS
// interposer (the CMake target gaitopt_kkt_interposer, core/solve/interpose/mumps_hook.cpp):
// its own `dmumps_c` between IPOPT and Debian's MUMPS counts and times MUMPS's analyses,
// factorizations and solves for the report's CPU table, and can hand MUMPS a METIS
// nested-dissection ordering of the KKT matrix (Debian's MUMPS is built without METIS).
// Without the interposer MUMPS runs unobserved and `solver.ordering: metis` is refused.

#include <string>
#include <vector>

#include "core/solve/solver_options.hpp"

namespace gaitopt {

/// What MUMPS did during one solve.
struct MumpsActivity {
  int analyses = 0;        ///< symbolic factorizations (one per matrix structure)
  int factorizations = 0;  ///< numerical factorizations, retries for memory included
  int solves = 0;          ///< MUMPS solve calls (one right-hand side each in IPOPT 3.11)
  double analysis_cpu = 0, factorization_cpu = 0, solve_cpu = 0;  ///< CPU seconds
  double ordering_cpu = 0;      ///< computing the METIS ordering (part of analysis_cpu)
  long long factor_entries = 0; ///< entries of the last factorization's factors (INFOG(29))
  int max_front = 0;            ///< largest frontal matrix of the last factorization (INFOG(11))
  int delayed_pivots = 0;       ///< pivots delayed in the last factorization (INFOG(13))
  double factor_flops = 0;      ///< floating-point operations of the last factorization (RINFOG(3))
  bool hooked = false;          ///< the hook saw the calls (false: MUMPS was not used)
  /// MUMPS could not allocate a workspace this many times (INFO(1) = -5 or -7 in the analysis,
  /// -13 in the factorization or solve); of the last: INFO(1), and INFO(2), the size it asked
  /// for in entries (negative: millions of entries).
  int out_of_memory = 0;
  int memory_error = 0;
  long long memory_asked = 0;
  std::string ordering_used;    ///< "metis" or MUMPS's choice after analysis (INFOG(7))
};

/// The interposer's entry points.
struct MumpsInterposer {
  /// Starts a solve's accounting with the given ordering.
  void (*begin)(KktOrdering ordering);
  /// The activity since `begin`.
  MumpsActivity (*activity)();
};

/// Called once by the interposer when the program starts.
void register_mumps_interposer(const MumpsInterposer& interposer);

/// The interposer this program links, or nullptr.
const MumpsInterposer* mumps_interposer();

}  // namespace gaitopt
