#include "core/common/coloring.hpp"

#include <algorithm>
#include <numeric>

namespace gaitopt {

ColumnColoring color_columns(const Sparsity& s) {
  std::vector<std::vector<int>> rows_of(s.n_cols), cols_of(s.n_rows);
  for (int k = 0; k < s.nnz(); ++k) {
    rows_of[s.col[k]].push_back(s.row[k]);
    cols_of[s.row[k]].push_back(s.col[k]);
  }
  std::vector<int> order(s.n_cols);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return rows_of[a].size() > rows_of[b].size();
  });

  ColumnColoring c;
  c.color.assign(s.n_cols, -1);
  std::vector<int> used_by(s.n_cols + 1, -1);  // used_by[color] == col: color taken near col
  for (int col : order) {
    if (rows_of[col].empty()) continue;
    for (int r : rows_of[col]) {
      for (int other : cols_of[r]) {
        if (c.color[other] >= 0) used_by[c.color[other]] = col;
      }
    }
    int color = 0;
    while (used_by[color] == col) ++color;
    c.color[col] = color;
    c.n_colors = std::max(c.n_colors, color + 1);
  }
  return c;
}

}  // namespace gaitopt
