// Oracle test: the general multibody inverse dynamics against Simbody's residual-force
// inverse dynamics on the same systems, built with FunctionBased mobilizers (what OpenSim
// builds for a CustomJoint): random trees with random axes, offsets, linear, constant and
// polynomial axis functions, a locked coordinate, and an external point force.

#include <Simbody.h>
#include <gtest/gtest.h>

#include <map>
#include <random>

#include <cstdlib>
#include <filesystem>

#include "core/dynamics/inverse_dynamics.hpp"
#include "core/io/osim_import.hpp"

namespace gaitopt {
namespace {

SimTK::Vec3 v3(const Vec3<double>& v) { return {v.x, v.y, v.z}; }
SimTK::Mat33 m33(const Mat3<double>& m) {
  SimTK::Mat33 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m.m[i][j];
  return r;
}
SimTK::Transform tf(const Transform& t) {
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

class SimbodyOracle {
 public:
  explicit SimbodyOracle(const MultibodyModel& m) : m_(m), matter_(system_) {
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
    system_.realizeTopology();
  }

  std::vector<double> residual(const std::vector<double>& q, const std::vector<double>& qd,
                               const std::vector<double>& qdd,
                               const std::vector<PointForce<double>>& external) {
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
    SimTK::Vector_<SimTK::SpatialVec> forces(matter_.getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
    for (const auto& [index, mb] : mobods_) {
      const Body& b = m_.bodies[index];
      mb.applyForceToBodyPoint(s, v3(b.com), b.mass * v3(m_.gravity), forces);
    }
    for (const auto& e : external) mobods_.at(e.body).applyForceToBodyPoint(s, v3(e.point_B), v3(e.force_G), forces);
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
  std::map<int, SimTK::MobilizedBody> mobods_;
  std::map<int, std::pair<int, int>> coordinate_slot_;
};

Vec3<double> random_unit(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  Vec3<double> v{n(rng), n(rng), n(rng)};
  const double s = std::sqrt(dot(v, v));
  return {v.x / s, v.y / s, v.z / s};
}

// A random tree: body i hangs from a random earlier body (or ground); each joint has up to
// three rotations and three translations about random axes, driven by its own coordinates
// (linear, sometimes polynomial) or constants; one coordinate is locked.
MultibodyModel random_tree(int n_bodies, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1), pos(0.3, 1.0);
  MultibodyModel m;
  m.gravity = {0.3, -9.81, 0.2};
  for (int b = 0; b < n_bodies; ++b) {
    Body body;
    body.name = "b" + std::to_string(b);
    body.mass = 1 + 5 * pos(rng);
    body.com = {0.2 * u(rng), -0.3 * pos(rng), 0.1 * u(rng)};
    // A symmetric positive definite inertia: diagonal plus small products.
    // Principal moments within a factor 1.5 of each other satisfy the triangle inequality.
    const double a = 0.5 + 0.5 * pos(rng), bb = 0.5 + 0.5 * pos(rng), c = 0.5 + 0.5 * pos(rng), xy = 0.05 * u(rng), xz = 0.05 * u(rng), yz = 0.05 * u(rng);
    body.inertia.m[0][0] = a; body.inertia.m[1][1] = bb; body.inertia.m[2][2] = c;
    body.inertia.m[0][1] = body.inertia.m[1][0] = xy;
    body.inertia.m[0][2] = body.inertia.m[2][0] = xz;
    body.inertia.m[1][2] = body.inertia.m[2][1] = yz;
    m.bodies.push_back(body);

    Joint j;
    j.name = "j" + std::to_string(b);
    j.child = b;
    j.parent = b == 0 ? -1 : static_cast<int>(rng() % b);
    j.X_PF.R = body_fixed_xyz({u(rng), u(rng), u(rng)});
    j.X_PF.p = {0.2 * u(rng), -0.4 * pos(rng), 0.1 * u(rng)};
    j.X_BM.R = body_fixed_xyz({u(rng), u(rng), u(rng)});
    j.X_BM.p = {0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng)};
    const int n_rot = 1 + static_cast<int>(rng() % 3), n_trans = b == 0 ? 3 : static_cast<int>(rng() % 2);
    for (int k = 0; k < 6; ++k) {
      TransformAxis& ax = j.axes[k];
      ax.axis = random_unit(rng);
      const bool used = k < 3 ? k < n_rot : (k - 3) < n_trans;
      if (!used) {
        ax.function = {AxisFunction::Kind::kConstant, -1, {k < 3 ? 0.0 : 0.05 * u(rng)}};
        continue;
      }
      Coordinate c;
      c.name = j.name + "_q" + std::to_string(k);
      c.default_value = 0.2 * u(rng);
      c.rotational = k < 3;
      m.coordinates.push_back(c);
      const int ci = static_cast<int>(m.coordinates.size()) - 1;
      if (rng() % 4 == 0) {
        ax.function = {AxisFunction::Kind::kPolynomial, ci, {0.1 * u(rng), 1 + 0.3 * u(rng), 0.2 * u(rng), 0.1 * u(rng)}};
      } else {
        ax.function = {AxisFunction::Kind::kLinear, ci, {1 + 0.5 * u(rng), 0.1 * u(rng)}};
      }
    }
    m.joints.push_back(j);
  }
  m.coordinates[1].locked = true;
  return m;
}

struct TreeOptions {
  bool offsets = true, translations = true, polynomials = true, products = true;
};

// One or two bodies with the chosen features, for locating a disagreement.
MultibodyModel simple_model(const TreeOptions& o, int n_rot, int n_trans, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  MultibodyModel m;
  for (int b = 0; b < 2; ++b) {
    Body body{"b" + std::to_string(b), 2.0 + b, {0.1, -0.3, 0.05}, {}};
    body.inertia.m[0][0] = 0.3; body.inertia.m[1][1] = 0.2; body.inertia.m[2][2] = 0.4;
    if (o.products) body.inertia.m[0][1] = body.inertia.m[1][0] = 0.02;
    m.bodies.push_back(body);
    Joint j;
    j.child = b;
    j.parent = b - 1;
    if (o.offsets) {
      j.X_PF.R = body_fixed_xyz({0.3, -0.2, 0.5});
      j.X_PF.p = {0.1, -0.5, 0.05};
      j.X_BM.R = body_fixed_xyz({-0.1, 0.4, 0.2});
      j.X_BM.p = {0.02, 0.1, -0.03};
    }
    for (int k = 0; k < 6; ++k) {
      j.axes[k].axis = random_unit(rng);
      const bool used = k < 3 ? k < n_rot : k - 3 < n_trans;
      if (!used) {
        j.axes[k].function = {AxisFunction::Kind::kConstant, -1, {0.0}};
        continue;
      }
      m.coordinates.push_back({"q" + std::to_string(m.coordinates.size()), 0.0});
      const int ci = static_cast<int>(m.coordinates.size()) - 1;
      j.axes[k].function = o.polynomials
                               ? AxisFunction{AxisFunction::Kind::kPolynomial, ci, {0.1, 1.2, 0.3, 0.1}}
                               : AxisFunction{AxisFunction::Kind::kLinear, ci, {1.0, 0.0}};
    }
    m.joints.push_back(j);
  }
  return m;
}


void compare(const MultibodyModel& m, std::mt19937& rng, bool external, const std::string& what) {
  std::uniform_real_distribution<double> u(-1, 1);
  SimbodyOracle oracle(m);
  const int n = static_cast<int>(m.dofs().size());
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<double> q(n), qd(n), qdd(n), tau(n);
    for (int k = 0; k < n; ++k) {
      q[k] = u(rng);
      qd[k] = 2 * u(rng);
      qdd[k] = 10 * u(rng);
    }
    std::vector<PointForce<double>> ext;
    if (external) {
      ext.push_back({static_cast<int>(m.bodies.size()) - 1, {0.05, -0.1, 0.02},
                     {30 * u(rng), 200 * u(rng), 10 * u(rng)}});
    }
    inverse_dynamics(m, q.data(), qd.data(), qdd.data(), ext, tau.data());
    const std::vector<double> expected = oracle.residual(q, qd, qdd, ext);
    for (int k = 0; k < n; ++k) {
      EXPECT_NEAR(tau[k], expected[k], 1e-9 * std::max(1.0, std::abs(expected[k])))
          << what << " trial " << trial << " dof " << k;
    }
    if (::testing::Test::HasFailure()) return;
  }
}

TEST(InverseDynamicsVsSimbody, RandomTrees) {
  std::mt19937 rng(7);
  for (int model = 0; model < 6; ++model) {
    compare(random_tree(3 + model, rng), rng, true, "random tree " + std::to_string(model));
  }
}

TEST(InverseDynamicsVsSimbody, FeatureByFeature) {
  std::mt19937 rng(3);
  TreeOptions plain{false, false, false, false};
  compare(simple_model(plain, 1, 0, rng), rng, false, "one rotation");
  compare(simple_model(plain, 3, 0, rng), rng, false, "three rotations");
  TreeOptions products = plain;
  products.products = true;
  compare(simple_model(products, 3, 0, rng), rng, false, "inertia products");
  TreeOptions offsets = products;
  offsets.offsets = true;
  compare(simple_model(offsets, 3, 0, rng), rng, false, "frame offsets");
  compare(simple_model(offsets, 0, 2, rng), rng, false, "translations only");
  compare(simple_model(offsets, 2, 2, rng), rng, false, "rotations and translations");
  compare(simple_model(offsets, 2, 2, rng), rng, true, "external force");
  TreeOptions poly = offsets;
  poly.polynomials = true;
  compare(simple_model(poly, 2, 2, rng), rng, true, "polynomials");
  compare(simple_model(offsets, 3, 3, rng), rng, false, "six axes");
  for (int which : {0, 1, 2, 3, 4}) {
    MultibodyModel locked = simple_model(offsets, 3, 1, rng);
    locked.coordinates[which].locked = true;
    locked.coordinates[which].default_value = 0.3;
    compare(locked, rng, false, "locked coordinate " + std::to_string(which));
  }
}

TEST(InverseDynamicsVsSimbody, ImportedOpenSimModels) {
  const char* env = std::getenv("GAITOPT_SHARED_DATA");
  const std::string shared = env ? env : std::string(GAITOPT_TEST_SOURCE_DIR) + "/../shared/data";
  std::mt19937 rng(11);
  for (const char* file : {"2D_gait.osim", "subject1_3d.osim", "Falisse_et_al_2022.osim"}) {
    const std::string path = shared + "/models/" + file;
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared model not found: " << path;
    MultibodyModel m = import_osim(path).model;
    // Simbody refuses inertias that violate the triangle inequality (one toes body of the
    // 2022 model does; the importer warns). Both sides get the same repaired inertia.
    for (Body& b : m.bodies) {
      double* d[3] = {&b.inertia.m[0][0], &b.inertia.m[1][1], &b.inertia.m[2][2]};
      for (int k = 0; k < 3; ++k) {
        const double others = *d[(k + 1) % 3] + *d[(k + 2) % 3];
        if (*d[k] > others) *d[k] = others;
      }
    }
    compare(m, rng, true, file);
  }
}

}  // namespace
}  // namespace gaitopt
