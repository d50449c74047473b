#pragma once
// `gaitopt check-derivatives`: every available backend against the interpreter (vm) on every
// kernel of a spec's NLP, at the initial guess and at random points within the bounds.

#include <string>
#include <vector>

#include "core/run/spec.hpp"

namespace gaitopt {

struct DerivativeCheckRow {
  std::string kernel, block, backend;  ///< block: f, g, grad_f, jac_g, hess_l
  double max_abs = 0;  ///< largest |a − b|
  double max_rel = 0;  ///< largest max|a − b| / max(1, max|b|) over a block (normwise)
  double tolerance = 0;  ///< on max_rel
  bool ok() const { return max_rel <= tolerance; }
};

struct DerivativeCheck {
  std::string reference = "vm";
  int points = 0;
  std::vector<std::string> backends;  ///< requested; each row names the backend that ran
  std::vector<DerivativeCheckRow> rows;
  /// Requested backends that ran as another ("codegen ran as vm": no C compiler): not checked.
  std::vector<std::string> fell_back;
  bool ok() const;
  std::string table() const;  ///< Markdown
};

/// Tolerances on the normwise relative difference: 1e-9 for exact backends, 1e-5 for fd
/// (forward differences, O(sqrt(eps))).
DerivativeCheck check_derivatives(const Spec& spec, int random_points, unsigned seed);

}  // namespace gaitopt
