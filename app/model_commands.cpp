#include "app/model_commands.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>

#include "app/exit_codes.hpp"
#include "core/io/model_file.hpp"
#include "core/io/motion_file.hpp"
#include "core/io/osim_import.hpp"
#include "core/io/surrogate_file.hpp"
#include "core/run/eval_paths.hpp"
#include "core/run/fit_surrogates.hpp"

namespace gaitopt_app {
namespace {

int run_import_osim(const ModelCommands& c) {
  const gaitopt::OsimImport imp = gaitopt::import_osim(c.model_file);
  for (const auto& m : imp.messages) {
    const std::string who = m.component.empty() ? m.type : m.type + " '" + m.component + "'";
    std::fprintf(stderr, "%s:%d: %s: %s: %s\n", c.model_file.c_str(), m.line,
                 m.severity == gaitopt::ImportMessage::Severity::kError ? "error" : "warning",
                 who.c_str(), m.what.c_str());
  }
  const gaitopt::ModelFile file{imp.model, imp.muscles, imp.contacts, imp.actuators};
  gaitopt::write_model_yaml(file, c.output,
                            std::filesystem::path(c.model_file).filename().string());
  const auto with_activation = std::count_if(imp.actuators.begin(), imp.actuators.end(),
                                             [](const auto& a) { return a.activation_dynamics; });
  const std::string activation =
      with_activation > 0 ? fmt::format(" ({} with activation dynamics)", with_activation) : "";
  fmt::print("{} (OpenSim {}): {} bodies, {} joints, {} coordinates ({} degrees of freedom), {} "
             "muscles, {} contact spheres, {} coordinate actuators{} -> {}\n",
             c.model_file, imp.format, imp.model.bodies.size(), imp.model.joints.size(),
             imp.model.coordinates.size(), imp.model.dofs().size(), imp.muscles.size(),
             imp.contacts.size(), imp.actuators.size(), activation, c.output);
  return kSolved;
}

int run_fit_surrogates(const ModelCommands& c) {
  gaitopt::SurrogateFitRequest request;
  request.model_file = c.model_file;
  request.output_file = c.surrogate_output;
  request.samples = c.fit_samples;
  request.ranges_file = c.ranges_file;
  request.margin_deg = c.margin_deg;
  request.model_ranges = c.model_ranges;
  const gaitopt::SurrogateFitSummary s = gaitopt::fit_model_surrogates(request);
  fmt::print("{}\n{}: {} of {} muscles within {:.0f} mm RMS -> {} (report {}.md)\n", s.report,
             std::filesystem::path(c.model_file).filename().string(), s.within_tolerance,
             s.muscles, 1e3 * s.tolerance, request.output_file, request.output_file);
  return s.misses.empty() ? kSolved : kNotConverged;
}

int run_eval_paths(const ModelCommands& c) {
  const gaitopt::ModelFile model = gaitopt::load_model(c.model_file);
  const gaitopt::MotionTable input = gaitopt::read_motion_table(c.coordinates_file);
  std::vector<gaitopt::MuscleSurrogate> surrogates;
  if (!c.surrogate_file.empty()) {
    surrogates = gaitopt::read_surrogates_yaml(c.surrogate_file, model.model, model.muscles);
  }
  const gaitopt::PathTable t =
      gaitopt::evaluate_paths(model, input, c.surrogate_file.empty() ? nullptr : &surrogates);
  gaitopt::write_path_table_csv(c.output, t);
  fmt::print("{}: {} rows x {} columns ({}) -> {}\n", c.coordinates_file, t.rows.size(),
             t.columns.size(), c.surrogate_file.empty() ? "path geometry" : "surrogates",
             c.output);
  return kSolved;
}

}  // namespace

ModelCommands& add_model_commands(CLI::App& app) {
  static ModelCommands c;
  c.import = app.add_subcommand(
      "import-osim",
      "Convert an OpenSim model (.osim, 3.x or 4.x) into gaitopt's model YAML (docs/models.md): "
      "bodies, joints, coordinates, muscles with their paths, contact spheres and coordinate "
      "actuators; every component it does not import is listed");
  c.import->add_option("MODEL", c.model_file, "OpenSim model file")->required()->check(CLI::ExistingFile);
  c.import->add_option("-o,--output", c.output, "Model YAML to write")->required();
  c.import->footer(std::string("Example:\n"
                               "  gaitopt import-osim ../shared/data/models/gait10dof18musc.osim "
                               "-o gait10dof18musc.yaml\n\n"
                               "Exit codes:\n"
                               "  0  imported (warnings name what was not)\n"
                               "  2  not an OpenSim model gaitopt can read (the message names the "
                               "element and line)\n") +
                   kInternalErrorLine);

  c.fit = app.add_subcommand(
      "fit-surrogates",
      "Fit polynomial muscle-path surrogates (docs/formulation.md §2.7) to a model's muscle "
      "geometry: per muscle, the coordinates it spans, order raised from 3 to 9 until the RMS "
      "errors of length and every moment arm are within 3 mm, on the fitted samples and on as "
      "many fresh ones; writes coefficients and a report. "
      "Each coordinate is sampled over a range that serves gait: the gait table's "
      "(data/surrogates/gait_ranges.yaml, PredSim's ranges) for the coordinates it names, else "
      "the model's range within 90° of the default value; the ranges used are listed");
  c.fit->add_option("MODEL", c.model_file, "gaitopt model YAML or OpenSim .osim")->required()->check(CLI::ExistingFile);
  c.fit->add_option("-o,--output", c.surrogate_output, "Coefficient file (YAML)")->capture_default_str();
  c.fit->add_option("--samples", c.fit_samples, "Samples per muscle (fitted; as many fresh ones check the fit)")
      ->check(CLI::Range(50, 1000000))
      ->capture_default_str();
  CLI::Option* ranges =
      c.fit->add_option("--ranges", c.ranges_file,
                        "Sample each coordinate this motion holds (.mot/.sto or CSV with a header "
                        "of coordinate names) over its range there widened by --margin; the others "
                        "as by default")
          ->check(CLI::ExistingFile);
  c.fit->add_option("--margin", c.margin_deg, "Margin around --ranges [deg]")->capture_default_str();
  c.fit->add_flag("--model-ranges", c.model_ranges,
                  "Sample every coordinate over its full range in the model instead")
      ->excludes(ranges);
  c.fit->footer(std::string("Examples:\n"
                            "  gaitopt fit-surrogates gait2392.yaml -o gait2392_surrogates.yaml\n"
                            "  gaitopt fit-surrogates data/models/subject1_3d.yaml -o fit.yaml "
                            "--ranges data/tracking3d/ik_gait_1.mot\n\n"
                            "Exit codes:\n"
                            "  0  every muscle within 3 mm RMS\n"
                            "  1  some muscle above (each is named with its errors; the file is "
                            "written)\n"
                            "  2  bad input\n") +
                kInternalErrorLine);

  c.eval_paths = app.add_subcommand(
      "eval-paths",
      "Muscle-tendon lengths and moment arms at given coordinates, from the path geometry or a "
      "surrogate file: columns lmt_<muscle> and ma_<muscle>_<coordinate> [m], one row per input "
      "row");
  c.eval_paths->add_option("MODEL", c.model_file, "gaitopt model YAML or OpenSim .osim")->required()->check(CLI::ExistingFile);
  c.eval_paths->add_option("--coordinates", c.coordinates_file,
                           "CSV with a header of coordinate names (radians; others at their "
                           "defaults) or an OpenSim .mot/.sto")
      ->required()
      ->check(CLI::ExistingFile);
  c.eval_paths->add_option("--surrogate", c.surrogate_file, "Surrogate file from fit-surrogates")
      ->check(CLI::ExistingFile);
  c.eval_paths->add_option("-o,--output", c.output, "CSV to write")->required();
  c.eval_paths->footer(std::string("Example (a fit against the geometry it was fit to):\n"
                                   "  gaitopt eval-paths data/models/gait2d.yaml --coordinates "
                                   "q.mot -o geometry.csv\n"
                                   "  gaitopt eval-paths data/models/gait2d.yaml --coordinates "
                                   "q.mot --surrogate data/surrogates/gait2d.yaml -o fit.csv\n\n"
                                   "Exit codes:\n"
                                   "  0  written\n"
                                   "  2  bad input\n") +
                       kInternalErrorLine);
  return c;
}

int run_model_command(const ModelCommands& c) {
  if (c.import->parsed()) return run_import_osim(c);
  if (c.fit->parsed()) return run_fit_surrogates(c);
  if (c.eval_paths->parsed()) return run_eval_paths(c);
  return -1;
}

}  // namespace gaitopt_app
