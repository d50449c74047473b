#pragma once
// The OpenSim files of a musculoskeletal solution: the motion of every model coordinate and
// the ground reactions per foot as external loads, to open on the model in OpenSim.

#include <string>
#include <vector>

#include "core/problems/musculoskeletal/feet.hpp"
#include "core/problems/musculoskeletal/musculoskeletal_dynamics.hpp"

namespace gaitopt {

/// motion.mot: every coordinate of `dynamics`' model at each time (q[row][dof], physical
/// units; locked coordinates at their defaults), rotations in degrees (inDegrees=yes).
void write_coordinates_mot(const std::string& path, const MusculoskeletalDynamics& dynamics,
                           const std::vector<double>& time,
                           const std::vector<std::vector<double>>& q);

/// grf.mot: OpenSim external loads, per foot `ground_force_<side>_v{x,y,z}` (N, ground on
/// foot) and `ground_force_<side>_p{x,y,z}` (m, the centre of pressure), then per foot
/// `ground_torque_<side>_{x,y,z}` (N·m, the free torque); loads[row][foot] in `feet`' order.
void write_ground_reactions_mot(const std::string& path, const Feet& feet,
                                const std::vector<double>& time,
                                const std::vector<std::vector<FootLoad>>& loads);

}  // namespace gaitopt
