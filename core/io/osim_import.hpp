#pragma once
// Reading OpenSim models (.osim XML, the 3.x format with joints nested in bodies and the 4.x
// format with a JointSet and sockets) into gaitopt's MultibodyModel.
//
// Imported: bodies (mass, COM, inertia), joints CustomJoint (SpatialTransform with
// LinearFunction, Constant, MultiplierFunction and PolynomialFunction axes), PinJoint,
// PlanarJoint, WeldJoint, FreeJoint, and their coordinates (default value, range, locked);
// muscles of any *Muscle class (max isometric force, optimal fiber length, tendon slack
// length, pennation, max contraction velocity) with their PathPoint, ConditionalPathPoint
// and MovingPathPoint paths.
// Everything else is reported as a message naming the component, its type and its line.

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

/// An ideal torque (or force) actuator on one coordinate: optimal_force × control.
struct CoordinateActuatorSpec {
  std::string name;
  int coordinate = -1;
  double optimal_force = 1, min_control = -1, max_control = 1;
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
