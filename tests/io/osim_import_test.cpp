// Importing the OpenSim models of the shared data: sizes, mass properties and joint frames
// against docs/formulation.md §2.1 and §3.1, and messages for what is not imported.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "core/common/error.hpp"
#include "core/io/osim_import.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

std::string model_path(const std::string& name) { return testing::shared_data() + "/models/" + name; }

#define REQUIRE_MODEL(file) GAITOPT_REQUIRE_SHARED(model_path(file))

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
  // Muscles are imported (docs/formulation.md §2.5 parameters); contacts are reported, not dropped.
  ASSERT_EQ(imp.muscles.size(), 18u);
  const auto soleus = std::find_if(imp.muscles.begin(), imp.muscles.end(), [](const Muscle& mu) { return mu.name == "soleus_r"; });
  ASSERT_NE(soleus, imp.muscles.end());
  EXPECT_NEAR(soleus->parameters.max_isometric_force, 5137, 1e-9);
  EXPECT_NEAR(soleus->parameters.tendon_slack_length, 0.24085275562, 1e-6);
  EXPECT_NEAR(soleus->parameters.max_contraction_velocity, 10 * soleus->parameters.optimal_fiber_length, 1e-12);
  // Contacts (docs/formulation.md §2.2) and the lumbar actuator.
  ASSERT_EQ(imp.contacts.size(), 4u);
  const ContactSphere& heel = imp.contacts[0];
  EXPECT_EQ(heel.name, "contactHeel_r");
  EXPECT_EQ(m.bodies[heel.body].name, "calcn_r");
  EXPECT_NEAR(heel.center.x, 0.031307527581931796, 1e-15);
  EXPECT_NEAR(heel.radius, 0.035, 1e-15);
  EXPECT_NEAR(heel.parameters.stiffness, 3067776, 1e-6);
  EXPECT_NEAR(heel.normal.y, 1.0, 1e-12);  // ground y up
  EXPECT_NEAR(heel.normal.x, 0.0, 1e-12);
  ASSERT_EQ(imp.actuators.size(), 1u);
  EXPECT_EQ(m.coordinates[imp.actuators[0].coordinate].name, "lumbar");
  EXPECT_EQ(imp.actuators[0].max_control, 150);
  for (const auto& msg : imp.messages) EXPECT_NE(msg.type, "SmoothSphereHalfSpaceForce");
}

TEST(OsimImport, Subject3dHas29DegreesOfFreedom) {
  REQUIRE_MODEL("subject1_3d.osim");
  const OsimImport imp = import_osim(model_path("subject1_3d.osim"));
  EXPECT_EQ(imp.format, "3.x");
  EXPECT_EQ(imp.model.coordinates.size(), 37u);
  EXPECT_EQ(imp.model.dofs().size(), 29u);
  EXPECT_EQ(imp.model.bodies.size(), 20u);  // ground is not a body
  EXPECT_EQ(imp.model.body_index("ground"), -1);
  EXPECT_NEAR(total_mass(imp.model), 62.0, 1e-3);
  const Joint& ankle_l = joint(imp.model, "ankle_l");
  EXPECT_NEAR(ankle_l.axes[0].axis.x, 0.10501355, 1e-8);  // docs/formulation.md §3.1
  const Joint& hip_l = joint(imp.model, "hip_l");
  EXPECT_NEAR(hip_l.axes[1].axis.x, -1.0, 1e-12);
}

// The message the import gives for components of `type`, or "".
std::string message_for(const OsimImport& imp, const std::string& type) {
  for (const auto& m : imp.messages) {
    if (m.type == type && m.component.empty()) return m.what;
  }
  return "";
}

TEST(OsimImport, Falisse2022Has31DegreesOfFreedom) {
  REQUIRE_MODEL("Falisse_et_al_2022.osim");
  const OsimImport imp = import_osim(model_path("Falisse_et_al_2022.osim"));
  EXPECT_EQ(imp.format, "4.x");
  EXPECT_EQ(imp.model.bodies.size(), 20u);
  EXPECT_EQ(imp.model.dofs().size(), 31u);
  EXPECT_EQ(imp.muscles.size(), 92u);  // the <defaults> template is not a muscle
  EXPECT_EQ(imp.contacts.size(), 12u);
  // The 8 arm ActivationCoordinateActuators, with their parameters (file lines 10319–10430).
  ASSERT_EQ(imp.actuators.size(), 8u);
  const CoordinateActuatorSpec& arm = imp.actuators[0];
  EXPECT_EQ(arm.name, "actuator_arm_flex_r");
  EXPECT_EQ(imp.model.coordinates[arm.coordinate].name, "arm_flex_r");
  EXPECT_EQ(arm.optimal_force, 150);
  EXPECT_TRUE(arm.activation_dynamics);
  EXPECT_EQ(arm.activation_time_constant, 0.035000000000000003);
  EXPECT_EQ(arm.default_activation, 0);
  EXPECT_EQ(arm.min_control, -1);
  EXPECT_EQ(arm.max_control, 1);
  EXPECT_EQ(imp.model.coordinates[imp.actuators[7].coordinate].name, "elbow_flex_l");
  EXPECT_EQ(message_for(imp, "ActivationCoordinateActuator"), "");
  EXPECT_THAT(message_for(imp, "Thelen2003Muscle"),
              ::testing::HasSubstr("92 muscle(s) imported as De Groote et al. 2016 muscles"));
}

// The 2022 model's toes have principal moments 6.9e-5, 1.38e-4, 6.89e-4 kg·m² (Izz above the
// sum of the other two): imported as the closest rigid body's, Izz kept and Ixx, Iyy raised by
// half the excess each, with a warning that gives both inertias and the change.
TEST(OsimImport, Falisse2022ToesGetARigidBodysInertia) {
  REQUIRE_MODEL("Falisse_et_al_2022.osim");
  const OsimImport imp = import_osim(model_path("Falisse_et_al_2022.osim"));
  const double Ixx = 6.8896770091018202e-05, Iyy = 0.0001377935401820364, Izz = 0.00068896770091018207;
  const double half_excess = (Izz - Ixx - Iyy) / 2;
  for (const char* name : {"toes_r", "toes_l"}) {
    const int b = imp.model.body_index(name);
    ASSERT_GE(b, 0) << name;
    const Mat3<double>& I = imp.model.bodies[b].inertia;
    EXPECT_NEAR(I.m[0][0], Ixx + half_excess, 1e-15) << name;
    EXPECT_NEAR(I.m[1][1], Iyy + half_excess, 1e-15) << name;
    EXPECT_EQ(I.m[2][2], Izz) << name;
    EXPECT_EQ(I.m[0][1], 0) << name;
    EXPECT_EQ(I.m[0][2], 0) << name;
    EXPECT_EQ(I.m[1][2], 0) << name;
    EXPECT_NEAR(I.m[2][2], I.m[0][0] + I.m[1][1], 1e-18) << name;  // flat: on the boundary
    std::string warning;
    for (const auto& m : imp.messages) {
      if (m.component == name) warning = m.what;
    }
    EXPECT_THAT(warning, ::testing::HasSubstr("[6.88968e-05 0.000137794 0.000688968 0 0 0] kg·m² is no "
                                              "rigid body's"));
    EXPECT_THAT(warning, ::testing::HasSubstr("0.000688968 > 6.88968e-05 + 0.000137794"));
    EXPECT_THAT(warning, ::testing::HasSubstr("[0.000310035 0.000378932 0.000688968 0 0 0] (Ixx +0.000241, "
                                              "Iyy +0.000241;"));
  }
  // Every other body is kept bit for bit: the talus's three equal moments, the calcaneus's.
  EXPECT_EQ(imp.model.bodies[imp.model.body_index("calcn_r")].inertia.m[0][0], 0.00096455478127425477);
  EXPECT_EQ(imp.model.bodies[imp.model.body_index("talus_r")].inertia.m[2][2], 0.00068896770091018207);
  int warnings = 0;
  for (const auto& m : imp.messages) warnings += m.type == "Body";
  EXPECT_EQ(warnings, 2);
}

// OpenSim's generic models: knees whose translations are SimmSplines of the knee angle.
TEST(OsimImport, Gait10dof18muscHasSplineKneesAndMillardMuscles) {
  REQUIRE_MODEL("gait10dof18musc.osim");
  const OsimImport imp = import_osim(model_path("gait10dof18musc.osim"));
  const MultibodyModel& m = imp.model;
  EXPECT_EQ(imp.format, "4.x");
  EXPECT_EQ(m.bodies.size(), 12u);
  EXPECT_EQ(m.dofs().size(), 10u);
  EXPECT_NEAR(total_mass(m), 75.1646, 1e-4);
  EXPECT_EQ(imp.muscles.size(), 18u);
  EXPECT_EQ(imp.actuators.size(), 0u);
  EXPECT_EQ(imp.contacts.size(), 0u);
  const Joint& knee = joint(m, "knee_r");
  ASSERT_EQ(knee.axes[3].function.kind, AxisFunction::Kind::kSpline);
  ASSERT_EQ(knee.axes[4].function.kind, AxisFunction::Kind::kSpline);
  EXPECT_EQ(m.coordinates[knee.axes[3].function.coordinate].name, "knee_angle_r");
  EXPECT_TRUE(m.coordinates[knee.axes[3].function.coordinate].rotational);  // the angle drives them
  // The file's knots (line 911): x from −2.0944, y(x_0) = −0.0032.
  EXPECT_EQ(knee.axes[3].function.spline.x().size(), 12u);
  EXPECT_EQ(knee.axes[3].function.spline.x()[0], -2.0944);
  EXPECT_EQ(knee.axes[3].function.spline.value(-2.0944), -0.0032);
  EXPECT_EQ(knee.axes[4].function.spline.y().back(), -0.396);
  const auto soleus = std::find_if(imp.muscles.begin(), imp.muscles.end(), [](const Muscle& mu) { return mu.name == "soleus_r"; });
  ASSERT_NE(soleus, imp.muscles.end());
  EXPECT_EQ(soleus->type, "Millard2012EquilibriumMuscle");
  EXPECT_GT(soleus->parameters.max_isometric_force, 0);
  EXPECT_GT(soleus->parameters.optimal_fiber_length, 0);
  EXPECT_GT(soleus->parameters.tendon_slack_length, 0);
  const std::string note = message_for(imp, "Millard2012EquilibriumMuscle");
  EXPECT_THAT(note, ::testing::HasSubstr("18 muscle(s) imported as De Groote et al. 2016 muscles"));
  EXPECT_THAT(note, ::testing::HasSubstr("curves become De Groote's"));
  EXPECT_THAT(note, ::testing::HasSubstr("not used: ActiveForceLengthCurve, FiberForceLengthCurve"));
  EXPECT_THAT(note, ::testing::HasSubstr("deactivation_time_constant"));
}

TEST(OsimImport, Gait2392HasSplineKneesAndThelenMuscles) {
  REQUIRE_MODEL("gait2392_thelen2003muscle.osim");
  const OsimImport imp = import_osim(model_path("gait2392_thelen2003muscle.osim"));
  const MultibodyModel& m = imp.model;
  EXPECT_EQ(m.bodies.size(), 12u);
  EXPECT_EQ(m.coordinates.size(), 23u);
  EXPECT_EQ(m.dofs().size(), 23u);
  EXPECT_NEAR(total_mass(m), 75.1646, 1e-4);
  EXPECT_EQ(imp.muscles.size(), 92u);
  EXPECT_EQ(imp.actuators.size(), 0u);
  for (const char* name : {"knee_r", "knee_l"}) {
    const Joint& knee = joint(m, name);
    EXPECT_EQ(knee.axes[3].function.kind, AxisFunction::Kind::kSpline) << name;
    EXPECT_EQ(knee.axes[4].function.kind, AxisFunction::Kind::kSpline) << name;
  }
  EXPECT_THAT(message_for(imp, "Thelen2003Muscle"), ::testing::HasSubstr("92 muscle(s)"));
}

// A MultiplierFunction around a knee spline scales it (a spline is linear in its y values);
// bad spline data is an error naming the file, line and what was expected.
TEST(OsimImport, SplineAxesScaleAndRejectBadKnots) {
  const auto dir = std::filesystem::temp_directory_path() / "gaitopt_osim_spline";
  std::filesystem::create_directories(dir);
  auto model = [&](const std::string& name, const std::string& function) {
    const auto path = (dir / name).string();
    std::ofstream(path)
        << "<OpenSimDocument Version=\"40000\"><Model name=\"m\">\n"
           "<BodySet><objects><Body name=\"a\"><mass>1</mass><inertia>1 1 1 0 0 0</inertia></Body></objects></BodySet>\n"
           "<JointSet><objects><CustomJoint name=\"j\"><socket_parent_frame>/ground</socket_parent_frame>\n"
           "<socket_child_frame>/bodyset/a</socket_child_frame><coordinates><Coordinate name=\"q\"/></coordinates>\n"
           "<SpatialTransform><TransformAxis name=\"rotation1\"><coordinates>q</coordinates><axis>0 0 1</axis>\n"
           "<LinearFunction name=\"function\"><coefficients>1 0</coefficients></LinearFunction></TransformAxis>\n"
           "<TransformAxis name=\"translation1\"><coordinates>q</coordinates><axis>1 0 0</axis>\n"
        << function
        << "</TransformAxis></SpatialTransform></CustomJoint></objects></JointSet></Model></OpenSimDocument>\n";
    return path;
  };
  const std::string knots = "<x>-1 0 0.5 1.5</x><y>0.1 0.3 -0.2 0.4</y>";
  const OsimImport plain = import_osim(model("plain.osim", "<SimmSpline name=\"function\">" + knots + "</SimmSpline>\n"));
  const OsimImport scaled = import_osim(model("scaled.osim", "<MultiplierFunction name=\"function\"><function>"
                                              "<NaturalCubicSpline name=\"function\">" + knots +
                                              "</NaturalCubicSpline></function><scale>1.25</scale></MultiplierFunction>\n"));
  const SimmSpline& a = plain.model.joints[0].axes[3].function.spline;
  const SimmSpline& b = scaled.model.joints[0].axes[3].function.spline;
  ASSERT_EQ(scaled.model.joints[0].axes[3].function.kind, AxisFunction::Kind::kSpline);
  for (double v = -1.5; v <= 2.0; v += 0.05) EXPECT_NEAR(b.value(v), 1.25 * a.value(v), 1e-15) << v;
  EXPECT_EQ(b.value(0.5), 1.25 * -0.2);
  try {
    import_osim(model("bad.osim", "<SimmSpline name=\"function\"><x>0 1 1</x><y>0 1 2</y></SimmSpline>\n"));
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("bad.osim:8: SimmSpline 'function': spline knots must increase"));
  }
  try {
    import_osim(model("gcv.osim", "<GCVSpline name=\"function\"><half_order>3</half_order></GCVSpline>\n"));
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("gcv.osim:7: TransformAxis 'translation1': transform axis function "
                                               "GCVSpline (line 8) is not supported"));
  }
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

#include "core/io/model_file.hpp"

namespace gaitopt {
namespace {

void expect_same(const MultibodyModel& a, const MultibodyModel& b) {
  ASSERT_EQ(a.bodies.size(), b.bodies.size());
  ASSERT_EQ(a.joints.size(), b.joints.size());
  ASSERT_EQ(a.coordinates.size(), b.coordinates.size());
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    EXPECT_EQ(a.bodies[i].name, b.bodies[i].name);
    EXPECT_EQ(a.bodies[i].mass, b.bodies[i].mass);
    EXPECT_EQ(a.bodies[i].com.y, b.bodies[i].com.y);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(a.bodies[i].inertia.m[r][c], b.bodies[i].inertia.m[r][c]);
  }
  for (std::size_t i = 0; i < a.coordinates.size(); ++i) {
    EXPECT_EQ(a.coordinates[i].name, b.coordinates[i].name);
    EXPECT_EQ(a.coordinates[i].locked, b.coordinates[i].locked);
    EXPECT_EQ(a.coordinates[i].range_max, b.coordinates[i].range_max);
    EXPECT_EQ(a.coordinates[i].default_value, b.coordinates[i].default_value);
  }
  for (std::size_t i = 0; i < a.joints.size(); ++i) {
    const Joint &x = a.joints[i], &y = b.joints[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.parent, y.parent);
    EXPECT_EQ(x.child, y.child);
    for (int r = 0; r < 3; ++r) {
      EXPECT_EQ(x.X_PF.p[r], y.X_PF.p[r]);
      for (int c = 0; c < 3; ++c) EXPECT_EQ(x.X_BM.R.m[r][c], y.X_BM.R.m[r][c]);
    }
    for (int k = 0; k < 6; ++k) {
      EXPECT_EQ(x.axes[k].function.kind, y.axes[k].function.kind) << x.name << " axis " << k;
      EXPECT_EQ(x.axes[k].function.coordinate, y.axes[k].function.coordinate);
      if (x.axes[k].function.kind != AxisFunction::Kind::kConstant || x.axes[k].function.coefficients[0] != 0) {
        EXPECT_EQ(x.axes[k].function.coefficients, y.axes[k].function.coefficients);
        EXPECT_EQ(x.axes[k].axis.z, y.axes[k].axis.z);
        EXPECT_EQ(x.axes[k].function.spline.x(), y.axes[k].function.spline.x()) << x.name << " axis " << k;
        EXPECT_EQ(x.axes[k].function.spline.y(), y.axes[k].function.spline.y()) << x.name << " axis " << k;
      }
    }
  }
}

TEST(ModelFile, RoundTripIsExact) {
  GAITOPT_REQUIRE_SHARED(testing::shared_data() + "/models");
  for (const char* file : {"2D_gait.osim", "subject1_3d.osim", "gait10dof18musc.osim", "Falisse_et_al_2022.osim"}) {
    if (!testing::shared_file_present(model_path(file))) continue;
    const OsimImport imp = import_osim(model_path(file));
    const MultibodyModel& m = imp.model;
    const auto out = (std::filesystem::temp_directory_path() / "gaitopt_model_roundtrip.yaml").string();
    write_model_yaml({m, imp.muscles, imp.contacts, imp.actuators}, out, file);
    const ModelFile back = read_model_file(out);
    expect_same(m, back.model);
    ASSERT_EQ(back.contacts.size(), imp.contacts.size());
    for (std::size_t i = 0; i < imp.contacts.size(); ++i) {
      EXPECT_EQ(back.contacts[i].center.y, imp.contacts[i].center.y);
      EXPECT_EQ(back.contacts[i].parameters.stiffness, imp.contacts[i].parameters.stiffness);
    }
    ASSERT_EQ(back.actuators.size(), imp.actuators.size());
    for (std::size_t i = 0; i < imp.actuators.size(); ++i) {
      EXPECT_EQ(back.actuators[i].activation_dynamics, imp.actuators[i].activation_dynamics);
      EXPECT_EQ(back.actuators[i].activation_time_constant, imp.actuators[i].activation_time_constant);
      EXPECT_EQ(back.actuators[i].default_activation, imp.actuators[i].default_activation);
      EXPECT_EQ(back.actuators[i].optimal_force, imp.actuators[i].optimal_force);
    }
    // The same body poses (spline knees included) at random coordinates in and beyond the knots.
    for (int trial = 0; trial < 5; ++trial) {
      std::mt19937 pose_rng(trial);
      std::vector<double> c;
      for (std::size_t i = 0; i < m.coordinates.size(); ++i) c.push_back(std::uniform_real_distribution<double>(-2.5, 1.0)(pose_rng));
      std::vector<Mat3<double>> Ra, Rb;
      std::vector<Vec3<double>> pa, pb;
      body_poses(m, c, Ra, pa);
      body_poses(back.model, c, Rb, pb);
      for (std::size_t b = 0; b < pa.size(); ++b) {
        for (int r = 0; r < 3; ++r) EXPECT_EQ(pa[b][r], pb[b][r]) << file << " body " << b;
      }
    }
    // Muscles: the same parameters and the same lengths at random poses.
    ASSERT_EQ(back.muscles.size(), imp.muscles.size());
    std::mt19937 rng(5);
    std::vector<double> q;
    for (const auto& c : m.coordinates) {
      q.push_back(std::max(c.range_min, std::min(c.range_max, std::uniform_real_distribution<double>(-0.6, 0.6)(rng))));
    }
    for (std::size_t i = 0; i < imp.muscles.size(); ++i) {
      EXPECT_EQ(back.muscles[i].name, imp.muscles[i].name);
      EXPECT_EQ(back.muscles[i].parameters.tendon_slack_length, imp.muscles[i].parameters.tendon_slack_length);
      EXPECT_EQ(muscle_tendon_length(back.model, back.muscles[i], q), muscle_tendon_length(m, imp.muscles[i], q))
          << imp.muscles[i].name;
    }
  }
}

TEST(ModelFile, ShippedModelsMatchAFreshImport) {
  GAITOPT_REQUIRE_SHARED(testing::shared_data() + "/models");
  for (const auto& [file, shipped] : {std::pair{"2D_gait.osim", "gait2d.yaml"}, std::pair{"subject1_3d.osim", "subject1_3d.yaml"},
                                      std::pair{"gait10dof18musc.osim", "gait10dof18musc.yaml"}}) {
    if (!testing::shared_file_present(model_path(file))) continue;
    expect_same(import_osim(model_path(file)).model,
                read_model_yaml(testing::source_dir() + "/data/models/" + shipped));
  }
}

TEST(ModelFile, ErrorsNameTheKey) {
  const auto dir = std::filesystem::temp_directory_path() / "gaitopt_model_errors";
  std::filesystem::create_directories(dir);
  const auto f = (dir / "m.yaml").string();
  std::ofstream(f) << "name: m\ngravity: [0, -9.81, 0]\nbodies:\n  - {name: a, mass: 1, com: [0, 0], inertia: [1, 1, 1, 0, 0, 0]}\n";
  try {
    read_model_yaml(f);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("m.yaml:4:"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("bodies[0].com: expected a list of 3 numbers, got 2 values"));
  }
}

}  // namespace
}  // namespace gaitopt

namespace gaitopt {
namespace {

// The shipped 2D model with one edit; the error read_model_file gives (or "").
std::string model_error(const std::string& from, const std::string& to) {
  std::ifstream in(testing::source_dir() + "/data/models/gait2d.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const auto at = yaml.find(from);
  if (at == std::string::npos) return "edit not applied: " + from;
  yaml.replace(at, from.size(), to);
  const std::string path = (std::filesystem::temp_directory_path() / "edited_model.yaml").string();
  std::ofstream(path) << yaml;
  try {
    read_model_file(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ModelFile, LoadTimeChecksNameTheComponent) {
  using ::testing::HasSubstr;
  EXPECT_EQ(model_error("", ""), "");  // the shipped model loads
  EXPECT_THAT(model_error("inertia: [0.081492884605030597, 0.081492884605030597, 0.044542759153066699",
                          "inertia: [0.0001, 0.0001, 0.044542759153066699"),
              HasSubstr("bodies[0].inertia: expected principal moments that satisfy the triangle inequality"));
  EXPECT_THAT(model_error("inertia: [0.081492884605030597, 0.081492884605030597, 0.044542759153066699",
                          "inertia: [-0.08, 0.081492884605030597, 0.044542759153066699"),
              HasSubstr("bodies[0].inertia: expected a positive semi-definite inertia"));
  EXPECT_THAT(model_error("range: [-1.0471975511965981, 2.0943951023931948]", "range: [2.0943951023931948, -1.0471975511965981]"),
              HasSubstr("coordinates[3].range: expected [lower, upper] with lower ≤ upper"));
  EXPECT_THAT(model_error("optimal_fiber_length: 0.10905928770854099", "optimal_fiber_length: 0"),
              HasSubstr("muscles[0].optimal_fiber_length: expected a positive value for muscle 'hamstrings_r'"));
  EXPECT_THAT(model_error("max_isometric_force: 2700", "max_isometric_force: 0"),
              HasSubstr("muscles[0].max_isometric_force: expected a positive value"));
  EXPECT_THAT(model_error("parent: ground", "parent: nowhere"), HasSubstr("joints[0].parent"));
}

// Before, any gravity was read: a planar walking model with gravity along x, or in cm/s², was
// solved as given.
TEST(ModelFile, GravityAlongAnotherAxisIsAnErrorAndAnUnusualOneAWarning) {
  using ::testing::HasSubstr;
  const std::string shipped = "gravity: [0, -9.8100000000000005, 0]";
  EXPECT_THAT(model_error(shipped, "gravity: [9.81, 0, 0]"),
              HasSubstr("edited_model.yaml:3:10: gravity: got [9.81, 0, 0], 90° from -y; gaitopt's "
                        "ground is the plane y = 0 with y up"));
  EXPECT_THAT(model_error(shipped, "gravity: [0, 0, -9.81]"), HasSubstr("expected [0, -g, 0]"));
  EXPECT_THAT(model_error(shipped, "gravity: [0, 9.81, 0]"), HasSubstr("180° from -y"));
  // Doubtful but possible (a slope, another planet): the model loads, with a warning that says why.
  for (const auto& [gravity, says] :
       {std::pair{"[0.5, -9.8, 0]", "points 2.9° away from -y"},
        std::pair{"[0, -981, 0]", "a magnitude of 981 m/s², not Earth's 9.78–9.83"},
        std::pair{"[0, -1.62, 0]", "a magnitude of 1.62 m/s²"},
        std::pair{"[0, 0, 0]", "is no gravity"}}) {
    ::testing::internal::CaptureStderr();
    EXPECT_EQ(model_error(shipped, fmt::format("gravity: {}", gravity)), "") << gravity;
    const std::string warning = ::testing::internal::GetCapturedStderr();
    EXPECT_THAT(warning, HasSubstr("gaitopt: warning: "));
    EXPECT_THAT(warning, HasSubstr("edited_model.yaml:3:10: gravity: "));
    EXPECT_THAT(warning, HasSubstr(says));
  }
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(model_error(shipped, "gravity: [0, -9.80665, 0]"), "");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace gaitopt
