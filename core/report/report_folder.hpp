#pragma once
// The folder a solve writes its report into, held for the whole run.
//
// - Locked: `.gaitopt-lock` (core/common/file_lock.hpp), so that a second solve into the same
//   folder is refused, naming the process that holds it, instead of mixing two reports.
// - Staged: every file of the report is written into `.gaitopt-staging/` inside the folder and
//   moved into place by publish(), metrics.json last. A write that fails (a full disk, the
//   file-size limit) leaves the previous report as it was; a run killed before publish leaves
//   the previous report as it was too, and one killed while publishing leaves none that looks
//   complete (no metrics.json).
// - Listed: `.gaitopt-report` names the files the report consists of (what publish moved in),
//   and only those are removed when the next report replaces it: a user's notes in the folder,
//   or another report in a folder beneath it, are never touched.
//
// The staging folder is inside the report folder rather than beside it: it is then on the
// same file system (so publishing is renames) and needs no write access to the parent (-o /tmp).

#include <filesystem>
#include <string>
#include <vector>

#include "core/common/file_lock.hpp"

namespace gaitopt {

class ReportFolder {
 public:
  /// Creates `folder` if needed, locks it, removes what a killed run left in it (its staging
  /// folder, temporary files of the report's names) and creates the staging folder. Throws
  /// gaitopt::Error naming the folder when it cannot be written, when another process holds
  /// it, or (unless `overwrite`) when it holds files that are not a gaitopt report.
  ReportFolder(const std::filesystem::path& folder, bool overwrite);
  ReportFolder(const ReportFolder&) = delete;
  ReportFolder& operator=(const ReportFolder&) = delete;
  /// Removes the staging folder when the report was not published.
  ~ReportFolder();

  const std::filesystem::path& folder() const { return folder_; }
  /// Where this run's files are written until publish().
  const std::filesystem::path& staging() const { return staging_; }

  /// Replaces the folder's previous report by the staged files: removes metrics.json, then the
  /// previous report's other files, moves the staged files in, writes the list and moves
  /// metrics.json in last. Throws gaitopt::Error when a file cannot be moved.
  void publish();

  /// The file that lists a report's files, relative to its folder, one per line.
  static constexpr const char* kManifest = ".gaitopt-report";
  static constexpr const char* kLock = ".gaitopt-lock";
  static constexpr const char* kStaging = ".gaitopt-staging";

 private:
  std::vector<std::string> previous_report() const;
  void clean_after_killed_runs() const;

  std::filesystem::path folder_, staging_;
  FileLock lock_;
  bool published_ = false;
};

}  // namespace gaitopt
