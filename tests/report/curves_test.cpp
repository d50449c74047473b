// The gait plots' gnuplot script (core/report/curves.cpp): labels printed as written, y axes
// with their quantity and unit, the activations' sheet against EMG from 0.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "core/report/curves.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

GaitCurve curve(std::string id, std::string title, std::string unit, std::string group, bool measured) {
  GaitCurve c;
  c.id = std::move(id);
  c.title = std::move(title);
  c.unit = std::move(unit);
  c.group = std::move(group);
  for (int i = 0; i <= 10; ++i) {
    c.percent.push_back(10.0 * i);
    c.simulated.push_back(0.1 * i);
    if (measured) {
      c.mean.push_back(0.1 * i + 0.01);
      c.sd.push_back(0.02);
    }
  }
  compare_with_measurement(c);
  return c;
}

// Before, every plot's y label was the bare unit ("deg", "-" for activations), titles were
// enhanced text (R^2, and '_' a subscript) and the activations' sheet said what the others did.
TEST(GaitPlots, LabelsAreLiteralWithQuantityAndUnitAndActivationsAreAgainstEmgFromZero) {
  const fs::path dir = fs::temp_directory_path() / "gaitopt_curves";
  fs::remove_all(dir);
  CurvePlotLayout layout;
  layout.sheets = {{"kinematics", {.title = "right leg angles"}}, {"activations", emg_activation_sheet()}};
  std::vector<std::string> notes;
  write_gait_plots(dir.string(),
                   {curve("angle_knee_angle_r", coordinate_title("knee_angle"), "deg", "kinematics", true),
                    curve("grf_vertical_r", "GRF vertical (right)", "%BW", "kinematics", false),
                    curve("activation_soleus_r", "soleus", "-", "activations", true)},
                   notes, layout);
  const std::string gp = testing::read_text(dir / "plots" / "gait.gp");
  const std::string activations = gp.substr(0, gp.rfind("set terminal", gp.find("set output 'kinematics.png'")));
  const std::string kinematics = gp.substr(activations.size());
  ASSERT_THAT(activations, HasSubstr("set output 'activations.png'"));
  for (const std::string* sheet : {&activations, &kinematics}) {
    EXPECT_THAT(*sheet, HasSubstr("set terminal pngcairo size 1500,330 noenhanced"));
    EXPECT_THAT(*sheet, HasSubstr("set terminal svg size 1500,330 noenhanced"));
  }
  EXPECT_THAT(activations, AllOf(HasSubstr("title \"gaitopt muscle activations (red) vs EMG envelopes, mean ± 2 SD "
                                           "scaled to the simulated peak"),
                                 HasSubstr("set ylabel \"activation (0–1)\""), HasSubstr("set yrange [0:*]"),
                                 HasSubstr("set title \"soleus  R² = 1.00\""), Not(HasSubstr("R^2"))));
  EXPECT_THAT(kinematics, AllOf(HasSubstr("title \"gaitopt right leg angles (red) vs measured mean ± 2 SD"),
                                HasSubstr("set ylabel \"angle [deg]\""),
                                HasSubstr("set ylabel \"force [% body weight]\""),
                                HasSubstr("set yrange [*:*]"), HasSubstr("set title \"knee angle  R² = ")));
  // A curve without a measurement is drawn alone (gnuplot warned of an empty data set before).
  EXPECT_THAT(kinematics, HasSubstr("plot 'data/grf_vertical_r.dat' using 1:2 with lines"));
}

TEST(GaitPlots, CoordinateTitlesNameTheSideAndTheJointsMoment) {
  EXPECT_EQ(coordinate_title("knee_angle_r"), "knee angle (right)");
  EXPECT_EQ(coordinate_title("knee_angle_r", true), "knee moment (right)");
  EXPECT_EQ(coordinate_title("hip_flexion_l", true), "hip flexion moment (left)");
  EXPECT_EQ(coordinate_title("lumbar_extension"), "lumbar extension");
  EXPECT_EQ(axis_label("N·m/kg"), "moment [N·m/kg]");
  EXPECT_EQ(axis_label("furlong"), "[furlong]");
}

}  // namespace
}  // namespace gaitopt
