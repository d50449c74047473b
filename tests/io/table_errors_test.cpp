// Bad cells in data tables (motions, GRF, guesses, perturbations — every table goes through
// read_motion_table or read_numeric_table): a clear error naming file, line, column and the
// column's name; NaN and Inf are refused, time must increase.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/common/error.hpp"
#include "core/common/numeric_table.hpp"
#include "core/io/model_file.hpp"
#include "core/io/motion_file.hpp"
#include "tests/test_support.hpp"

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

std::vector<std::string> rotational_coordinates(const std::string& model) {
  std::vector<std::string> names;
  for (const Coordinate& c : read_model_yaml(testing::source_dir() + "/data/models/" + model).coordinates) {
    if (c.rotational) names.push_back(c.name);
  }
  return names;
}

// A motion read in degrees whose rotations only make sense in radians: before, a trial in
// radians with inDegrees=yes was read as angles of about 1° (a standing skeleton), silently.
TEST(MotionUnits, RadiansReadAsDegreesAreFlaggedAndTheShippedTrialsAreNot) {
  const std::vector<std::string> rot3d = rotational_coordinates("subject1_3d.yaml");
  const std::vector<std::string> rot2d = rotational_coordinates("gait2d.yaml");
  const std::string data = testing::source_dir() + "/data/";
  // Every shipped trial in degrees reads as it is.
  EXPECT_EQ(radians_read_as_degrees(read_motion_table(data + "tracking3d/ik_gait_1.mot"), rot3d), "");
  for (const char* f : {"ik_walking_half_cycle.mot", "ik_running_half_cycle.mot"}) {
    EXPECT_EQ(radians_read_as_degrees(read_motion_table(data + "predictive2d/" + f), rot2d), "") << f;
  }
  const std::string shared = testing::shared_data() + "/";
  for (const char* f : {"experimental/subject1/IK_gait_1.mot", "experimental/subject1/IK_average_walking_HGC.mot",
                        "experimental/subject1/IK_average_walking_FGC.mot",
                        "experimental/subject1_2d/IK_motion_ave_walking.mot",  // no inDegrees line
                        "experimental/subject1_2d/IK_motion_ave_running.mot"}) {
    if (!testing::shared_file_present(shared + f)) continue;
    EXPECT_EQ(radians_read_as_degrees(read_motion_table(shared + f), rot3d), "") << f;
  }
  // A measured trial in radians (inDegrees=no) with its header changed to yes is flagged, by file
  // and line.
  const std::string radian_trial = shared + "predictive3d/IK_Guess_Full_GC.mot";
  if (testing::shared_file_present(radian_trial)) {
    std::string says_degrees = testing::read_text(radian_trial);
    const auto at = says_degrees.find("inDegrees=no");
    ASSERT_NE(at, std::string::npos);
    says_degrees.replace(at, 12, "inDegrees=yes");
    const std::string file = write("radians_saying_degrees.mot", says_degrees);
    const MotionTable t = read_motion_table(file);
    const std::string why = radians_read_as_degrees(t, rot3d);
    EXPECT_THAT(why, HasSubstr(fmt::format("radians_saying_degrees.mot:{}: inDegrees=yes, but its "
                                           "values look like radians", t.degrees_line)));
    EXPECT_THAT(why, HasSubstr("the widest, knee_angle_"));
    EXPECT_THAT(why, HasSubstr("write inDegrees=no in its header"));
  }
  // Small synthetic tables: radians of a knee flexing by 60° are flagged (also when the header
  // does not say, and the file is read in degrees); a motion that barely moves says nothing,
  // nor one with a rotation beyond π, nor a table without the model's rotations.
  const std::string head = "trial\nversion=1\ninDegrees=yes\nendheader\ntime\tknee\thip\tpelvis_tx\n";
  const std::string rows = "0.0\t0.0\t0.3\t0.0\n0.1\t-1.05\t-0.1\t1.2\n";
  const std::vector<std::string> rot{"knee", "hip"};
  EXPECT_THAT(radians_read_as_degrees(read_motion_table(write("rad.mot", head + rows)), rot),
              HasSubstr("rad.mot:3: inDegrees=yes, but its values look like radians: all 2 "
                        "rotational columns lie within ±π (largest |value| 1.05), and the widest, "
                        "knee, ranges over 1.05: 1.05° if degrees"));
  EXPECT_THAT(radians_read_as_degrees(read_motion_table(write("undeclared.mot", "endheader\ntime\tknee\thip\tpelvis_tx\n" + rows)), rot),
              HasSubstr("undeclared.mot: no inDegrees line (read as degrees), but its values look like radians"));
  EXPECT_EQ(radians_read_as_degrees(read_motion_table(write("still.mot", head + "0.0\t0.0\t1.0\t0.0\n0.1\t0.1\t1.1\t1.2\n")), rot), "");
  EXPECT_EQ(radians_read_as_degrees(read_motion_table(write("wide.mot", head + "0.0\t0.0\t1.0\t0.0\n0.1\t-4.0\t1.1\t1.2\n")), rot), "");
  EXPECT_EQ(radians_read_as_degrees(read_motion_table(write("rad.mot", head + rows)), {"ankle"}), "");
}

}  // namespace
}  // namespace gaitopt
