#pragma once
// Files that are either complete or absent: written under a temporary name in the same folder
// (`<name>.<pid>.tmp`) and renamed into place, so that a process killed while writing
// (SIGKILL, a node failure) never leaves a half-written file under the final name, and a write
// that fails (a full disk, the file-size limit) leaves the previous file as it was.

#include <filesystem>
#include <string>
#include <vector>

#include "core/common/error.hpp"

namespace gaitopt {

/// A file could not be written (the disk is full, the file-size limit was reached, the folder
/// is not writable): the message names the file and the system's reason.
class FileWriteError : public Error {
 public:
  using Error::Error;
};

/// Writes `text` to `path` atomically; throws FileWriteError naming `path` and the system's
/// reason when it cannot (every byte is checked written, and the file closed, before the
/// rename).
void write_file_atomically(const std::string& path, const std::string& text);

/// Removes from `dir` (not its subfolders) the files a killed writer left behind: names
/// `<name>.<pid>.<extension>` with `extension` one of `extensions` whose process `pid` no
/// longer runs, and, when `only` is not empty, `<name>` one of `only`. Call it while holding
/// the folder's lock, so that no live writer of another host is taken for a dead one. Returns
/// how many files it removed.
int remove_stale_temporaries(const std::filesystem::path& dir,
                             std::initializer_list<const char*> extensions = {"tmp"},
                             const std::vector<std::string>& only = {});

}  // namespace gaitopt
