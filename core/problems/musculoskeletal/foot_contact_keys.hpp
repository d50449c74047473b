#pragma once
// Spec keys for the feet of a walking model that the model file lacks: a list of the right
// foot's contact spheres (the left foot gets their mirror images) and the force-law constants
// — read alike by every musculoskeletal problem (docs/spec.md, `model.contact`).

#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/dynamics/smooth_contact.hpp"
#include "core/io/model_file.hpp"
#include "core/io/yaml_reader.hpp"
#include "core/problems/musculoskeletal/feet.hpp"

namespace gaitopt {

/// `spheres:` of `contact` as a list of {name, body, location, radius} on the right foot's
/// bodies of `model` (each with its _l twin), located errors for a missing key, a duplicate
/// name, a body that is not a right foot's or that the model lacks.
std::vector<FootSphere> read_right_foot_spheres(MapReader& contact, const ModelFile& model);

/// The force-law constants of `contact` (stiffness, dissipation, static_friction,
/// dynamic_friction, viscous_friction, transition_velocity), `law`'s values as defaults.
void read_contact_law(MapReader& contact, SmoothContactParameters& law);

/// The law's keys and the spheres' list, as read (inside an open `contact:` map).
void emit_contact_law(YAML::Emitter& e, const SmoothContactParameters& law);
void emit_right_foot_spheres(YAML::Emitter& e, const std::vector<FootSphere>& spheres);

}  // namespace gaitopt
