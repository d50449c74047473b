#pragma once
// Whether a folder the user named for gaitopt's output is gaitopt's to write into: empty, or
// marked by what gaitopt writes there (a report's list, a sweep's lock). Anything else is a
// folder of the user's files, given as -o by mistake, and is refused unless they say
// --overwrite.

#include <filesystem>
#include <initializer_list>
#include <string>

namespace gaitopt {

/// "" when `dir` is empty or holds one of `marks`; otherwise the name of one of its entries,
/// for the refusal to quote.
inline std::string foreign_entry(const std::filesystem::path& dir, std::initializer_list<const char*> marks) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_empty(dir, ec)) return "";
  for (const char* mark : marks) {
    if (fs::exists(fs::symlink_status(dir / mark, ec))) return "";
  }
  for (const auto& e : fs::directory_iterator(dir, ec)) return e.path().filename().string();
  return "";
}

}  // namespace gaitopt
