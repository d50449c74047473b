#pragma once
// The 3D tracking problem with contact calibration (docs/formulation.md §3) as gaitopt registers it:
// `problem: tracking3d`.

#include "core/problems/registry.hpp"

namespace gaitopt {

ProblemType tracking3d_type();

}  // namespace gaitopt
