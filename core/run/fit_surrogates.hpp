#pragma once
// `gaitopt fit-surrogates`: polynomial muscle-path surrogates for every muscle of a model, fit
// over ranges that serve gait (or where a motion goes, or the model's ranges), written with a
// report beside them.

#include <string>
#include <vector>

#include "core/muscle/surrogate.hpp"

namespace gaitopt {

/// Where each coordinate is sampled by default, when the model names it:
/// data/surrogates/gait_ranges.yaml.
std::string default_gait_ranges_file();

/// The maximal angle between a coordinate's samples and its default value when the gait table
/// does not name it [deg].
inline constexpr double kUnlistedHalfRangeDeg = 90;

struct SurrogateFitRequest {
  std::string model_file;   ///< gaitopt model YAML or OpenSim .osim
  std::string output_file;  ///< the coefficients (YAML); the report goes to OUTPUT.md
  int samples = 1500;       ///< per muscle
  /// A motion (.mot/.sto or CSV): each coordinate it holds is sampled over its range there,
  /// widened by `margin_deg` (rotations) or 0.05 m, within the model's range; the others as
  /// by default. "" = the default ranges.
  std::string ranges_file;
  double margin_deg = 10;
  bool model_ranges = false;  ///< every coordinate over its full range in the model
  std::string gait_ranges_file = default_gait_ranges_file();
};

/// The interval a coordinate is sampled over, and where it comes from.
struct SamplingRange {
  int coordinate = -1;
  double lower = 0, upper = 0;  ///< in the coordinate's unit (rad or m)
  std::string source;           ///< e.g. "gait table", "model's range within 90° of the default"
};

struct SurrogateFitSummary {
  std::string report;  ///< the Markdown report (also written to OUTPUT.md)
  int muscles = 0;
  int within_tolerance = 0;  ///< muscles whose length and moment-arm RMS errors are all ≤ tolerance
  double tolerance = 0;      ///< m
  std::vector<SamplingRange> ranges;  ///< per candidate coordinate, in the model's order
  /// One line per muscle above the tolerance: its name, each RMS error above it and by how much.
  std::vector<std::string> misses;
};

/// The sampling range of every coordinate a muscle may span (the floating base and locked
/// coordinates excluded), in the model's order. By default: the gait table's range (rotational
/// coordinates it names) within the model's range; any other coordinate over its range in the
/// model, rotations within kUnlistedHalfRangeDeg of the default value. With a motion
/// (`ranges_file`) the coordinates it holds take its range ± the margin; with `model_ranges`
/// every coordinate takes the model's range.
std::vector<SamplingRange> surrogate_sampling_ranges(const MultibodyModel& model,
                                                     const SurrogateFitRequest& request);

/// Fits every muscle over the coordinates it spans, sampled over `surrogate_sampling_ranges`,
/// and writes the coefficients and the report.
SurrogateFitSummary fit_model_surrogates(const SurrogateFitRequest& request);

}  // namespace gaitopt
