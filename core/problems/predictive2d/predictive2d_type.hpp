#pragma once
// The 2D predictive walking problem (docs/formulation.md §2) as gaitopt registers it:
// `problem: predictive2d`.

#include "core/problems/registry.hpp"

namespace gaitopt {

ProblemType predictive2d_type();

}  // namespace gaitopt
