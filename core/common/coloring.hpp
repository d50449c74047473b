#pragma once
// Column coloring for compressed Jacobian evaluation (Curtis–Powell–Reid): columns that share
// no row get the same color, so one perturbation per color recovers every nonzero.

#include <vector>

#include "core/common/sparsity.hpp"

namespace gaitopt {

struct ColumnColoring {
  int n_colors = 0;
  std::vector<int> color;  ///< color of each column (dim n_cols); columns without nonzeros get -1
};

/// Greedy coloring in largest-degree-first order. Kernel Jacobians are small (≤ a few hundred
/// columns), where greedy is within a color or two of the best known orderings.
ColumnColoring color_columns(const Sparsity& pattern);

}  // namespace gaitopt
