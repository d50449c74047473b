// Cost of the pendulum interval kernel and of its FD derivatives, per call.
// Reports only; run build/release/bench/kernel_bench.

#include <benchmark/benchmark.h>

#include <random>

#include "core/ocp/kernel_structure.hpp"
#include "core/ocp/radau_transcription.hpp"
#include "core/problems/pendulum/pendulum_problem.hpp"
#include "core/solve/fd_backend.hpp"

namespace gaitopt {
namespace {

PendulumOptions options(int n) {
  PendulumOptions o;
  o.dofs = n;
  o.links = paper_pendulum_links(n);
  o.perturbation_time = {0.0, 1.0};
  o.perturbation_value = {0.1, 0.1};
  return o;
}

struct Fixture {
  explicit Fixture(int n)
      : problem(options(n)), kernel(problem), structure(analyze_structure(kernel)) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> d(-0.5, 0.5);
    in.resize(kernel.n_in());
    for (double& v : in) v = d(rng);
    out.resize(kernel.n_out());
    jac.resize(structure.jacobian.nnz());
    grad.resize(structure.gradient_deps.size());
  }
  PendulumProblem problem;
  RadauIntervalKernel<PendulumProblem> kernel;
  KernelStructure structure;
  std::vector<double> in, out, jac, grad;
  const double param[2] = {0.04, 0.1};
};

void BM_IntervalKernel(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)));
  double objective = 0;
  for (auto _ : state) {
    f.kernel.eval(f.in.data(), f.param, f.out.data(), &objective);
    benchmark::DoNotOptimize(f.out.data());
  }
}
BENCHMARK(BM_IntervalKernel)->Arg(2)->Arg(5)->Arg(10);

void BM_FdJacobian(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)));
  FiniteDifferenceBackend backend;
  auto fd = backend.prepare(f.kernel, f.structure);
  for (auto _ : state) {
    fd->jacobian(f.in.data(), f.param, f.jac.data());
    benchmark::DoNotOptimize(f.jac.data());
  }
}
BENCHMARK(BM_FdJacobian)->Arg(2)->Arg(5)->Arg(10);

void BM_FdGradient(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)));
  FiniteDifferenceBackend backend;
  auto fd = backend.prepare(f.kernel, f.structure);
  for (auto _ : state) {
    fd->gradient(f.in.data(), f.param, f.grad.data());
    benchmark::DoNotOptimize(f.grad.data());
  }
}
BENCHMARK(BM_FdGradient)->Arg(2)->Arg(5)->Arg(10);

}  // namespace
}  // namespace gaitopt

BENCHMARK_MAIN();
