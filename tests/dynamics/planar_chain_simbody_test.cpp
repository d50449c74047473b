// Oracle test: our planar-chain inverse dynamics against Simbody's residual-force inverse
// dynamics on the same n-link pendulum, for n = 2..10 at random states.

#include <Simbody.h>
#include <gtest/gtest.h>

#include <random>

#include "core/problems/pendulum/pendulum_problem.hpp"

namespace gaitopt {
namespace {

// The pendulum of docs/formulation.md §1.1 built in Simbody: pin joints about z, gravity and the
// perturbation applied as explicit forces at each COM (as the paper's external function).
class SimbodyPendulum {
 public:
  explicit SimbodyPendulum(const std::vector<PlanarLink>& links)
      : links_(links), matter_(system_) {
    SimTK::MobilizedBody parent = matter_.Ground();
    double offset = 0.0;
    for (const PlanarLink& l : links) {
      const SimTK::Vec3 com(0, l.com, 0);
      const SimTK::Inertia about_origin = SimTK::Inertia(l.inertia).shiftFromMassCenter(com, l.mass);
      SimTK::Body::Rigid body(SimTK::MassProperties(l.mass, com, about_origin));
      SimTK::MobilizedBody::Pin pin(parent, SimTK::Transform(SimTK::Vec3(0, offset, 0)), body,
                                    SimTK::Transform());
      bodies_.push_back(pin);
      parent = pin;
      offset = l.length;
    }
    system_.realizeTopology();
  }

  std::vector<double> residual(const std::vector<double>& q, const std::vector<double>& qdot,
                               const std::vector<double>& qddot, double p) {
    SimTK::State s = system_.getDefaultState();
    const int n = static_cast<int>(links_.size());
    for (int i = 0; i < n; ++i) {
      s.updQ()[i] = q[i];
      s.updU()[i] = qdot[i];
    }
    system_.realize(s, SimTK::Stage::Velocity);
    SimTK::Vector_<SimTK::SpatialVec> body_forces(matter_.getNumBodies(),
                                                  SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
    for (int i = 0; i < n; ++i) {
      const double m = links_[i].mass;
      bodies_[i].applyForceToBodyPoint(s, SimTK::Vec3(0, links_[i].com, 0),
                                       SimTK::Vec3(-9.81 * m * p, -9.81 * m, 0), body_forces);
    }
    SimTK::Vector mobility_forces(n, 0.0), udot(n), residual;
    for (int i = 0; i < n; ++i) udot[i] = qddot[i];
    matter_.calcResidualForceIgnoringConstraints(s, mobility_forces, body_forces, udot, residual);
    return std::vector<double>(&residual[0], &residual[0] + n);
  }

 private:
  std::vector<PlanarLink> links_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  std::vector<SimTK::MobilizedBody> bodies_;
};

PendulumOptions options_for(int n) {
  PendulumOptions o;
  o.dofs = n;
  o.links = paper_pendulum_links(n);
  o.perturbation_time = {0.0};
  o.perturbation_value = {0.0};
  return o;
}

TEST(PlanarChainVsSimbody, InverseDynamicsAtRandomStates) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-10, 10), accel(-200, 200),
      pert(-0.5, 0.5);
  for (int n = 2; n <= 10; ++n) {
    const PendulumProblem problem(options_for(n));
    SimbodyPendulum oracle(problem.options().links);
    double max_rel = 0;
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<double> q(n), qd(n), qdd(n), tau(n);
      for (int i = 0; i < n; ++i) {
        q[i] = angle(rng);
        qd[i] = rate(rng);
        qdd[i] = accel(rng);
      }
      const double p = pert(rng);
      problem.inverse_dynamics(q.data(), qd.data(), qdd.data(), p, tau.data());
      const std::vector<double> expected = oracle.residual(q, qd, qdd, p);
      for (int i = 0; i < n; ++i) {
        const double scale = std::max(1.0, std::abs(expected[i]));
        max_rel = std::max(max_rel, std::abs(tau[i] - expected[i]) / scale);
        ASSERT_NEAR(tau[i], expected[i], 1e-9 * scale) << "n=" << n << " joint " << i;
      }
    }
    RecordProperty("max_rel_error_n" + std::to_string(n), std::to_string(max_rel));
  }
}

// Closed form for one link about a fixed pin: τ = (I + m c²) q̈ − (applied torque).
// The COM is at c·e with e = (−sin q, cos q); gravity (0, −m g) gives c e × F = m g c sin q,
// and the perturbation force (−g m p, 0) gives c e × F = c cos q · g m p.
TEST(PlanarChain, SingleLinkClosedForm) {
  const std::vector<PlanarLink> links{{26.0, 0.55, 1.4, 0.853}};
  const double q = 0.3, qd = -1.2, qdd = 4.0, g = 9.81, p = 0.2;
  const double force[2] = {-g * p, -g};
  double tau = 0;
  planar_chain_inverse_dynamics(links, &q, &qd, &qdd, force, &tau);
  const double m = 26.0, c = 0.55, I = 1.4;
  const double expected =
      (I + m * c * c) * qdd - m * g * c * std::sin(q) - c * std::cos(q) * g * m * p;
  EXPECT_NEAR(tau, expected, 1e-12);
}

}  // namespace
}  // namespace gaitopt
