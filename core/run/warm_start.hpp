#pragma once
// A warm start (`initial_guess.from` in a spec): the solution of an earlier report replaces the
// problem's own guess. Its solution.csv holds the states and controls in physical units at the
// mesh start and every collocation point; they are matched by name and interpolated, linearly
// in time normalized by each solve's horizon, at the new mesh's points, so that a report of the
// same problem on a coarser (or the same) mesh seeds a solve, or an interrupted solve goes on.
// The static parameters and a free final time come from the report's metrics.json
// (results.solution). Values outside the new problem's bounds are moved onto them. On the same
// NLP (same problem, mesh and sizes) the report's exact point and IPOPT's multipliers are
// used instead, so that IPOPT resumes where it stopped.

#include <optional>
#include <string>
#include <vector>

#include "core/ocp/nlp.hpp"
#include "core/ocp/ocp.hpp"
#include "core/solve/solve_result.hpp"

namespace gaitopt {

/// The report file that holds IPOPT's last iterate with its multipliers.
inline constexpr const char* kRestartPointFile = "ipopt_point.txt";

/// Writes `result`'s point (scaled x, bound and constraint multipliers, barrier parameter) to
/// `path`; nothing when IPOPT returned no point.
void write_restart_point(const std::string& path, const SolveResult& result);

struct WarmStartSummary {
  std::string source;                   ///< the solution.csv read
  int rows = 0;                         ///< its time points
  int matched_states = 0, matched_controls = 0, matched_parameters = 0;
  std::vector<std::string> not_found;   ///< variables the report lacks (the problem's guess kept)
  int clipped = 0;                      ///< values moved onto their bounds
  bool final_time = false;              ///< a free final time taken from the report
  /// Same problem and mesh, and the report holds IPOPT's point: the start with multipliers.
  std::optional<PrimalDualStart> restart;
  std::string note() const;             ///< for the report's notes
};

/// Replaces the start of `nlp` (the Radau transcription of `d` on `intervals` intervals) by the
/// report `from` (a folder or its solution.csv). When the report solved an NLP of the same
/// size on the same mesh and holds ipopt_point.txt, the start is that point exactly and
/// `restart` holds its multipliers. Throws gaitopt::Error naming the file for an unreadable
/// table or one that shares no variable with the problem.
WarmStartSummary warm_start(const std::string& from, const OcpDescription& d, int intervals, Nlp& nlp);

}  // namespace gaitopt
