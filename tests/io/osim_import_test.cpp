// Importing the OpenSim models of the shared data: sizes, mass properties and joint frames
// against FORMULATION.md §2.1 and §3.1, and messages for what is not imported.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "core/common/error.hpp"
#include "core/io/osim_import.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

std::string model_path(const std::string& name) { return testing::shared_data() + "/models/" + name; }

#define REQUIRE_MODEL(file)                                                        \
  if (!std::filesystem::exists(model_path(file))) {                               \
    GTEST_SKIP() << "shared model not found: " << model_path(file);               \
  }

double total_mass(const MultibodyModel& m) {
  double s = 0;
  for (const auto& b : m.bodies) s += b.mass;
  return s;
}

const Joint& joint(const MultibodyModel& m, const std::string& name) {
  for (const auto& j : m.joints) {
    if (j.name == name) return j;
  }
  throw std::runtime_error("no joint " + name);
}

TEST(OsimImport, Gait2dMatchesTheFormulation) {
  REQUIRE_MODEL("2D_gait.osim");
  const OsimImport imp = import_osim(model_path("2D_gait.osim"));
  const MultibodyModel& m = imp.model;
  EXPECT_EQ(imp.format, "4.x");
  EXPECT_EQ(m.dofs().size(), 10u);
  EXPECT_NEAR(total_mass(m), 62.0, 1e-6);
  EXPECT_NEAR(m.bodies[m.body_index("pelvis")].mass, 9.7143336091724, 1e-9);
  EXPECT_NEAR(m.bodies[m.body_index("torso")].com.y, 0.309037, 1e-9);
  EXPECT_NEAR(m.bodies[m.body_index("calcn_r")].inertia.m[2][2], 0.00282476757373175, 1e-12);
  const Joint& hip_l = joint(m, "hip_l");
  EXPECT_NEAR(hip_l.X_PF.p.z, -0.0823306940058688, 1e-12);
  EXPECT_EQ(m.bodies[hip_l.parent].name, "pelvis");
  const Joint& pelvis = joint(m, "groundPelvis");
  EXPECT_EQ(pelvis.parent, -1);
  EXPECT_FALSE(m.coordinates[pelvis.axes[3].function.coordinate].rotational);  // pelvis_tx
  // The muscles and contacts are reported, not silently dropped.
  bool muscles = false;
  for (const auto& msg : imp.messages) muscles |= msg.type == "DeGrooteFregly2016Muscle";
  EXPECT_TRUE(muscles);
}

TEST(OsimImport, Subject3dHas29DegreesOfFreedom) {
  REQUIRE_MODEL("subject1_3d.osim");
  const OsimImport imp = import_osim(model_path("subject1_3d.osim"));
  EXPECT_EQ(imp.format, "3.x");
  EXPECT_EQ(imp.model.coordinates.size(), 37u);
  EXPECT_EQ(imp.model.dofs().size(), 29u);
  EXPECT_NEAR(total_mass(imp.model), 62.0, 1e-3);
  const Joint& ankle_l = joint(imp.model, "ankle_l");
  EXPECT_NEAR(ankle_l.axes[0].axis.x, 0.10501355, 1e-8);  // FORMULATION §3.1
  const Joint& hip_l = joint(imp.model, "hip_l");
  EXPECT_NEAR(hip_l.axes[1].axis.x, -1.0, 1e-12);
}

TEST(OsimImport, Falisse2022Has31DegreesOfFreedom) {
  REQUIRE_MODEL("Falisse_et_al_2022.osim");
  const OsimImport imp = import_osim(model_path("Falisse_et_al_2022.osim"));
  EXPECT_EQ(imp.format, "4.x");
  EXPECT_EQ(imp.model.dofs().size(), 31u);
}

TEST(OsimImport, ErrorsNameFileLineAndComponent) {
  const auto dir = std::filesystem::temp_directory_path() / "gaitopt_osim_test";
  std::filesystem::create_directories(dir);
  const auto bad = (dir / "bad.osim").string();
  std::ofstream(bad) << "<OpenSimDocument Version=\"40000\"><Model name=\"m\">\n"
                        "<BodySet><objects><Body name=\"a\"><mass>1</mass><inertia>1 1 1 0 0 0</inertia></Body></objects></BodySet>\n"
                        "<JointSet><objects>\n<BallJoint name=\"j\"><socket_parent_frame>/ground</socket_parent_frame>"
                        "<socket_child_frame>/bodyset/a</socket_child_frame></BallJoint>\n</objects></JointSet></Model></OpenSimDocument>\n";
  try {
    import_osim(bad);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("bad.osim:4: BallJoint 'j': joint type BallJoint is not supported"));
  }
  std::ofstream(dir / "broken.osim") << "<OpenSimDocument><Model>\n<oops></Model>";
  EXPECT_THROW(import_osim((dir / "broken.osim").string()), Error);
}

}  // namespace
}  // namespace gaitopt
