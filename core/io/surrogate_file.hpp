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
std::string surrogate_fit_report(const MultibodyModel& model, const std::vector<MuscleSurrogate>& fits);

}  // namespace gaitopt
