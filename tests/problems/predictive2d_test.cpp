// The 2D predictive walking problem: the paper's sizes, the objective and boundary constraints
// at a point computed by hand, the guesses, and the transcription's exact derivatives
// (Jacobian, gradient and Lagrangian Hessian) against differences.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/model_file.hpp"
#include "core/io/motion_file.hpp"
#include "core/io/surrogate_file.hpp"
#include "core/ocp/radau_transcription.hpp"
#include "core/problems/musculoskeletal/gait_cycle.hpp"
#include "core/problems/predictive2d/predictive2d_guess.hpp"
#include "core/problems/predictive2d/predictive2d_problem.hpp"
#include "core/solve/derivative_backend.hpp"
#include "core/solve/nlp_evaluator.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

struct Gait2d {
  ModelFile model = read_model_file(testing::source_dir() + "/data/models/gait2d.yaml");
  Predictive2dProblem problem{
      model, read_surrogates_yaml(testing::source_dir() + "/data/surrogates/gait2d.yaml", model.model),
      Predictive2dOptions{}};
};

TEST(Predictive2d, PaperProblemSizes) {
  // docs/formulation.md §2.14 / paper Table 2: 13 808 declared variables (13 807 after IPOPT removes
  // the fixed initial forward position), 12 857 equalities, 1 800 inequalities.
  const Gait2d g;
  const OcpDescription& d = g.problem.description();
  EXPECT_EQ(d.nx, 57);
  EXPECT_EQ(d.nu, 47);
  const int N = 50;
  const Nlp nlp = transcribe_radau(g.problem, N, predictive2d_guess(g.problem, quasi_random_guess(g.problem, N)));
  EXPECT_EQ(nlp.n_variables(), 13808);
  int fixed = 0;
  for (int i = 0; i < nlp.n_variables(); ++i) fixed += nlp.x_lower()[i] == nlp.x_upper()[i];
  EXPECT_EQ(fixed, 1);
  EXPECT_EQ(nlp.n_equality_constraints(), 12857);
  EXPECT_EQ(nlp.n_inequality_constraints(), 1800);
}

TEST(Predictive2d, ObjectiveAndSpeedAtTheQuasiRandomGuess) {
  // Guess 1: a = 0.1, ȧ = dF̃/dt = 0.01/s, e_trunk = 0.1, q̈ = 0 everywhere, T = 0.6 s;
  // so L = 18·0.1³ + 0.1² + 0.001·36·(0.01/100)² at every point and J = T·L / distance.
  const Gait2d g;
  const int N = 6;
  const Nlp nlp = transcribe_radau(g.problem, N, predictive2d_guess(g.problem, quasi_random_guess(g.problem, N)));
  auto backend = make_derivative_backend(DerivativeMethod::kVm, {});
  NlpEvaluator ev(nlp, *backend);
  const double step = 0.6 * 1.33 / (N - 1);
  const double distance = 0.6 * 1.33 + step;  // the last mesh state is one step further
  const double L = 18 * 1e-3 + 1e-2 + 0.001 * 36 * 1e-8;
  EXPECT_NEAR(ev.f(nlp.x_start().data()), 0.6 * L / distance, 1e-14);
  std::vector<double> c(nlp.n_constraints());
  ev.g(nlp.x_start().data(), c.data());
  // Boundary rows come first; the speed constraint is their last.
  const int n_boundary = g.problem.description().n_boundary;
  EXPECT_EQ(n_boundary, 57);
  EXPECT_NEAR(c[n_boundary - 1], distance / 0.6 - 1.33, 1e-12);
  // The final guess state is the first one mirrored: every other periodicity row is 0.
  for (int i = 0; i + 1 < n_boundary; ++i) EXPECT_NEAR(c[i], 0.0, 1e-14) << i;
}

TEST(Predictive2d, MetabolicTermEntersAtMeshPointsTimesIntervalPerDistance) {
  // J_on − J_off = (1/d) Σ_k h · w · Σ_m Ė_m(x_k, u_k) at the mesh points k = 0..N−1.
  const Gait2d g;
  Predictive2dOptions on;
  on.metabolics.assign(g.model.muscles.size(), MetabolicMuscle{0.6, 0.5});
  on.weights.metabolic = 1e-4;
  const Predictive2dProblem with(g.model, read_surrogates_yaml(testing::source_dir() + "/data/surrogates/gait2d.yaml", g.model.model), on);
  const int N = 4;
  const MotionTable motion =
      read_motion_table(testing::source_dir() + "/data/predictive2d/ik_walking_half_cycle.mot");
  std::vector<std::string> notes;
  const OcpGuess guess = predictive2d_guess(with, motion_guess(with, motion, N, {}, notes));
  const Nlp nlp_on = transcribe_radau(with, N, guess);
  const Nlp nlp_off = transcribe_radau(g.problem, N, guess);
  auto backend = make_derivative_backend(DerivativeMethod::kVm, {});
  NlpEvaluator ev_on(nlp_on, *backend), ev_off(nlp_off, *backend);
  const double T = 0.6, h = T / N;
  const int fwd = g.problem.x_q(g.problem.forward_dof());
  const double d = guess.states[4 * N][fwd] - guess.states[0][fwd];
  double energy = 0;
  std::vector<MetabolicRate<double>> rates(g.model.muscles.size());
  for (int k = 0; k < N; ++k) {
    with.metabolic_rates(guess.states[4 * k].data(), guess.controls[k].data(), rates.data());
    for (const auto& r : rates) energy += h * r.total;
  }
  EXPECT_GT(energy, 0.0);
  EXPECT_NEAR(ev_on.f(nlp_on.x_start().data()) - ev_off.f(nlp_off.x_start().data()),
              1e-4 * energy / d, 1e-12);
}

TEST(Predictive2d, WalkingGuessFromMeasuredHalfCycle) {
  const Gait2d g;
  const MotionTable motion =
      read_motion_table(testing::source_dir() + "/data/predictive2d/ik_walking_half_cycle.mot");
  std::vector<std::string> notes;
  const int N = 50;
  const CoordinateGuess c = motion_guess(g.problem, motion, N, {}, notes);
  const int fwd = g.problem.forward_dof();
  EXPECT_EQ(c.q[0][fwd], 0.0);
  // The filtered, splined forward speed averages the distance over the duration (1.33 m/s
  // walking), and with N = 50 the rows are the file's own samples.
  const double span = motion.rows.back()[0];
  double mean_speed = 0;
  for (int r = 0; r < N; ++r) mean_speed += c.qdot[r][fwd] / N;
  EXPECT_NEAR(mean_speed, c.q[N - 1][fwd] / span, 0.03);
  const int knee = motion.column("knee_angle_r");
  int knee_dof = -1;
  for (int k = 0; k < g.problem.n_dof(); ++k) {
    if (g.model.model.coordinates[g.problem.dynamics_model().dofs()[k]].name == "knee_angle_r") knee_dof = k;
  }
  ASSERT_GE(knee_dof, 0);
  for (int r = 5; r < N - 5; ++r) {  // 6 Hz filtering changes the measured angles by < 1°
    EXPECT_NEAR(c.q[r][knee_dof] * 180 / M_PI, motion.rows[r][knee], 1.0) << r;
  }
  EXPECT_FALSE(notes.empty());
}

// The half cycle in radians under a header that says degrees: before, the guess was a walk
// with joints moving about 1°, without a word.
TEST(Predictive2d, AGuessInRadiansThatSaysDegreesIsFlaggedInTheNotes) {
  const Gait2d g;
  MotionTable motion =
      read_motion_table(testing::source_dir() + "/data/predictive2d/ik_walking_half_cycle.mot");
  std::vector<std::string> notes;
  (void)motion_guess(g.problem, motion, 50, {}, notes);
  for (const std::string& n : notes) EXPECT_THAT(n, ::testing::Not(::testing::HasSubstr("radians"))) << n;
  for (std::size_t col = 0; col < motion.columns.size(); ++col) {  // lumbar_extension too
    const std::string& name = motion.columns[col];
    if (name == "time" || name == "pelvis_tx" || name == "pelvis_ty") continue;
    for (auto& row : motion.rows) row[col] *= M_PI / 180;
  }
  notes.clear();
  (void)motion_guess(g.problem, motion, 50, {}, notes);
  EXPECT_THAT(notes, ::testing::Contains(::testing::HasSubstr(
                         "ik_walking_half_cycle.mot:5: inDegrees=yes, but its values look like radians")));
}

// Small mesh; the NLP's Jacobian and gradient (vm) against central differences of g and f,
// and the Lagrangian Hessian against differences of σ∇f + Jᵀλ. Covers the objective's
// 1/distance factor, which reads the first and last forward positions in every interval.
void check_exact_derivatives(const Predictive2dProblem& problem) {
  const int N = 2;
  const MotionTable motion =
      read_motion_table(testing::source_dir() + "/data/predictive2d/ik_walking_half_cycle.mot");
  std::vector<std::string> notes;
  const Nlp nlp = transcribe_radau(problem, N, predictive2d_guess(problem, motion_guess(problem, motion, N, {}, notes)));
  BackendOptions options;
  options.exact_hessian = true;
  auto backend = make_derivative_backend(DerivativeMethod::kVm, options);
  NlpEvaluator ev(nlp, *backend);
  const int n = nlp.n_variables(), m = nlp.n_constraints();
  std::vector<double> x = nlp.x_start();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  for (double& v : x) v += jitter(rng);

  const Sparsity& js = ev.jacobian_sparsity();
  std::vector<double> jv(js.nnz());
  ev.jac_g(x.data(), jv.data());
  const auto J = testing::dense_jacobian([&](const double* in, double* out) { ev.g(in, out); }, x, m);
  double jmax = 1, jdiff = 0;
  std::vector<double> dense(J.size(), 0.0);
  for (int k = 0; k < js.nnz(); ++k) dense[static_cast<std::size_t>(js.row[k]) * n + js.col[k]] = jv[k];
  for (std::size_t i = 0; i < J.size(); ++i) {
    jmax = std::max(jmax, std::abs(J[i]));
    jdiff = std::max(jdiff, std::abs(J[i] - dense[i]));
  }
  EXPECT_LT(jdiff / jmax, 1e-7) << "normwise Jacobian difference";

  std::vector<double> grad(n);
  ev.grad_f(x.data(), grad.data());
  const auto G = testing::dense_jacobian([&](const double* in, double* out) { *out = ev.f(in); }, x, 1);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(grad[i], G[i], 1e-7 * std::max(1.0, std::abs(G[i]))) << i;

  const double sigma = 0.7;
  std::vector<double> lambda(m);
  for (double& l : lambda) l = jitter(rng) * 50;
  auto lagrangian_gradient = [&](const double* in, double* out) {
    std::vector<double> gf(n), jvals(js.nnz());
    ev.grad_f(in, gf.data());
    ev.jac_g(in, jvals.data());
    for (int i = 0; i < n; ++i) out[i] = sigma * gf[i];
    for (int k = 0; k < js.nnz(); ++k) out[js.col[k]] += lambda[js.row[k]] * jvals[k];
  };
  // The stiff contact has large third derivatives: the central-difference error falls as h²
  // (normwise 7e-2, 7e-4, 7e-6 at h = 1e-4, 1e-5, 1e-6), so a small step.
  const auto H = testing::dense_jacobian(lagrangian_gradient, x, n, 1e-7);
  const Sparsity& hs = ev.hessian_sparsity();
  std::vector<double> hv(hs.nnz());
  ev.hess_l(x.data(), sigma, lambda.data(), hv.data());
  std::vector<double> lower(static_cast<std::size_t>(n) * n, 0.0);
  for (int k = 0; k < hs.nnz(); ++k) lower[static_cast<std::size_t>(hs.row[k]) * n + hs.col[k]] = hv[k];
  double hmax = 1, hdiff = 0;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c <= r; ++c) {
      const double fd = 0.5 * (H[static_cast<std::size_t>(r) * n + c] + H[static_cast<std::size_t>(c) * n + r]);
      hmax = std::max(hmax, std::abs(fd));
      hdiff = std::max(hdiff, std::abs(fd - lower[static_cast<std::size_t>(r) * n + c]));
    }
  }
  EXPECT_LT(hdiff / hmax, 1e-6) << "normwise Hessian difference (max entry " << hmax << ")";
}

TEST(Predictive2d, ExactDerivativesOfTheTranscriptionMatchDifferences) { check_exact_derivatives(Gait2d().problem); }

// OpenSim's generic gait10dof18musc (spline knees, its own muscles; data/models/
// gait10dof18musc.yaml): the paper's sizes, and exact derivatives through the knees' splines.
struct GenericGait2d {
  ModelFile model = read_model_file(testing::source_dir() + "/data/models/gait10dof18musc.yaml");
  Predictive2dProblem problem{
      model, read_surrogates_yaml(testing::source_dir() + "/data/surrogates/gait10dof18musc.yaml", model.model),
      Predictive2dOptions{}};
};

TEST(Predictive2d, GenericModelWithSplineKneesHasThePapersSizesAndExactDerivatives) {
  const GenericGait2d g;
  int spline_axes = 0;
  for (const Joint& j : g.model.model.joints) {
    for (const TransformAxis& ax : j.axes) spline_axes += ax.function.kind == AxisFunction::Kind::kSpline;
  }
  EXPECT_EQ(spline_axes, 4);  // two translations per knee
  const Nlp nlp = transcribe_radau(g.problem, 50, predictive2d_guess(g.problem, quasi_random_guess(g.problem, 50)));
  EXPECT_EQ(nlp.n_variables(), 13808);
  EXPECT_EQ(nlp.n_equality_constraints(), 12857);
  check_exact_derivatives(g.problem);
}

TEST(Predictive2d, GaitCycleReconstructionMirrorsTheHalfCycle) {
  // A synthetic half cycle: right foot loaded in the second half of the samples only.
  const Gait2d g;
  const Predictive2dProblem& p = g.problem;
  const int N = 8, nd = p.n_dof(), nm = p.n_muscle();
  GaitSamples half;
  for (int k = 0; k < N; ++k) {
    half.time.push_back(0.05 * k);
    std::vector<double> q(nd, 0.0);
    for (int i = 0; i < nd; ++i) q[i] = 0.01 * (i + 1) * k;
    q[p.forward_dof()] = 0.1 * k;
    half.q.push_back(q);
    half.qdot.push_back(q);
    half.qddot.push_back(q);
    half.torque.push_back(q);
    const double right = k >= 3 ? 600.0 : 0.0, left = k < 3 ? 500.0 : 0.0;
    half.feet.push_back({FootLoad{{1.0, right, 0.0}, {}, {}}, FootLoad{{2.0, left, 0.0}, {}, {}}});
    std::vector<double> a(nm);
    for (int i = 0; i < nm; ++i) a[i] = i + 0.1 * k;
    half.activation.push_back(a);
    half.excitation.push_back(a);
    half.tendon_force.push_back(a);
    half.actuator_activation.push_back({0.0});
    half.actuator_excitation.push_back({0.0});
  }
  const double distance = 0.8, duration = 0.4;
  const GaitCycle c = reconstruct_gait_cycle(p.symmetry(), half, distance, duration, 62.0);
  ASSERT_TRUE(c.heel_strike_found);
  EXPECT_FALSE(c.from_left);
  EXPECT_EQ(c.heel_strike_index, 3);  // last index below 20 N is 2
  ASSERT_EQ(c.samples.size(), 2u * N);
  // Row 0 = mesh 3; row N − 3 = mesh 0 mirrored, one half cycle later and further.
  EXPECT_DOUBLE_EQ(c.samples.time[0], 0.0);
  EXPECT_DOUBLE_EQ(c.samples.q[0][p.forward_dof()], 0.0);
  const auto& mirrored = c.samples;
  const int r = N - 3;
  EXPECT_NEAR(mirrored.time[r], duration - 0.15, 1e-12);
  EXPECT_NEAR(mirrored.q[r][p.forward_dof()], distance - 0.3, 1e-12);
  for (int i = 0; i < nd; ++i) EXPECT_DOUBLE_EQ(mirrored.q[r + 1][i] - (i == p.forward_dof() ? distance - 0.3 : 0.0), i == p.forward_dof() ? 0.1 : half.q[1][p.mirror_dof(i)]);
  EXPECT_DOUBLE_EQ(mirrored.feet[r][0].force.y, half.feet[0][1].force.y);  // right ← left
  EXPECT_DOUBLE_EQ(mirrored.activation[r][0], half.activation[0][p.mirror_muscle(0)]);
  EXPECT_NEAR(c.stride_length, 1.6, 1e-12);
  EXPECT_NEAR(c.cadence, 150.0, 1e-12);
  EXPECT_NEAR(c.stance_fraction, (N - 3 + 3) / (2.0 * N), 1e-12);  // right loaded 5 + mirrored-left 3 rows
}

}  // namespace
}  // namespace gaitopt
