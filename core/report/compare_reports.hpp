#pragma once
// Comparing two runs or two sweeps by their metrics.json (docs/compare.md): which metrics
// differ, and whether any of them regressed beyond its tolerance.

#include <optional>
#include <string>
#include <vector>

namespace gaitopt {

/// Tolerances of `gaitopt compare` (defaults as documented in docs/compare.md).
struct CompareOptions {
  double objective = 1e-4;  ///< relative change of solver.objective, either direction
  double iterations = 0.10;  ///< relative increase of solver.iterations
  double r2 = 0.01;          ///< absolute drop of an R² under results
  std::optional<double> timing;  ///< regression when B's timing_s.total > timing × A's; unset: timings ignored
};

/// The keys `--tolerance KEY=VALUE` accepts, in the order the help lists them.
const std::vector<std::string>& compare_tolerance_keys();

/// Applies one `KEY=VALUE` to `options`; throws gaitopt::Error naming the valid keys when KEY is
/// unknown or VALUE is not a finite number ≥ 0.
void set_compare_tolerance(CompareOptions& options, const std::string& assignment);

/// One metric that differs between A and B.
struct MetricDiff {
  std::string run;   ///< run id (sweeps), "" when two reports are compared
  std::string key;   ///< key path in metrics.json, e.g. solver.objective
  std::string a, b;  ///< the values as JSON text ("" when the side lacks the key or it is null)
  std::optional<double> relative;  ///< (B − A)/|A| for numbers (±inf when A is 0)
  std::string tolerance;           ///< what is allowed, e.g. "1e-04 relative"
  enum class Verdict { kOk, kRegressed, kNote } verdict = Verdict::kNote;
};

/// One run id and how it compared.
struct RunComparison {
  std::string id;  ///< "" when two reports are compared
  /// Where the run has a metrics.json (a run folder without one is an incomplete report).
  enum class Presence { kBoth, kOnlyA, kOnlyB, kNeither } presence = Presence::kBoth;
  std::string a_summary, b_summary;  ///< status, iterations, objective ("—" when absent)
  std::vector<std::string> regressed_keys;  ///< keys beyond tolerance (also "missing from B")
  int differing = 0;                         ///< metrics shown for this run
  std::string note;  ///< e.g. which side holds a run folder without metrics.json
  /// False when A and B are reports of different problems (problem.name): nothing compared.
  bool comparable = true;
  bool regressed() const { return !regressed_keys.empty(); }
};

struct Comparison {
  std::string a_path, b_path;
  bool sweeps = false;  ///< two sweep folders (runs matched by id), else two reports
  CompareOptions options;
  std::vector<MetricDiff> metrics;
  std::vector<RunComparison> runs;

  bool regressed() const;
  std::string markdown() const;  ///< table of differing metrics, a line per run, the verdict
  std::string json() const;      ///< the same as a JSON document
};

/// Compares A with B. Each is a report folder (holding metrics.json), a metrics.json file or a
/// sweep folder (holding runs/<run id>/ report folders); two reports or two sweeps. Throws
/// gaitopt::Error naming the path for a missing path, unreadable or invalid JSON, a value of
/// another type or range than gaitopt writes, a folder that is neither, a report compared with a
/// sweep, or two reports of different problems (a sweep's run of another problem is not
/// compared, and says so).
Comparison compare_reports(const std::string& a, const std::string& b,
                           const CompareOptions& options = {});

}  // namespace gaitopt
