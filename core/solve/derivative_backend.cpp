#include "core/solve/derivative_backend.hpp"

#include "core/common/error.hpp"
#include "core/ad/compiler.hpp"
#include "core/solve/adolc_backend.hpp"
#include "core/solve/fd_backend.hpp"
#include "core/solve/graph_backends.hpp"

namespace gaitopt {

std::string derivative_method_unavailable(DerivativeMethod method) {
  if (method == DerivativeMethod::kAdolc && !adolc_available()) {
    return "adolc is unavailable: gaitopt was built without ADOL-C (install libadolc-dev and "
           "rebuild)";
  }
  return "";
}

std::vector<DerivativeMethod> available_derivative_methods() {
  std::vector<DerivativeMethod> methods;
  for (const auto& v : EnumTable<DerivativeMethod>::values) {
    if (derivative_method_unavailable(v.value).empty()) methods.push_back(v.value);
  }
  return methods;
}

void KernelDerivatives::hessian(const double*, const double*, double, const double*, double*) {
  throw InternalError("this derivative backend has no Hessian");
}

std::unique_ptr<DerivativeBackend> make_derivative_backend(DerivativeMethod method,
                                                           const BackendOptions& options) {
  switch (method) {
    case DerivativeMethod::kFd:
      return std::make_unique<FiniteDifferenceBackend>();
    case DerivativeMethod::kVm:
      return std::make_unique<VmBackend>(options);
    case DerivativeMethod::kAdolc:
      return make_adolc_backend(options);
    case DerivativeMethod::kCodegen:
      if (!ad::compiler_available(options.codegen.compiler)) {
        fmt::print(stderr,
                   "gaitopt: warning: C compiler '{}' not found; derivatives: codegen falls "
                   "back to vm (the interpreter, same results, slower). Install gcc or set "
                   "codegen.compiler.\n",
                   options.codegen.compiler);
        return std::make_unique<VmBackend>(options);
      }
      return std::make_unique<CodegenBackend>(options);
  }
  throw InternalError("internal error: unknown derivative method");
}

}  // namespace gaitopt
