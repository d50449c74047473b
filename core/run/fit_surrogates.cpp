#include "core/run/fit_surrogates.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include "core/common/atomic_file.hpp"
#include "core/io/data_dirs.hpp"
#include "core/io/model_file.hpp"
#include "core/io/motion_file.hpp"
#include "core/io/surrogate_file.hpp"

namespace gaitopt {
namespace {

// Every coordinate but those of the floating base (the joint on ground) and locked ones.
std::vector<int> candidate_coordinates(const MultibodyModel& model) {
  std::vector<int> candidates;
  const std::vector<bool> base = model.floating_base_coordinates();
  for (int c : model.dofs()) {
    if (!base[c]) candidates.push_back(c);
  }
  return candidates;
}

constexpr double kDeg = M_PI / 180;

// A coordinate's value as the report gives it: degrees for rotations, metres for translations.
std::string value_text(const Coordinate& co, double v) {
  return co.rotational ? fmt::format("{:.4g}°", v / kDeg) : fmt::format("{:.4g} m", v);
}

// Every range below is within the model's range; `within` says so when that narrowed it.
SamplingRange within_model(int c, const Coordinate& co, double lo, double hi, std::string source) {
  SamplingRange r{c, std::max(co.range_min, lo), std::min(co.range_max, hi), std::move(source)};
  if (r.lower > lo || r.upper < hi) {
    r.source += fmt::format(", within the model's [{}, {}]", value_text(co, co.range_min),
                            value_text(co, co.range_max));
  }
  return r;
}

// A coordinate no table or motion gives a range: the model's, a rotation within
// kUnlistedHalfRangeDeg of its default value (a model's full range, e.g. ±120° at gait2392's
// hips, reaches poses no gait visits and where straight-line paths bend sharply).
SamplingRange unlisted(int c, const Coordinate& co, const std::string& why) {
  const std::string model = fmt::format("model's range{}", why);
  if (!co.rotational) return {c, co.range_min, co.range_max, model};
  const double half = kUnlistedHalfRangeDeg * kDeg;
  const double lo = std::max(co.range_min, co.default_value - half);
  const double hi = std::min(co.range_max, co.default_value + half);
  if (!(lo < hi)) return {c, co.range_min, co.range_max, model};
  if (lo == co.range_min && hi == co.range_max) return {c, lo, hi, model};
  return {
      c, lo, hi,
      fmt::format("model's [{}, {}] within {:g}° of the default{}", value_text(co, co.range_min),
                  value_text(co, co.range_max), kUnlistedHalfRangeDeg, why)};
}

std::string sampling_ranges_markdown(const MultibodyModel& model,
                                     const std::vector<SamplingRange>& ranges,
                                     const std::string& table_file) {
  std::string r =
      "Sampling ranges (uniform; coordinates not listed stay at their default values):\n\n"
      "| coordinate | lower | upper | from |\n|---|---|---|---|\n";
  bool table_used = false;
  for (const SamplingRange& s : ranges) {
    const Coordinate& co = model.coordinates[s.coordinate];
    r += fmt::format("| {} | {} | {} | {} |\n", co.name, value_text(co, s.lower),
                     value_text(co, s.upper), s.source);
    table_used |= s.source.rfind("gait table", 0) == 0;
  }
  if (table_used) r += fmt::format("\nThe gait table: {} (PredSim's ranges).\n", table_file);
  return r + "\n";
}

// "muscle: l_MT 4.618 mm RMS (1.618 mm above 3 mm), …, at order 9 (10 terms)", or "" within.
std::string miss_line(const MultibodyModel& model, const MuscleSurrogate& s, double tolerance) {
  std::vector<std::string> above;
  auto check = [&](const std::string& what, double rms) {
    if (rms > tolerance) {
      above.push_back(fmt::format("{} {:.3f} mm RMS ({:.3f} mm above {:.0f} mm)", what, 1e3 * rms,
                                  1e3 * (rms - tolerance), 1e3 * tolerance));
    }
  };
  check("l_MT", s.rms_length);
  check("l_MT on fresh samples", s.fresh_rms_length);
  for (std::size_t i = 0; i < s.rms_moment_arm.size(); ++i) {
    const std::string arm = "moment arm about " + model.coordinates[s.coordinates[i]].name;
    check(arm, s.rms_moment_arm[i]);
    if (i < s.fresh_rms_moment_arm.size())
      check(arm + " on fresh samples", s.fresh_rms_moment_arm[i]);
  }
  if (above.empty()) return "";
  return fmt::format("{}: {}, at order {} ({} terms)", s.muscle, fmt::join(above, ", "), s.order,
                     s.coefficients.size());
}

}  // namespace

std::string default_gait_ranges_file() {
  return gaitopt_data_dir() + "/surrogates/gait_ranges.yaml";
}

std::vector<SamplingRange> surrogate_sampling_ranges(const MultibodyModel& model,
                                                     const SurrogateFitRequest& request) {
  std::vector<SamplingRange> out;
  const std::vector<int> candidates = candidate_coordinates(model);
  if (request.model_ranges) {
    for (int c : candidates) {
      const Coordinate& co = model.coordinates[c];
      out.push_back({c, co.range_min, co.range_max, "model's range"});
    }
    return out;
  }
  std::map<std::string, CoordinateRangeDeg> table;
  for (const CoordinateRangeDeg& r : read_coordinate_ranges_deg(request.gait_ranges_file))
    table[r.name] = r;
  std::optional<MotionTable> motion;
  if (!request.ranges_file.empty()) motion = read_motion_table(request.ranges_file);
  for (int c : candidates) {
    const Coordinate& co = model.coordinates[c];
    const int col = motion ? motion->column(co.name) : -1;
    if (col >= 0 && !motion->rows.empty()) {
      // The coordinate's range in the motion, widened by the margin.
      const double to_model = co.rotational && motion->in_degrees ? kDeg : 1.0;
      double lo = 1e300, hi = -1e300;
      for (const auto& row : motion->rows) {
        lo = std::min(lo, row[col] * to_model);
        hi = std::max(hi, row[col] * to_model);
      }
      const double margin = co.rotational ? request.margin_deg * kDeg : 0.05;
      const std::string name = std::filesystem::path(request.ranges_file).filename().string();
      const SamplingRange r =
          within_model(c, co, lo - margin, hi + margin,
                       co.rotational ? fmt::format("{} ± {:g}°", name, request.margin_deg)
                                     : fmt::format("{} ± 0.05 m", name));
      out.push_back(r.lower < r.upper
                        ? r
                        : unlisted(c, co, fmt::format(" ({}'s range is outside it)", name)));
      continue;
    }
    const auto it = table.find(co.name);
    if (it == table.end()) {
      out.push_back(unlisted(c, co, ""));
    } else if (!co.rotational) {
      out.push_back(
          unlisted(c, co, " (the gait table's range is in degrees, the coordinate translational)"));
    } else if (it->second.upper * kDeg <= co.range_min || it->second.lower * kDeg >= co.range_max) {
      out.push_back(unlisted(c, co,
                             fmt::format(" (the gait table's [{:g}°, {:g}°] is outside it)",
                                         it->second.lower, it->second.upper)));
    } else {
      out.push_back(
          within_model(c, co, it->second.lower * kDeg, it->second.upper * kDeg, "gait table"));
    }
  }
  return out;
}

SurrogateFitSummary fit_model_surrogates(const SurrogateFitRequest& request) {
  const ModelFile model = load_model(request.model_file);
  SurrogateFitSummary summary;
  summary.ranges = surrogate_sampling_ranges(model.model, request);
  SurrogateFitOptions options;
  options.samples = request.samples;
  options.check_samples = request.samples;
  std::vector<int> candidates;
  for (const SamplingRange& r : summary.ranges) {
    options.ranges[r.coordinate] = {r.lower, r.upper};
    candidates.push_back(r.coordinate);
  }
  std::vector<MuscleSurrogate> fits;
  summary.tolerance = options.tolerance;
  for (const auto& muscle : model.muscles) {
    fits.push_back(fit_surrogate(model.model, muscle, candidates, options));
    const std::string miss = miss_line(model.model, fits.back(), options.tolerance);
    if (!miss.empty()) summary.misses.push_back(miss);
  }
  summary.muscles = static_cast<int>(fits.size());
  summary.within_tolerance = summary.muscles - static_cast<int>(summary.misses.size());
  const std::string origin = std::filesystem::path(request.model_file).filename().string();
  write_surrogates_yaml(request.output_file, origin, model.model, fits);
  summary.report = sampling_ranges_markdown(model.model, summary.ranges, request.gait_ranges_file) +
                   surrogate_fit_report(model.model, fits);
  if (!summary.misses.empty()) {
    summary.report += fmt::format("\nAbove {:.0f} mm RMS ({} of {} muscles):\n\n",
                                  1e3 * options.tolerance, summary.misses.size(), summary.muscles);
    for (const std::string& m : summary.misses) summary.report += "- " + m + "\n";
  }
  write_file_atomically(request.output_file + ".md",
                        "# Surrogate fit of " + origin + "\n\n" + summary.report);
  return summary;
}

}  // namespace gaitopt
