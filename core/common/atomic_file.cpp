#include "core/common/atomic_file.hpp"

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "core/common/error.hpp"

namespace gaitopt {

void write_file_atomically(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const std::string tmp = path + fmt::format(".{}.tmp", getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    if (!out) {
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw Error(fmt::format("{}: cannot write the file", path));
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error(fmt::format("{}: cannot write the file ({})", path, ec.message()));
  }
}

}  // namespace gaitopt
