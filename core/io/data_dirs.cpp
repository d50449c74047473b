#include "core/io/data_dirs.hpp"

#include <cstdlib>
#include <filesystem>

#ifndef GAITOPT_SOURCE_DIR
#define GAITOPT_SOURCE_DIR "."
#endif

namespace gaitopt {
namespace fs = std::filesystem;

std::string gaitopt_data_dir() {
  if (const char* env = std::getenv("GAITOPT_DATA_DIR")) return env;
  return (fs::path(GAITOPT_SOURCE_DIR) / "data").string();
}

std::string shared_data_dir() {
  if (const char* env = std::getenv("GAITOPT_SHARED_DATA")) return env;
  return (fs::path(GAITOPT_SOURCE_DIR) / ".." / "shared" / "data").lexically_normal().string();
}

}  // namespace gaitopt
