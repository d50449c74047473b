#pragma once
// The Simbody oracle shared by the tests: a MultibodyModel built in Simbody as OpenSim builds
// it, for inverse dynamics and force elements at given states. Include only in tests compiled
// with the Simbody flags (C++17, without NDEBUG: tests/CMakeLists.txt).

#include <Simbody.h>

#include <functional>
#include <map>
#include <vector>

#include "core/dynamics/inverse_dynamics.hpp"

namespace gaitopt::testing {

inline SimTK::Vec3 v3(const Vec3<double>& v) { return {v.x, v.y, v.z}; }
inline SimTK::Mat33 m33(const Mat3<double>& m) {
  SimTK::Mat33 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m.m[i][j];
  return r;
}
inline SimTK::Transform tf(const Transform& t) {
  return SimTK::Transform(SimTK::Rotation(m33(t.R), true), v3(t.p));
}

// f(x) = Σ c_k x^k with its first two derivatives, as a Simbody Function.
class PolynomialOf1 : public SimTK::Function {
 public:
  explicit PolynomialOf1(std::vector<double> c) : c_(std::move(c)) {}
  SimTK::Real calcValue(const SimTK::Vector& x) const override { return eval(x[0], 0); }
  SimTK::Real calcDerivative(const SimTK::Array_<int>& components, const SimTK::Vector& x) const override {
    return eval(x[0], static_cast<int>(components.size()));
  }
  int getArgumentSize() const override { return 1; }
  int getMaxDerivativeOrder() const override { return 2; }

 private:
  double eval(double x, int order) const {
    double r = 0, p = 1;
    for (std::size_t k = order; k < c_.size(); ++k) {
      double f = 1;
      for (int o = 0; o < order; ++o) f *= static_cast<double>(k - o);
      r += f * c_[k] * p;
      p *= x;
    }
    return r;
  }
  std::vector<double> c_;
};

/// OpenSim's SimmSpline (and NaturalCubicSpline, computed alike) written out independently of
/// core/common/spline.cpp, as a Simbody Function: the Forsythe–Malcolm–Moler cubic spline in
/// their σ = S''/6 form, the tridiagonal system solved by elimination, the third derivative on
/// each end interval that of the cubic through the four end points (zero for three points, a
/// line for two), linear outside the knots with the end slopes (second derivative 0 there),
/// the segment found by bisection.
class OpenSimSpline : public SimTK::Function {
 public:
  OpenSimSpline(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)) {
    const int n = static_cast<int>(x_.size());
    b_.assign(n, 0.0);
    c_.assign(n, 0.0);
    d_.assign(n, 0.0);
    if (n == 2) {
      b_[0] = b_[1] = (y_[1] - y_[0]) / (x_[1] - x_[0]);
      return;
    }
    std::vector<double> h(n - 1), slope(n - 1);
    for (int i = 0; i + 1 < n; ++i) {
      h[i] = x_[i + 1] - x_[i];
      slope[i] = (y_[i + 1] - y_[i]) / h[i];
    }
    // Rows: diag[i] σ_i + h[i] σ_{i+1} + h[i-1] σ_{i-1} = rhs[i] (sub- and super-diagonal
    // both h, as the end rows are written with the sign that keeps the system symmetric).
    std::vector<double> diag(n), rhs(n, 0.0), sigma(n);
    diag[0] = -h[0];
    diag[n - 1] = -h[n - 2];
    for (int i = 1; i + 1 < n; ++i) {
      diag[i] = 2 * (h[i - 1] + h[i]);
      rhs[i] = slope[i] - slope[i - 1];
    }
    if (n > 3) {
      auto second = [&](int i) { return (slope[i + 1] - slope[i]) / (x_[i + 2] - x_[i]); };  // f[x_i..x_i+2]
      const double third0 = (second(1) - second(0)) / (x_[3] - x_[0]);
      const double third1 = (second(n - 3) - second(n - 4)) / (x_[n - 1] - x_[n - 4]);
      rhs[0] = h[0] * h[0] * third0;
      rhs[n - 1] = -h[n - 2] * h[n - 2] * third1;
    }
    for (int i = 1; i < n; ++i) {  // elimination below the diagonal
      const double m = h[i - 1] / diag[i - 1];
      diag[i] -= m * h[i - 1];
      rhs[i] -= m * rhs[i - 1];
    }
    sigma[n - 1] = rhs[n - 1] / diag[n - 1];
    for (int i = n - 2; i >= 0; --i) sigma[i] = (rhs[i] - h[i] * sigma[i + 1]) / diag[i];
    for (int i = 0; i + 1 < n; ++i) {
      b_[i] = slope[i] - h[i] * (sigma[i + 1] + 2 * sigma[i]);
      c_[i] = 3 * sigma[i];
      d_[i] = (sigma[i + 1] - sigma[i]) / h[i];
    }
    b_[n - 1] = slope[n - 2] + h[n - 2] * (sigma[n - 2] + 2 * sigma[n - 1]);
    c_[n - 1] = 3 * sigma[n - 1];
  }
  SimTK::Real calcValue(const SimTK::Vector& x) const override { return eval(x[0], 0); }
  SimTK::Real calcDerivative(const SimTK::Array_<int>& components, const SimTK::Vector& x) const override {
    return eval(x[0], static_cast<int>(components.size()));
  }
  int getArgumentSize() const override { return 1; }
  int getMaxDerivativeOrder() const override { return 2; }

  double eval(double v, int order) const {
    const int n = static_cast<int>(x_.size());
    if (v < x_[0] || v > x_[n - 1]) {
      const int e = v < x_[0] ? 0 : n - 1;
      return order == 0 ? y_[e] + b_[e] * (v - x_[e]) : (order == 1 ? b_[e] : 0.0);
    }
    int lo = 0, hi = n - 1;  // x_[lo] ≤ v ≤ x_[hi]
    while (hi - lo > 1) {
      const int mid = (lo + hi) / 2;
      (v < x_[mid] ? hi : lo) = mid;
    }
    const double t = v - x_[lo];
    if (order == 0) return y_[lo] + t * (b_[lo] + t * (c_[lo] + t * d_[lo]));
    if (order == 1) return b_[lo] + t * (2 * c_[lo] + 3 * t * d_[lo]);
    return 2 * c_[lo] + 6 * t * d_[lo];
  }

 private:
  std::vector<double> x_, y_, b_, c_, d_;
};

/// A MultibodyModel built in Simbody with FunctionBased mobilizers (what OpenSim builds for a
/// CustomJoint). `add_forces` may add force elements (to forces()) before the topology is
/// realized.
class SimbodyOracle {
 public:
  explicit SimbodyOracle(const MultibodyModel& m,
                         const std::function<void(SimbodyOracle&)>& add_forces = {})
      : m_(m), matter_(system_), forces_(system_) {
    for (const Joint& j : m.joints) {
      const Body& b = m.bodies[j.child];
      SimTK::Mat33 I = m33(b.inertia);
      const SimTK::Inertia central(SimTK::SymMat33(I(0, 0), I(1, 0), I(1, 1), I(2, 0), I(2, 1), I(2, 2)));
      SimTK::Body::Rigid body(SimTK::MassProperties(b.mass, v3(b.com), central.shiftFromMassCenter(v3(b.com), b.mass)));
      SimTK::MobilizedBody& parent = j.parent < 0 ? matter_.updGround() : mobods_.at(j.parent);
      // This mobilizer's coordinates: the free ones its axes use, in first-use order.
      std::vector<int> local;
      std::vector<const SimTK::Function*> functions;
      std::vector<std::vector<int>> indices;
      std::vector<SimTK::Vec3> axes;
      for (int k = 0; k < 6; ++k) {
        const TransformAxis& ax = j.axes[k];
        const AxisFunction& f = ax.function;
        axes.push_back(v3(ax.axis));
        // A locked coordinate stays a mobility, held at its default with zero rate (as OpenSim
        // does); constant functions of no argument are used only for unused axes.
        if (f.kind == AxisFunction::Kind::kConstant) {
          functions.push_back(new SimTK::Function::Constant(f.coefficients.empty() ? 0.0 : f.coefficients[0], 0));
          indices.push_back({});
          continue;
        }
        auto it = std::find(local.begin(), local.end(), f.coordinate);
        if (it == local.end()) {
          local.push_back(f.coordinate);
          it = local.end() - 1;
        }
        indices.push_back({static_cast<int>(it - local.begin())});
        if (f.kind == AxisFunction::Kind::kLinear) {
          functions.push_back(new SimTK::Function::Linear(SimTK::Vector(SimTK::Vec2(f.coefficients[0], f.coefficients[1]))));
        } else if (f.kind == AxisFunction::Kind::kSpline) {
          functions.push_back(new OpenSimSpline(f.spline.x(), f.spline.y()));
        } else {
          functions.push_back(new PolynomialOf1(f.coefficients));
        }
      }
      // Simbody wants independent rotation axes even where a rotation is unused: complete
      // unused (zero) axes to a basis with the used ones.
      for (int k = 0; k < 3; ++k) {
        if (axes[k].norm() > 0.5) continue;
        for (const SimTK::Vec3& e : {SimTK::Vec3(1, 0, 0), SimTK::Vec3(0, 1, 0), SimTK::Vec3(0, 0, 1)}) {
          SimTK::Vec3 c = e;
          for (int o = 0; o < 3; ++o) {
            if (o != k && axes[o].norm() > 0.5) c -= (~c * axes[o].normalize()) * axes[o].normalize();
          }
          if (c.norm() > 0.5) {
            axes[k] = c.normalize();
            break;
          }
        }
      }
      for (int k = 3; k < 6; ++k) {
        if (axes[k].norm() < 0.5) axes[k] = SimTK::Vec3(k == 3, k == 4, k == 5);
      }
      if (local.empty()) {
        for (auto* f : functions) delete f;
        mobods_.emplace(j.child, SimTK::MobilizedBody::Weld(parent, tf(j.X_PF), body, tf(j.X_BM)));
      } else {
        std::vector<const SimTK::Function*> fs(functions.begin(), functions.end());
        SimTK::MobilizedBody::FunctionBased mb(parent, tf(j.X_PF), body, tf(j.X_BM),
                                               static_cast<int>(local.size()), fs, indices, axes);
        mobods_.emplace(j.child, mb);
        for (std::size_t k = 0; k < local.size(); ++k) coordinate_slot_[local[k]] = {j.child, static_cast<int>(k)};
      }
    }
    if (add_forces) add_forces(*this);
    system_.realizeTopology();
  }

  SimTK::MultibodySystem& system() { return system_; }
  SimTK::SimbodyMatterSubsystem& matter() { return matter_; }
  SimTK::GeneralForceSubsystem& forces() { return forces_; }
  /// The mobilized body of model body `body`.
  SimTK::MobilizedBody& mobilized_body(int body) { return mobods_.at(body); }

  /// A state at coordinates q and speeds qd of the model's DOFs, realized to Velocity.
  SimTK::State state(const std::vector<double>& q, const std::vector<double>& qd) {
    SimTK::State s = system_.getDefaultState();
    const std::vector<int> dofs = m_.dofs();
    for (int c = 0; c < static_cast<int>(m_.coordinates.size()); ++c) {
      if (!m_.coordinates[c].locked) continue;
      const auto [body, slot] = coordinate_slot_.at(c);
      mobods_.at(body).setOneQ(s, slot, m_.coordinates[c].default_value);
    }
    for (std::size_t k = 0; k < dofs.size(); ++k) {
      const auto [body, slot] = coordinate_slot_.at(dofs[k]);
      mobods_.at(body).setOneQ(s, slot, q[k]);
    }
    system_.realize(s, SimTK::Stage::Position);
    for (std::size_t k = 0; k < dofs.size(); ++k) {
      const auto [body, slot] = coordinate_slot_.at(dofs[k]);
      mobods_.at(body).setOneU(s, slot, qd[k]);
    }
    system_.realize(s, SimTK::Stage::Velocity);
    return s;
  }

  /// τ = M q̈ + c − g − Jᵀ f per DOF: inverse dynamics with gravity, the point forces
  /// `external` and what `add_body_forces` adds (e.g. Simbody's own force elements).
  std::vector<double> residual(
      const std::vector<double>& q, const std::vector<double>& qd, const std::vector<double>& qdd,
      const std::vector<PointForce<double>>& external,
      const std::function<void(const SimTK::State&, SimTK::Vector_<SimTK::SpatialVec>&)>&
          add_body_forces = {}) {
    const SimTK::State s = state(q, qd);
    const std::vector<int> dofs = m_.dofs();
    SimTK::Vector_<SimTK::SpatialVec> forces(matter_.getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
    for (const auto& [index, mb] : mobods_) {
      const Body& b = m_.bodies[index];
      mb.applyForceToBodyPoint(s, v3(b.com), b.mass * v3(m_.gravity), forces);
    }
    for (const auto& e : external) mobods_.at(e.body).applyForceToBodyPoint(s, v3(e.point_B), v3(e.force_G), forces);
    if (add_body_forces) add_body_forces(s, forces);
    SimTK::Vector udot(s.getNU(), 0.0), mobility(s.getNU(), 0.0), out;
    for (std::size_t k = 0; k < dofs.size(); ++k) {
      const auto [body, slot] = coordinate_slot_.at(dofs[k]);
      udot[mobods_.at(body).getFirstUIndex(s) + slot] = qdd[k];
    }
    matter_.calcResidualForceIgnoringConstraints(s, mobility, forces, udot, out);
    std::vector<double> r;
    for (std::size_t k = 0; k < dofs.size(); ++k) {
      const auto [body, slot] = coordinate_slot_.at(dofs[k]);
      r.push_back(out[mobods_.at(body).getFirstUIndex(s) + slot]);
    }
    return r;
  }

 private:
  const MultibodyModel& m_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  std::map<int, SimTK::MobilizedBody> mobods_;
  std::map<int, std::pair<int, int>> coordinate_slot_;
};

}  // namespace gaitopt::testing
