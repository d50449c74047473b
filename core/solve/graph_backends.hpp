#pragma once
// The backends that evaluate a traced kernel's graph: `vm` (the interpreter) and `codegen`
// (C generated from the same Functions, compiled and loaded, cached by graph hash).

#include "core/ad/compiler.hpp"
#include "core/solve/derivative_backend.hpp"

namespace gaitopt {

class VmBackend : public DerivativeBackend {
 public:
  explicit VmBackend(const BackendOptions& options) : options_(options) {}
  std::string name() const override { return "vm"; }
  bool provides_exact_hessian() const override { return true; }
  std::unique_ptr<KernelDerivatives> prepare(const Kernel& kernel,
                                             const KernelStructure& structure) override;

 private:
  BackendOptions options_;
};

class CodegenBackend : public DerivativeBackend {
 public:
  explicit CodegenBackend(const BackendOptions& options) : options_(options) {}
  std::string name() const override { return "codegen"; }
  bool provides_exact_hessian() const override { return true; }
  std::unique_ptr<KernelDerivatives> prepare(const Kernel& kernel,
                                             const KernelStructure& structure) override;

 private:
  BackendOptions options_;
};

}  // namespace gaitopt
