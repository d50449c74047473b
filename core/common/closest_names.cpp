#include "core/common/closest_names.hpp"

#include <algorithm>
#include <utility>

namespace gaitopt {
namespace {

// Optimal string alignment distance: insertions, deletions, substitutions and swaps of
// neighbouring letters ("mumsp" → "mumps") each cost 1.
int edit_distance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1,
                          d[i - 1][j - 1] + (a[i - 1] != b[j - 1])});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[n][m];
}

int typo_limit(const std::string& word) { return std::max(1, static_cast<int>(word.size()) / 3); }

}  // namespace

std::string closest_match(const std::string& word, const std::vector<std::string>& choices) {
  std::string best;
  int best_d = 1 << 30;
  for (const auto& c : choices) {
    const int d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best_d <= typo_limit(word) ? best : "";
}

std::vector<std::string> closest_matches(const std::string& word,
                                         const std::vector<std::string>& choices, std::size_t count) {
  std::vector<std::pair<int, std::string>> near;
  for (const auto& c : choices) {
    const int d = edit_distance(word, c);
    if (d <= typo_limit(word) || (word.size() >= 4 && c.find(word) != std::string::npos)) {
      near.emplace_back(d, c);
    }
  }
  std::sort(near.begin(), near.end());
  // Beside the nearest, only those about as near: "acceptible_tol" is 'acceptable_tol', not
  // also 'acceptable_iter' (4 edits).
  std::vector<std::string> out;
  for (std::size_t i = 0; i < near.size() && out.size() < count; ++i) {
    const bool holds = word.size() >= 4 && near[i].second.find(word) != std::string::npos;
    if (holds || near[i].first <= near.front().first + 1) out.push_back(near[i].second);
  }
  return out;
}

}  // namespace gaitopt
