#pragma once
// Reading OpenSim models (.osim XML, the 3.x format with joints nested in bodies and the 4.x
// format with a JointSet and sockets) into gaitopt's MultibodyModel.
//
// Imported: bodies (mass, COM, inertia), joints CustomJoint (SpatialTransform with
// LinearFunction, Constant, MultiplierFunction, PolynomialFunction, SimmSpline and
// NaturalCubicSpline axes), PinJoint, PlanarJoint, WeldJoint, FreeJoint, and their coordinates
// (default value, range, locked); muscles of any *Muscle class (max isometric force, optimal
// fiber length, tendon slack length, pennation, max contraction velocity), which become
// De Groote 2016 muscles, with their PathPoint, ConditionalPathPoint and MovingPathPoint paths;
// SmoothSphereHalfSpaceForce contacts; CoordinateActuator and ActivationCoordinateActuator.
// Everything else is reported once per type, naming the type, its count and its first line
// (docs/models.md).

#include <string>
#include <vector>

#include "core/dynamics/multibody_model.hpp"
#include "core/dynamics/smooth_contact.hpp"
#include "core/muscle/geometry_path.hpp"

namespace gaitopt {

struct ImportMessage {
  enum class Severity { kWarning, kError };
  Severity severity = Severity::kWarning;
  std::string component, type;  ///< e.g. "soleus_r", "DeGrooteFregly2016Muscle"
  int line = 0;
  std::string what;
};

/// An ideal torque (or force) actuator on one coordinate: optimal_force × control
/// (CoordinateActuator), or optimal_force × activation with first-order activation dynamics
/// ȧ = (u − a)/τ (ActivationCoordinateActuator; the control bounds then bound u).
struct CoordinateActuatorSpec {
  std::string name;
  int coordinate = -1;
  double optimal_force = 1, min_control = -1, max_control = 1;
  bool activation_dynamics = false;     ///< ActivationCoordinateActuator
  double activation_time_constant = 0;  ///< τ [s], when activation_dynamics
  double default_activation = 0;        ///< a in the default state, when activation_dynamics
};

struct OsimImport {
  MultibodyModel model;
  std::vector<Muscle> muscles;  ///< Hill-type muscles of any OpenSim class, with their paths
  std::vector<ContactSphere> contacts;  ///< SmoothSphereHalfSpaceForce with its geometry
  std::vector<CoordinateActuatorSpec> actuators;
  std::string format;  ///< "4.x" or "3.x"
  std::vector<ImportMessage> messages;
};

/// Throws gaitopt::Error (file, line, component) for a file it cannot read or a joint it
/// cannot represent; unsupported non-skeleton components become warnings.
OsimImport import_osim(const std::string& path);

}  // namespace gaitopt
