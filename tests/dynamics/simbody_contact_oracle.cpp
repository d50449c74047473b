#include "tests/dynamics/simbody_contact_oracle.hpp"

#include "tests/dynamics/simbody_oracle.hpp"

namespace gaitopt::testing {

namespace {

// SmoothSphereHalfSpaceForces for `spheres`, added to the oracle's force subsystem.
std::function<void(SimbodyOracle&)> add_contacts(const std::vector<ContactSphere>& spheres,
                                                 std::vector<SimTK::SmoothSphereHalfSpaceForce>& contacts) {
  contacts.reserve(spheres.size());  // handles; the subsystem owns the forces
  return [&spheres, &contacts](SimbodyOracle& o) {
    for (const ContactSphere& c : spheres) {
      const SmoothContactParameters& k = c.parameters;
      contacts.emplace_back(o.forces());
      SimTK::SmoothSphereHalfSpaceForce& f = contacts.back();
      f.setParameters(k.stiffness, k.dissipation, k.static_friction, k.dynamic_friction,
                      k.viscous_friction, k.transition_velocity, k.epsilon, k.hertz_smoothing,
                      k.hunt_crossley_smoothing);
      f.setContactSphereBody(o.mobilized_body(c.body));
      f.setContactSphereLocationInBody(v3(c.center));
      f.setContactSphereRadius(c.radius);
      f.setContactHalfSpaceBody(o.matter().updGround());
      // The half space's frame has its x axis as the normal: turn it to +y.
      f.setContactHalfSpaceFrame(SimTK::Transform(SimTK::Rotation(-0.5 * SimTK::Pi, SimTK::ZAxis), SimTK::Vec3(0)));
    }
  };
}

}  // namespace

std::vector<OracleContactForce> simbody_contact_forces(const MultibodyModel& model,
                                                       const std::vector<ContactSphere>& spheres,
                                                       const std::vector<double>& q,
                                                       const std::vector<double>& qd) {
  std::vector<SimTK::SmoothSphereHalfSpaceForce> contacts;
  SimbodyOracle oracle(model, add_contacts(spheres, contacts));
  const SimTK::State s = oracle.state(q, qd);
  std::vector<OracleContactForce> out;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    SimTK::Vector_<SimTK::SpatialVec> body_forces(oracle.matter().getNumBodies(),
                                                  SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
    SimTK::Vector_<SimTK::Vec3> particles(0);
    SimTK::Vector mobility(s.getNU(), 0.0);
    contacts[i].calcForceContribution(s, body_forces, particles, mobility);
    const SimTK::MobilizedBody& mb = oracle.mobilized_body(spheres[i].body);
    const SimTK::SpatialVec F = body_forces[mb.getMobilizedBodyIndex()];
    // Simbody's torque is about the body origin; about the ground origin it gains p × f.
    const SimTK::Vec3 m = F[0] + mb.getBodyOriginLocation(s) % F[1];
    out.push_back({{F[1][0], F[1][1], F[1][2]}, {m[0], m[1], m[2]}});
  }
  return out;
}

std::vector<double> simbody_inverse_dynamics_with_contact(const MultibodyModel& model,
                                                          const std::vector<ContactSphere>& spheres,
                                                          const std::vector<double>& q,
                                                          const std::vector<double>& qd,
                                                          const std::vector<double>& qdd) {
  std::vector<SimTK::SmoothSphereHalfSpaceForce> contacts;
  SimbodyOracle oracle(model, add_contacts(spheres, contacts));
  return oracle.residual(q, qd, qdd, {}, [&](const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& forces) {
    // calcForceContribution assigns (zeroes its outputs first): add each sphere's in turn.
    for (const auto& c : contacts) {
      SimTK::Vector_<SimTK::SpatialVec> one;
      SimTK::Vector_<SimTK::Vec3> particles;
      SimTK::Vector mobility;
      c.calcForceContribution(s, one, particles, mobility);
      forces += one;
    }
  });
}

}  // namespace gaitopt::testing
