#include "core/io/motion_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/common/error.hpp"
#include "core/common/warning.hpp"
#include "core/common/numeric_table.hpp"

namespace gaitopt {

int MotionTable::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

MotionTable read_motion_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(fmt::format("{}: cannot open the file (does it exist?)", path));
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    lines.push_back(l);
  }
  MotionTable t;
  t.file = path;
  std::size_t first = 0;
  char separator = ',';
  const auto end = std::find_if(lines.begin(), lines.end(), [](const std::string& l) { return l.rfind("endheader", 0) == 0; });
  if (end != lines.end()) {  // OpenSim storage
    for (auto it = lines.begin(); it != end; ++it) {
      if (it->rfind("inDegrees", 0) == 0) {
        t.in_degrees = it->find("yes") != std::string::npos;
        t.degrees_declared = true;
        t.degrees_line = static_cast<int>(it - lines.begin()) + 1;
      }
    }
    first = static_cast<std::size_t>(end - lines.begin()) + 1;
    separator = '\t';
  }
  // Blank lines and '#' comments before the column header are skipped.
  auto skippable = [&](const std::string& l) {
    const auto b = l.find_first_not_of(" \t");
    return b == std::string::npos || l[b] == '#';
  };
  while (first < lines.size() && skippable(lines[first])) ++first;
  if (first >= lines.size()) throw Error(fmt::format("{}: no column header found", path));
  auto split = [&](const std::string& line) {
    if (separator == ',') return split_table_line(line);
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string c; s >> c;) cells.push_back(c);
    return cells;
  };
  t.columns = split(lines[first]);
  const int time = t.column("time");
  for (std::size_t i = first + 1; i < lines.size(); ++i) {
    if (lines[i].find_first_not_of(" \t") == std::string::npos) continue;
    const auto cells = split(lines[i]);
    if (cells.size() != t.columns.size()) {
      throw Error(fmt::format("{}:{}: expected {} values like the header, found {}", path, i + 1,
                              t.columns.size(), cells.size()));
    }
    std::vector<double> row;
    for (std::size_t k = 0; k < cells.size(); ++k) {
      row.push_back(parse_table_cell(cells[k], path, static_cast<int>(i + 1), static_cast<int>(k + 1), t.columns[k]));
    }
    if (time >= 0 && !t.rows.empty() && !(row[time] > t.rows.back()[time])) {
      throw Error(fmt::format("{}:{}:{} (time): {} is not after the previous row's {} (time must increase)",
                              path, i + 1, time + 1, row[time], t.rows.back()[time]));
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::string radians_read_as_degrees(const MotionTable& t, const std::vector<std::string>& rotational) {
  constexpr double kPi = 3.14159265358979323846;
  constexpr double kMovesAsRadians = 0.2;  // 11° as radians, 0.2° as degrees
  double largest_value = 0, largest_range = 0;
  std::string widest;
  int columns = 0;
  for (const std::string& name : rotational) {
    const int col = t.column(name);
    if (col < 0 || t.rows.empty()) continue;
    ++columns;
    double lo = t.rows.front()[col], hi = lo;
    for (const auto& row : t.rows) {
      lo = std::min(lo, row[col]);
      hi = std::max(hi, row[col]);
    }
    largest_value = std::max({largest_value, std::abs(lo), std::abs(hi)});
    if (hi - lo > largest_range) {
      largest_range = hi - lo;
      widest = name;
    }
  }
  if (columns == 0 || largest_value > kPi || largest_range < kMovesAsRadians) return "";
  const std::string header =
      t.degrees_declared ? fmt::format("{}:{}: inDegrees=yes", t.file, t.degrees_line)
                         : fmt::format("{}: no inDegrees line (read as degrees)", t.file);
  return fmt::format(
      "{}, but its values look like radians: all {} rotational columns lie within ±π (largest "
      "|value| {:.3g}), and the widest, {}, ranges over {:.3g}: {:.3g}° if degrees (a gait trial "
      "in degrees spans tens), {:.0f}° if radians. If they are radians, write inDegrees=no in its "
      "header",
      header, columns, largest_value, widest, largest_range, largest_range,
      largest_range * 180 / kPi);
}

std::string warn_if_radians_read_as_degrees(const MotionTable& t,
                                            const std::vector<std::string>& rotational,
                                            std::vector<std::string>* notes) {
  const std::string why = radians_read_as_degrees(t, rotational);
  if (why.empty()) return why;
  warn_once(why);
  if (notes) notes->push_back("warning: " + why);
  return why;
}

}  // namespace gaitopt
