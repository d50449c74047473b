#include "core/run/fit_surrogates.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/common/atomic_file.hpp"
#include "core/io/model_file.hpp"
#include "core/io/motion_file.hpp"
#include "core/io/surrogate_file.hpp"

namespace gaitopt {
namespace {

// Every coordinate but those of the floating base (the joint on ground) and locked ones.
std::vector<int> candidate_coordinates(const MultibodyModel& model) {
  std::vector<int> candidates;
  for (std::size_t i = 0; i < model.coordinates.size(); ++i) {
    bool base = false;
    for (const auto& j : model.joints) {
      if (j.parent >= 0) continue;
      for (const auto& ax : j.axes) base |= ax.function.coordinate == static_cast<int>(i);
    }
    if (!base && !model.coordinates[i].locked) candidates.push_back(static_cast<int>(i));
  }
  return candidates;
}

// Each coordinate's range in the motion, widened by a margin, within the model's range.
void sample_where_the_motion_goes(const MultibodyModel& model, const MotionTable& motion,
                                  double margin_deg, SurrogateFitOptions& options) {
  for (std::size_t i = 0; i < model.coordinates.size(); ++i) {
    const auto& co = model.coordinates[i];
    const int col = motion.column(co.name);
    if (col < 0 || motion.rows.empty()) continue;
    const double to_model = co.rotational && motion.in_degrees ? M_PI / 180 : 1.0;
    double lo = 1e300, hi = -1e300;
    for (const auto& row : motion.rows) {
      lo = std::min(lo, row[col] * to_model);
      hi = std::max(hi, row[col] * to_model);
    }
    const double margin = co.rotational ? margin_deg * M_PI / 180 : 0.05;
    options.ranges[static_cast<int>(i)] = {std::max(co.range_min, lo - margin),
                                           std::min(co.range_max, hi + margin)};
  }
}

}  // namespace

SurrogateFitSummary fit_model_surrogates(const SurrogateFitRequest& request) {
  const ModelFile model = load_model(request.model_file);
  SurrogateFitOptions options;
  options.samples = request.samples;
  if (!request.ranges_file.empty()) {
    sample_where_the_motion_goes(model.model, read_motion_table(request.ranges_file),
                                 request.margin_deg, options);
  }
  const std::vector<int> candidates = candidate_coordinates(model.model);
  std::vector<MuscleSurrogate> fits;
  SurrogateFitSummary summary;
  summary.tolerance = options.tolerance;
  for (const auto& muscle : model.muscles) {
    fits.push_back(fit_surrogate(model.model, muscle, candidates, options));
    bool ok = fits.back().rms_length <= options.tolerance;
    for (double r : fits.back().rms_moment_arm) ok = ok && r <= options.tolerance;
    summary.within_tolerance += ok;
  }
  summary.muscles = static_cast<int>(fits.size());
  const std::string origin = std::filesystem::path(request.model_file).filename().string();
  write_surrogates_yaml(request.output_file, origin, model.model, fits);
  summary.report = surrogate_fit_report(model.model, fits);
  write_file_atomically(request.output_file + ".md",
                        "# Surrogate fit of " + origin + "\n\n" + summary.report);
  return summary;
}

}  // namespace gaitopt
