#pragma once
// The pendulum problem (docs/formulation.md §1) as gaitopt registers it: `problem: pendulum`.

#include "core/problems/registry.hpp"

namespace gaitopt {

ProblemType pendulum_type();

}  // namespace gaitopt
