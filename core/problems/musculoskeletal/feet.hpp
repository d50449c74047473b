#pragma once
// The feet of a musculoskeletal model and the ground reactions under them, for any number of
// feet: a contact sphere is under the foot of its body's side (the body's name ends in _r or
// _l); each foot's reaction is the sum of its spheres' forces, and OpenSim applies it at a
// centre of pressure on the ground with a free torque about the vertical.

#include <string>
#include <vector>

#include "core/dynamics/multibody_model.hpp"
#include "core/dynamics/smooth_contact.hpp"
#include "core/io/model_file.hpp"

namespace gaitopt {

/// The feet of a model in the order right, left (those it has spheres under), and which foot
/// each of its contact spheres is under.
struct Feet {
  std::vector<std::string> sides;   ///< the body-name suffix of each foot: "r", "l"
  std::vector<int> foot_of_sphere;  ///< per model contact sphere (model order); -1: no side
  int size() const { return static_cast<int>(sides.size()); }
  /// The foot on the other side of foot f (f itself when the model has none there).
  int twin(int f) const;
};

/// "r" or "l" for a body name ending in _r or _l, else "".
std::string body_side(const std::string& body);

/// The feet of `model`'s contact spheres.
Feet feet_of(const ModelFile& model);

/// Each foot's total force (ground on foot) and moment about the ground origin,
/// force[3f + a] and moment[3f + a] for foot f and axis a, from every sphere's contact force.
template <class S>
void sum_foot_loads(const Feet& feet, const std::vector<ContactForce<S>>& contacts, S* force,
                    S* moment) {
  for (int i = 0; i < 3 * feet.size(); ++i) force[i] = moment[i] = S(0.0);
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const int f = feet.foot_of_sphere[i];
    if (f < 0) continue;
    const ContactForce<S>& c = contacts[i];
    const Vec3<S> m = cross(c.point_G, c.force_G);
    for (int a = 0; a < 3; ++a) {
      force[3 * f + a] += c.force_G[a];
      moment[3 * f + a] += m[a];
    }
  }
}

/// One foot's ground reaction as OpenSim's external loads take it: the force, applied at the
/// centre of pressure `cop` on the ground plane (y = 0) with the free torque about the vertical
/// (x and z components 0), equivalent to force and moment about the origin. While the foot
/// carries at most `min_vertical_force`, the force is applied at the origin with the whole
/// moment as torque.
struct FootLoad {
  Vec3<double> force{0, 0, 0};   ///< ground on foot [N]
  Vec3<double> cop{0, 0, 0};     ///< on the ground plane [m]
  Vec3<double> torque{0, 0, 0};  ///< free torque [N·m]
};
inline constexpr double kCopMinVerticalForce = 10.0;  ///< N
FootLoad foot_load(const Vec3<double>& force, const Vec3<double>& moment_about_origin,
                   double min_vertical_force = kCopMinVerticalForce);

/// Each foot's load (Feet order) from every sphere's contact force (sum_foot_loads, foot_load).
std::vector<FootLoad> foot_loads(const Feet& feet, const std::vector<ContactForce<double>>& contacts);

/// The same load seen in a mirror through the sagittal plane (z → −z): forces and positions
/// change the sign of z, moments that of x and y.
FootLoad mirrored_sagittally(const FootLoad& load);

/// A contact sphere under the right foot; the left foot has its mirror image (body …_r → …_l,
/// z → −z), as the seed paper's 3D model (docs/formulation.md §3.2).
struct FootSphere {
  std::string name;                ///< e.g. s1 (the spheres are s1_r, s1_l)
  std::string body;                ///< the right foot's body, e.g. calcn_r
  Vec3<double> location{0, 0, 0};  ///< centre in the body [m]
  double radius = 0.032;           ///< [m]
};

/// `model` with its contact spheres replaced by `right` (named <name>_r) and their mirror
/// images on the left foot's bodies (<name>_l), all with the force law `contact`. Throws
/// gaitopt::Error naming `problem` when a body is missing.
ModelFile with_mirrored_foot_spheres(ModelFile model, const std::vector<FootSphere>& right,
                                     const SmoothContactParameters& contact,
                                     const std::string& problem);

}  // namespace gaitopt
