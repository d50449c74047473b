#include "core/problems/registry.hpp"

#include "core/problems/pendulum/pendulum_type.hpp"
#include "core/problems/predictive2d/predictive2d_type.hpp"
#include "core/problems/tracking3d/tracking3d_type.hpp"

namespace gaitopt {

// One line per problem. An explicit list rather than static self-registration: objects of a
// static library that nothing references are dropped by the linker, and with them their
// registrars; a list also fixes the order users see.
const std::vector<ProblemType>& problem_types() {
  static const std::vector<ProblemType> types{pendulum_type(), predictive2d_type(),
                                               tracking3d_type()};
  return types;
}

Spec load_spec(const std::string& file, const std::vector<std::string>& overrides) {
  std::vector<ProblemSpecMaker> makers;
  for (const ProblemType& t : problem_types()) makers.push_back({t.name, t.make_spec});
  return load_spec(file, overrides, makers);
}

std::unique_ptr<ProblemSession> make_session(const Spec& spec) {
  for (const ProblemType& t : problem_types()) {
    if (t.name == spec.problem) return t.make_session(spec);
  }
  throw InternalError("no problem registered as '" + spec.problem + "'");
}

}  // namespace gaitopt
