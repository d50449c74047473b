// gaitopt's dtrsm_: the reference BLAS's triangular solves op(A)·X = alpha·B with an upper
// triangular A on the left, bit for bit, faster.
//
// MUMPS's forward and backward substitutions call dtrsm('L', 'U', 'T' or 'N', 'U', m, 1, ...)
// once per front and right-hand side (about 5 000 calls per walking iteration, m < 64). The
// reference BLAS solves
//   A·x = b  column-wise: for k = m..1, if b(k) ≠ 0: b(k) /= A(k, k) (non-unit A), then
//            b(i) = b(i) − b(k)·A(i, k) for i < k;
//   Aᵀ·x = b row-wise: for i = 1..m, temp = alpha·b(i); temp = temp − A(k, i)·b(k) for
//            k = 1..i−1 in order; temp /= A(i, i) (non-unit A); b(i) = temp.
// Here the column updates run four rows per AVX2 instruction and four columns per pass over
// the rows, and the row sums of eight rows
// run as eight chains at once (each in the reference order; the rows of a group finish one
// after another, since each needs its predecessors), so every entry gets exactly the
// reference's operations (a multiply and a subtraction, never fused) in the same order.
// Other sides and triangles, alpha = 0 and bad arguments go to the library's dtrsm_
// (core/solve/reference_blas.hpp).

#include <immintrin.h>

#include <cstddef>

#include "core/solve/next_definition.hpp"
#include "core/solve/reference_blas.hpp"

namespace {

using DtrsmFunction = void (*)(const char*, const char*, const char*, const char*, const int*,
                               const int*, const double*, const double*, const int*, double*,
                               const int*, std::size_t, std::size_t, std::size_t, std::size_t);

DtrsmFunction library_dtrsm() {
  static const auto f = gaitopt::next_definition<DtrsmFunction>("dtrsm_");
  return f;
}

const double* column(const double* a, int lda, int j) {
  return a + static_cast<std::ptrdiff_t>(j) * lda;
}

// x := alpha·A⁻¹·x for one column x, A upper triangular, in groups of four rows aligned to
// four: the rows of a group are read as one vector and solved in registers (the reference's
// order: column by column from the last, skipping columns whose x(k) is zero), then one pass
// over the rows above applies the group's columns in turn, each row loaded and stored once per
// group. Its updates still come from the last column down, as in the reference; a row kept in
// memory between columns would make every column wait for the previous column's store.
__attribute__((target("avx2"))) void solve_upper(int m, double alpha, const double* a, int lda,
                                                 bool unit, double* x) {
  if (alpha != 1.0) {
    for (int i = 0; i < m; ++i) x[i] = alpha * x[i];
  }
  const int grouped = m / 4 * 4;
  for (int k = m - 1; k >= grouped; --k) {  // the last rows, column by column
    if (x[k] == 0.0) continue;
    const double* ak = column(a, lda, k);
    if (!unit) x[k] = x[k] / ak[k];
    for (int i = 0; i < k; ++i) x[i] = x[i] - x[k] * ak[i];
  }
  for (int top = grouped - 4; top >= 0; top -= 4) {
    const __m256d group = _mm256_loadu_pd(x + top);
    const __m128d low = _mm256_castpd256_pd128(group), high = _mm256_extractf128_pd(group, 1);
    double t[4] = {_mm_cvtsd_f64(low), _mm_cvtsd_f64(_mm_unpackhi_pd(low, low)),
                   _mm_cvtsd_f64(high), _mm_cvtsd_f64(_mm_unpackhi_pd(high, high))};
    const double* cols[4];
    double xs[4];
    int active = 0;
#pragma GCC unroll 4
    for (int r = 3; r >= 0; --r) {
      if (t[r] == 0.0) continue;
      const double* ak = column(a, lda, top + r);
      if (!unit) t[r] = t[r] / ak[top + r];
#pragma GCC unroll 3
      for (int i = 0; i < r; ++i) t[i] = t[i] - t[r] * ak[top + i];
      cols[active] = ak;
      xs[active] = t[r];
      ++active;
    }
    _mm256_storeu_pd(x + top, _mm256_setr_pd(t[0], t[1], t[2], t[3]));
    for (int i = 0; i < top; i += 4) {
      __m256d v = _mm256_loadu_pd(x + i);
      for (int c = 0; c < active; ++c) {
        v = _mm256_sub_pd(v, _mm256_mul_pd(_mm256_set1_pd(xs[c]), _mm256_loadu_pd(cols[c] + i)));
      }
      _mm256_storeu_pd(x + i, v);
    }
  }
}

// x := alpha·A⁻ᵀ·x for one column x, A upper triangular.
void solve_upper_transposed(int m, double alpha, const double* a, int lda, bool unit, double* x) {
  int i = 0;
  for (; i + 8 <= m; i += 8) {
    const double* ar[8];
    double t[8];
#pragma GCC unroll 8
    for (int r = 0; r < 8; ++r) ar[r] = column(a, lda, i + r), t[r] = alpha * x[i + r];
    for (int k = 0; k < i; ++k) {  // the rows before the group, final already
      const double xk = x[k];
#pragma GCC unroll 8
      for (int r = 0; r < 8; ++r) t[r] = t[r] - ar[r][k] * xk;
    }
    for (int r = 0; r < 8; ++r) {  // within the group, row by row
      double tr = t[r];
      for (int k = i; k < i + r; ++k) tr = tr - ar[r][k] * x[k];
      if (!unit) tr = tr / ar[r][i + r];
      x[i + r] = tr;
    }
  }
  for (; i < m; ++i) {
    const double* ai = column(a, lda, i);
    double temp = alpha * x[i];
    for (int k = 0; k < i; ++k) temp = temp - ai[k] * x[k];
    if (!unit) temp = temp / ai[i];
    x[i] = temp;
  }
}

}  // namespace

extern "C" void dtrsm_(const char* side, const char* uplo, const char* transa, const char* diag,
                       const int* m, const int* n, const double* alpha, const double* a,
                       const int* lda, double* b, const int* ldb, std::size_t side_len,
                       std::size_t uplo_len, std::size_t transa_len, std::size_t diag_len) {
  using gaitopt::reference_blas::flag_is;
  const bool unit = flag_is(diag, 'U'), nonunit = flag_is(diag, 'N');
  const bool notrans = flag_is(transa, 'N');
  const bool trans = flag_is(transa, 'T') || flag_is(transa, 'C');
  const bool covered = flag_is(side, 'L') && flag_is(uplo, 'U') && (notrans || trans) &&
                       (unit || nonunit) && *m > 0 && *n > 0 && *lda >= *m && *ldb >= *m &&
                       *alpha != 0.0;
  if (covered && gaitopt::reference_blas::fast_path_enabled()) {
    for (int j = 0; j < *n; ++j) {
      double* x = b + static_cast<std::ptrdiff_t>(j) * *ldb;
      if (notrans) {
        solve_upper(*m, *alpha, a, *lda, unit, x);
      } else {
        solve_upper_transposed(*m, *alpha, a, *lda, unit, x);
      }
    }
    return;
  }
  library_dtrsm()(side, uplo, transa, diag, m, n, alpha, a, lda, b, ldb, side_len, uplo_len,
                  transa_len, diag_len);
}
