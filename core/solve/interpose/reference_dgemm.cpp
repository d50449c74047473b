// gaitopt's dgemm_: the reference BLAS's C := alpha·A·B + beta·C, bit for bit, faster.
//
// MUMPS spends most of its factorization time in dgemm('N', 'N') (Schur-complement updates of
// the KKT fronts: 7 600 calls per factorization on the walk). The reference BLAS computes each
// C(i, j) as beta·C(i, j) (or 0, or unchanged for beta = 1) followed by
// C(i, j) + (alpha·B(l, j))·A(i, l) for l = 1..K in order, reading and writing the column of C
// once per l. Here blocks of up to 8 × 4 entries of C stay in AVX registers while l runs, and
// every element sees exactly the same floating-point operations in the same order (a multiply,
// then an add: no fused multiply-add, so no different rounding), so the results are identical
// to the last bit and a spec solved with the reference BLAS takes the same iterates as
// before, only sooner. dgemm('T', 'N') (7 000 small calls per factorization) is summed in several chains
// at once, each in the reference order. Everything else (B transposed, alpha = 0, K = 0, bad
// arguments, a CPU without AVX2, and any BLAS other than the reference one) goes to the
// library's dgemm_.
// GAITOPT_REFERENCE_DGEMM=library turns the fast path off (for comparisons).

#include <immintrin.h>

#include <cstdlib>
#include <cstring>
#include <utility>

#include "core/solve/blas_choice.hpp"
#include "core/solve/interpose/next_definition.hpp"

namespace {

using DgemmFunction = void (*)(const char*, const char*, const int*, const int*, const int*,
                               const double*, const double*, const int*, const double*,
                               const int*, const double*, double*, const int*, std::size_t,
                               std::size_t);

DgemmFunction library_dgemm() {
  static const auto f = gaitopt::next_definition<DgemmFunction>("dgemm_");
  return f;
}

// The fast path only replaces the reference BLAS: OpenBLAS and others round differently and
// are faster themselves.
bool fast_path_enabled() {
  static const bool enabled = [] {
    const char* env = std::getenv("GAITOPT_REFERENCE_DGEMM");
    if (env != nullptr && std::strcmp(env, "library") == 0) return false;
    __builtin_cpu_init();
    if (!__builtin_cpu_supports("avx2")) return false;
    return gaitopt::loaded_blas().family == "reference";
  }();
  return enabled;
}

bool is(const char* c, char upper) { return *c == upper || *c == upper + ('a' - 'A'); }

// C(:, j) for the columns of one block, before the updates: as the reference BLAS leaves it.
void scale_columns(int m, int j0, int j1, double beta, double* c, int ldc) {
  if (beta == 1.0) return;
  for (int j = j0; j < j1; ++j) {
    double* cj = c + static_cast<std::ptrdiff_t>(j) * ldc;
    if (beta == 0.0) {
      for (int i = 0; i < m; ++i) cj[i] = 0.0;
    } else {
      for (int i = 0; i < m; ++i) cj[i] = beta * cj[i];
    }
  }
}

// C(i0:i0+4·NV, j0:j0+NJ) += Σ_l (alpha·B(l, j))·A(i, l), l ascending: NV vectors of 4 rows
// by NJ columns held in registers while l runs.
template <int NV, int NJ>
__attribute__((target("avx2"))) void block(int k, double alpha, const double* a, int lda,
                                           const double* b, int ldb, double* c, int ldc) {
  __m256d acc[NJ][NV];
  for (int j = 0; j < NJ; ++j) {
    for (int v = 0; v < NV; ++v) {
      acc[j][v] = _mm256_loadu_pd(c + static_cast<std::ptrdiff_t>(j) * ldc + 4 * v);
    }
  }
  for (int l = 0; l < k; ++l) {
    const double* al = a + static_cast<std::ptrdiff_t>(l) * lda;
    __m256d av[NV];
    for (int v = 0; v < NV; ++v) av[v] = _mm256_loadu_pd(al + 4 * v);
    for (int j = 0; j < NJ; ++j) {
      const __m256d temp = _mm256_set1_pd(alpha * b[l + static_cast<std::ptrdiff_t>(j) * ldb]);
      for (int v = 0; v < NV; ++v) acc[j][v] = _mm256_add_pd(acc[j][v], _mm256_mul_pd(temp, av[v]));
    }
  }
  for (int j = 0; j < NJ; ++j) {
    for (int v = 0; v < NV; ++v) {
      _mm256_storeu_pd(c + static_cast<std::ptrdiff_t>(j) * ldc + 4 * v, acc[j][v]);
    }
  }
}

// The last R < 4 rows, each entry of a column summed in a register while l runs (the
// reference order; kept in memory, every step would wait for the previous step's store).
template <int R>
void rows_tail(int i0, int j0, int j1, int k, double alpha, const double* a, int lda,
               const double* b, int ldb, double* c, int ldc) {
  for (int j = j0; j < j1; ++j) {
    double* cj = c + i0 + static_cast<std::ptrdiff_t>(j) * ldc;
    const double* bj = b + static_cast<std::ptrdiff_t>(j) * ldb;
    double acc[R];
#pragma GCC unroll 4
    for (int r = 0; r < R; ++r) acc[r] = cj[r];
    for (int l = 0; l < k; ++l) {
      const double temp = alpha * bj[l];
      const double* al = a + i0 + static_cast<std::ptrdiff_t>(l) * lda;
#pragma GCC unroll 4
      for (int r = 0; r < R; ++r) acc[r] = acc[r] + temp * al[r];
    }
#pragma GCC unroll 4
    for (int r = 0; r < R; ++r) cj[r] = acc[r];
  }
}

void rows_scalar(int i0, int m, int j0, int j1, int k, double alpha, const double* a, int lda,
                 const double* b, int ldb, double* c, int ldc) {
  switch (m - i0) {
    case 3: rows_tail<3>(i0, j0, j1, k, alpha, a, lda, b, ldb, c, ldc); break;
    case 2: rows_tail<2>(i0, j0, j1, k, alpha, a, lda, b, ldb, c, ldc); break;
    case 1: rows_tail<1>(i0, j0, j1, k, alpha, a, lda, b, ldb, c, ldc); break;
    default: break;
  }
}

// Rows [i0, i0 + 4·NV) of the columns [0, n): four columns at a time, then the rest.
template <int NV>
void row_band(int i0, int n, int k, double alpha, const double* a, int lda, const double* b,
              int ldb, double* c, int ldc) {
  const double* ai = a + i0;
  int j = 0;
  const auto at = [&](int col) {
    return std::pair{b + static_cast<std::ptrdiff_t>(col) * ldb,
                     c + i0 + static_cast<std::ptrdiff_t>(col) * ldc};
  };
  for (; j + 4 <= n; j += 4) {
    const auto [bj, cj] = at(j);
    block<NV, 4>(k, alpha, ai, lda, bj, ldb, cj, ldc);
  }
  const auto [bj, cj] = at(j);
  switch (n - j) {
    case 3: block<NV, 3>(k, alpha, ai, lda, bj, ldb, cj, ldc); break;
    case 2: block<NV, 2>(k, alpha, ai, lda, bj, ldb, cj, ldc); break;
    case 1: block<NV, 1>(k, alpha, ai, lda, bj, ldb, cj, ldc); break;
    default: break;
  }
}

void dgemm_nn(int m, int n, int k, double alpha, const double* a, int lda, const double* b,
              int ldb, double beta, double* c, int ldc) {
  scale_columns(m, 0, n, beta, c, ldc);
  int i = 0;
  // With one or two columns (the solves' updates, n = 1) a loaded column of A serves few
  // products: sixteen rows at a time keep four chains of adds in flight per column, not two.
  if (n <= 2) {
    for (; i + 16 <= m; i += 16) row_band<4>(i, n, k, alpha, a, lda, b, ldb, c, ldc);
  }
  for (; i + 8 <= m; i += 8) row_band<2>(i, n, k, alpha, a, lda, b, ldb, c, ldc);
  if (i + 4 <= m) {
    row_band<1>(i, n, k, alpha, a, lda, b, ldb, c, ldc);
    i += 4;
  }
  if (i < m) rows_scalar(i, m, 0, n, k, alpha, a, lda, b, ldb, c, ldc);
}

// C := alpha·Aᵀ·B + beta·C. The reference BLAS forms each entry as a dot product from +0 in
// l order, then alpha·temp (beta = 0) or alpha·temp + beta·C(i, j). Here 4 × 2 entries are
// summed at once, each its own chain in the same order, which hides the add latency that
// bounds the one-chain loop.
void dgemm_tn(int m, int n, int k, double alpha, const double* a, int lda, const double* b,
              int ldb, double beta, double* c, int ldc) {
  const auto finish = [&](double temp, double& cij) {
    cij = beta == 0.0 ? alpha * temp : alpha * temp + beta * cij;
  };
  const auto col = [](auto* base, int ld, int index) {
    return base + static_cast<std::ptrdiff_t>(index) * ld;
  };
  int j = 0;
  for (; j + 2 <= n; j += 2) {
    const double *b0 = col(b, ldb, j), *b1 = col(b, ldb, j + 1);
    double *c0 = col(c, ldc, j), *c1 = col(c, ldc, j + 1);
    int i = 0;
    for (; i + 4 <= m; i += 4) {
      const double *a0 = col(a, lda, i), *a1 = col(a, lda, i + 1), *a2 = col(a, lda, i + 2),
                   *a3 = col(a, lda, i + 3);
      double s00 = 0, s10 = 0, s20 = 0, s30 = 0, s01 = 0, s11 = 0, s21 = 0, s31 = 0;
      for (int l = 0; l < k; ++l) {
        s00 = s00 + a0[l] * b0[l];
        s10 = s10 + a1[l] * b0[l];
        s20 = s20 + a2[l] * b0[l];
        s30 = s30 + a3[l] * b0[l];
        s01 = s01 + a0[l] * b1[l];
        s11 = s11 + a1[l] * b1[l];
        s21 = s21 + a2[l] * b1[l];
        s31 = s31 + a3[l] * b1[l];
      }
      finish(s00, c0[i]), finish(s10, c0[i + 1]), finish(s20, c0[i + 2]), finish(s30, c0[i + 3]);
      finish(s01, c1[i]), finish(s11, c1[i + 1]), finish(s21, c1[i + 2]), finish(s31, c1[i + 3]);
    }
    for (; i < m; ++i) {
      const double* ai = col(a, lda, i);
      double s0 = 0, s1 = 0;
      for (int l = 0; l < k; ++l) {
        s0 = s0 + ai[l] * b0[l];
        s1 = s1 + ai[l] * b1[l];
      }
      finish(s0, c0[i]), finish(s1, c1[i]);
    }
  }
  for (; j < n; ++j) {  // the last column (the solves' n = 1): eight rows' chains at once
    const double* bj = col(b, ldb, j);
    double* cj = col(c, ldc, j);
    int i = 0;
    for (; i + 8 <= m; i += 8) {
      const double* ar[8];
      double s[8];
#pragma GCC unroll 8
      for (int r = 0; r < 8; ++r) ar[r] = col(a, lda, i + r), s[r] = 0;
      for (int l = 0; l < k; ++l) {
        const double bl = bj[l];
#pragma GCC unroll 8
        for (int r = 0; r < 8; ++r) s[r] = s[r] + ar[r][l] * bl;
      }
#pragma GCC unroll 8
      for (int r = 0; r < 8; ++r) finish(s[r], cj[i + r]);
    }
    for (; i < m; ++i) {
      const double* ai = col(a, lda, i);
      double s0 = 0;
      for (int l = 0; l < k; ++l) s0 = s0 + ai[l] * bj[l];
      finish(s0, cj[i]);
    }
  }
}

}  // namespace

extern "C" void dgemm_(const char* transa, const char* transb, const int* m, const int* n,
                       const int* k, const double* alpha, const double* a, const int* lda,
                       const double* b, const int* ldb, const double* beta, double* c,
                       const int* ldc, std::size_t transa_len, std::size_t transb_len) {
  const bool nota = is(transa, 'N'), transposed_a = is(transa, 'T') || is(transa, 'C');
  const bool common = is(transb, 'N') && *m > 0 && *n > 0 && *k > 0 && *alpha != 0.0 &&
                      *ldb >= *k && *ldc >= *m;
  if (common && fast_path_enabled()) {
    if (nota && *lda >= *m) {
      dgemm_nn(*m, *n, *k, *alpha, a, *lda, b, *ldb, *beta, c, *ldc);
      return;
    }
    if (transposed_a && *lda >= *k) {
      dgemm_tn(*m, *n, *k, *alpha, a, *lda, b, *ldb, *beta, c, *ldc);
      return;
    }
  }
  library_dgemm()(transa, transb, m, n, k, alpha, a, lda, b, ldb, beta, c, ldc, transa_len,
                  transb_len);
}
