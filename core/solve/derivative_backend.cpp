#include "core/solve/derivative_backend.hpp"

#include "core/common/error.hpp"
#include "core/solve/fd_backend.hpp"

namespace gaitopt {

const std::vector<std::string>& derivative_backend_names() {
  static const std::vector<std::string> names{"fd"};
  return names;
}

std::unique_ptr<DerivativeBackend> make_derivative_backend(const std::string& name) {
  if (name == "fd") return std::make_unique<FiniteDifferenceBackend>();
  throw Error(fmt::format("unknown derivative backend '{}' (valid: {})", name,
                          fmt::join(derivative_backend_names(), ", ")));
}

}  // namespace gaitopt
