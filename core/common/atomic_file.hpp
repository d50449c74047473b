#pragma once
// Files that are either complete or absent: written under a temporary name in the same folder
// and renamed into place, so that a process killed while writing (SIGKILL, a node failure)
// never leaves a half-written file under the final name.

#include <string>

namespace gaitopt {

/// Writes `text` to `path` atomically; throws gaitopt::Error naming `path` when it cannot.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace gaitopt
