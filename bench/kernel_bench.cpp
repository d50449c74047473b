// Per-call cost of the pendulum interval kernel's values, Jacobian, gradient and Lagrangian
// Hessian with every derivative backend, and the cold compile time of the codegen kernels.
// Reports only. Run: build/release/bench/kernel_bench [--benchmark_filter=...]

#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "core/ad/compiler.hpp"
#include "core/common/cpu_timer.hpp"
#include "core/ocp/kernel_structure.hpp"
#include "core/ocp/radau_transcription.hpp"
#include "core/problems/pendulum/pendulum_problem.hpp"
#include "core/solve/derivative_backend.hpp"

namespace gaitopt {
namespace {

namespace fs = std::filesystem;

PendulumOptions options(int n) {
  PendulumOptions o;
  o.dofs = n;
  o.links = paper_pendulum_links(n);
  o.perturbation_time = {0.0, 1.0};
  o.perturbation_value = {0.1, 0.1};
  return o;
}

std::string bench_cache() { return (fs::temp_directory_path() / "gaitopt_bench_cache").string(); }

struct Fixture {
  Fixture(int n, const std::string& backend_name)
      : problem(options(n)), kernel(problem), structure(analyze_structure(kernel)) {
    BackendOptions o;
    o.exact_hessian = backend_name != "fd";
    o.codegen.cache_dir = bench_cache();
    const bool tcc = backend_name == "codegen-libtcc";
    if (tcc) o.codegen.compiler = ad::kLibtcc;
    backend = make_derivative_backend(
        tcc ? DerivativeMethod::kCodegen : *enum_from_name<DerivativeMethod>(backend_name), o);
    derivs = backend->prepare(kernel, structure);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> d(-0.5, 0.5);
    in.resize(kernel.n_in());
    for (double& v : in) v = d(rng);
    lambda.resize(kernel.n_out());
    for (double& v : lambda) v = d(rng);
    out.resize(kernel.n_out());
    jac.resize(structure.jacobian.nnz());
    grad.resize(structure.gradient_deps.size());
    if (derivs->hessian_structure()) hess.resize(derivs->hessian_structure()->nnz());
  }
  PendulumProblem problem;
  RadauIntervalKernel<PendulumProblem> kernel;
  KernelStructure structure;
  std::unique_ptr<DerivativeBackend> backend;
  std::unique_ptr<KernelDerivatives> derivs;
  std::vector<double> in, lambda, out, jac, grad, hess;
  const double param[2] = {0.04, 0.1};
};

enum class Block { kValues, kJacobian, kGradient, kHessian };

void run(benchmark::State& state, int n, std::string backend, Block block) {
  Fixture f(n, backend);
  double objective = 0;
  for (auto _ : state) {
    switch (block) {
      case Block::kValues: f.derivs->values(f.in.data(), f.param, f.out.data(), &objective); break;
      case Block::kJacobian: f.derivs->jacobian(f.in.data(), f.param, f.jac.data()); break;
      case Block::kGradient: f.derivs->gradient(f.in.data(), f.param, f.grad.data()); break;
      case Block::kHessian:
        f.derivs->hessian(f.in.data(), f.param, 1.0, f.lambda.data(), f.hess.data());
        break;
    }
    benchmark::ClobberMemory();
  }
}

// Trace, generate and compile one interval kernel with an empty cache; then load it warm.
void compile(benchmark::State& state, int n, bool warm, bool tcc) {
  const PendulumProblem problem(options(n));
  const RadauIntervalKernel<PendulumProblem> kernel(problem);
  const KernelStructure structure = analyze_structure(kernel);
  BackendOptions o;
  o.exact_hessian = true;
  o.codegen.cache_dir = (fs::temp_directory_path() / "gaitopt_bench_compile").string();
  if (tcc) o.codegen.compiler = ad::kLibtcc;
  for (auto _ : state) {
    if (!warm) fs::remove_all(o.codegen.cache_dir);
    const double t0 = wall_seconds();
    auto backend = make_derivative_backend(DerivativeMethod::kCodegen, o);
    auto d = backend->prepare(kernel, structure);
    state.SetIterationTime(wall_seconds() - t0);
  }
}

}  // namespace
}  // namespace gaitopt

int main(int argc, char** argv) {
  using gaitopt::Block;
  std::vector<std::string> backends;
  for (const auto method : gaitopt::available_derivative_methods()) {
    backends.emplace_back(gaitopt::enum_name(method));
  }
  if (gaitopt::ad::libtcc_available()) backends.push_back("codegen-libtcc");
  for (int n : {2, 5, 10}) {
    for (const auto& b : backends) {
      const std::string suffix = "/" + b + "/" + std::to_string(n);
      benchmark::RegisterBenchmark(("values" + suffix).c_str(), gaitopt::run, n, b, Block::kValues);
      benchmark::RegisterBenchmark(("jacobian" + suffix).c_str(), gaitopt::run, n, b, Block::kJacobian);
      benchmark::RegisterBenchmark(("gradient" + suffix).c_str(), gaitopt::run, n, b, Block::kGradient);
      if (b != "fd") {
        benchmark::RegisterBenchmark(("hessian" + suffix).c_str(), gaitopt::run, n, b, Block::kHessian);
      }
    }
    benchmark::RegisterBenchmark(("compile_cold/codegen/" + std::to_string(n)).c_str(),
                                 gaitopt::compile, n, false, false)
        ->UseManualTime()->Iterations(2)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("compile_warm/codegen/" + std::to_string(n)).c_str(),
                                 gaitopt::compile, n, true, false)
        ->UseManualTime()->Iterations(3)->Unit(benchmark::kMillisecond);
    if (gaitopt::ad::libtcc_available()) {
      benchmark::RegisterBenchmark(("compile/codegen-libtcc/" + std::to_string(n)).c_str(),
                                   gaitopt::compile, n, false, true)
          ->UseManualTime()->Iterations(3)->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
