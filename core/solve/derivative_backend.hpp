#pragma once
// The interface every derivative backend implements (codegen, vm, adolc, fd). A backend
// prepares one KernelDerivatives per kernel; the NlpEvaluator evaluates it once per instance
// and scatters the blocks into IPOPT's vectors.

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/ad/compiler.hpp"
#include "core/common/options.hpp"
#include "core/common/sparsity.hpp"
#include "core/ocp/kernel.hpp"
#include "core/ocp/kernel_structure.hpp"

namespace gaitopt {

/// Values and derivatives of one kernel. Implementations may keep work memory, so one object
/// is used by one thread at a time.
class KernelDerivatives {
 public:
  virtual ~KernelDerivatives() = default;

  /// out (dim n_out) and objective (scalar) at in (dim n_in), param (dim n_param).
  virtual void values(const double* in, const double* param, double* out,
                      double* objective) = 0;
  /// Nonzeros of d out / d in, in the order of KernelStructure::jacobian.
  virtual void jacobian(const double* in, const double* param, double* jac_nz) = 0;
  /// d objective / d in at the inputs KernelStructure::gradient_deps (same order).
  virtual void gradient(const double* in, const double* param, double* grad) = 0;

  /// Lower triangle (row ≥ col) of the pattern of ∇²_in (σ·objective + λᵀ·out), or nullptr
  /// when this backend has no second derivatives.
  virtual const Sparsity* hessian_structure() const { return nullptr; }
  /// Its nonzeros at (in, param) for weights σ and λ (dim n_out).
  virtual void hessian(const double* in, const double* param, double sigma,
                       const double* lambda, double* hess_nz);

  /// An independent copy (own work memory, shared read-only code) for another thread, or
  /// nullptr when evaluations cannot run concurrently (ADOL-C's tapes are global state).
  virtual std::unique_ptr<KernelDerivatives> clone() const { return nullptr; }
};

class DerivativeBackend {
 public:
  virtual ~DerivativeBackend() = default;
  virtual std::string name() const = 0;
  /// True when the backend provides the Hessian of the Lagrangian (hessian: exact).
  virtual bool provides_exact_hessian() const = 0;
  virtual std::unique_ptr<KernelDerivatives> prepare(const Kernel& kernel,
                                                     const KernelStructure& structure) = 0;
  /// What preparing the kernels did (op counts, compile or cache), for the report.
  const std::vector<std::string>& notes() const { return notes_; }

 protected:
  std::vector<std::string> notes_;
};

/// How derivatives are computed (the spec's `derivatives:`), the seed paper's comparison.
enum class DerivativeMethod { kCodegen, kVm, kAdolc, kFd };
template <>
struct EnumTable<DerivativeMethod> {
  static constexpr std::array<EnumValue<DerivativeMethod>, 4> values{{
      {DerivativeMethod::kCodegen, "codegen",
       "trace, generate C for values and derivatives, compile and load it (cached)"},
      {DerivativeMethod::kVm, "vm", "the same expression graph run by gaitopt's interpreter"},
      {DerivativeMethod::kAdolc, "adolc", "the same kernels taped with ADOL-C"},
      {DerivativeMethod::kFd, "fd", "forward finite differences (no second derivatives)"},
  }};
};

/// Why `method` cannot be used in this build ("" when it can): adolc without ADOL-C.
std::string derivative_method_unavailable(DerivativeMethod method);

/// The methods this build can use, in the order shown to users.
std::vector<DerivativeMethod> available_derivative_methods();

struct BackendOptions {
  bool exact_hessian = false;  ///< prepare second derivatives (hessian: exact)
  ad::CompilerOptions codegen;  ///< the C compiler, its flags and the kernel cache
  /// Told what a long preparation step is doing (e.g. compiling a kernel); may be empty.
  std::function<void(const std::string&)> on_progress;
};

/// The backend of `method`; throws gaitopt::Error when it is unavailable in this build.
std::unique_ptr<DerivativeBackend> make_derivative_backend(DerivativeMethod method,
                                                           const BackendOptions& options = {});

}  // namespace gaitopt
