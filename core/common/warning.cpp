#include "core/common/warning.hpp"

#include <cstdio>
#include <mutex>
#include <set>

namespace gaitopt {

bool warn_once(const std::string& message) {
  static std::mutex mutex;
  static std::set<std::string> printed;
  const std::lock_guard<std::mutex> lock(mutex);
  if (!printed.insert(message).second) return false;
  std::fprintf(stderr, "gaitopt: warning: %s\n", message.c_str());
  return true;
}

}  // namespace gaitopt
