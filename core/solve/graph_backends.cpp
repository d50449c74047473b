#include "core/solve/graph_backends.hpp"

#include <algorithm>

#include "core/ad/codegen.hpp"
#include "core/common/cpu_timer.hpp"
#include "core/common/error.hpp"
#include "core/common/stop_request.hpp"
#include "core/solve/traced_kernel.hpp"

namespace gaitopt {
namespace {

enum Which { kValues, kJacobian, kGradient, kHessian, kWhichCount };

// Shared by both backends: packs [in | param | σ | λ] and unpacks [out | objective].
class GraphKernel : public KernelDerivatives {
 public:
  GraphKernel(const Kernel& kernel, TracedKernel traced)
      : kernel_(kernel), traced_(std::make_shared<const TracedKernel>(std::move(traced))),
        args_(kernel.n_in() + kernel.n_param() + 1 + kernel.n_out()),
        values_(kernel.n_out() + 1) {}

  void values(const double* in, const double* param, double* out, double* objective) override {
    call(kValues, pack(in, param), values_.data());
    std::copy_n(values_.data(), kernel_.n_out(), out);
    *objective = values_[kernel_.n_out()];
  }
  void jacobian(const double* in, const double* param, double* jac_nz) override {
    call(kJacobian, pack(in, param), jac_nz);
  }
  void gradient(const double* in, const double* param, double* grad) override {
    call(kGradient, pack(in, param), grad);
  }
  const Sparsity* hessian_structure() const override {
    return traced_->hessian ? &traced_->hessian_pattern : nullptr;
  }
  void hessian(const double* in, const double* param, double sigma, const double* lambda,
               double* hess_nz) override {
    GAITOPT_ASSERT(traced_->hessian != nullptr, "{}: Hessian not prepared", kernel_.name());
    double* a = pack(in, param);
    a[kernel_.n_in() + kernel_.n_param()] = sigma;
    std::copy_n(lambda, kernel_.n_out(), a + kernel_.n_in() + kernel_.n_param() + 1);
    call(kHessian, a, hess_nz);
  }

 protected:
  virtual void call(Which which, const double* args, double* out) = 0;
  const ad::Function* function(Which which) const {
    switch (which) {
      case kValues: return traced_->values.get();
      case kJacobian: return traced_->jacobian.get();
      case kGradient: return traced_->gradient.get();
      default: return traced_->hessian.get();
    }
  }

 private:
  double* pack(const double* in, const double* param) {
    std::copy_n(in, kernel_.n_in(), args_.data());
    std::copy_n(param, kernel_.n_param(), args_.data() + kernel_.n_in());
    return args_.data();
  }
  const Kernel& kernel_;
  std::shared_ptr<const TracedKernel> traced_;  // shared by clones (read-only)
  std::vector<double> args_, values_;
};

class VmKernel : public GraphKernel {
 public:
  using GraphKernel::GraphKernel;
  std::unique_ptr<KernelDerivatives> clone() const override {
    return std::make_unique<VmKernel>(*this);
  }

 protected:
  void call(Which which, const double* args, double* out) override {
    const ad::Function* f = function(which);
    work_.resize(std::max<std::size_t>(work_.size(), f->n_work()));
    f->eval(args, out, work_.data());
  }

 private:
  std::vector<double> work_;
};

class CompiledKernel : public GraphKernel {
 public:
  CompiledKernel(const Kernel& kernel, TracedKernel traced,
                 std::shared_ptr<ad::CompiledLibrary> library)
      : GraphKernel(kernel, std::move(traced)), library_(std::move(library)) {
    for (int w = 0; w < kWhichCount; ++w) {
      const ad::Function* f = function(static_cast<Which>(w));
      if (f == nullptr) continue;
      fn_[w] = reinterpret_cast<Fn>(library_->symbol(f->name()));
      auto work = reinterpret_cast<int (*)()>(library_->symbol(f->name() + "_work"));
      work_.resize(std::max<std::size_t>(work_.size(), static_cast<std::size_t>(work())));
    }
  }
  std::unique_ptr<KernelDerivatives> clone() const override {
    return std::make_unique<CompiledKernel>(*this);
  }

 protected:
  void call(Which which, const double* args, double* out) override {
    fn_[which](args, out, work_.data());
  }

 private:
  using Fn = void (*)(const double*, double*, double*);
  std::shared_ptr<ad::CompiledLibrary> library_;
  Fn fn_[kWhichCount] = {};
  std::vector<double> work_;
};

std::string describe(const Kernel& kernel, const TracedKernel& t) {
  std::string s = fmt::format("{}: traced in {:.3f} s; operations values {}, jacobian {}, "
                              "gradient {}",
                              kernel.name(), t.seconds, t.values->n_operations(),
                              t.jacobian->n_operations(), t.gradient->n_operations());
  if (t.hessian) s += fmt::format(", hessian {}", t.hessian->n_operations());
  return s;
}

}  // namespace

std::unique_ptr<KernelDerivatives> VmBackend::prepare(const Kernel& kernel,
                                                      const KernelStructure& structure) {
  throw_if_stop_requested("tracing " + kernel.name());
  TracedKernel t = trace_kernel(kernel, structure, options_.exact_hessian);
  notes_.push_back(describe(kernel, t));
  return std::make_unique<VmKernel>(kernel, std::move(t));
}

std::unique_ptr<KernelDerivatives> CodegenBackend::prepare(const Kernel& kernel,
                                                           const KernelStructure& structure) {
  throw_if_stop_requested("tracing " + kernel.name());
  TracedKernel t = trace_kernel(kernel, structure, options_.exact_hessian);
  throw_if_stop_requested("generating C for " + kernel.name());
  std::vector<const ad::Function*> functions{t.values.get(), t.jacobian.get(), t.gradient.get()};
  if (t.hessian) functions.push_back(t.hessian.get());
  std::uint64_t h = 1469598103934665603ull;
  for (const auto* f : functions) h = (h ^ f->hash()) * 1099511628211ull;
  const std::string hash = fmt::format("{:016x}", h);
  const double t0 = process_cpu_seconds();
  const ad::GeneratedC source = ad::generate_c(kernel.name(), hash, functions);
  const double generate_seconds = process_cpu_seconds() - t0;
  const ad::CompilerOptions& compiler = options_.codegen;
  if (options_.on_progress && compiler.compiler != ad::kLibtcc && source.lines() > 100000) {
    options_.on_progress(fmt::format(
        "preparing {}: {} lines of C in {} translation units ({} {}; compiled once, then "
        "loaded from the kernel cache)",
        kernel.name(), source.lines(), source.units.size(), compiler.compiler, compiler.flags));
  }
  std::shared_ptr<ad::CompiledLibrary> library;
  try {
    library = ad::compile_and_load(source, hash, compiler);
  } catch (const Interrupted&) {
    throw Interrupted(fmt::format("compiling {} ({} {})", kernel.name(), compiler.compiler,
                                  compiler.flags));
  }
  notes_.push_back(fmt::format(
      "{}; C generated in {:.3f} s ({} lines in {} translation units); {}", describe(kernel, t),
      generate_seconds, source.lines(), source.units.size(),
      library->from_cache() ? "loaded from the cache " + library->path()
                            : fmt::format("compiled ({}) in {:.2f} s into {}",
                                          compiler.compiler == ad::kLibtcc
                                              ? std::string("libtcc, in memory")
                                              : compiler.compiler + " " + compiler.flags,
                                          library->compile_seconds(), library->path())));
  return std::make_unique<CompiledKernel>(kernel, std::move(t), std::move(library));
}

}  // namespace gaitopt
