// Per-call cost of the 2D walking problem's interval kernel (docs/formulation.md §2: skeleton, contact,
// 18 muscles, collocation, path constraints) with every derivative backend: values, Jacobian,
// objective gradient (what one L-BFGS iteration needs) and the Lagrangian Hessian. Reports only.
// Run: build/release/bench/walking_bench [--benchmark_filter=...]

#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "core/io/model_file.hpp"
#include "core/io/surrogate_file.hpp"
#include "core/ocp/kernel_structure.hpp"
#include "core/ocp/radau_transcription.hpp"
#include "core/problems/predictive2d/predictive2d_guess.hpp"
#include "core/problems/predictive2d/predictive2d_problem.hpp"
#include "core/solve/derivative_backend.hpp"

#ifndef GAITOPT_SOURCE_DIR
#define GAITOPT_SOURCE_DIR "."
#endif

namespace gaitopt {
namespace {

namespace fs = std::filesystem;

struct Walking {
  ModelFile model = read_model_file(std::string(GAITOPT_SOURCE_DIR) + "/data/models/gait2d.yaml");
  Predictive2dProblem problem{
      model,
      read_surrogates_yaml(std::string(GAITOPT_SOURCE_DIR) + "/data/surrogates/gait2d.yaml", model.model),
      Predictive2dOptions{}};
  RadauIntervalKernel<Predictive2dProblem> kernel{problem};
  KernelStructure structure = analyze_structure(kernel);
};

Walking& walking() {
  static Walking w;
  return w;
}

enum class Block { kValues, kJacobian, kGradient, kHessian };

void run(benchmark::State& state, std::string backend_name, Block block) {
  Walking& w = walking();
  BackendOptions o;
  o.exact_hessian = block == Block::kHessian;
  o.codegen.cache_dir = (fs::temp_directory_path() / "gaitopt_bench_cache").string();
  auto backend = make_derivative_backend(*enum_from_name<DerivativeMethod>(backend_name), o);
  auto derivs = backend->prepare(w.kernel, w.structure);
  // Interval 10 of the 50-interval transcription of the quasi-random guess, jittered.
  const int N = 50;
  const Nlp nlp = transcribe_radau(w.problem, N, predictive2d_guess(w.problem, quasi_random_guess(w.problem, N)));
  const KernelInstance& inst = nlp.instances()[1 + 10];
  std::vector<double> in;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> jitter(-0.01, 0.01);
  for (int v : inst.inputs) in.push_back(nlp.x_start()[v] + jitter(rng));
  std::vector<double> out(w.kernel.n_out()), jac(w.structure.jacobian.nnz()),
      grad(w.structure.gradient_deps.size()), lambda(w.kernel.n_out(), 0.3), hess;
  if (derivs->hessian_structure()) hess.resize(derivs->hessian_structure()->nnz());
  double objective = 0;
  for (auto _ : state) {
    switch (block) {
      case Block::kValues: derivs->values(in.data(), inst.param.data(), out.data(), &objective); break;
      case Block::kJacobian: derivs->jacobian(in.data(), inst.param.data(), jac.data()); break;
      case Block::kGradient: derivs->gradient(in.data(), inst.param.data(), grad.data()); break;
      case Block::kHessian: derivs->hessian(in.data(), inst.param.data(), 1.0, lambda.data(), hess.data()); break;
    }
    benchmark::ClobberMemory();
  }
  state.counters["jacobian_nnz"] = static_cast<double>(jac.size());
}

}  // namespace
}  // namespace gaitopt

int main(int argc, char** argv) {
  using gaitopt::Block;
  for (const auto method : gaitopt::available_derivative_methods()) {
    const std::string b(gaitopt::enum_name(method));
    benchmark::RegisterBenchmark(("values/" + b).c_str(), gaitopt::run, b, Block::kValues)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("jacobian/" + b).c_str(), gaitopt::run, b, Block::kJacobian)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("gradient/" + b).c_str(), gaitopt::run, b, Block::kGradient)->Unit(benchmark::kMicrosecond);
    if (b != "fd") {
      benchmark::RegisterBenchmark(("hessian/" + b).c_str(), gaitopt::run, b, Block::kHessian)->Unit(benchmark::kMicrosecond);
    }
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
