// The assembled musculoskeletal dynamics of the 2D walking model against a computation that
// shares none of its assembly: inverse dynamics with the foot contacts from Simbody, each
// muscle's length from its path polynomial alone, moment arms and lengthening velocity by
// central differences of that length (along each coordinate, and along the trajectory
// q + t·q̇), and De Groote's equations written out below from docs/formulation.md §2.5. Checked for
// MusculoskeletalDynamics (every kernel's muscle part), the walking problem's path constraints
// (with the trunk actuator and the activation-rate bounds) and the walking interval kernel's
// path outputs, from its scaled inputs. A swapped muscle, a flipped velocity sign or a 1 %
// moment-arm error in the assembly moves the residuals by 1e-3 to 1e2 of their scale; the
// tolerances below are 1e-7 of it.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/io/model_file.hpp"
#include "core/io/surrogate_file.hpp"
#include "core/ocp/radau_transcription.hpp"
#include "core/problems/musculoskeletal/musculoskeletal_dynamics.hpp"
#include "core/problems/predictive2d/predictive2d_problem.hpp"
#include "tests/dynamics/simbody_contact_oracle.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

// docs/formulation.md §2.5, one muscle: the Hill equilibrium residual
// (a·f_l·f_v + 0.01·ṽ_M + f_pe)·cos α − F̃_T.
double hill_written_out(const MuscleParameters& p, double a, double l_mt, double v_mt, double ft,
                        double ft_dot) {
  const double lt = std::log(5 * (ft + 0.25)) / 35 + 0.995;
  const double along = l_mt - p.tendon_slack_length * lt;
  const double width = p.optimal_fiber_length * std::sin(p.pennation_angle);
  const double lm = std::sqrt(width * width + along * along);
  const double lm_n = lm / p.optimal_fiber_length, cos_a = along / lm;
  const double v_t = p.tendon_slack_length * ft_dot / (7 * std::exp(35 * (lt - 0.995)));
  const double vm_n = (v_mt - v_t) * cos_a / p.max_contraction_velocity;
  const double b[3][4] = {{0.8144834783, 1.055033429, 0.1623845736, 0.0633034485},
                          {0.4330049844, 0.7167754134, -0.029947117, 0.2003568473},
                          {0.1, 1, 0.5 * std::sqrt(0.5), 0}};
  double f_l = 0;
  for (const auto& g : b) {
    const double w = g[2] + g[3] * lm_n;
    f_l += g[0] * std::exp(-0.5 * (lm_n - g[1]) * (lm_n - g[1]) / (w * w));
  }
  const double x = -8.1491560435 * vm_n - 0.3741215086;
  const double f_v = -0.3183234369 * std::log(x + std::sqrt(x * x + 1)) + 0.8856440599;
  const double f_pe = ((std::exp(4 * (lm_n - 1) / 0.6) - 1) + 0.99517205) / 53.5981500331;
  return (a * f_l * f_v + 0.01 * vm_n + f_pe) * cos_a - ft;
}

struct State {
  std::vector<double> q, qd, qdd, a, ft, ft_dot;
};

struct Residuals {
  std::vector<double> torque;  ///< τ_k − Σ_m r_mk F_T,m per DOF
  std::vector<double> hill;    ///< per muscle
  std::vector<double> scale;   ///< per DOF: |τ_k| + Σ_m |r_mk F_T,m|, for tolerances
  double max_contact_force = 0;
};

Residuals independent(const ModelFile& model, const std::vector<MuscleSurrogate>& surrogates,
                      const State& x) {
  Residuals r;
  r.torque = testing::simbody_inverse_dynamics_with_contact(model.model, model.contacts, x.q, x.qd, x.qdd);
  for (const auto& f : testing::simbody_contact_forces(model.model, model.contacts, x.q, x.qd)) {
    r.max_contact_force = std::max(r.max_contact_force, std::abs(f.force_G.y));
  }
  r.scale.resize(r.torque.size());
  for (std::size_t k = 0; k < r.torque.size(); ++k) r.scale[k] = std::abs(r.torque[k]);
  const std::vector<int> dofs = model.model.dofs();
  auto dof = [&](int coordinate) {
    return static_cast<int>(std::find(dofs.begin(), dofs.end(), coordinate) - dofs.begin());
  };
  const double h = 1e-6;
  for (std::size_t m = 0; m < model.muscles.size(); ++m) {
    const MuscleSurrogate& s = surrogates[m];
    const std::size_t n = s.coordinates.size();
    // The length along q + t·direction.
    auto length = [&](const std::vector<double>& direction, double t) {
      std::vector<double> c(n);
      for (std::size_t i = 0; i < n; ++i) {
        const int k = dof(s.coordinates[i]);
        c[i] = x.q[k] + t * direction[k];
      }
      return s.length(c.data());
    };
    const std::vector<double> none(x.q.size(), 0.0);
    const double v_mt = (length(x.qd, h) - length(x.qd, -h)) / (2 * h);
    r.hill.push_back(hill_written_out(model.muscles[m].parameters, x.a[m], length(none, 0), v_mt,
                                      x.ft[m], x.ft_dot[m]));
    const double force = model.muscles[m].parameters.max_isometric_force * x.ft[m];
    for (std::size_t i = 0; i < n; ++i) {
      const int k = dof(s.coordinates[i]);
      std::vector<double> e(x.q.size(), 0.0);
      e[k] = 1;
      const double arm = -(length(e, h) - length(e, -h)) / (2 * h);
      r.torque[k] -= arm * force;
      r.scale[k] += std::abs(arm * force);
    }
  }
  return r;
}

// Walking-like states: feet near the ground, so that the contacts carry load in some.
std::vector<State> random_states(const ModelFile& model, int count) {
  std::mt19937 rng(20190917);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  const int n_m = static_cast<int>(model.muscles.size());
  std::vector<State> states;
  for (int i = 0; i < count; ++i) {
    State x;
    for (int c : model.model.dofs()) {
      const std::string& name = model.model.coordinates[c].name;
      double lo = -0.2, hi = 0.2;
      if (name == "pelvis_ty") lo = 0.86, hi = 0.94;
      if (name == "pelvis_tx") lo = -1, hi = 1;
      if (name.rfind("hip", 0) == 0) lo = -0.4, hi = 0.6;
      if (name.rfind("knee", 0) == 0) lo = -1.0, hi = 0.0;
      if (name.rfind("ankle", 0) == 0) lo = -0.3, hi = 0.3;
      x.q.push_back(uniform(lo, hi));
      x.qd.push_back(uniform(-2, 2));
      x.qdd.push_back(uniform(-10, 10));
    }
    for (int m = 0; m < n_m; ++m) {
      x.a.push_back(uniform(0.02, 1));
      x.ft.push_back(uniform(0.02, 1.2));
      x.ft_dot.push_back(uniform(-3, 3));
    }
    states.push_back(x);
  }
  return states;
}

struct Walking2d {
  ModelFile model = read_model_file(testing::source_dir() + "/data/models/gait2d.yaml");
  std::vector<MuscleSurrogate> surrogates =
      read_surrogates_yaml(testing::source_dir() + "/data/surrogates/gait2d.yaml", model.model);
};

TEST(MuscleAssembly, MusculoskeletalDynamicsMatchesSimbodyAndTheWrittenOutMuscles) {
  const Walking2d w;
  // The paper's plain min() in the friction law, as Simbody computes it.
  const MusculoskeletalDynamics dynamics("gait2d", w.model, w.surrogates, true);
  const int n_dof = dynamics.n_dof(), n_m = dynamics.n_muscle();
  int loaded = 0;
  for (const State& x : random_states(w.model, 8)) {
    const Residuals expected = independent(w.model, w.surrogates, x);
    loaded += expected.max_contact_force > 50;
    std::vector<double> torque(n_dof), hill(n_m);
    dynamics.evaluate(x.q.data(), x.qd.data(), x.qdd.data(), x.a.data(), x.ft.data(),
                      x.ft_dot.data(), torque.data(), hill.data());
    for (int k = 0; k < n_dof; ++k) {
      EXPECT_NEAR(torque[k], expected.torque[k], 1e-7 * expected.scale[k] + 1e-9)
          << w.model.model.coordinates[w.model.model.dofs()[k]].name;
    }
    for (int m = 0; m < n_m; ++m) EXPECT_NEAR(hill[m], expected.hill[m], 1e-8) << w.model.muscles[m].name;
  }
  EXPECT_GE(loaded, 2) << "too few states with the feet on the ground: contact is untested";
}

TEST(MuscleAssembly, WalkingPathConstraintsAndIntervalKernelMatchTheIndependentComputation) {
  const Walking2d w;
  Predictive2dOptions options;
  options.paper_friction_min = true;  // Simbody's friction law
  const Predictive2dProblem problem(w.model, w.surrogates, options);
  const OcpDescription& d = problem.description();
  const RadauIntervalKernel<Predictive2dProblem> kernel(problem);
  const int n_dof = problem.n_dof(), n_m = problem.n_muscle();
  ASSERT_EQ(d.n_path, n_dof + 3 * n_m);
  const std::vector<int> dofs = w.model.model.dofs();
  std::mt19937 rng(7);
  for (const State& s : random_states(w.model, 4)) {
    std::vector<double> x(d.nx), u(d.nu), c(d.n_path);
    for (int k = 0; k < n_dof; ++k) {
      x[problem.x_q(k)] = s.q[k];
      x[problem.x_qdot(k)] = s.qd[k];
      u[problem.u_qddot(k)] = s.qdd[k];
    }
    std::vector<double> a_dot(n_m);
    for (int m = 0; m < n_m; ++m) {
      x[problem.x_activation(m)] = s.a[m];
      x[problem.x_tendon_force(m)] = s.ft[m];
      u[problem.u_tendon_force_rate(m)] = s.ft_dot[m];
      a_dot[m] = std::uniform_real_distribution<double>(-10, 10)(rng);
      u[problem.u_activation_rate(m)] = a_dot[m];
    }
    std::vector<double> actuator(w.model.actuators.size());
    for (std::size_t j = 0; j < actuator.size(); ++j) {
      actuator[j] = std::uniform_real_distribution<double>(-1, 1)(rng);
      x[problem.x_actuator(static_cast<int>(j))] = actuator[j];
    }
    problem.path(x.data(), u.data(), static_cast<const double*>(nullptr),
                 static_cast<const double*>(nullptr), c.data());
    // The walking interval kernel evaluates the same constraints from its scaled inputs
    // [X_k, U_k, X_k1..3, X_k+1, trailing (duration, endpoint states)] at its mesh point.
    std::vector<double> in(kernel.n_in(), 1.0), out(kernel.n_out()), param(kernel.n_param(), 0.02);
    for (int i = 0; i < d.nx; ++i) in[i] = x[i] / d.x_scale[i];
    for (int i = 0; i < d.nu; ++i) in[d.nx + i] = u[i] / d.u_scale[i];
    double objective = 0;
    kernel.eval(in.data(), param.data(), out.data(), &objective);
    const double* kernel_path = out.data() + 3 * d.nx;

    Residuals expected = independent(w.model, w.surrogates, s);
    // The trunk actuator: (τ − Σ r F_T)/gain − a_act, with gain = optimal force · max |control|.
    for (std::size_t j = 0; j < actuator.size(); ++j) {
      const CoordinateActuatorSpec& act = w.model.actuators[j];
      const int k = static_cast<int>(std::find(dofs.begin(), dofs.end(), act.coordinate) - dofs.begin());
      const double gain = act.optimal_force * std::max(std::abs(act.min_control), std::abs(act.max_control));
      expected.torque[k] = expected.torque[k] / gain - actuator[j];
      expected.scale[k] = expected.scale[k] / gain + 1;
    }
    for (int k = 0; k < n_dof; ++k) {
      EXPECT_NEAR(c[k], expected.torque[k], 1e-7 * expected.scale[k] + 1e-9)
          << w.model.model.coordinates[dofs[k]].name;
      EXPECT_NEAR(kernel_path[k], expected.torque[k], 1e-7 * expected.scale[k] + 1e-9)
          << "interval kernel, " << w.model.model.coordinates[dofs[k]].name;
    }
    for (int m = 0; m < n_m; ++m) {
      EXPECT_NEAR(c[n_dof + m], expected.hill[m], 1e-8) << w.model.muscles[m].name;
      EXPECT_NEAR(kernel_path[n_dof + m], expected.hill[m], 1e-8) << "interval kernel, " << w.model.muscles[m].name;
      // −a/τ_d ≤ ȧ ≤ (1 − a)/τ_a as ȧ + a/0.06 ≥ 0 and ȧ + a/0.015 ≤ 1/0.015 (§2.6).
      EXPECT_NEAR(c[n_dof + n_m + m], a_dot[m] + s.a[m] / 0.06, 1e-12);
      EXPECT_NEAR(c[n_dof + 2 * n_m + m], a_dot[m] + s.a[m] / 0.015, 1e-12);
    }
  }
}

}  // namespace
}  // namespace gaitopt
