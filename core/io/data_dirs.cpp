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
  const fs::path source = fs::path(GAITOPT_SOURCE_DIR) / "data";
  std::error_code ec;
  if (fs::is_directory(source, ec)) return source.string();
  // An installed gaitopt (cmake --install): PREFIX/bin/gaitopt beside PREFIX/share/gaitopt/data.
  const fs::path installed = fs::read_symlink("/proc/self/exe", ec).parent_path().parent_path() /
                             "share" / "gaitopt" / "data";
  if (!ec && fs::is_directory(installed, ec)) return installed.string();
  return source.string();
}

std::string shared_data_dir() {
  if (const char* env = std::getenv("GAITOPT_SHARED_DATA")) return env;
  return (fs::path(GAITOPT_SOURCE_DIR) / ".." / "shared" / "data").lexically_normal().string();
}

}  // namespace gaitopt
