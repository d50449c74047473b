// Bad cells in data tables (motions, GRF, guesses, perturbations — every table goes through
// read_motion_table or read_numeric_table): a clear error naming file, line, column and the
// column's name; NaN and Inf are refused, time must increase.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/common/error.hpp"
#include "core/common/numeric_table.hpp"
#include "core/io/motion_file.hpp"

namespace gaitopt {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string write(const std::string& name, const std::string& text) {
  const std::string path = (fs::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

template <class Read>
std::string error_of(Read read, const std::string& path) {
  try {
    read(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

const auto motion = [](const std::string& p) { return read_motion_table(p); };
const auto numeric = [](const std::string& p) { return read_numeric_table(p); };

TEST(TableErrors, MotionCsvCellsAreFiniteNumbers) {
  const std::string head = "time,hip,knee\n0.0,0.1,0.2\n";
  EXPECT_THAT(error_of(motion, write("nan.csv", head + "0.01,nan,0.2\n")),
              HasSubstr("nan.csv:3:2 (hip): 'nan' is not a finite number"));
  EXPECT_THAT(error_of(motion, write("inf.csv", head + "0.01,0.1,-inf\n")),
              HasSubstr("inf.csv:3:3 (knee): '-inf' is not a finite number"));
  EXPECT_THAT(error_of(motion, write("empty.csv", head + "0.01,,0.2\n")),
              HasSubstr("empty.csv:3:2 (hip): empty cell, expected a number"));
  EXPECT_THAT(error_of(motion, write("trailing.csv", head + "0.01,0.1,\n")),
              HasSubstr("trailing.csv:3:3 (knee): empty cell"));
  EXPECT_THAT(error_of(motion, write("text.csv", head + "0.01,0.1,knee\n")),
              HasSubstr("text.csv:3:3 (knee): expected a number, found 'knee'"));
  EXPECT_THAT(error_of(motion, write("short.csv", head + "0.01,0.1\n")),
              HasSubstr("short.csv:3: expected 3 values like the header, found 2"));
  EXPECT_THAT(error_of(motion, write("time.csv", head + "0.0,0.1,0.2\n")),
              HasSubstr("time.csv:3:1 (time): 0 is not after the previous row's 0 (time must increase)"));
  EXPECT_EQ(read_motion_table(write("good.csv", head + "0.01,0.1,0.2\n")).rows.size(), 2u);
}

TEST(TableErrors, OpenSimStorageLikewise) {
  const std::string head = "name\ninDegrees=yes\nendheader\ntime\thip\n0.0\t1.0\n";
  EXPECT_THAT(error_of(motion, write("nan.mot", head + "0.01\tNaN\n")),
              HasSubstr("nan.mot:6:2 (hip): 'NaN' is not a finite number"));
  EXPECT_THAT(error_of(motion, write("back.mot", head + "-0.01\t1.0\n")),
              HasSubstr("back.mot:6:1 (time): -0.01 is not after the previous row's 0"));
}

TEST(TableErrors, NumericTablesLikewise) {
  EXPECT_THAT(error_of(numeric, write("n.csv", "# comment\n1,2,3\n4,nan,6\n")),
              HasSubstr("n.csv:3:2: 'nan' is not a finite number"));
  EXPECT_THAT(error_of(numeric, write("e.csv", "1,2,3\n4,,6\n")), HasSubstr("e.csv:2:2: empty cell"));
  EXPECT_THAT(error_of(numeric, write("t.csv", "1,2,3\n4,5,\n")), HasSubstr("t.csv:2:3: empty cell"));
  EXPECT_THAT(error_of(numeric, write("r.csv", "1,2,3\n4,5\n")),
              HasSubstr("r.csv:2: expected 3 columns like the first data row, found 2"));
}

}  // namespace
}  // namespace gaitopt
