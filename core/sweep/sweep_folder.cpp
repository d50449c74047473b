#include "core/sweep/sweep_folder.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "core/common/atomic_file.hpp"
#include "core/common/error.hpp"
#include "core/common/folder_marks.hpp"

namespace gaitopt {
namespace fs = std::filesystem;

SweepFolder::SweepFolder(const std::string& dir, Use use, bool overwrite) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(fmt::format("{}: cannot create the sweep folder: {}", dir, ec.message()));
  // A sweep's folder: its lock, or what sweeps wrote before they had one.
  const std::string example = overwrite ? "" : foreign_entry(dir, {kLock, "sweep.json", "state"});
  if (!example.empty()) {
    throw Error(fmt::format("{}: the folder holds files that are not a gaitopt sweep's (e.g. '{}'); "
                            "choose another folder (-o) or pass --overwrite to write the sweep's "
                            "files (summary.md, runs.csv, plots/, runs/) beside them",
                            dir, example));
  }
  lock_ = FileLock::open(fs::path(dir) / kLock, ec);
  if (!lock_.valid()) throw Error(fmt::format("{}: cannot write into the sweep folder: {}", dir, ec.message()));
  if (!lock_.try_acquire(use == Use::kWithOtherTasks)) {
    const long pid = lock_.holder();
    throw Error(fmt::format("{}: another gaitopt sweep{} is running in this folder; wait for it "
                            "to end or choose another folder (-o)",
                            dir, pid > 0 ? fmt::format(" (pid {})", pid) : ""));
  }
  if (use == Use::kAlone) {
    for (const char* sub : {"", "state", "plots"}) {
      if (fs::is_directory(fs::path(dir) / sub, ec)) remove_stale_temporaries(fs::path(dir) / sub);
    }
  }
}

}  // namespace gaitopt
