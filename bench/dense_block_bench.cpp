// The dense kernels a structure-exploiting KKT solver of the collocation NLP would run
// (docs/design.md, "A KKT solve that knows the structure"): the symmetric indefinite LDLᵀ
// (LAPACK dsytrf, Bunch–Kaufman) of a block the size of a mesh point's separator (250 states,
// 500 with their continuity multipliers) or of an interval (about 1 000), and the dgemm of a
// Schur-complement update, with the BLAS the process loaded (reference BLAS with gaitopt's
// dgemm by default; LD_LIBRARY_PATH=/usr/lib/x86_64-linux-gnu/openblas-serial for OpenBLAS).
// Reports GFlop/s (n³/3 for the factorization, 2n³ for dgemm) next to MUMPS's rate on the
// 3D tracking KKT matrix, which the solve's metrics.json gives.

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

extern "C" {
void dsytrf_(const char* uplo, const int* n, double* a, const int* lda, int* ipiv, double* work,
             const int* lwork, int* info, std::size_t uplo_len);
void dgemm_(const char* ta, const char* tb, const int* m, const int* n, const int* k,
            const double* alpha, const double* a, const int* lda, const double* b, const int* ldb,
            const double* beta, double* c, const int* ldc, std::size_t, std::size_t);
}

namespace {

// A symmetric indefinite matrix like a KKT block: a random symmetric part with a diagonal of
// both signs.
std::vector<double> symmetric_indefinite(int n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> a(static_cast<std::size_t>(n) * n);
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) a[i + static_cast<std::size_t>(j) * n] = a[j + static_cast<std::size_t>(i) * n] = u(rng);
    a[j + static_cast<std::size_t>(j) * n] += (j % 2 ? -1 : 1) * n * 0.1;
  }
  return a;
}

void BM_DenseLdlt(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::vector<double> a0 = symmetric_indefinite(n);
  std::vector<int> ipiv(n);
  int lwork = -1, info = 0;
  double query = 0;
  std::vector<double> a = a0;
  dsytrf_("L", &n, a.data(), &n, ipiv.data(), &query, &lwork, &info, 1);
  lwork = static_cast<int>(query);
  std::vector<double> work(lwork);
  for (auto _ : state) {
    state.PauseTiming();
    a = a0;
    state.ResumeTiming();
    dsytrf_("L", &n, a.data(), &n, ipiv.data(), work.data(), &lwork, &info, 1);
    benchmark::DoNotOptimize(a.data());
  }
  state.counters["GFlop/s"] = benchmark::Counter(static_cast<double>(n) * n * n / 3 * state.iterations(),
                                                 benchmark::Counter::kIsRate, benchmark::Counter::kIs1000);
}

void BM_Dgemm(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<double> a = symmetric_indefinite(n), b = symmetric_indefinite(n), c(a.size());
  const double one = 1, minus_one = -1;
  for (auto _ : state) {
    dgemm_("N", "N", &n, &n, &n, &minus_one, a.data(), &n, b.data(), &n, &one, c.data(), &n, 1, 1);
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["GFlop/s"] = benchmark::Counter(2.0 * n * n * n * state.iterations(),
                                                 benchmark::Counter::kIsRate, benchmark::Counter::kIs1000);
}

}  // namespace

BENCHMARK(BM_DenseLdlt)->Arg(250)->Arg(500)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Dgemm)->Arg(250)->Arg(500)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
