#pragma once
// A sweep's folder, held while a sweep works in it (`.gaitopt-sweep`, core/common/file_lock.hpp):
// a whole sweep, its --collect and its Slurm submission hold it alone; the tasks of a Slurm
// array (--only K) hold it together. So a second sweep into the same folder is refused, naming
// the first, instead of solving its runs a second time. A folder of other files is refused
// unless the user says --overwrite: the sweep writes summary.md, runs.csv and plots/ into it.

#include <string>

#include "core/common/file_lock.hpp"

namespace gaitopt {

class SweepFolder {
 public:
  enum class Use { kAlone, kWithOtherTasks };
  /// Creates `dir` if needed and locks it; when alone, removes what a killed sweep left
  /// (temporary files in it, state/ and plots/). Throws gaitopt::Error naming the folder.
  SweepFolder(const std::string& dir, Use use, bool overwrite);

  static constexpr const char* kLock = ".gaitopt-sweep";

 private:
  FileLock lock_;
};

}  // namespace gaitopt
