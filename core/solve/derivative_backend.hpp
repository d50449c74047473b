#pragma once
// The interface every derivative backend implements (fd now; codegen, vm and adolc plug in
// here). A backend prepares one KernelDerivatives per kernel; the NlpEvaluator evaluates it
// once per instance and scatters the blocks into IPOPT's vectors.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/ocp/kernel.hpp"
#include "core/common/sparsity.hpp"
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

struct BackendOptions {
  bool exact_hessian = false;    ///< prepare second derivatives (hessian: exact)
  std::string compiler = "cc";   ///< codegen: C compiler
  std::string flags = "-O1";     ///< codegen: its flags
  std::string cache_dir;         ///< codegen: "" = the default cache folder
  /// Told what a long preparation step is doing (e.g. compiling a kernel); may be empty.
  std::function<void(const std::string&)> on_progress;
};

/// Backends this build knows, in the order shown to users.
const std::vector<std::string>& derivative_backend_names();

/// The backend called `name` (one of derivative_backend_names()).
std::unique_ptr<DerivativeBackend> make_derivative_backend(const std::string& name,
                                                           const BackendOptions& options = {});

}  // namespace gaitopt
