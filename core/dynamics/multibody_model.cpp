#include "core/dynamics/multibody_model.hpp"

namespace gaitopt {

std::vector<int> MultibodyModel::dofs() const {
  std::vector<int> d;
  for (int i = 0; i < static_cast<int>(coordinates.size()); ++i) {
    if (!coordinates[i].locked) d.push_back(i);
  }
  return d;
}

int MultibodyModel::body_index(const std::string& n) const {
  for (int i = 0; i < static_cast<int>(bodies.size()); ++i) {
    if (bodies[i].name == n) return i;
  }
  return -1;
}

double MultibodyModel::total_mass() const {
  double mass = 0;
  for (const Body& b : bodies) mass += b.mass;
  return mass;
}

}  // namespace gaitopt
