#pragma once
// Sparsity patterns in coordinate form, row-major sorted, no duplicates.

#include <vector>

namespace gaitopt {

struct Sparsity {
  int n_rows = 0;
  int n_cols = 0;
  std::vector<int> row;  ///< (dim nnz)
  std::vector<int> col;  ///< (dim nnz)

  int nnz() const { return static_cast<int>(row.size()); }
  bool operator==(const Sparsity&) const = default;
};

}  // namespace gaitopt
