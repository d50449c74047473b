#pragma once
// Linear interpolation in a table: a column y over increasing times t.

#include <algorithm>
#include <vector>

#include "core/common/error.hpp"

namespace gaitopt {

/// y at `at`, linear between the table's points, its end values outside them.
inline double interpolate_linear(const std::vector<double>& t, const std::vector<double>& y, double at) {
  GAITOPT_ASSERT(!t.empty() && t.size() == y.size(), "interpolation table");
  if (at <= t.front()) return y.front();
  if (at >= t.back()) return y.back();
  const std::size_t i = std::upper_bound(t.begin(), t.end(), at) - t.begin();
  const double w = (at - t[i - 1]) / (t[i] - t[i - 1]);
  return (1 - w) * y[i - 1] + w * y[i];
}

}  // namespace gaitopt
