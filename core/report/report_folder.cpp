#include "core/report/report_folder.hpp"

#include <algorithm>
#include <fstream>
#include <set>

#include "core/common/atomic_file.hpp"
#include "core/common/error.hpp"
#include "core/common/folder_marks.hpp"

namespace gaitopt {
namespace fs = std::filesystem;

namespace {

// A line of a report list that names a file inside the folder (not "../x", not "/x").
bool is_inside(const std::string& line) {
  const fs::path p(line);
  if (line.empty() || p.is_absolute()) return false;
  return std::none_of(p.begin(), p.end(), [](const fs::path& part) { return part == ".."; });
}

// Removes `relative` from `dir`, and the folders it was in (plots/data, plots) when they are
// left empty.
void remove_with_empty_folders(const fs::path& dir, const fs::path& relative) {
  std::error_code ec;
  fs::remove(dir / relative, ec);
  for (fs::path p = relative.parent_path(); !p.empty(); p = p.parent_path()) {
    if (!fs::is_empty(dir / p, ec) || !fs::remove(dir / p, ec)) break;
  }
}

std::string reason(const std::error_code& ec) { return ec.message(); }

}  // namespace

ReportFolder::ReportFolder(const fs::path& folder, bool overwrite)
    : folder_(folder), staging_(folder / kStaging) {
  std::error_code ec;
  fs::create_directories(folder_, ec);
  if (ec) throw Error(fmt::format("{}: cannot create the output folder: {}", folder_.string(), reason(ec)));
  if (!fs::is_directory(folder_, ec)) {
    throw Error(fmt::format("{}: the output folder is a file, not a folder", folder_.string()));
  }
  // A report folder: its list, its lock, or the metrics.json of a report written before lists.
  const std::string example = overwrite ? "" : foreign_entry(folder_, {kManifest, kLock, "metrics.json"});
  if (!example.empty()) {
    throw Error(fmt::format("{}: the folder holds files that are not a gaitopt report (e.g. "
                            "'{}'); choose another output folder (-o) or pass --overwrite to "
                            "write the report beside them",
                            folder_.string(), example));
  }
  lock_ = FileLock::open(folder_ / kLock, ec);
  if (!lock_.valid()) {
    throw Error(fmt::format("{}: cannot write into the output folder: {}", folder_.string(), reason(ec)));
  }
  if (!lock_.try_acquire()) {
    const long pid = lock_.holder();
    throw Error(fmt::format("{}: another gaitopt process{} is writing a report into this folder; "
                            "wait for it to end or choose another output folder (-o)",
                            folder_.string(), pid > 0 ? fmt::format(" (pid {})", pid) : ""));
  }
  clean_after_killed_runs();
  fs::create_directory(staging_, ec);
  if (ec) {
    throw Error(fmt::format("{}: cannot write into the output folder: {}", folder_.string(), reason(ec)));
  }
}

ReportFolder::~ReportFolder() {
  if (published_) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

std::vector<std::string> ReportFolder::previous_report() const {
  std::vector<std::string> files;
  std::ifstream in(folder_ / kManifest);
  for (std::string line; std::getline(in, line);) {
    if (is_inside(line)) files.push_back(line);
  }
  return files;
}

void ReportFolder::clean_after_killed_runs() const {
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
  // Temporary files of a report's own names only (and in its own folders): the folder may
  // hold a user's files too.
  std::vector<std::string> names{"metrics.json", kManifest};
  std::set<fs::path> folders{fs::path()};
  for (const std::string& f : previous_report()) {
    names.push_back(fs::path(f).filename().string());
    folders.insert(fs::path(f).parent_path());
  }
  for (const fs::path& sub : folders) {
    if (fs::is_directory(folder_ / sub, ignored)) remove_stale_temporaries(folder_ / sub, {"tmp"}, names);
  }
}

void ReportFolder::publish() {
  std::vector<std::string> staged;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(staging_, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->is_regular_file(ec)) staged.push_back(fs::relative(it->path(), staging_).generic_string());
  }
  if (ec) throw Error(fmt::format("{}: cannot list the report's files: {}", staging_.string(), reason(ec)));
  std::sort(staged.begin(), staged.end());
  // From here until metrics.json is moved in, the folder holds no report that looks complete.
  fs::remove(folder_ / "metrics.json", ec);
  for (const std::string& f : previous_report()) {
    if (!std::binary_search(staged.begin(), staged.end(), f)) remove_with_empty_folders(folder_, f);
  }
  auto move_in = [&](const std::string& f) {
    const fs::path to = folder_ / f;
    std::error_code failed;
    fs::create_directories(to.parent_path(), failed);
    if (!failed) fs::rename(staging_ / f, to, failed);
    if (failed) {
      throw Error(fmt::format("{}: cannot move the report's file into place: {} (the new report "
                              "is in {})", to.string(), reason(failed), staging_.string()));
    }
  };
  published_ = true;  // from here on the staged files are kept when a move fails
  std::string list;
  for (const std::string& f : staged) {
    list += f + "\n";
    if (f != "metrics.json") move_in(f);
  }
  write_file_atomically((folder_ / kManifest).string(), list);
  if (std::binary_search(staged.begin(), staged.end(), "metrics.json")) move_in("metrics.json");
  fs::remove_all(staging_, ec);
}

}  // namespace gaitopt
