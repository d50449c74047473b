// The 3D tracking problem (docs/formulation.md §3): the paper's sizes from the shipped specs and how they
// scale with the mesh, the parameter mapping and scaling of the calibrated spheres, the DOF
// roles, the path constraints and the objective recomputed by hand at a point, and the guesses.

#include <gtest/gtest.h>

#include <cmath>

#include "core/io/model_file.hpp"
#include "core/io/motion_file.hpp"
#include "core/io/surrogate_file.hpp"
#include "core/ocp/radau_transcription.hpp"
#include "core/run/spec.hpp"
#include "core/problems/tracking3d/tracking3d_guess.hpp"
#include "core/problems/tracking3d/tracking3d_problem.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

std::string spec_file(const std::string& name) {
  return testing::source_dir() + "/specs/tracking3d/" + name + ".yaml";
}

struct Sizes {
  int variables, equalities, inequalities;
};

Sizes sizes_of(const std::string& spec, const std::vector<std::string>& sets = {}) {
  const std::unique_ptr<ProblemSession> s = make_session(load_spec(spec_file(spec), sets));
  return {s->nlp().n_variables(), s->nlp().n_equality_constraints(),
          s->nlp().n_inequality_constraints()};
}

TEST(Tracking3d, ThePapersSizes) {
  // Paper Table 3 / docs/formulation.md §3.12: 61 318 variables, 56 050 equalities, 9 200 inequalities.
  for (const char* spec : {"track_ig1", "track_ig2", "track_ig3", "track"}) {
    const Sizes s = sizes_of(spec);
    EXPECT_EQ(s.variables, 61318) << spec;
    EXPECT_EQ(s.equalities, 56050) << spec;
    EXPECT_EQ(s.inequalities, 9200) << spec;
  }
}

TEST(Tracking3d, SizesScaleWithTheMeshAndTheCalibration) {
  // 18 parameters + 250 initial states + N·(221 controls + 4·250 states); per interval
  // 3·250 collocation + 29 generalized forces + 92 Hill + 250 continuity, 184 inequalities.
  for (int N : {8, 20}) {
    const Sizes s = sizes_of("track", {"transcription.intervals=" + std::to_string(N)});
    EXPECT_EQ(s.variables, 18 + 250 + N * 1221) << N;
    EXPECT_EQ(s.equalities, N * 1121) << N;
    EXPECT_EQ(s.inequalities, N * 184) << N;
  }
  EXPECT_EQ(sizes_of("track", {"ocp.calibration.free=[]"}).variables, 61318 - 18);
  EXPECT_EQ(sizes_of("track", {"ocp.calibration.free=[radius]"}).variables, 61318 - 12);
}

class Problem3d : public ::testing::Test {
 protected:
  static std::unique_ptr<Tracking3dProblem> make(int samples, TrackingSampling sampling) {
    const std::string dir = testing::source_dir() + "/data/";
    const ModelFile model = read_model_file(dir + "models/subject1_3d.yaml");
    TrialProcessing processing;
    processing.sampling = sampling;
    TrackedTrial trial = process_trial(
        read_motion_table(dir + "tracking3d/ik_gait_1.mot"), read_motion_table(dir + "tracking3d/id_gait_1.sto"),
        read_motion_table(dir + "tracking3d/grf_gait_1.mot"), Tracking3dProblem::dof_names(model),
        Tracking3dProblem::dof_rotational(model), samples, processing);
    Tracking3dOptions o;
    o.spheres = paper_foot_spheres();
    o.passive_torques = paper_passive_torques_3d();
    return std::make_unique<Tracking3dProblem>(
        model, read_surrogates_yaml(dir + "surrogates/subject1_3d.yaml", model.model), std::move(trial), o);
  }
};

TEST_F(Problem3d, RolesOfTheDegreesOfFreedom) {
  const auto p = make(10, TrackingSampling::kMesh);
  int base = 0, actuated = 0, muscle = 0;
  for (int k = 0; k < p->n_dof(); ++k) {
    const std::string& name = p->trial().coordinates[k];
    switch (p->dof_role(k)) {
      case Tracking3dProblem::DofRole::kFloatingBase:
        ++base;
        EXPECT_TRUE(name.rfind("pelvis_", 0) == 0) << name;
        break;
      case Tracking3dProblem::DofRole::kActuated:
        ++actuated;
        EXPECT_TRUE(name.rfind("arm_", 0) == 0 || name.rfind("elbow_", 0) == 0) << name;
        break;
      case Tracking3dProblem::DofRole::kMuscle:
        ++muscle;
        break;
    }
    EXPECT_EQ(p->tracked(k), name != "pelvis_ty") << name;
  }
  EXPECT_EQ(base, 6);
  EXPECT_EQ(actuated, 8);   // §3.5
  EXPECT_EQ(muscle, 15);    // §3.3: hips 6, knees 2, ankles 2, subtalars 2, lumbar 3
}

TEST_F(Problem3d, ContactParametersMirrorAndScaleAsThePaper) {
  const auto p = make(10, TrackingSampling::kMesh);
  const OcpDescription& d = p->description();
  ASSERT_EQ(d.n_parameters, 18);
  EXPECT_EQ(d.parameter_names[0], "s1_x");
  EXPECT_EQ(d.parameter_names[1], "s1_z");
  EXPECT_EQ(d.parameter_names[12], "s1_radius");
  const std::vector<FootSphere> generic = paper_foot_spheres();
  EXPECT_DOUBLE_EQ(d.p_bounds.lower[0], generic[0].location.x - 0.025);
  EXPECT_DOUBLE_EQ(d.p_bounds.upper[3], generic[1].location.z + 0.025);
  EXPECT_DOUBLE_EQ(d.p_bounds.lower[13], 0.016);
  EXPECT_DOUBLE_EQ(d.p_bounds.upper[13], 0.048);
  // §3.2: p̃ = p·v + r with v = 1/(ub − lb), r = 0.5 − ub/(ub − lb), so p̃ ∈ [−0.5, 0.5].
  for (int i = 0; i < d.n_parameters; ++i) {
    const double lb = d.p_bounds.lower[i], ub = d.p_bounds.upper[i];
    const double v = 1 / (ub - lb), r = 0.5 - ub / (ub - lb);
    for (double pt : {-0.5, 0.1, 0.5}) {
      EXPECT_NEAR(pt * d.p_scale[i] + d.p_offset[i], (pt - r) / v, 1e-15) << i;
    }
  }
  // Left spheres mirror the right ones in z; both take the same parameters.
  std::vector<double> params = p->generic_parameters();
  params[1] = 0.01;   // s1_z
  params[12] = 0.04;  // s1_radius
  const std::vector<SphereGeometry<double>> g = p->sphere_geometry(params.data());
  const auto& contacts = p->model().contacts;
  ASSERT_EQ(contacts.size(), 12u);
  EXPECT_EQ(contacts[0].name, "s1_r");
  EXPECT_EQ(contacts[6].name, "s1_l");
  EXPECT_EQ(p->model().model.bodies[contacts[6].body].name, "calcn_l");
  EXPECT_EQ(p->model().model.bodies[contacts[3].body].name, "toes_r");
  EXPECT_DOUBLE_EQ(g[0].center.z, 0.01);
  EXPECT_DOUBLE_EQ(g[6].center.z, -0.01);
  EXPECT_DOUBLE_EQ(g[0].center.x, g[6].center.x);
  EXPECT_DOUBLE_EQ(g[0].center.y, -0.021859);  // not calibrated
  EXPECT_DOUBLE_EQ(g[0].radius, 0.04);
  EXPECT_DOUBLE_EQ(g[6].radius, 0.04);
  EXPECT_DOUBLE_EQ(g[1].radius, 0.032);
}

TEST_F(Problem3d, PathConstraintsAndObjectiveByHand) {
  const int N = 10;
  const auto p = make(N, TrackingSampling::kMesh);
  const OcpDescription& d = p->description();
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  const int k = 4;
  std::vector<double> x(d.nx), uu(d.nu), params = p->generic_parameters();
  for (int i = 0; i < d.nx; ++i) x[i] = 0.5 * (d.x_bounds.lower[i] + d.x_bounds.upper[i]) + 0.1 * u(rng) * d.x_scale[i];
  for (int i = 0; i < d.nu; ++i) uu[i] = 0.3 * u(rng) * d.u_scale[i];
  for (int m = 0; m < p->n_muscle(); ++m) x[p->x_activation(m)] = 0.3 + 0.2 * u(rng);
  const std::vector<double> data = p->interval_data(k, 0.0);
  std::vector<double> c(d.n_path);
  const double L = p->path_and_mesh_lagrange(x.data(), uu.data(), params.data(), data.data(), c.data());
  const TrackingMeshOutputs<double> out = p->evaluate_mesh(x.data(), uu.data(), params.data(), data.data(), static_cast<double*>(nullptr));

  // Objective (docs/formulation.md §3.9), each term written out.
  const TrackedTrial& t = p->trial();
  double q_term = 0, t_term = 0, grf = 0, grm = 0, qdd = 0, da = 0, dft = 0;
  int nq = 0, nt = 0;
  for (int i = 0; i < p->n_dof(); ++i) {
    const std::string& name = t.coordinates[i];
    const double s_q = t.bounds[i].q_scale;
    if (name != "pelvis_ty") {
      q_term += std::pow((x[p->x_q(i)] - t.q[k][i]) / s_q, 2);
      ++nq;
    }
    if (name.rfind("pelvis_", 0) != 0) {
      t_term += std::pow((out.generalized_forces[i] - t.generalized_force[k][i]) / 150.0, 2);
      ++nt;
    }
    qdd += std::pow(uu[p->u_qddot(i)] / t.bounds[i].qddot_scale, 2);
  }
  for (int i = 0; i < 6; ++i) {
    grf += std::pow((out.grf[i] - t.grf[k][i]) / t.grf_scale[i], 2);
    grm += std::pow((out.grm[i] - t.grm[k][i]) / t.grm_scale[i], 2);
  }
  for (int m = 0; m < p->n_muscle(); ++m) {
    da += std::pow(uu[p->u_activation_rate(m)] / 100.0, 2);
    dft += std::pow(uu[p->u_tendon_force_rate(m)] / 100.0, 2);
  }
  EXPECT_EQ(nq, 28);
  EXPECT_EQ(nt, 23);
  const double expected = 10 * q_term / 28 + grf / 6 + grm / 6 + 10 * t_term / 23 +
                          0.001 * (qdd / 29 + da / 92 + dft / 92);
  EXPECT_NEAR(L, expected, 1e-12 * expected);
  double a2 = 0;
  for (int m = 0; m < p->n_muscle(); ++m) a2 += x[p->x_activation(m)] * x[p->x_activation(m)];
  EXPECT_NEAR(p->lagrange(x.data(), uu.data(), params.data(), data.data()), a2 / 92, 1e-14);

  // Path constraints (§3.8) per DOF role.
  for (int i = 0; i < p->n_dof(); ++i) {
    const double tau = out.generalized_forces[i];
    switch (p->dof_role(i)) {
      case Tracking3dProblem::DofRole::kFloatingBase:
        EXPECT_NEAR(c[i], (t.generalized_force[k][i] - tau) / 150.0, 1e-12) << i;
        break;
      case Tracking3dProblem::DofRole::kActuated: {
        int j = 0;
        while (p->actuator_dof(j) != i) ++j;
        EXPECT_NEAR(c[i], tau / 150.0 - x[p->x_actuator(j)], 1e-12) << i;
        break;
      }
      case Tracking3dProblem::DofRole::kMuscle:
        EXPECT_NEAR(c[i], tau - out.muscle_torques[i] - out.passive_torques[i], 1e-9 * std::max(1.0, std::abs(tau))) << i;
        break;
    }
  }
  // Passive torques (§3.4) at the knee, by hand.
  for (int i = 0; i < p->n_dof(); ++i) {
    if (t.coordinates[i] != "knee_angle_r") continue;
    const double q = x[p->x_q(i)], qd = x[p->x_qdot(i)];
    const double expected_passive = -6.09 * std::exp(33.94 * (q - 0.13)) + 11.03 * std::exp(-11.33 * (q + 2.4)) - 0.001 * qd;
    EXPECT_NEAR(out.passive_torques[i], expected_passive, 1e-12 * std::max(1.0, std::abs(expected_passive)));
  }
  // Activation-rate inequalities (§2.6).
  const int m0 = 0, base = p->n_dof() + p->n_muscle();
  EXPECT_NEAR(c[base + m0], uu[p->u_activation_rate(m0)] + x[p->x_activation(m0)] / 0.06, 1e-12);
  EXPECT_NEAR(c[base + p->n_muscle() + m0], uu[p->u_activation_rate(m0)] + x[p->x_activation(m0)] / 0.015, 1e-12);
}

TEST_F(Problem3d, GuessesFollowThePaper) {
  const int N = 20;
  const auto p = make(N, TrackingSampling::kPaper);
  std::vector<std::string> notes;
  Tracking3dGuessOptions o;
  o.number = 2;
  const OcpGuess g2 = tracking3d_guess(*p, N, o, nullptr, notes);
  ASSERT_EQ(g2.states.size(), static_cast<std::size_t>(4 * N + 1));
  const TrackedTrial& t = p->trial();
  for (int k : {0, 7, N - 1}) {
    for (int i = 0; i < p->n_dof(); ++i) {
      EXPECT_DOUBLE_EQ(g2.states[4 * k][p->x_q(i)], t.q[k][i]);
      EXPECT_DOUBLE_EQ(g2.states[4 * k + 2][p->x_q(i)], t.q[k][i]);  // row k for the collocation points
    }
  }
  EXPECT_EQ(g2.states[4 * N], g2.states[4 * (N - 1)]);  // the final mesh point from the last row
  EXPECT_EQ(g2.parameters, p->generic_parameters());
  EXPECT_DOUBLE_EQ(g2.states[0][p->x_activation(0)], 0.1);
  EXPECT_DOUBLE_EQ(g2.controls[3][p->u_activation_rate(5)], 0.01);

  o.number = 1;
  const OcpGuess g1 = tracking3d_guess(*p, N, o, nullptr, notes);
  int tx = -1, ty = -1, hip = -1;
  for (int i = 0; i < p->n_dof(); ++i) {
    if (t.coordinates[i] == "pelvis_tx") tx = i;
    if (t.coordinates[i] == "pelvis_ty") ty = i;
    if (t.coordinates[i] == "hip_flexion_r") hip = i;
  }
  const double speed = (t.q[N - 1][tx] - t.q[0][tx]) / 0.8;  // §3.10, the paper's sampling
  EXPECT_NEAR(g1.states[4 * 5][p->x_q(tx)], t.q[0][tx] + 5 * 0.8 / (N - 1) * speed, 1e-12);
  EXPECT_NEAR(g1.states[4 * 5][p->x_qdot(tx)], speed, 1e-12);
  EXPECT_DOUBLE_EQ(g1.states[4 * 5][p->x_q(ty)], 0.9385);
  EXPECT_DOUBLE_EQ(g1.states[4 * 5][p->x_q(hip)], 0.0);

  o.number = 3;
  const std::string dir = testing::source_dir() + "/data/tracking3d/";
  const MuscleRedundancyGuess muscles{read_muscle_guess_table(dir + "muscle_guess_activation.csv"),
                                      read_muscle_guess_table(dir + "muscle_guess_tendon_force.csv"),
                                      read_muscle_guess_table(dir + "muscle_guess_activation_rate.csv"),
                                      read_muscle_guess_table(dir + "muscle_guess_tendon_force_rate.csv")};
  const OcpGuess g3 = tracking3d_guess(*p, N, o, &muscles, notes);
  // Sample 3 (t = 3.45 + 3·0.8/19) between the table's rows at 3.57 and 3.58 s, by name.
  const std::string name = p->model().muscles[10].name;
  const auto& col = muscles.activation.columns.at(name);
  const double at = t.time[3];
  const std::size_t r = static_cast<std::size_t>(std::floor((at - 3.35) / 0.01 + 1e-9));
  const double w = (at - muscles.activation.time[r]) / (muscles.activation.time[r + 1] - muscles.activation.time[r]);
  EXPECT_NEAR(g3.states[4 * 3][p->x_activation(10)], (1 - w) * col[r] + w * col[r + 1], 1e-12) << name;
  EXPECT_DOUBLE_EQ(g3.states[4 * 3][p->x_q(hip)], t.q[3][hip]);
}

}  // namespace
}  // namespace gaitopt
