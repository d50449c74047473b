#pragma once
// Small CSV tables keyed by name in their first column (muscle or coordinate parameters), read
// for a spec key so that an error names the spec's key as well as the file, line and column.

#include <map>
#include <string>
#include <vector>

#include "core/io/yaml_reader.hpp"

namespace gaitopt {

/// The rows of `file`, a header line then `name,<columns...>` per line ('#' lines and blank
/// lines skipped), as name → the numbers in the order of `columns`. The header must name the
/// first column anything and then exactly `columns`; a bad header, cell count, number or a name
/// given twice fails the spec at `key` of `where`.
std::map<std::string, std::vector<double>> read_named_rows(const std::string& file,
                                                           const std::vector<std::string>& columns,
                                                           MapReader& where, const std::string& key);

}  // namespace gaitopt
