#pragma once
// The 3D predictive walking problem (docs/formulation.md §6) as gaitopt registers it:
// `problem: predictive3d`.

#include "core/problems/registry.hpp"

namespace gaitopt {

ProblemType predictive3d_type();

}  // namespace gaitopt
