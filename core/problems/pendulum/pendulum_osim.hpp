#pragma once
// The pendulum as an OpenSim 4 model, so a solved motion (coordinates.mot) opens in OpenSim.

#include <string>

#include "core/problems/pendulum/pendulum_problem.hpp"

namespace gaitopt {

/// OpenSim 4 model XML: bodies link1..linkn on PinJoints joint1..jointn with coordinates
/// q1..qn (the names used in the reports), mass properties as the problem's, and a cylinder
/// along each link for display.
std::string pendulum_osim_xml(const std::string& model_name, const PendulumOptions& options);

}  // namespace gaitopt
