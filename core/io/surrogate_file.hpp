#pragma once
// Surrogate coefficient files (YAML) and their fit report (Markdown).

#include <string>
#include <vector>

#include "core/muscle/geometry_path.hpp"
#include "core/muscle/surrogate.hpp"

namespace gaitopt {

void write_surrogates_yaml(const std::string& path, const std::string& origin,
                           const MultibodyModel& model, const std::vector<MuscleSurrogate>& fits);
/// Reads a file written by write_surrogates_yaml; coordinate names must exist in `model`.
std::vector<MuscleSurrogate> read_surrogates_yaml(const std::string& path, const MultibodyModel& model);
/// Reads the surrogates of `muscles`, one each, in the muscles' order: a surrogate for a
/// muscle that is not among them, a second one for a muscle or a muscle without one is a
/// gaitopt::Error naming the file (and the line).
std::vector<MuscleSurrogate> read_surrogates_yaml(const std::string& path, const MultibodyModel& model,
                                                  const std::vector<Muscle>& muscles);
/// One coordinate's row of a range table: [lower, upper] in degrees.
struct CoordinateRangeDeg {
  std::string name;
  double lower = 0, upper = 0;  ///< deg
};
/// A table of ranges of rotational coordinates (data/surrogates/gait_ranges.yaml): the key
/// `coordinates` maps each name to [lower, upper] in degrees, lower < upper, within ±360°.
/// Errors name the file, line and key.
std::vector<CoordinateRangeDeg> read_coordinate_ranges_deg(const std::string& path);

std::string surrogate_fit_report(const MultibodyModel& model, const std::vector<MuscleSurrogate>& fits);

}  // namespace gaitopt
