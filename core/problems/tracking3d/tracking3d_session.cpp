// The 3D tracking problem (docs/formulation.md §3) as a session: model, trial, guess and NLP from the
// spec; after the solve, the tracked curves with R² (§4.2), the calibrated spheres and the
// OpenSim files.

#include <cmath>
#include <filesystem>
#include <memory>

#include "core/io/model_file.hpp"
#include "core/io/motion_file.hpp"
#include "core/io/surrogate_file.hpp"
#include "core/ocp/radau_transcription.hpp"
#include "core/problems/musculoskeletal/musculoskeletal_files.hpp"
#include "core/problems/tracking3d/tracking3d_guess.hpp"
#include "core/problems/tracking3d/tracking3d_problem.hpp"
#include "core/problems/tracking3d/tracking3d_section.hpp"
#include "core/problems/tracking3d/tracking3d_type.hpp"
#include "core/problems/tracking3d/tracking_files.hpp"
#include "core/report/trajectory_files.hpp"

namespace gaitopt {
namespace fs = std::filesystem;

namespace {

std::unique_ptr<Tracking3dProblem> make_problem(const Tracking3dSection& s, int intervals,
                                                std::vector<std::string>& notes) {
  const ModelFile model = with_coordinate_locks(load_model(s.files.model), s.locks);
  const MotionTable ik = read_motion_table(s.files.ik);
  if (!ik.degrees_declared || ik.in_degrees) {  // read in degrees (tracked_trial.cpp)
    std::vector<std::string> rotational;
    for (const Coordinate& c : model.model.coordinates) {
      if (c.rotational) rotational.push_back(c.name);
    }
    warn_if_radians_read_as_degrees(ik, rotational, &notes);
  }
  TrackedTrial trial = process_trial(
      ik, read_motion_table(s.files.id), read_motion_table(s.files.grf),
      Tracking3dProblem::dof_names(model), Tracking3dProblem::dof_rotational(model),
      intervals, s.processing);
  return std::make_unique<Tracking3dProblem>(model, read_surrogates_yaml(s.files.surrogates, model.model, model.muscles),
                                             std::move(trial), s.options);
}

class Tracking3dSession : public ProblemSession {
 public:
  Tracking3dSession(const Tracking3dSection& section, int intervals)
      : intervals_(intervals), section_(section), problem_(make_problem(section_, intervals, notes_)) {
    std::unique_ptr<MuscleRedundancyGuess> muscles;
    if (section_.guess.number == 3) {
      muscles = std::make_unique<MuscleRedundancyGuess>(MuscleRedundancyGuess{
          read_muscle_guess_table(section_.files.activation),
          read_muscle_guess_table(section_.files.tendon_force),
          read_muscle_guess_table(section_.files.activation_rate),
          read_muscle_guess_table(section_.files.tendon_force_rate)});
    }
    const OcpGuess guess =
        tracking3d_guess(*problem_, intervals, section_.guess, muscles.get(), notes_);
    nlp_ = transcribe_radau(*problem_, intervals, guess);
    transcribed(problem_->description(), intervals);

    std::vector<std::string> actuated;
    for (int j = 0; j < problem_->n_actuator(); ++j) {
      actuated.push_back(problem_->trial().coordinates[problem_->actuator_dof(j)]);
    }
    if (!actuated.empty()) {
      notes_.push_back(fmt::format("torque actuators (the model's; no muscle spans these "
                                   "coordinates), {:g} N·m, τ {:g} s: {}",
                                   section_.options.actuator_optimal_force,
                                   section_.options.actuator_time_constant, fmt::join(actuated, ", ")));
    }
    if (!section_.locks.empty()) notes_.push_back(coordinate_locks_note(section_.locks));
    for (const std::string& n : problem_->trial().notes) notes_.push_back(n);
    notes_.push_back(sphere_set_text(section_.options));
    std::vector<std::string> passive;
    for (int k = 0; k < problem_->n_dof(); ++k) {
      const std::string& name = problem_->trial().coordinates[k];
      if (section_.options.passive_torques.count(name)) passive.push_back(name);
    }
    notes_.push_back(fmt::format("passive joint torques ({}) on {} coordinates: {}",
                                 section_.options.paper_passive_torques
                                     ? "the seed paper's, docs/formulation.md §3.4, by coordinate "
                                       "name; model.passive_torques gives others"
                                     : "model.passive_torques",
                                 passive.size(), passive.empty() ? "none" : fmt::format("{}", fmt::join(passive, ", "))));
    const int np = problem_->description().n_parameters;
    notes_.push_back(np == 0 ? std::string("contact model as given (no calibrated parameters)")
                             : fmt::format("{} contact parameters calibrated (shared by both feet)", np));
  }

  std::string name() const override { return problem_->name(); }

  void write_results(const std::string& dir, const std::vector<double>& x,
                     RunRecord& record) const override {
    const Tracking3dProblem& p = *problem_;
    const OcpDescription& d = p.description();
    const int N = intervals_;
    Trajectory all = extract_radau_trajectory(d, N, x);
    for (double& t : all.time) t += p.trial().window_start;
    write_solution_csv((fs::path(dir) / "solution.csv").string(), d, all);
    record.files.push_back("solution.csv — time (trial clock), states and controls at the mesh "
                           "start and the collocation points (physical units)");

    const TrackingSolution s = evaluate_tracking_solution(p, N, x);
    write_coordinates_mot((fs::path(dir) / "motion.mot").string(), p.dynamics_model(), s.time,
                          mesh_coordinates(p, s));
    write_ground_reactions_mot((fs::path(dir) / "grf.mot").string(), p.feet(), s.time,
                               mesh_foot_loads(s));
    write_contact_spheres((fs::path(dir) / "contact_spheres.csv").string(), p, s);
    record.files.push_back("motion.mot — the mesh points, every model coordinate (OpenSim motion, "
                           "degrees): load it on " + section_.files.model + "'s .osim");
    record.files.push_back("grf.mot — ground reaction force, centre of pressure and free torque "
                           "per foot (OpenSim external loads)");
    record.files.push_back("contact_spheres.csv — every contact sphere's centre and radius "
                           "(calibrated and generic, m, body frame)");

    const std::vector<GaitCurve> curves = tracking_curves(p, s);
    std::vector<double> sample_time(s.time.begin(), s.time.begin() + N);
    write_tracking_csv((fs::path(dir) / "tracking.csv").string(), curves, sample_time);
    record.files.push_back("tracking.csv — per tracking sample, the tracked and simulated joint "
                           "angles (deg), torques (N·m), GRF (%BW) and GRM (N·m)");
    CurvePlotLayout layout;
    layout.x_label = "time [s]";
    layout.x_min = p.trial().window_start;
    layout.x_max = p.trial().window_end;
    layout.against = "the tracked trial (grey, dashed)";
    layout.caption = "dotted lines: right and left heel strike and toe off (vertical GRF 20 N)";
    layout.sheets = {{"angles", {.title = "joint angles"}},
                     {"torques", {.title = "joint moments"}},
                     {"ground_reactions", {.title = "ground reactions"}},
                     {"activations", emg_activation_sheet()}};
    for (int side = 0; side < 2; ++side) {
      for (double t : contact_events(s, side)) layout.vertical_lines.push_back(t);
    }
    layout.script = "tracking.gp";
    std::vector<GaitCurve> plotted = curves;
    for (GaitCurve& c : activation_curves(p, s, section_.files.emg, record.notes)) {
      plotted.push_back(std::move(c));
    }
    for (const auto& f : write_gait_plots(dir, plotted, record.notes, layout)) record.files.push_back(f);
    for (const auto& f : write_foot_plot(dir, p, s, record.notes)) record.files.push_back(f);

    const MeanSd r2 = r2_mean_sd(curves);
    const double r2_mean = r2.mean, r2_sd = r2.sd;
    std::string section = "## Tracking\n\n";
    section += fmt::format("R² over the {} tracked curves{}: {:.3f} ± {:.3f} (mean ± SD{}). "
                           "Simulated mesh point k against tracking sample k; R² = max(0, 1 − "
                           "Σ(y − f)²/Σ(y − ȳ)²) (docs/formulation.md §4.2).\n\n",
                           curves.size(), section_.paper_subject ? " of the paper's Fig 5" : "",
                           r2_mean, r2_sd, section_.paper_subject ? "; the paper: 0.95 ± 0.17" : "");
    section += gait_curves_table(curves);
    section += "\n## Contact spheres\n\n| sphere | body | x [mm] | z [mm] | radius [mm] | generic x / z / radius [mm] |\n|---|---|---:|---:|---:|---|\n";
    const ModelFile& m = p.model();
    for (std::size_t i = 0; i < m.contacts.size(); ++i) {
      const SphereGeometry<double>& c = s.spheres[i];
      const SphereGeometry<double>& g = s.generic[i];
      section += fmt::format("| {} | {} | {:.2f} | {:.2f} | {:.2f} | {:.2f} / {:.2f} / {:.2f} |\n",
                             m.contacts[i].name, m.model.bodies[m.contacts[i].body].name,
                             1e3 * c.center.x, 1e3 * c.center.z, 1e3 * c.radius, 1e3 * g.center.x,
                             1e3 * g.center.z, 1e3 * g.radius);
    }
    record.sections.push_back(section);

    nlohmann::ordered_json& j = record.results;
    nlohmann::ordered_json tracking;
    tracking["r2_mean"] = r2_mean;
    tracking["r2_sd"] = r2_sd;
    nlohmann::ordered_json per_curve = nlohmann::ordered_json::object();
    nlohmann::ordered_json rmse = nlohmann::ordered_json::object();
    for (const GaitCurve& c : curves) {
      per_curve[c.id] = c.r2;
      rmse[c.id] = {{"rmse", c.rmse}, {"unit", c.unit}};
    }
    tracking["r2"] = per_curve;
    tracking["rmse"] = rmse;
    j["tracking"] = tracking;
    nlohmann::ordered_json params = nlohmann::ordered_json::object();
    for (int i = 0; i < d.n_parameters; ++i) {
      params[d.parameter_names[i]] = {{"value", s.parameters[i]},
                                      {"generic", p.generic_parameters()[i]},
                                      {"lower", d.p_bounds.lower[i]},
                                      {"upper", d.p_bounds.upper[i]}};
    }
    j["contact_parameters"] = params;
    j["window_s"] = {p.trial().window_start, p.trial().window_end};
  }

 private:
  int intervals_;
  const Tracking3dSection& section_;
  std::unique_ptr<Tracking3dProblem> problem_;
};

}  // namespace

ProblemType tracking3d_type() {
  return {"tracking3d",
          "3D muscle-driven tracking of walking with contact-model calibration (the paper's "
          "example 3)",
          [] { return std::make_unique<Tracking3dSection>(); },
          [](const ProblemSection& section, const TranscriptionOptions& t) {
            return std::make_unique<Tracking3dSession>(section_as<Tracking3dSection>(section),
                                                       t.intervals);
          }};
}

}  // namespace gaitopt
