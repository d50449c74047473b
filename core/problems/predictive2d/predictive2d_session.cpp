// The 2D predictive walking problem (docs/formulation.md §2) as a session: model, surrogates and
// guess from the spec; after the solve, the gait analysis of §4.1 and its files.

#include <cmath>
#include <filesystem>

#include "core/io/model_file.hpp"
#include "core/io/motion_file.hpp"
#include "core/io/surrogate_file.hpp"
#include "core/ocp/radau_transcription.hpp"
#include "core/problems/musculoskeletal/gait_cycle.hpp"
#include "core/problems/musculoskeletal/gait_report.hpp"
#include "core/problems/musculoskeletal/musculoskeletal_files.hpp"
#include "core/problems/predictive2d/gait_files.hpp"
#include "core/problems/predictive2d/gait_samples.hpp"
#include "core/problems/predictive2d/predictive2d_guess.hpp"
#include "core/problems/predictive2d/predictive2d_problem.hpp"
#include "core/problems/predictive2d/predictive2d_section.hpp"
#include "core/problems/predictive2d/predictive2d_type.hpp"
#include "core/report/trajectory_files.hpp"

namespace gaitopt {
namespace fs = std::filesystem;

namespace {

class Predictive2dSession : public ProblemSession {
 public:
  Predictive2dSession(const Predictive2dSection& section, int intervals)
      : intervals_(intervals), section_(section),
        model_(section_.model()),
        problem_(model_, read_surrogates_yaml(section_.surrogate_file, model_.model, model_.muscles),
                 section_.options) {
    const int N = intervals;
    CoordinateGuess coords;
    if (section_.guess.number == 1) {
      coords = quasi_random_guess(problem_, N);
      notes_.push_back("initial guess 1: quasi-random (standing straight, moving forward at the "
                       "prescribed speed)");
    } else {
      coords = motion_guess(problem_, read_motion_table(section_.guess.file), N,
                            section_.guess.motion, notes_);
    }
    nlp_ = transcribe_radau(problem_, N, predictive2d_guess(problem_, coords));
    transcribed(problem_.description(), N);
    if (!section_.locks.empty()) notes_.push_back(coordinate_locks_note(section_.locks));
    notes_.push_back(section_.spheres.empty()
                         ? fmt::format("contact spheres: the model's own ({})", model_.contacts.size())
                         : fmt::format("contact spheres: the {} per foot listed in the spec "
                                       "(model.contact.spheres), replacing the model's {}",
                                       section_.spheres.size(), section_.model_spheres));
    for (const Predictive2dSection::SpecActuator& a : section_.actuators) {
      notes_.push_back(fmt::format("torque actuator from the spec (model.actuators) on {}: optimal "
                                   "force {:g}, control [{:g}, {:g}]", a.coordinate,
                                   a.actuator.optimal_force, a.actuator.min_control,
                                   a.actuator.max_control));
    }
  }

  std::string name() const override { return problem_.name(); }

  void write_results(const std::string& dir, const std::vector<double>& x,
                     RunRecord& record) const override {
    const OcpDescription& d = problem_.description();
    const int N = intervals_;
    write_solution_csv((fs::path(dir) / "solution.csv").string(), d,
                       extract_radau_trajectory(d, N, x));
    record.files.push_back("solution.csv — the half gait cycle: time, states and controls at t0 "
                           "and the collocation points (physical units)");

    const Trajectory mesh = extract_radau_trajectory(d, N, x, true);
    const int fwd = problem_.x_q(problem_.forward_dof());
    const double distance = mesh.states[N][fwd] - mesh.states[0][fwd];
    const GaitSamples half = evaluate_mesh_points(problem_, mesh);
    const GaitCycle cycle = reconstruct_gait_cycle(problem_.symmetry(), half, distance,
                                                   mesh.final_time, model_.model.total_mass());
    if (!cycle.heel_strike_found) {
      record.notes.push_back("no heel strike found (the vertical GRF of neither foot crosses "
                             "20 N): the cycle starts at the half cycle's first mesh point");
    } else if (cycle.from_left) {
      record.notes.push_back("no right heel strike in the half cycle: the cycle was built from "
                             "the left one and mirrored");
    }
    write_gait_cycle_csv((fs::path(dir) / "gait_cycle.csv").string(), problem_, cycle);
    write_coordinates_mot((fs::path(dir) / "motion.mot").string(), problem_.dynamics_model(),
                          cycle.samples.time, cycle.samples.q);
    write_ground_reactions_mot((fs::path(dir) / "grf.mot").string(), problem_.feet(),
                               cycle.samples.time, cycle.samples.feet);
    record.files.push_back("gait_cycle.csv — the full gait cycle from right heel strike: angles "
                           "(deg), speeds, generalized forces (per kg), GRFs (%BW), activations, "
                           "excitations, tendon forces (N)");
    record.files.push_back("motion.mot — the full gait cycle, every model coordinate (OpenSim "
                           "motion, degrees): load it on " + section_.model_file +
                           "'s .osim");
    record.files.push_back("grf.mot — ground reaction forces, centres of pressure and free "
                           "moments per foot (OpenSim external loads)");

    const std::string experimental = (fs::path(shared_data_dir()) / "experimental" / "subject1").string();
    const std::vector<GaitCurve> curves = gait_curves(problem_, cycle, experimental, record.notes);
    CurvePlotLayout layout;
    layout.sheets = {{"kinematics", {.title = "right leg angles, moments and ground reactions"}},
                     {"activations", emg_activation_sheet()}};
    for (const auto& f : write_gait_plots(dir, curves, record.notes, layout)) record.files.push_back(f);

    std::string gait = gait_table(cycle, problem_.options().weights.metabolic > 0
                                             ? "Bhargava 2004"
                                             : "Bhargava 2004; not in the objective");
    gait += "## Against measured gait (subject1, mean ± SD of 11 trials)\n\n";
    gait += gait_curves_table(curves);
    gait += "\nR² = max(0, 1 − Σ(y − f)²/Σ(y − ȳ)²) with y the measured mean and f the simulation "
            "on the same 100-point grid (docs/formulation.md §4.2); EMG is in arbitrary units, scaled to "
            "the simulated activation's peak before comparing shapes.\n";
    record.sections.push_back(gait);

    nlohmann::ordered_json& j = record.results;
    add_gait_metrics(cycle, mesh.final_time, distance, j);
    nlohmann::ordered_json fits = nlohmann::ordered_json::object();
    for (const GaitCurve& c : curves) {
      if (!c.has_measurement()) continue;
      fits[c.id] = {{"r2", c.r2}, {"rmse", c.rmse}, {"unit", c.unit}};
    }
    j["curves"] = fits;
  }

 private:
  int intervals_;
  const Predictive2dSection& section_;
  ModelFile model_;
  Predictive2dProblem problem_;
};

}  // namespace

ProblemType predictive2d_type() {
  return {"predictive2d",
          "2D muscle-driven predictive simulation of walking (the paper's example 2)",
          [] { return std::make_unique<Predictive2dSection>(); },
          [](const ProblemSection& section, const TranscriptionOptions& t) {
            return std::make_unique<Predictive2dSession>(section_as<Predictive2dSection>(section),
                                                         t.intervals);
          }};
}

}  // namespace gaitopt
