// The 3D predictive walking problem (docs/formulation.md §6) as a session: model, surrogates and
// guess from the spec; after the solve, the full gait cycle, its OpenSim files, the gait metrics
// and the objective's terms.

#include <cmath>
#include <filesystem>

#include "core/io/model_file.hpp"
#include "core/io/motion_file.hpp"
#include "core/io/surrogate_file.hpp"
#include "core/ocp/radau.hpp"
#include "core/ocp/radau_transcription.hpp"
#include "core/problems/musculoskeletal/gait_cycle.hpp"
#include "core/problems/musculoskeletal/gait_report.hpp"
#include "core/problems/musculoskeletal/musculoskeletal_files.hpp"
#include "core/problems/musculoskeletal/half_cycle_guess.hpp"
#include "core/problems/predictive3d/predictive3d_files.hpp"
#include "core/problems/predictive3d/predictive3d_problem.hpp"
#include "core/problems/predictive3d/predictive3d_section.hpp"
#include "core/problems/predictive3d/predictive3d_type.hpp"
#include "core/report/trajectory_files.hpp"

namespace gaitopt {
namespace fs = std::filesystem;

namespace {

/// The spec's options with the vertical coordinate's bounds set relative to the model.
Predictive3dOptions options_for(const Predictive3dSection& s, const ModelFile& model) {
  Predictive3dOptions o = s.options;
  if (!s.height_coordinate.empty()) {
    const double h = reference_pelvis_height(model);
    CoordinateLimits& l = o.limits.at(s.height_coordinate);
    l.q_lower = s.height_relative[0] * h;
    l.q_upper = s.height_relative[1] * h;
  }
  return o;
}

/// The half cycle at its mesh points 0..N−1 (states of the mesh point, the per-point controls
/// of the interval's first collocation point), as the gait analysis takes it.
GaitSamples evaluate_mesh_points(const Predictive3dProblem& p, const Trajectory& mesh) {
  const int N = static_cast<int>(mesh.time.size()) - 1;
  const int nd = p.n_dof(), nm = p.n_muscle();
  GaitSamples s;
  for (int k = 0; k < N; ++k) {
    const std::vector<double>& x = mesh.states[k];
    const std::vector<double>& u = mesh.controls[k];
    const Predictive3dPoint<double> point = p.evaluate_point(x.data(), u.data(), static_cast<double*>(nullptr));
    const MusculoskeletalDetails<double>& details = point.details;
    std::vector<double> q(nd), qd(nd), qdd(nd);
    for (int i = 0; i < nd; ++i) {
      q[i] = x[p.x_q(i)];
      qd[i] = x[p.x_qdot(i)];
      qdd[i] = u[p.u_qddot(i)];
    }
    std::vector<FootLoad> loads = foot_loads(p.feet(), details.contacts);
    std::vector<double> a(nm), e(nm), ft(nm);
    double metabolic = 0;
    for (int m = 0; m < nm; ++m) {
      a[m] = x[p.x_activation(m)];
      e[m] = p.options().muscle_variables.activation.excitation(a[m], u[p.u_activation_rate(m)]);
      ft[m] = details.hill[m].tendon_force;
      metabolic += point.rates[m].total;
    }
    std::vector<double> aa, ae;
    for (int j = 0; j < p.n_actuator(); ++j) {
      aa.push_back(x[p.x_actuator(j)]);
      ae.push_back(u[p.u_excitation(j)]);
    }
    s.time.push_back(mesh.time[k]);
    s.q.push_back(q);
    s.qdot.push_back(qd);
    s.qddot.push_back(qdd);
    s.torque.push_back(details.generalized_forces);
    s.feet.push_back(std::move(loads));
    s.activation.push_back(a);
    s.excitation.push_back(e);
    s.tendon_force.push_back(ft);
    s.actuator_activation.push_back(aa);
    s.actuator_excitation.push_back(ae);
    s.metabolic_rate.push_back(metabolic);
  }
  return s;
}

/// The objective's terms: Σ_k Σ_j B_j·h·term(k, j) / distance (§6.13).
struct ObjectiveTerms {
  double metabolic = 0, activation = 0, acceleration = 0, limit_torque = 0, slack = 0,
         actuator_excitation = 0;
  double total() const {
    return metabolic + activation + acceleration + limit_torque + slack + actuator_excitation;
  }
};

ObjectiveTerms objective_terms(const Predictive3dProblem& p, const Trajectory& t, int N, double distance) {
  const RadauScheme& rs = radau3();
  const double h = t.final_time / N;
  ObjectiveTerms o;
  for (int k = 0; k < N; ++k) {
    for (int j = 1; j <= 3; ++j) {
      const int row = 1 + 3 * k + (j - 1);
      const Predictive3dPoint<double> point =
          p.evaluate_point(t.states[row].data(), t.controls[row].data(), static_cast<double*>(nullptr));
      const double w = rs.B[j] * h / distance;
      o.metabolic += w * point.metabolic;
      o.activation += w * point.activation;
      o.acceleration += w * point.acceleration;
      o.limit_torque += w * point.limit_torque;
      o.slack += w * point.slack;
      o.actuator_excitation += w * point.actuator_excitation;
    }
  }
  return o;
}

class Predictive3dSession : public ProblemSession {
 public:
  Predictive3dSession(const Predictive3dSection& section, int intervals)
      : intervals_(intervals), section_(section), model_(section_.model()),
        problem_(model_, read_surrogates_yaml(section_.surrogate_file, model_.model, model_.muscles),
                 options_for(section_, model_)) {
    const int N = intervals;
    const CoordinateGuess coords = motion_guess(problem_, read_motion_table(section_.guess_file), N,
                                                section_.guess_motion, notes_);
    nlp_ = transcribe_radau(problem_, N, half_cycle_guess(problem_, problem_.symmetry(), coords));
    transcribed(problem_.description(), N);
    if (!section_.height_coordinate.empty()) {
      const CoordinateLimits& l = problem_.options().limits.at(section_.height_coordinate);
      notes_.push_back(fmt::format("{} within [{:.4f}, {:.4f}] m: [{:g}, {:g}] × the reference pelvis "
                                   "height {:.6f} m", section_.height_coordinate, l.q_lower, l.q_upper,
                                   section_.height_relative[0], section_.height_relative[1],
                                   reference_pelvis_height(model_)));
    }
    std::vector<std::string> negated;
    for (int k = 0; k < problem_.n_dof(); ++k) {
      if (problem_.mirror_sign(k) < 0) {
        negated.push_back(model_.model.coordinates[problem_.dynamics_model().dofs()[k]].name);
      }
    }
    notes_.push_back(fmt::format("left–right symmetry: side coordinates, muscles and actuators map "
                                 "onto their twins; negated in the mirror{}: {}",
                                 section_.options.mirror_negated.empty() ? " (from the joint axes)" : "",
                                 fmt::join(negated, ", ")));
  }

  std::string name() const override { return problem_.name(); }

  void write_results(const std::string& dir, const std::vector<double>& x,
                     RunRecord& record) const override {
    const OcpDescription& d = problem_.description();
    const int N = intervals_;
    const Trajectory full = extract_radau_trajectory(d, N, x);
    write_solution_csv((fs::path(dir) / "solution.csv").string(), d, full);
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
    write_coordinates_mot((fs::path(dir) / "motion.mot").string(), problem_.dynamics_model(),
                          cycle.samples.time, cycle.samples.q);
    write_ground_reactions_mot((fs::path(dir) / "grf.mot").string(), problem_.feet(),
                               cycle.samples.time, cycle.samples.feet);
    record.files.push_back("motion.mot — the full gait cycle from right heel strike, every model "
                           "coordinate (OpenSim motion, degrees): load it on the model's .osim");
    record.files.push_back("grf.mot — ground reaction forces, centres of pressure and free "
                           "moments per foot (OpenSim external loads)");

    const ObjectiveTerms terms = distance > 0 ? objective_terms(problem_, full, N, distance) : ObjectiveTerms{};
    std::string gait = gait_table(cycle, "Bhargava 2004, muscles only");
    gait += "## Objective terms (docs/formulation.md §6.13)\n\n| term | value | share |\n|---|---|---|\n";
    const double total = terms.total();
    auto row = [&](const char* name, double v) {
      gait += fmt::format("| {} | {:.6g} | {:.1f} % |\n", name, v, total != 0 ? 100 * v / total : 0.0);
    };
    row("metabolic energy", terms.metabolic);
    row("activations", terms.activation);
    row("accelerations", terms.acceleration);
    row("limit torques", terms.limit_torque);
    row("slack controls", terms.slack);
    row("actuator excitations", terms.actuator_excitation);
    gait += fmt::format("| total | {:.8g} | |\n", total);
    std::unique_ptr<ReferenceCycle> reference;
    if (!section_.reference_file.empty()) {
      reference = std::make_unique<ReferenceCycle>(
          read_reference_cycle(section_.reference_file, section_.reference_label, problem_));
    }
    const std::vector<GaitCurve> curves = predictive3d_curves(problem_, cycle, reference.get());
    CurvePlotLayout layout;
    layout.against = reference ? reference->label + " (dashed)" : "nothing";
    layout.sheets = {{"kinematics", {.title = "coordinates"}},
                     {"grf", {.title = "ground reactions"}},
                     {"activations", {.title = "activations (right leg, trunk)", .y_label = "activation (0–1)",
                                      .y_from_zero = true}}};
    for (const auto& f : write_gait_plots(dir, curves, record.notes, layout)) record.files.push_back(f);
    double angle_r2 = 0, angle_rmse = 0;
    int angles = 0;
    for (const GaitCurve& c : curves) {
      if (c.has_measurement() && c.unit == "deg") {
        angle_r2 += c.r2;
        angle_rmse += c.rmse;
        ++angles;
      }
    }
    if (reference) {
      gait += fmt::format("## Against {} ({})\n\n", reference->label, reference->file);
      gait += gait_curves_table(curves);
      if (angles > 0) {
        gait += fmt::format("\nJoint angles: mean R² {:.3f}, mean RMSE {:.2f}° over {} coordinates; R² = max(0, 1 − "
                            "Σ(y − f)²/Σ(y − ȳ)²) with y the reference on its grid (docs/formulation.md §4.2).\n",
                            angle_r2 / angles, angle_rmse / angles, angles);
      }
    }
    record.sections.push_back(gait);

    nlohmann::ordered_json& j = record.results;
    add_gait_metrics(cycle, mesh.final_time, distance, j);
    if (reference && angles > 0) {
      j["reference_angle_r2_mean"] = angle_r2 / angles;
      j["reference_angle_rmse_deg_mean"] = angle_rmse / angles;
    }
    nlohmann::ordered_json fits = nlohmann::ordered_json::object();
    for (const GaitCurve& c : curves) {
      if (c.has_measurement()) fits[c.id] = {{"r2", c.r2}, {"rmse", c.rmse}, {"unit", c.unit}};
    }
    j["curves"] = fits;
    j["objective_terms"] = {{"metabolic", terms.metabolic}, {"activation", terms.activation},
                            {"acceleration", terms.acceleration}, {"limit_torque", terms.limit_torque},
                            {"slack", terms.slack}, {"actuator_excitation", terms.actuator_excitation}};
  }

 private:
  int intervals_;
  const Predictive3dSection& section_;
  ModelFile model_;
  Predictive3dProblem problem_;
};

}  // namespace

ProblemType predictive3d_type() {
  return {"predictive3d",
          "3D muscle-driven predictive simulation of walking (PredSim's reference problem)",
          [] { return std::make_unique<Predictive3dSection>(); },
          [](const ProblemSection& section, const TranscriptionOptions& t) {
            return std::make_unique<Predictive3dSession>(section_as<Predictive3dSection>(section),
                                                         t.intervals);
          }};
}

}  // namespace gaitopt
