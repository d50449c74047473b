#pragma once
// Reading small numeric CSV tables (comment lines start with '#').

#include <string>
#include <vector>

namespace gaitopt {

struct NumericTable {
  std::string file;
  std::vector<std::vector<double>> rows;  ///< every row has the same number of columns
};

/// Reads a comma-separated table of numbers; throws gaitopt::Error naming the file and line
/// for a missing file, a non-numeric cell or a ragged row.
NumericTable read_numeric_table(const std::string& path);

}  // namespace gaitopt
