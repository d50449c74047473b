#include "core/solve/derivative_backend.hpp"

#include "core/common/error.hpp"
#include "core/ad/compiler.hpp"
#include "core/solve/adolc_backend.hpp"
#include "core/solve/fd_backend.hpp"
#include "core/solve/graph_backends.hpp"

namespace gaitopt {

const std::vector<std::string>& derivative_backend_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n{"codegen", "vm", "fd"};
    if (adolc_available()) n.insert(n.begin() + 2, "adolc");
    return n;
  }();
  return names;
}

void KernelDerivatives::hessian(const double*, const double*, double, const double*, double*) {
  throw InternalError("this derivative backend has no Hessian");
}

std::unique_ptr<DerivativeBackend> make_derivative_backend(const std::string& name,
                                                           const BackendOptions& options) {
  if (name == "fd") return std::make_unique<FiniteDifferenceBackend>();
  if (name == "vm") return std::make_unique<VmBackend>(options);
  if (name == "adolc") return make_adolc_backend(options);
  if (name == "codegen") {
    if (!ad::compiler_available(options.compiler)) {
      auto vm = std::make_unique<VmBackend>(options);
      fmt::print(stderr,
                 "gaitopt: warning: C compiler '{}' not found; derivatives: codegen falls back "
                 "to vm (the interpreter, same results, slower). Install gcc or set "
                 "codegen.compiler.\n",
                 options.compiler);
      return vm;
    }
    return std::make_unique<CodegenBackend>(options);
  }
  throw Error(fmt::format("unknown derivative backend '{}' (valid: {})", name,
                          fmt::join(derivative_backend_names(), ", ")));
}

}  // namespace gaitopt
