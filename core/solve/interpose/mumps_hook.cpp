// gaitopt's own `dmumps_c`, between IPOPT and Debian's MUMPS (core/solve/mumps_activity.hpp):
// IPOPT calls `dmumps_c` through the dynamic linker; the definition in the executable comes
// first in the lookup, and forwards to the library's with dlsym(RTLD_NEXT). Only programs
// that link the target gaitopt_kkt_interposer have it.

#include <dmumps_c.h>
#include <metis.h>

#include <algorithm>

#include "core/common/cpu_timer.hpp"
#include "core/common/error.hpp"
#include "core/solve/interpose/next_definition.hpp"
#include "core/solve/mumps_activity.hpp"

namespace gaitopt {
namespace {

// MUMPS's job codes (MUMPS 5.5 user guide §5.1) and the 1-based control/info indices used.
constexpr int kJobAnalysis = 1, kJobFactorization = 2, kJobSolve = 3;
constexpr int kJobAnalysisFactorization = 4, kJobFactorizationSolve = 5, kJobAll = 6;
constexpr int kIcntlOrdering = 7;        // ICNTL(7): 1 = the ordering in PERM_IN
constexpr int kInfogOrderingUsed = 7;    // INFOG(7)
constexpr int kInfogMaxFront = 11;       // INFOG(11), after factorization
constexpr int kInfogDelayedPivots = 13;  // INFOG(13)
constexpr int kRinfogFlops = 3;          // RINFOG(3): flops of the elimination
constexpr int kInfogFactorEntries = 29;  // INFOG(29), negative: millions of entries
// INFO(1) when an allocation of INFO(2) entries failed: the analysis's real (-5) or integer (-7)
// workspace, the factorization's or solve's (-13).
constexpr int kInfoAllocationFailures[] = {-5, -7, -13};

struct HookState {
  KktOrdering ordering = KktOrdering::kAutomatic;
  MumpsActivity activity;
  std::vector<MUMPS_INT> perm_in;  // kept alive until MUMPS has read it in the analysis
};

HookState& state() {
  static HookState s;
  return s;
}

using DmumpsFunction = void (*)(DMUMPS_STRUC_C*);

DmumpsFunction real_dmumps() {
  static const auto f = next_definition<DmumpsFunction>("dmumps_c");
  return f;
}

bool has_analysis(int job) {
  return job == kJobAnalysis || job == kJobAnalysisFactorization || job == kJobAll;
}
bool has_factorization(int job) {
  return job == kJobFactorization || job == kJobAnalysisFactorization ||
         job == kJobFactorizationSolve || job == kJobAll;
}
bool has_solve(int job) {
  return job == kJobSolve || job == kJobFactorizationSolve || job == kJobAll;
}

// The symmetric pattern of MUMPS's (irn, jcn) triplets (1-based, one triangle, duplicates
// and the diagonal allowed) as sorted adjacency lists without the diagonal.
struct Graph {
  std::vector<idx_t> start, adjacent;
  idx_t size() const { return static_cast<idx_t>(start.size()) - 1; }
};

Graph graph_of(const DMUMPS_STRUC_C& id) {
  const idx_t n = id.n;
  const long long entries = id.nnz > 0 ? id.nnz : id.nz;
  Graph g;
  g.start.assign(n + 1, 0);
  for (long long k = 0; k < entries; ++k) {
    const int i = id.irn[k] - 1, j = id.jcn[k] - 1;
    if (i == j) continue;
    ++g.start[i + 1];
    ++g.start[j + 1];
  }
  for (idx_t i = 0; i < n; ++i) g.start[i + 1] += g.start[i];
  g.adjacent.resize(g.start[n]);
  std::vector<idx_t> fill(g.start.begin(), g.start.end() - 1);
  for (long long k = 0; k < entries; ++k) {
    const int i = id.irn[k] - 1, j = id.jcn[k] - 1;
    if (i == j) continue;
    g.adjacent[fill[i]++] = j;
    g.adjacent[fill[j]++] = i;
  }
  // METIS wants no repeated edges: sort each list and squeeze the repeats out.
  idx_t out = 0;
  for (idx_t i = 0; i < n; ++i) {
    const idx_t b = g.start[i], e = g.start[i + 1];
    std::sort(g.adjacent.begin() + b, g.adjacent.begin() + e);
    g.start[i] = out;
    for (idx_t p = b; p < e; ++p) {
      if (p != b && g.adjacent[p] == g.adjacent[p - 1]) continue;
      g.adjacent[out++] = g.adjacent[p];
    }
  }
  g.start[n] = out;
  g.adjacent.resize(out);
  return g;
}

// METIS nested dissection of the KKT pattern. Returns PERM_IN: the position of each row in
// the pivot order, 1-based. Rows much denser than the rest (the L-BFGS columns of IPOPT's
// extended system touch every variable) are set aside by METIS's pruning and ordered last,
// where they cost the least fill. The multiplier rows (zero diagonal) are ordered like any
// other node; MUMPS then delays those it cannot pivot on (docs/design.md has the counts; pairing
// each with a primal neighbour, as MUMPS's compressed orderings do, gave more fill here).
std::vector<MUMPS_INT> metis_positions(const DMUMPS_STRUC_C& id) {
  Graph g = graph_of(id);
  const idx_t n = g.size();
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_NUMBERING] = 0;
  options[METIS_OPTION_PFACTOR] = 100;  // prune nodes of degree > 10 × the average
  options[METIS_OPTION_SEED] = 1;       // the same ordering on every run
  std::vector<idx_t> perm(n), iperm(n);
  idx_t nv = n;
  const int status = METIS_NodeND(&nv, g.start.data(), g.adjacent.data(), nullptr, options,
                                  perm.data(), iperm.data());
  if (status != METIS_OK) return {};
  std::vector<MUMPS_INT> positions(n);
  for (idx_t i = 0; i < n; ++i) positions[i] = static_cast<MUMPS_INT>(iperm[i] + 1);
  return positions;
}

std::string ordering_name(int infog7) {
  switch (infog7) {
    case 0: return "AMD";
    case 1: return "metis";  // the user ordering, which only gaitopt's METIS sets
    case 2: return "AMF";
    case 3: return "SCOTCH";
    case 4: return "PORD";
    case 5: return "METIS (MUMPS)";
    case 6: return "QAMD";
    default: return "unknown";
  }
}

void begin_accounting(KktOrdering ordering) {
  state().ordering = ordering;
  state().activity = MumpsActivity{};
  state().perm_in.clear();
}

MumpsActivity activity() { return state().activity; }

// Linked into a program as an object file, this registers at start-up.
[[maybe_unused]] const bool registered = [] {
  register_mumps_interposer({begin_accounting, activity});
  return true;
}();

}  // namespace

}  // namespace gaitopt

// IPOPT's MUMPS interface calls this instead of the library's (see the top of this file).
extern "C" void dmumps_c(DMUMPS_STRUC_C* id) {
  using namespace gaitopt;
  HookState& s = state();
  MumpsActivity& a = s.activity;
  a.hooked = true;
  const int job = id->job;
  const double cpu0 = process_cpu_seconds();
  const bool analysis = has_analysis(job);
  if (analysis && s.ordering == KktOrdering::kMetis && id->irn != nullptr) {
    s.perm_in = metis_positions(*id);
    if (!s.perm_in.empty()) {
      id->icntl[kIcntlOrdering - 1] = 1;
      id->perm_in = s.perm_in.data();
    }
    a.ordering_cpu += process_cpu_seconds() - cpu0;
  }
  const double cpu1 = process_cpu_seconds();
  real_dmumps()(id);
  const double spent = process_cpu_seconds() - cpu1;
  if (std::find(std::begin(kInfoAllocationFailures), std::end(kInfoAllocationFailures), id->info[0]) !=
      std::end(kInfoAllocationFailures)) {
    ++a.out_of_memory;
    a.memory_error = id->info[0];
    a.memory_asked = id->info[1];
  }
  if (analysis) {
    ++a.analyses;
    a.analysis_cpu += process_cpu_seconds() - cpu0;  // the METIS ordering included
    a.ordering_used = ordering_name(id->infog[kInfogOrderingUsed - 1]);
  }
  // A job that combines steps is charged to its first numerical step.
  if (has_factorization(job)) {
    ++a.factorizations;
    if (!analysis) a.factorization_cpu += spent;
    const long long entries = id->infog[kInfogFactorEntries - 1];
    a.factor_entries = entries < 0 ? -entries * 1000000LL : entries;
    a.max_front = id->infog[kInfogMaxFront - 1];
    a.delayed_pivots = id->infog[kInfogDelayedPivots - 1];
    a.factor_flops = id->rinfog[kRinfogFlops - 1];
  }
  if (has_solve(job)) {
    ++a.solves;
    if (!analysis && !has_factorization(job)) a.solve_cpu += spent;
  }
}
