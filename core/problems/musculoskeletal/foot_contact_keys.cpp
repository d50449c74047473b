#include "core/problems/musculoskeletal/foot_contact_keys.hpp"

namespace gaitopt {

std::vector<FootSphere> read_right_foot_spheres(MapReader& contact, const ModelFile& model) {
  std::vector<FootSphere> out;
  for (MapReader s : contact.list_of_maps("spheres")) {
    FootSphere f;
    if (!s.has("name")) s.fail("name", "required key missing: a name such as s1");
    f.name = s.string("name", "");
    for (const FootSphere& other : out) {
      if (other.name == f.name) s.fail("name", fmt::format("a second sphere named '{}'", f.name));
    }
    if (!s.has("body")) s.fail("body", "required key missing: the right foot's body, e.g. calcn_r");
    f.body = s.string("body", "");
    if (!f.body.ends_with("_r")) {
      s.fail("body", fmt::format("'{}': spheres are given on the right foot (a body ending in _r); "
                                 "the left foot gets their mirror images", f.body));
    }
    for (const std::string& body : {f.body, f.body.substr(0, f.body.size() - 2) + "_l"}) {
      if (model.model.body_index(body) < 0) {
        std::vector<std::string> names;
        for (const Body& b : model.model.bodies) names.push_back(b.name);
        s.fail("body", fmt::format("the model has no body '{}'; bodies: {}", body, fmt::join(names, ", ")));
      }
    }
    const std::vector<double> at = s.numbers("location", 3);
    f.location = {at[0], at[1], at[2]};
    f.radius = s.number("radius", 0.032, 1e-4, 1.0);
    s.finish();
    out.push_back(f);
  }
  return out;
}

void read_contact_law(MapReader& contact, SmoothContactParameters& o) {
  o.stiffness = contact.number("stiffness", o.stiffness, 1, 1e12);
  o.dissipation = contact.number("dissipation", o.dissipation, 1e-6, 1e3);
  o.static_friction = contact.number("static_friction", o.static_friction, 0, 10);
  o.dynamic_friction = contact.number("dynamic_friction", o.dynamic_friction, 0, 10);
  o.viscous_friction = contact.number("viscous_friction", o.viscous_friction, 0, 1e3);
  o.transition_velocity = contact.number("transition_velocity", o.transition_velocity, 1e-6, 100);
}

void emit_contact_law(YAML::Emitter& e, const SmoothContactParameters& o) {
  e << YAML::Key << "stiffness" << YAML::Value << o.stiffness;
  e << YAML::Key << "dissipation" << YAML::Value << o.dissipation;
  e << YAML::Key << "static_friction" << YAML::Value << o.static_friction;
  e << YAML::Key << "dynamic_friction" << YAML::Value << o.dynamic_friction;
  e << YAML::Key << "viscous_friction" << YAML::Value << o.viscous_friction;
  e << YAML::Key << "transition_velocity" << YAML::Value << o.transition_velocity;
}

void emit_right_foot_spheres(YAML::Emitter& e, const std::vector<FootSphere>& spheres) {
  e << YAML::Key << "spheres" << YAML::Value << YAML::BeginSeq;
  for (const FootSphere& f : spheres) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << f.name << YAML::Key
      << "body" << YAML::Value << f.body << YAML::Key << "location" << YAML::Value << YAML::Flow
      << YAML::BeginSeq << f.location.x << f.location.y << f.location.z << YAML::EndSeq
      << YAML::Key << "radius" << YAML::Value << f.radius << YAML::EndMap;
  }
  e << YAML::EndSeq;
}

}  // namespace gaitopt
