#pragma once
// Polynomial surrogates of muscle–tendon length and moment arms (docs/formulation.md §2.7):
// l_MT(q) = Σ_k c_k Π_i q_i^{e_ki} over the coordinates a muscle spans, with all monomials of
// total degree ≤ p enumerated by nested loops (e1 = 0..p, e2 = 0..p−e1, …); moment arms are
// the exact derivatives −∂l_MT/∂q_i of the same polynomial. Fitting raises p from 3 to at most
// 9 until the RMS errors of the length and of every moment arm are ≤ 3 mm, on the fitted
// samples and on fresh ones.

#include <map>
#include <string>
#include <vector>

#include "core/dynamics/multibody_model.hpp"
#include "core/muscle/geometry_path.hpp"

namespace gaitopt {

/// Exponent tuples of the basis for `n` coordinates and order `p`, in the paper's loop order.
std::vector<std::vector<int>> polynomial_exponents(int n, int p);

struct MuscleSurrogate {
  std::string muscle;
  std::vector<int> coordinates;  ///< spanned model coordinates (indices), increasing
  int order = 0;
  std::vector<std::vector<int>> exponents;
  std::vector<double> coefficients;
  double rms_length = 0, max_length = 0;                ///< errors on the fit's samples [m]
  std::vector<double> rms_moment_arm, max_moment_arm;   ///< per spanned coordinate [m]
  /// RMS errors on fresh samples, drawn like the fit's but not fitted [m].
  double fresh_rms_length = 0;
  std::vector<double> fresh_rms_moment_arm;             ///< per spanned coordinate [m]

  /// l_MT at the spanned coordinates' values (dim coordinates.size()).
  template <class S>
  S length(const S* q) const {
    S l(0.0);
    for (std::size_t k = 0; k < exponents.size(); ++k) {
      S term(coefficients[k]);
      for (std::size_t i = 0; i < coordinates.size(); ++i) {
        for (int e = 0; e < exponents[k][i]; ++e) term = term * q[i];
      }
      l += term;
    }
    return l;
  }
  /// Moment arm −∂l_MT/∂q_i (the exact derivative of the polynomial).
  template <class S>
  S moment_arm(const S* q, std::size_t i) const {
    S d(0.0);
    for (std::size_t k = 0; k < exponents.size(); ++k) {
      if (exponents[k][i] == 0) continue;
      S term(coefficients[k] * exponents[k][i]);
      for (std::size_t j = 0; j < coordinates.size(); ++j) {
        const int e = exponents[k][j] - (j == i ? 1 : 0);
        for (int r = 0; r < e; ++r) term = term * q[j];
      }
      d += term;
    }
    return -d;
  }
};

/// The surrogate on the slice where the coordinates in `held` (model index → value, e.g. the
/// locked ones) take their values: each term's powers of a held coordinate fold into its
/// coefficient, equal terms merge, and the coordinate is dropped with its moment arm. Exact:
/// the result equals the fitted polynomial on that slice.
MuscleSurrogate hold_coordinates(const MuscleSurrogate& surrogate, const std::map<int, double>& held);

struct SurrogateFitOptions {
  int samples = 1500;        ///< fitted
  int check_samples = 1500;  ///< fresh samples the errors are checked on too
  unsigned seed = 1;
  int min_order = 3, max_order = 9;
  double tolerance = 0.003;         ///< RMS target for length and moment arms [m]
  double spanning_threshold = 1e-4; ///< a coordinate is spanned when |moment arm| exceeds it [m]
  /// Sampling ranges per coordinate (index → [lo, hi]); coordinates absent use the model's.
  std::map<int, std::pair<double, double>> ranges;
};

/// Fits one muscle: finds the coordinates it spans (moment arms above the threshold at some
/// sample), samples them uniformly over their ranges (others at their defaults), and fits at
/// the lowest order whose RMS errors are within the tolerance both on the fitted samples and
/// on `check_samples` fresh ones (the errors have long tails where paths bend sharply, so an order can
/// meet the tolerance on its own samples and not elsewhere). `candidates` are the coordinates
/// to consider (e.g. all but the floating base).
MuscleSurrogate fit_surrogate(const MultibodyModel& model, const Muscle& muscle,
                              const std::vector<int>& candidates, const SurrogateFitOptions& options);

/// Whether every RMS error of `s`, on the fitted and on the fresh samples, is ≤ tolerance [m].
bool within_tolerance(const MuscleSurrogate& s, double tolerance);

}  // namespace gaitopt
