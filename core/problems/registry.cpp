#include "core/problems/registry.hpp"

#include "core/problems/pendulum/pendulum_type.hpp"
#include "core/problems/predictive2d/predictive2d_type.hpp"
#include "core/problems/predictive3d/predictive3d_type.hpp"
#include "core/problems/tracking3d/tracking3d_type.hpp"

namespace gaitopt {

// One line per problem. An explicit list rather than static self-registration: objects of a
// static library that nothing references are dropped by the linker, and with them their
// registrars; a list also fixes the order users see.
const std::vector<ProblemType>& problem_types() {
  static const std::vector<ProblemType> types{pendulum_type(), predictive2d_type(),
                                               tracking3d_type(), predictive3d_type()};
  return types;
}

}  // namespace gaitopt
