// The multibody inverse dynamics traced with Sym: the graph (vm) reproduces the double
// evaluation, and its Jacobian matches differences of the double code.

#include <gtest/gtest.h>

#include <random>

#include "core/ad/derivatives.hpp"
#include "core/ad/function.hpp"
#include "core/ad/sym.hpp"
#include "core/dynamics/inverse_dynamics.hpp"

namespace gaitopt {
namespace {

MultibodyModel two_link_3d(bool spline_knee = false) {
  MultibodyModel m;
  for (int b = 0; b < 2; ++b) {
    Body body{"b" + std::to_string(b), 3.0 - b, {0.05, -0.2, 0.01}, {}};
    body.inertia.m[0][0] = 0.2; body.inertia.m[1][1] = 0.1; body.inertia.m[2][2] = 0.25;
    body.inertia.m[0][1] = body.inertia.m[1][0] = 0.01;
    m.bodies.push_back(body);
    Joint j;
    j.child = b;
    j.parent = b - 1;
    j.X_PF.R = body_fixed_xyz({0.1, 0.2, -0.3});
    j.X_PF.p = {0.0, -0.4 * b, 0.02};
    const Vec3<double> axes[3] = {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}};
    for (int k = 0; k < 6; ++k) {
      j.axes[k].axis = k < 3 ? axes[k] : Vec3<double>{k == 3 ? 1.0 : 0.0, k == 4 ? 1.0 : 0.0, k == 5 ? 1.0 : 0.0};
      const bool used = k < 3 || b == 0 || (spline_knee && k < 5);
      if (!used) {
        j.axes[k].function = {AxisFunction::Kind::kConstant, -1, {0.0}};
        continue;
      }
      if (spline_knee && b == 1 && k >= 3) {
        // A knee: the translations are splines of the joint's first rotation coordinate.
        j.axes[k].function.kind = AxisFunction::Kind::kSpline;
        j.axes[k].function.coordinate = static_cast<int>(m.coordinates.size()) - 3;
        j.axes[k].function.spline = k == 3 ? SimmSpline({-1.0, -0.4, 0.1, 0.5, 0.8}, {-0.003, 0.002, 0.004, -0.001, -0.005})
                                           : SimmSpline({-0.9, -0.2, 0.3, 0.7}, {-0.42, -0.40, -0.397, -0.395});
        continue;
      }
      m.coordinates.push_back({"q" + std::to_string(m.coordinates.size())});
      const int ci = static_cast<int>(m.coordinates.size()) - 1;
      j.axes[k].function = k == 5 ? AxisFunction{AxisFunction::Kind::kPolynomial, ci, {0.0, 1.0, 0.1}}
                                  : AxisFunction{AxisFunction::Kind::kLinear, ci, {1.0, 0.0}};
    }
    m.joints.push_back(j);
  }
  return m;
}

void check_traced(const MultibodyModel& m, int points, double spread) {
  const int n = static_cast<int>(m.dofs().size());
  ad::Graph g;
  ad::GraphScope scope(g);
  std::vector<ad::Sym> q, qd, qdd, tau(n);
  std::vector<int> inputs;
  for (int k = 0; k < 3 * n; ++k) inputs.push_back(g.input(k));
  for (int k = 0; k < n; ++k) {
    q.push_back(ad::Sym::from_id(inputs[k]));
    qd.push_back(ad::Sym::from_id(inputs[n + k]));
    qdd.push_back(ad::Sym::from_id(inputs[2 * n + k]));
  }
  inverse_dynamics<ad::Sym>(m, q.data(), qd.data(), qdd.data(), {}, tau.data());
  std::vector<int> outputs;
  for (const auto& t : tau) outputs.push_back(t.id());
  const ad::Function f("id", g, inputs, outputs);
  const Sparsity pattern = ad::jacobian_sparsity(g, outputs, inputs);
  const ad::Function jac("id_jac", g, inputs, ad::sparse_jacobian(g, outputs, inputs, pattern));
  ::testing::Test::RecordProperty("operations", f.n_operations());

  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> x(3 * n), w(std::max(f.n_work(), jac.n_work())), out(n), ref(n), J(pattern.nnz());
  for (int point = 0; point < points; ++point) {
    for (double& v : x) v = u(rng);
    for (int k = 0; k < n; ++k) x[k] *= spread;  // coordinates: every segment and beyond the knots
    f.eval(x.data(), out.data(), w.data());
    inverse_dynamics<double>(m, x.data(), x.data() + n, x.data() + 2 * n, {}, ref.data());
    for (int k = 0; k < n; ++k) EXPECT_NEAR(out[k], ref[k], 1e-12 * std::max(1.0, std::abs(ref[k])));
    jac.eval(x.data(), J.data(), w.data());
    for (int e = 0; e < pattern.nnz(); ++e) {
      auto plus = x, minus = x;
      plus[pattern.col[e]] += 1e-6;
      minus[pattern.col[e]] -= 1e-6;
      std::vector<double> tp(n), tm(n);
      inverse_dynamics<double>(m, plus.data(), plus.data() + n, plus.data() + 2 * n, {}, tp.data());
      inverse_dynamics<double>(m, minus.data(), minus.data() + n, minus.data() + 2 * n, {}, tm.data());
      const double fd = (tp[pattern.row[e]] - tm[pattern.row[e]]) / 2e-6;
      EXPECT_NEAR(J[e], fd, 1e-6 * std::max(1.0, std::abs(fd))) << e << " at point " << point;
    }
  }
}

TEST(InverseDynamicsTraced, GraphMatchesDoubleAndDifferences) { check_traced(two_link_3d(), 1, 1.0); }

// One graph, recorded once, holds every segment of the knee's splines: evaluated at random
// states inside, between and beyond the knots it reproduces the double code, and its Jacobian
// (through the selected cubic's exact derivatives) matches differences.
TEST(InverseDynamicsTraced, SplineKneeGraphIsValidOnEverySegment) { check_traced(two_link_3d(true), 40, 1.3); }

}  // namespace
}  // namespace gaitopt
