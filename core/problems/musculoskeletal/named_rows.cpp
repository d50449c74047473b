#include "core/problems/musculoskeletal/named_rows.hpp"

#include <fstream>

#include "core/common/numeric_table.hpp"

namespace gaitopt {

std::map<std::string, std::vector<double>> read_named_rows(const std::string& file,
                                                           const std::vector<std::string>& columns,
                                                           MapReader& where, const std::string& key) {
  std::ifstream in(file);
  if (!in) where.fail(key, fmt::format("cannot read '{}'", file));
  std::map<std::string, std::vector<double>> rows;
  std::string line;
  int line_no = 0;
  bool header = true;
  const std::string expected = fmt::format("name,{}", fmt::join(columns, ","));
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> cells = split_table_line(line);
    if (cells.size() != columns.size() + 1) {
      where.fail(key, fmt::format("{}:{}: {} cells, expected {} ({})", file, line_no, cells.size(),
                                  columns.size() + 1, expected));
    }
    if (header) {
      header = false;
      for (std::size_t c = 0; c < columns.size(); ++c) {
        if (cells[c + 1] != columns[c]) {
          where.fail(key, fmt::format("{}:{}: column {} is '{}', expected '{}' (header {})", file,
                                      line_no, c + 2, cells[c + 1], columns[c], expected));
        }
      }
      continue;
    }
    std::vector<double> values;
    for (std::size_t c = 0; c < columns.size(); ++c) {
      values.push_back(parse_table_cell(cells[c + 1], file, line_no, static_cast<int>(c) + 2, columns[c]));
    }
    if (!rows.emplace(cells[0], std::move(values)).second) {
      where.fail(key, fmt::format("{}:{}: '{}' has a row already", file, line_no, cells[0]));
    }
  }
  if (header) where.fail(key, fmt::format("{} has no header line ({})", file, expected));
  return rows;
}

}  // namespace gaitopt
