#pragma once
// Reading small numeric CSV tables (comment lines start with '#').

#include <string>
#include <vector>

namespace gaitopt {

struct NumericTable {
  std::string file;
  std::vector<std::vector<double>> rows;  ///< every row has the same number of columns
};

/// Reads a comma-separated table of numbers; throws gaitopt::Error naming the file, line and
/// column for a missing file, an empty, non-numeric or non-finite cell or a ragged row.
NumericTable read_numeric_table(const std::string& path);

/// The cells of one comma-separated line, trimmed of blanks; a trailing comma gives a last,
/// empty cell (so that parse_table_cell names it).
std::vector<std::string> split_table_line(const std::string& line);

/// One table cell (trimmed text) as a finite number; throws gaitopt::Error as
/// "file:line:column (name): …" for an empty, non-numeric, NaN or infinite cell. `column` is
/// 1-based; `name` (the column's header) may be empty.
double parse_table_cell(const std::string& text, const std::string& file, int line, int column,
                        const std::string& name = "");

}  // namespace gaitopt
