// Oracle test: our smooth sphere–half-space contact against Simbody's own
// SmoothSphereHalfSpaceForce on a free ball at random poses and velocities, in and out of
// contact, sticking and sliding (the paper's plain min in the friction law, as Simbody).

#include <Simbody.h>
#include <gtest/gtest.h>

#include <random>

#include "core/dynamics/smooth_contact.hpp"

namespace gaitopt {
namespace {

TEST(SmoothContactVsSimbody, FreeBall) {
  SmoothContactParameters k;
  k.stiffness = 3067776;  // the 2D model's spheres (docs/formulation.md §2.2)
  k.dissipation = 2.0;
  k.static_friction = 0.8;
  k.dynamic_friction = 0.6;
  k.viscous_friction = 0.5;
  k.transition_velocity = 0.2;
  k.paper_friction_min = true;
  const double radius = 0.035;
  const Vec3<double> center{0.031, 0.010, 0.004};

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Body::Rigid ball_body(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::UnitInertia(1.0)));
  SimTK::MobilizedBody::Free ball(matter.updGround(), SimTK::Transform(), ball_body, SimTK::Transform());
  SimTK::SmoothSphereHalfSpaceForce contact(forces);
  contact.setParameters(k.stiffness, k.dissipation, k.static_friction, k.dynamic_friction,
                        k.viscous_friction, k.transition_velocity, k.epsilon, k.hertz_smoothing,
                        k.hunt_crossley_smoothing);
  contact.setContactSphereBody(ball);
  contact.setContactSphereLocationInBody(SimTK::Vec3(center.x, center.y, center.z));
  contact.setContactSphereRadius(radius);
  contact.setContactHalfSpaceBody(matter.updGround());
  contact.setContactHalfSpaceFrame(SimTK::Transform(SimTK::Rotation(-0.5 * SimTK::Pi, SimTK::ZAxis), SimTK::Vec3(0)));
  system.realizeTopology();

  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  int in_contact = 0, sliding = 0;
  for (int trial = 0; trial < 200; ++trial) {
    SimTK::State s = system.getDefaultState();
    const SimTK::Rotation R(SimTK::BodyRotationSequence, u(rng), SimTK::XAxis, u(rng), SimTK::YAxis, u(rng), SimTK::ZAxis);
    // Place the sphere so that its indentation is between −1 cm and 2 cm.
    const SimTK::Vec3 c_rot = R * SimTK::Vec3(center.x, center.y, center.z);
    const double depth = 0.005 + 0.015 * u(rng);
    const SimTK::Vec3 origin(u(rng), radius - depth - c_rot[1], u(rng));
    const SimTK::Vec3 w(3 * u(rng), 3 * u(rng), 3 * u(rng));
    const double speed = trial % 2 ? 0.05 : 1.0;  // below and above the transition velocity
    const SimTK::Vec3 v(speed * u(rng), 0.3 * u(rng), speed * u(rng));
    ball.setQToFitTransform(s, SimTK::Transform(R, origin));
    ball.setUToFitVelocity(s, SimTK::SpatialVec(w, v));
    system.realize(s, SimTK::Stage::Velocity);
    SimTK::Vector_<SimTK::SpatialVec> body_forces(matter.getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
    SimTK::Vector_<SimTK::Vec3> particle_forces(0);
    SimTK::Vector mobility_forces(s.getNU(), 0.0);
    contact.calcForceContribution(s, body_forces, particle_forces, mobility_forces);
    const SimTK::SpatialVec expected = body_forces[ball.getMobilizedBodyIndex()];

    const SimTK::Rotation R_GB = ball.getBodyRotation(s);
    Mat3<double> Rm;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Rm.m[i][j] = R_GB.asMat33()(i, j);
    const SimTK::Vec3 p = ball.getBodyOriginLocation(s);
    const SimTK::Vec3 wg = ball.getBodyAngularVelocity(s), vg = ball.getBodyOriginVelocity(s);
    const ContactForce<double> f = smooth_sphere_half_space<double>(
        Rm, {p[0], p[1], p[2]}, {wg[0], wg[1], wg[2]}, {vg[0], vg[1], vg[2]}, center, radius, k);
    const Vec3<double> moment = cross(f.point_G - Vec3<double>{p[0], p[1], p[2]}, f.force_G);
    const double scale = std::max(1.0, expected[1].norm());
    for (int i = 0; i < 3; ++i) {
      ASSERT_NEAR(f.force_G[i], expected[1][i], 1e-9 * scale) << "trial " << trial << " force " << i;
      ASSERT_NEAR(moment[i], expected[0][i], 1e-9 * scale) << "trial " << trial << " moment " << i;
    }
    in_contact += f.indentation > 0;
    const Vec3<double> vp = Vec3<double>{vg[0], vg[1], vg[2]} + cross(Vec3<double>{wg[0], wg[1], wg[2]}, f.point_G - Vec3<double>{p[0], p[1], p[2]});
    sliding += std::hypot(vp.x, vp.z) > k.transition_velocity;
  }
  EXPECT_GT(in_contact, 100);  // most samples in contact, some out of it
  EXPECT_LT(in_contact, 200);
  EXPECT_GT(sliding, 30);      // both friction regimes are exercised
  EXPECT_LT(sliding, 170);
}

}  // namespace
}  // namespace gaitopt
