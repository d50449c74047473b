#include "core/common/numeric_table.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/common/error.hpp"

namespace gaitopt {

std::vector<std::string> split_table_line(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  for (auto& c : cells) {
    const auto b = c.find_first_not_of(" \t"), e = c.find_last_not_of(" \t");
    c = b == std::string::npos ? "" : c.substr(b, e - b + 1);
  }
  return cells;
}

double parse_table_cell(const std::string& text, const std::string& file, int line, int column,
                        const std::string& name) {
  const std::string where =
      name.empty() ? fmt::format("{}:{}:{}", file, line, column) : fmt::format("{}:{}:{} ({})", file, line, column, name);
  if (text.empty()) throw Error(fmt::format("{}: empty cell, expected a number", where));
  double value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end) {
    throw Error(fmt::format("{}: expected a number, found '{}'", where, text));
  }
  if (!std::isfinite(value)) throw Error(fmt::format("{}: '{}' is not a finite number", where, text));
  return value;
}

NumericTable read_numeric_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(fmt::format("{}: cannot open the file (does it exist?)", path));
  NumericTable table{path, {}};
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    std::vector<double> row;
    for (const std::string& cell : split_table_line(line)) {
      row.push_back(parse_table_cell(cell, path, line_no, static_cast<int>(row.size()) + 1));
    }
    if (!table.rows.empty() && row.size() != table.rows.front().size()) {
      throw Error(fmt::format("{}:{}: expected {} columns like the first data row, found {}",
                              path, line_no, table.rows.front().size(), row.size()));
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

}  // namespace gaitopt
