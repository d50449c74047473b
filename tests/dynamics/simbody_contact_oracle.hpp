#pragma once
// Simbody's SmoothSphereHalfSpaceForce on a MultibodyModel, behind an interface free of Simbody
// headers, so that tests compiled as C++20 (Simbody's headers need C++17) can use the oracle.

#include <vector>

#include "core/dynamics/multibody_model.hpp"
#include "core/dynamics/smooth_contact.hpp"

namespace gaitopt::testing {

/// Per sphere: the force on its body (ground frame) and its moment about the ground origin.
struct OracleContactForce {
  Vec3<double> force_G, moment_about_origin_G;
};

/// Builds `model` in Simbody with one SmoothSphereHalfSpaceForce per sphere (its body, centre,
/// radius and parameters; the ground plane y = 0) and evaluates every sphere's force at the
/// DOF coordinates q and speeds qd.
std::vector<OracleContactForce> simbody_contact_forces(const MultibodyModel& model,
                                                       const std::vector<ContactSphere>& spheres,
                                                       const std::vector<double>& q,
                                                       const std::vector<double>& qd);

/// Inverse dynamics of `model` with gravity and the spheres' SmoothSphereHalfSpaceForces, all
/// computed by Simbody: the generalized force per DOF that produces accelerations qdd.
std::vector<double> simbody_inverse_dynamics_with_contact(const MultibodyModel& model,
                                                          const std::vector<ContactSphere>& spheres,
                                                          const std::vector<double>& q,
                                                          const std::vector<double>& qd,
                                                          const std::vector<double>& qdd);

}  // namespace gaitopt::testing
