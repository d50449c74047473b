// The 3D predictive walking problem (docs/formulation.md §6) built from
// specs/predictive3d/predsim_falisse2022.yaml: PredSim's sizes, its objective at the initial
// guess, the symmetry map against the mirrored model, the distance constraints against the
// bodies' positions, and the transcription's derivatives against differences.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/dynamics/inverse_dynamics.hpp"
#include "core/ocp/radau_transcription.hpp"
#include "core/io/surrogate_file.hpp"
#include "core/problems/musculoskeletal/gait_cycle.hpp"
#include "core/problems/musculoskeletal/musculoskeletal_dynamics.hpp"
#include "core/problems/predictive3d/predictive3d_problem.hpp"
#include "core/problems/predictive3d/predictive3d_section.hpp"
#include "core/run/spec.hpp"
#include "core/solve/derivative_backend.hpp"
#include "core/solve/nlp_evaluator.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

std::string predsim_spec() { return testing::source_dir() + "/specs/predictive3d/predsim_falisse2022.yaml"; }

/// The problem of the reference spec, built directly (the session keeps its problem to itself).
struct PredSimProblem {
  Spec spec = load_spec(predsim_spec());
  ModelFile model = section().model();
  Predictive3dProblem problem{model, read_surrogates_yaml(section().surrogate_file, model.model, model.muscles),
                              section().options};
  const Predictive3dSection& section() const { return spec.section<Predictive3dSection>(); }
};

TEST(Predictive3d, PredSimReferenceSizesAtFiftyIntervals) {
  // §6.16: 74 505 declared variables (74 504 after IPOPT removes pelvis_tx at t = 0),
  // 69 504 equalities, 28 350 inequalities.
  const Spec spec = load_spec(predsim_spec());
  const auto session = make_session(spec);
  const Nlp& nlp = session->nlp();
  EXPECT_EQ(nlp.n_variables(), 74505);
  int fixed = 0;
  for (int i = 0; i < nlp.n_variables(); ++i) fixed += nlp.x_lower()[i] == nlp.x_upper()[i];
  EXPECT_EQ(fixed, 1);
  EXPECT_EQ(nlp.n_equality_constraints(), 69504);
  EXPECT_EQ(nlp.n_inequality_constraints(), 28350);
}

TEST(Predictive3d, ObjectiveAtTheInitialGuessIsPredSimsIterationZero) {
  // PredSim's reference log prints 1.0128e+04 at iteration 0 (§6.17): the same guess (the
  // filtered first half of IK_Guess_Full_GC.mot, constant muscle values, t_f = 0.65 s) and the
  // same objective (§6.13) give the same number, dominated by the acceleration term.
  const Spec spec = load_spec(predsim_spec());
  const auto session = make_session(spec);
  auto backend = make_derivative_backend(DerivativeMethod::kVm, {});
  NlpEvaluator ev(session->nlp(), *backend);
  const double f = ev.f(session->nlp().x_start().data());
  EXPECT_GE(f, 10127.5);
  EXPECT_LT(f, 10128.5);
}

TEST(Predictive3d, TheSymmetryMapIsTheModelsMirrorImage) {
  // Mirroring a pose by the map the problem derives from the joint axes (twins swapped, the
  // pelvis's list, rotation and lateral position and the trunk's bending and rotation negated)
  // must put every body where the mirror image (z → −z) of its twin was.
  const PredSimProblem r;
  const ModelFile& model = r.model;
  const Predictive3dProblem& p = r.problem;
  const MultibodyModel& mb = model.model;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-0.4, 0.4);
  std::vector<double> q(mb.coordinates.size()), mirrored(q.size());
  for (double& v : q) v = angle(rng);
  const std::vector<int>& dofs = p.dynamics_model().dofs();
  for (int k = 0; k < p.n_dof(); ++k) mirrored[dofs[p.mirror_dof(k)]] = p.mirror_sign(k) * q[dofs[k]];
  std::vector<Mat3<double>> R, Rm;
  std::vector<Vec3<double>> pos, pos_m;
  body_poses(mb, q, R, pos);
  body_poses(mb, mirrored, Rm, pos_m);
  std::vector<std::string> negated;
  for (int k = 0; k < p.n_dof(); ++k) {
    if (p.mirror_sign(k) < 0) negated.push_back(mb.coordinates[dofs[k]].name);
  }
  // The map tests/dynamics/inverse_dynamics_simbody_test.cpp checks against Simbody's mirror.
  EXPECT_EQ(negated, (std::vector<std::string>{"pelvis_list", "pelvis_rotation", "pelvis_tz",
                                               "lumbar_bending", "lumbar_rotation"}));
  for (std::size_t b = 0; b < mb.bodies.size(); ++b) {
    std::string twin = side_twin(mb.bodies[b].name);
    const int t = mb.body_index(twin);
    ASSERT_GE(t, 0) << twin;
    EXPECT_NEAR(pos_m[t].x, pos[b].x, 1e-12) << mb.bodies[b].name;
    EXPECT_NEAR(pos_m[t].y, pos[b].y, 1e-12) << mb.bodies[b].name;
    EXPECT_NEAR(pos_m[t].z, -pos[b].z, 1e-12) << mb.bodies[b].name;
  }
}

TEST(Predictive3d, DistanceConstraintsAreTheSquaredGroundPlaneDistancesOfBodyOrigins) {
  const PredSimProblem r;
  const Predictive3dSection& section = r.section();
  const ModelFile& model = r.model;
  const Predictive3dProblem& p = r.problem;
  const OcpDescription& d = p.description();
  ASSERT_EQ(section.options.distances.size(), 5u);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.2, 0.8);
  std::vector<double> x(d.nx), u(d.nu), c(d.n_point_path);
  for (int i = 0; i < d.nx; ++i) x[i] = d.x_bounds.lower[i] + unit(rng) * (d.x_bounds.upper[i] - d.x_bounds.lower[i]);
  for (int i = 0; i < d.nu; ++i) u[i] = d.u_bounds.lower[i] + unit(rng) * (d.u_bounds.upper[i] - d.u_bounds.lower[i]);
  p.evaluate_point(x.data(), u.data(), c.data());
  const MultibodyModel& mb = model.model;
  std::vector<double> q(mb.coordinates.size(), 0.0);
  for (int k = 0; k < p.n_dof(); ++k) q[p.dynamics_model().dofs()[k]] = x[p.x_q(k)];
  std::vector<Mat3<double>> R;
  std::vector<Vec3<double>> pos;
  body_poses(mb, q, R, pos);
  const int first = p.n_dof() + 3 * p.n_muscle();
  for (std::size_t i = 0; i < section.options.distances.size(); ++i) {
    const BodyDistance& b = section.options.distances[i];
    const Vec3<double>& A = pos[mb.body_index(b.body_a)];
    const Vec3<double>& B = pos[mb.body_index(b.body_b)];
    const double expected = (A.x - B.x) * (A.x - B.x) + (A.z - B.z) * (A.z - B.z);
    EXPECT_NEAR(c[first + i], expected, 1e-14) << b.body_a << "–" << b.body_b;
    EXPECT_DOUBLE_EQ(d.point_path_bounds.lower[first + i], b.min * b.min);
    EXPECT_DOUBLE_EQ(d.point_path_bounds.upper[first + i], 4.0);
  }
}

TEST(Predictive3d, ObjectiveTermsAreTheWeightedMeansOfFormulation6_13) {
  // At one collocation point, every term recomputed by hand from the inputs: the 23 coordinates
  // without an actuator in the acceleration term, the 8 arm accelerations with the slack
  // controls, the 17 limit torques, the energy rates per kilogram of the 62 kg model.
  const PredSimProblem r;
  const Predictive3dSection& section = r.section();
  const ModelFile& model = r.model;
  const Predictive3dProblem& p = r.problem;
  const OcpDescription& d = p.description();
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(0.2, 0.8);
  std::vector<double> x(d.nx), u(d.nu), c(d.n_point_path);
  for (int i = 0; i < d.nx; ++i) x[i] = d.x_bounds.lower[i] + unit(rng) * (d.x_bounds.upper[i] - d.x_bounds.lower[i]);
  for (int i = 0; i < d.nu; ++i) u[i] = d.u_bounds.lower[i] + unit(rng) * (d.u_bounds.upper[i] - d.u_bounds.lower[i]);
  const Predictive3dPoint<double> point = p.evaluate_point(x.data(), u.data(), c.data());
  ASSERT_EQ(p.n_actuator(), 8);
  ASSERT_EQ(p.n_limit_torques(), 17);
  double qdd = 0, arm_qdd = 0, limit = 0, e = 0, a2 = 0, adot = 0, ftdot = 0, energy = 0;
  for (int k = 0; k < p.n_dof(); ++k) {
    const double scaled = u[p.u_qddot(k)] / d.u_scale[p.u_qddot(k)];
    (p.dof_role(k) == Predictive3dProblem::DofRole::kActuated ? arm_qdd : qdd) += scaled * scaled;
    const std::string& name = model.model.coordinates[p.dynamics_model().dofs()[k]].name;
    const auto it = section.options.limit_torques.find(name);
    if (it != section.options.limit_torques.end()) {
      const PassiveJointTorque& t = it->second;
      const double q = x[p.x_q(k)];
      const double tau = t.k1 * std::exp(t.k2 * (q - t.theta_up)) + t.k3 * std::exp(t.k4 * (q - t.theta_low));
      limit += tau * tau;
    }
  }
  for (int j = 0; j < 8; ++j) e += u[p.u_excitation(j)] * u[p.u_excitation(j)];
  for (int m = 0; m < 92; ++m) {
    a2 += x[p.x_activation(m)] * x[p.x_activation(m)];
    adot += std::pow(u[p.u_activation_rate(m)] / 100, 2);
    ftdot += std::pow(u[p.u_tendon_force_rate(m)] / 100, 2);
    const MuscleParameters& mp = model.muscles[m].parameters;
    const double mass = mp.max_isometric_force * mp.optimal_fiber_length * 1059.7 /
                        (section.options.metabolics[m].specific_tension_mpa * 1e6);
    const double rate = muscle_energy_rate(mp, point.details.hill[m], x[p.x_activation(m)], mass,
                                           section.options.metabolics[m].slow_twitch_fraction).total;
    energy += rate * rate;
  }
  EXPECT_NEAR(model.model.total_mass(), 62.0, 0.01);
  EXPECT_NEAR(point.acceleration, 50000 * qdd / 23, 1e-9 * point.acceleration);
  EXPECT_NEAR(point.limit_torque, 1000 * limit / 17, 1e-9 * point.limit_torque);
  EXPECT_NEAR(point.actuator_excitation, 1e6 * e / 8, 1e-9 * point.actuator_excitation);
  EXPECT_NEAR(point.activation, 2000 * a2 / 92, 1e-12 * point.activation);
  EXPECT_NEAR(point.slack, 0.001 * ((adot + ftdot) / 92 + arm_qdd / 8), 1e-12);
  EXPECT_NEAR(point.metabolic, 500 / model.model.total_mass() * energy / 92, 1e-9 * point.metabolic);
}

TEST(Predictive3d, TranscriptionDerivativesMatchDifferences) {
  // Three intervals of the reference problem at a jittered guess: the exact Jacobian and
  // gradient (vm backend) against central differences, on every 7th variable (every kind of
  // variable is among them: the blocks' sizes are not multiples of 7).
  const Spec spec = load_spec(predsim_spec(), {"transcription.intervals=3"});
  const auto session = make_session(spec);
  const Nlp& nlp = session->nlp();
  auto backend = make_derivative_backend(DerivativeMethod::kVm, {});
  NlpEvaluator ev(nlp, *backend);
  const int n = nlp.n_variables(), m = nlp.n_constraints();
  std::vector<double> x = nlp.x_start();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  for (double& v : x) v += jitter(rng);
  const Sparsity& js = ev.jacobian_sparsity();
  std::vector<double> jv(js.nnz());
  ev.jac_g(x.data(), jv.data());
  std::vector<std::vector<std::pair<int, double>>> by_column(n);
  for (int k = 0; k < js.nnz(); ++k) by_column[js.col[k]].emplace_back(js.row[k], jv[k]);
  std::vector<double> grad(n);
  ev.grad_f(x.data(), grad.data());
  // Each constraint's scale: its largest derivative over the checked columns (the contact
  // rows are 1e6 times the others).
  const double h = 1e-6;
  std::vector<double> plus(m), minus(m), row_max(m, 1.0);
  std::vector<std::vector<double>> fd_columns;
  std::vector<int> columns;
  for (int col = 0; col < n; col += 7) columns.push_back(col);
  for (int col : columns) {
    std::vector<double> xp = x, xm = x;
    xp[col] += h;
    xm[col] -= h;
    ev.g(xp.data(), plus.data());
    ev.g(xm.data(), minus.data());
    std::vector<double> fd(m);
    for (int r = 0; r < m; ++r) {
      fd[r] = (plus[r] - minus[r]) / (2 * h);
      row_max[r] = std::max(row_max[r], std::abs(fd[r]));
    }
    fd_columns.push_back(std::move(fd));
    const double df = (ev.f(xp.data()) - ev.f(xm.data())) / (2 * h);
    EXPECT_NEAR(grad[col], df, 1e-6 * std::max(1.0, std::abs(df))) << "gradient, variable " << col;
  }
  int checked = 0;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    std::vector<double> exact(m, 0.0);
    for (const auto& [r, v] : by_column[columns[c]]) exact[r] = v;
    for (int r = 0; r < m; ++r) {
      EXPECT_LT(std::abs(exact[r] - fd_columns[c][r]) / row_max[r], 1e-6)
          << "constraint " << r << ", variable " << columns[c];
      checked += exact[r] != 0.0;
    }
  }
  EXPECT_GT(checked, 1000);
}

}  // namespace
}  // namespace gaitopt
