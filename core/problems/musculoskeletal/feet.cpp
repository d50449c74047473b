#include "core/problems/musculoskeletal/feet.hpp"

#include "core/common/error.hpp"

namespace gaitopt {

std::string body_side(const std::string& body) {
  if (body.size() > 2 && body.ends_with("_r")) return "r";
  if (body.size() > 2 && body.ends_with("_l")) return "l";
  return "";
}

Feet feet_of(const ModelFile& model) {
  Feet feet;
  std::vector<std::string> seen;
  for (const ContactSphere& c : model.contacts) seen.push_back(body_side(model.model.bodies[c.body].name));
  for (const char* side : {"r", "l"}) {
    for (const std::string& s : seen) {
      if (s == side) {
        feet.sides.emplace_back(side);
        break;
      }
    }
  }
  for (const std::string& s : seen) {
    int f = -1;
    for (int i = 0; i < feet.size(); ++i) {
      if (feet.sides[i] == s) f = i;
    }
    feet.foot_of_sphere.push_back(f);
  }
  return feet;
}

int Feet::twin(int f) const {
  const std::string other = sides[f] == "r" ? "l" : "r";
  for (int i = 0; i < size(); ++i) {
    if (sides[i] == other) return i;
  }
  return f;
}

FootLoad foot_load(const Vec3<double>& F, const Vec3<double>& M, double min_vertical_force) {
  FootLoad l;
  l.force = F;
  l.torque = M;
  if (F.y > min_vertical_force) {
    // M = p × F + (0, T_y, 0) with p on the ground plane (p_y = 0).
    l.cop.x = M.z / F.y;
    l.cop.z = -M.x / F.y;
    l.torque = {0.0, M.y - (l.cop.z * F.x - l.cop.x * F.z), 0.0};
  }
  return l;
}

FootLoad mirrored_sagittally(const FootLoad& l) {
  return {{l.force.x, l.force.y, -l.force.z},
          {l.cop.x, l.cop.y, -l.cop.z},
          {-l.torque.x, -l.torque.y, l.torque.z}};
}

ModelFile with_mirrored_foot_spheres(ModelFile m, const std::vector<FootSphere>& right,
                                     const SmoothContactParameters& contact,
                                     const std::string& problem) {
  m.contacts.clear();
  for (int side = 0; side < 2; ++side) {
    for (const FootSphere& f : right) {
      const std::string body =
          side == 0 ? f.body
                    : (body_side(f.body) == "r" ? f.body.substr(0, f.body.size() - 2) + "_l" : "");
      const int index = m.model.body_index(body);
      if (index < 0) {
        throw Error(fmt::format("{}: contact sphere '{}' is on body '{}', which the model does "
                                "not have{}",
                                problem, f.name, side == 0 ? f.body : body,
                                side == 0 ? "" : " (the left foot mirrors the right: …_r → …_l)"));
      }
      ContactSphere c;
      c.name = f.name + (side == 0 ? "_r" : "_l");
      c.body = index;
      c.center = {f.location.x, f.location.y, side == 0 ? f.location.z : -f.location.z};
      c.radius = f.radius;
      c.parameters = contact;
      m.contacts.push_back(c);
    }
  }
  return m;
}

std::vector<FootLoad> foot_loads(const Feet& feet, const std::vector<ContactForce<double>>& contacts) {
  std::vector<double> force(3 * feet.size()), moment(3 * feet.size());
  sum_foot_loads(feet, contacts, force.data(), moment.data());
  std::vector<FootLoad> loads;
  for (int f = 0; f < feet.size(); ++f) {
    loads.push_back(foot_load({force[3 * f], force[3 * f + 1], force[3 * f + 2]},
                              {moment[3 * f], moment[3 * f + 1], moment[3 * f + 2]}));
  }
  return loads;
}

}  // namespace gaitopt
