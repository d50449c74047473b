#pragma once
// Sweep specs (docs/sweeps.md): base problem specs × a grid of `--set` overrides (cartesian
// product, plus explicit extra combinations) × repeats, and how the runs are compared.

#include <string>
#include <utility>
#include <vector>

namespace gaitopt {

/// One overridden key and its value, as `--set key=value` takes them.
using Setting = std::pair<std::string, std::string>;

struct SweepAxis {
  std::string key;                  ///< a spec key path, e.g. derivatives, initial_guess.number
  std::vector<std::string> values;  ///< YAML scalar texts
};

/// How runs are compared (docs/formulation.md §4.3–4.4): ratios of `axis`'s other values to
/// `reference`, formed per value of `per` (and per spec and every other axis), then mean ± SD.
struct SweepComparison {
  std::string axis, reference, per;
  std::vector<std::string> metrics;  ///< runs.csv columns, e.g. total, iterations
  double exclusion = 1.01;  ///< a run is excluded when its objective > exclusion × its setting's best
};

struct SweepSpec {
  std::string file, name;
  std::vector<std::string> specs;  ///< absolute paths of the base problem specs
  std::vector<Setting> fixed;      ///< `set:` overrides for every run
  std::vector<SweepAxis> grid;
  /// Per spec (by its name): grid axes whose values differ for it (e.g. the walking problem
  /// has 3 initial guesses where the pendulums have 10).
  std::vector<std::pair<std::string, std::vector<SweepAxis>>> per_spec;
  /// Per spec: overrides of other keys for that spec only (e.g. a coarser mesh for one problem).
  std::vector<std::pair<std::string, std::vector<Setting>>> per_spec_fixed;
  std::vector<std::vector<Setting>> extra;  ///< combinations beyond the grid
  int repeat = 1;
  double run_timeout_s = 0;  ///< 0 = none
  bool has_comparison = false;
  SweepComparison compare;
};

struct SweepRun {
  std::string id;    ///< e.g. pendulum4__derivatives=fd__initial_guess.number=3__r1
  std::string spec;  ///< absolute path of the base spec
  std::string spec_name;  ///< its stem
  std::vector<Setting> settings;  ///< the grid / extra values of this run (axis order)
  int repeat = 1;                 ///< 1-based
  std::vector<std::string> overrides;  ///< key=value: fixed then settings
};

/// The metric columns a comparison may name (runs.csv).
const std::vector<std::string>& sweep_metric_names();

/// Why `name` cannot name a sweep ("" when it can): [A-Za-z0-9._-], not starting with '.', as it
/// names the sweep's folder under reports/sweeps/ and its Slurm jobs.
std::string sweep_name_problem(const std::string& name);

/// Reads and validates a sweep spec: every key, value and the comparison; every run's spec
/// with its overrides is loaded as `gaitopt solve` would (errors name the sweep file's line).
SweepSpec load_sweep_spec(const std::string& file);

/// Every run of the sweep in a stable order: specs, then the grid (first key slowest), then
/// the extra combinations, each repeated. Throws gaitopt::Error when two runs would share an id.
std::vector<SweepRun> expand_runs(const SweepSpec& sweep);

/// The run id's text for a value: letters, digits and ._+- kept, anything else becomes '-'.
std::string id_text(const std::string& value);

/// A run id's part for a spec name, key or value: its id_text, and when that is not the text
/// itself, '~' and 8 hex digits of the text's hash, so that different values never share an id
/// ("a b" → a-b~1c2d3e4f, "a-b" → a-b).
std::string run_id_part(const std::string& value);

}  // namespace gaitopt
