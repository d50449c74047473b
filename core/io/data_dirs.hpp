#pragma once
// Where gaitopt's own data and the shared reference data are.

#include <string>

namespace gaitopt {

/// Where gaitopt's own data folder is: GAITOPT_DATA_DIR, else the source tree's data/, else
/// (an installed gaitopt whose source tree is gone) PREFIX/share/gaitopt/data.
std::string gaitopt_data_dir();
/// Where the shared reference data are (GAITOPT_SHARED_DATA, else ../shared/data beside the
/// source tree); may not exist.
std::string shared_data_dir();

}  // namespace gaitopt
