// The report folder: locked for the run, staged, published as a whole, and cleaned of what a
// killed run left (core/report/report_folder.hpp).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <optional>

#include <unistd.h>

#include "core/common/error.hpp"
#include "core/report/report_folder.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::read_text;

fs::path fresh_folder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "gaitopt_report_folder_test" / name;
  fs::remove_all(dir);
  return dir;
}

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

// Publishes a report of `files` (each holding `text`) into `dir`.
void publish_report(const fs::path& dir, const std::vector<std::string>& files, const std::string& text) {
  ReportFolder folder(dir, false);
  for (const std::string& f : files) write(folder.staging() / f, text);
  folder.publish();
}

TEST(ReportFolder, PublishingReplacesTheListedFilesAndNothingElse) {
  const fs::path dir = fresh_folder("replace");
  publish_report(dir, {"summary.md", "plots/data/a.dat", "metrics.json"}, "old");
  EXPECT_EQ(read_text(dir / ReportFolder::kManifest), "metrics.json\nplots/data/a.dat\nsummary.md\n");
  // Beside the report: a user's notes and another report in a folder beneath it.
  write(dir / "notes.md", "mine");
  publish_report(dir / "nested", {"metrics.json"}, "nested");
  publish_report(dir, {"summary.md", "metrics.json"}, "new");
  EXPECT_EQ(read_text(dir / "summary.md"), "new");
  EXPECT_EQ(read_text(dir / "metrics.json"), "new");
  EXPECT_FALSE(fs::exists(dir / "plots")) << "the previous report's file and its emptied folders go";
  EXPECT_EQ(read_text(dir / "notes.md"), "mine");
  EXPECT_EQ(read_text(dir / "nested" / "metrics.json"), "nested");
  EXPECT_EQ(read_text(dir / ReportFolder::kManifest), "metrics.json\nsummary.md\n");
  EXPECT_FALSE(fs::exists(dir / ReportFolder::kStaging));
}

TEST(ReportFolder, AReportThatIsNotPublishedLeavesThePreviousOneAsItWas) {
  const fs::path dir = fresh_folder("unpublished");
  publish_report(dir, {"summary.md", "solution.csv", "metrics.json"}, "old");
  {
    ReportFolder folder(dir, false);
    write(folder.staging() / "solution.csv", "half");
    // A failed write: the run ends without publishing.
  }
  for (const char* f : {"summary.md", "solution.csv", "metrics.json"}) EXPECT_EQ(read_text(dir / f), "old") << f;
  EXPECT_FALSE(fs::exists(dir / ReportFolder::kStaging));
}

TEST(ReportFolder, ASecondRunIntoTheFolderIsRefusedAndToldWhoHoldsIt) {
  const fs::path dir = fresh_folder("held");
  std::optional<ReportFolder> first;
  first.emplace(dir, false);
  try {
    ReportFolder second(dir, false);
    ADD_FAILURE() << "a second holder was let in";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr(fmt::format("{}: another gaitopt process (pid {}) is writing "
                                                "a report into this folder", dir.string(), getpid())));
  }
  EXPECT_TRUE(fs::is_directory(first->staging())) << "the refused run touched nothing";
  first.reset();
  EXPECT_NO_THROW(ReportFolder(dir, false));
}

TEST(ReportFolder, WhatAKilledRunLeftIsRemovedAndAUsersFilesAreNot) {
  const fs::path dir = fresh_folder("leftovers");
  publish_report(dir, {"summary.md", "plots/runs.png", "metrics.json"}, "old");
  const std::string gone = std::to_string(testing::ended_process_id());
  write(dir / ReportFolder::kStaging / "solution.csv", "half");
  for (const std::string& f : {"metrics.json." + gone + ".tmp", "plots/runs.png." + gone + ".tmp",
                              ".gaitopt-report." + gone + ".tmp", "trial." + gone + ".tmp"}) {
    write(dir / f, "x");
  }
  ReportFolder folder(dir, false);
  EXPECT_FALSE(fs::exists(folder.staging() / "solution.csv"));
  EXPECT_FALSE(fs::exists(dir / ("metrics.json." + gone + ".tmp")));
  EXPECT_FALSE(fs::exists(dir / ("plots/runs.png." + gone + ".tmp")));
  EXPECT_FALSE(fs::exists(dir / (".gaitopt-report." + gone + ".tmp")));
  EXPECT_TRUE(fs::exists(dir / ("trial." + gone + ".tmp"))) << "not a name of the report's";
}

TEST(ReportFolder, AFolderOfOtherFilesIsRefusedUnlessOverwrite) {
  const fs::path dir = fresh_folder("foreign");
  write(dir / "trial.mot", "mine");
  EXPECT_THROW(ReportFolder(dir, false), Error);
  EXPECT_FALSE(fs::exists(dir / ReportFolder::kLock)) << "a refused folder is not marked";
  EXPECT_NO_THROW(ReportFolder(dir, true));
  EXPECT_NO_THROW(ReportFolder(dir, false)) << "its lock marks it a report folder now";
}

TEST(ReportFolder, AFileInPlaceOfTheFolderIsAClearError) {
  const fs::path dir = fresh_folder("a_file");
  write(dir, "x");
  try {
    ReportFolder folder(dir, false);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr(dir.string() + ": cannot create the output folder"));
  }
}

}  // namespace
}  // namespace gaitopt
