#include "core/dynamics/multibody_model.hpp"

namespace gaitopt {

std::vector<bool> MultibodyModel::floating_base_coordinates() const {
  std::vector<bool> base(coordinates.size(), false);
  for (const Joint& j : joints) {
    if (j.parent >= 0) continue;
    for (const TransformAxis& a : j.axes) {
      if (a.function.coordinate >= 0) base[a.function.coordinate] = true;
    }
  }
  return base;
}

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
