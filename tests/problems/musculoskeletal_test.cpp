// The musculoskeletal parts the problems share (core/problems/musculoskeletal): the feet and
// their loads, the left–right symmetry of a gait cycle in 3D, the guess rows.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.hpp"
#include "core/problems/musculoskeletal/feet.hpp"
#include "core/problems/musculoskeletal/gait_cycle.hpp"
#include "core/problems/musculoskeletal/muscle_driven_layout.hpp"

namespace gaitopt {
namespace {

using ::testing::HasSubstr;

ModelFile two_feet_and_a_trunk() {
  ModelFile m;
  for (const char* name : {"pelvis", "calcn_r", "toes_r", "calcn_l", "toes_l"}) {
    Body b;
    b.name = name;
    b.mass = 10;
    m.model.bodies.push_back(b);
  }
  return m;
}

TEST(Feet, SpheresAreUnderTheFootOfTheirBodysSide) {
  ModelFile m = two_feet_and_a_trunk();
  const std::vector<FootSphere> right{{"heel", "calcn_r", {0.01, -0.02, 0.03}, 0.032},
                                      {"toe", "toes_r", {0.05, -0.02, -0.01}, 0.02}};
  m = with_mirrored_foot_spheres(m, right, SmoothContactParameters{}, "test");
  ASSERT_EQ(m.contacts.size(), 4u);
  EXPECT_EQ(m.contacts[2].name, "heel_l");
  EXPECT_EQ(m.model.bodies[m.contacts[3].body].name, "toes_l");
  EXPECT_DOUBLE_EQ(m.contacts[2].center.z, -0.03);  // mirrored through the sagittal plane
  const Feet feet = feet_of(m);
  EXPECT_EQ(feet.sides, (std::vector<std::string>{"r", "l"}));
  EXPECT_EQ(feet.foot_of_sphere, (std::vector<int>{0, 0, 1, 1}));
  EXPECT_EQ(feet.twin(0), 1);
  EXPECT_EQ(feet.twin(1), 0);
  EXPECT_DOUBLE_EQ(m.model.total_mass(), 50.0);
  EXPECT_THAT(
      [&] {
        try {
          with_mirrored_foot_spheres(m, {{"x", "heel_r", {}, 0.01}}, {}, "problemx");
        } catch (const Error& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      HasSubstr("problemx: contact sphere 'x' is on body 'heel_r', which the model does not have"));
}

TEST(Feet, EachFootSumsItsSpheresAndItsLoadIsEquivalentAtTheCentreOfPressure) {
  Feet feet;
  feet.sides = {"r", "l"};
  feet.foot_of_sphere = {0, 1, 0, -1};
  std::vector<ContactForce<double>> c(4);
  c[0].force_G = {10, 300, -5};
  c[0].point_G = {0.2, -0.001, 0.1};
  c[1].force_G = {-3, 40, 2};
  c[1].point_G = {0.7, 0.002, -0.1};
  c[2].force_G = {4, 200, 1};
  c[2].point_G = {0.35, 0.0, 0.12};
  c[3].force_G = {1000, 1000, 1000};  // under no foot
  double force[6], moment[6];
  sum_foot_loads(feet, c, force, moment);
  EXPECT_DOUBLE_EQ(force[0], 14);
  EXPECT_DOUBLE_EQ(force[1], 500);
  EXPECT_DOUBLE_EQ(force[4], 40);
  const Vec3<double> m0 = cross(c[0].point_G, c[0].force_G) + cross(c[2].point_G, c[2].force_G);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(moment[a], m0[a], 1e-12);
  // OpenSim's form: the force at the centre of pressure on the ground plus a free torque about
  // the vertical has the same moment about the origin.
  const FootLoad l = foot_load({force[0], force[1], force[2]}, {moment[0], moment[1], moment[2]});
  EXPECT_DOUBLE_EQ(l.cop.y, 0.0);
  EXPECT_DOUBLE_EQ(l.torque.x, 0.0);
  EXPECT_DOUBLE_EQ(l.torque.z, 0.0);
  const Vec3<double> back = cross(l.cop, l.force) + l.torque;
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(back[a], moment[a], 1e-12);
  EXPECT_GT(l.cop.x, 0.2);
  EXPECT_LT(l.cop.x, 0.35);
  // A foot in the air: its force at the origin with the whole moment.
  const FootLoad air = foot_load({1, 5, 0}, {0.3, 0.2, 0.1});
  EXPECT_DOUBLE_EQ(air.cop.x, 0.0);
  EXPECT_DOUBLE_EQ(air.torque.z, 0.1);
  const FootLoad seen = mirrored_sagittally(l);
  EXPECT_DOUBLE_EQ(seen.force.z, -l.force.z);
  EXPECT_DOUBLE_EQ(seen.cop.z, -l.cop.z);
  EXPECT_DOUBLE_EQ(seen.torque.y, -l.torque.y);
}

TEST(GaitCycle, TwinsAreFoundByTheirSideAndAMissingOneIsNamed) {
  EXPECT_EQ(twin_indices({"pelvis_tx", "hip_r", "hip_l"}, "coordinate", "p"),
            (std::vector<int>{0, 2, 1}));
  try {
    twin_indices({"knee_r"}, "coordinate", "predictive3d");
    ADD_FAILURE() << "knee_r has no twin";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("predictive3d: coordinate 'knee_r' has no twin 'knee_l'"));
  }
}

// A 3D half cycle: the mirror negates the lateral DOF and the lateral components of the loads
// and swaps the arm actuators.
TEST(GaitCycle, The3dMirrorReflectsLateralQuantities) {
  BilateralSymmetry sym;
  sym.dof_twin = {0, 1, 3, 2};  // forward x, pelvis list, hip_r, hip_l
  sym.dof_sign = {1, -1, 1, 1};
  sym.muscle_twin = {1, 0};
  sym.foot_twin = {1, 0};
  sym.actuator_twin = {1, 0};
  sym.forward_dof = 0;
  sym.sagittal_mirror = true;
  GaitSamples half;
  const int N = 4;
  for (int k = 0; k < N; ++k) {
    half.time.push_back(0.1 * k);
    const std::vector<double> q{0.3 * k, 0.05, 0.2, -0.1};
    half.q.push_back(q);
    half.qdot.push_back(q);
    half.qddot.push_back(q);
    half.torque.push_back(q);
    // Right foot loaded from row 1 (heel strike there), left foot before.
    const FootLoad right{{1, k >= 1 ? 600.0 : 0.0, 7}, {0.3 * k, 0, 0.1}, {0, 2, 0}};
    const FootLoad left{{2, k < 1 ? 500.0 : 0.0, -3}, {0.3 * k, 0, -0.1}, {0, -1, 0}};
    half.feet.push_back({right, left});
    half.activation.push_back({0.2, 0.4});
    half.excitation.push_back({0.2, 0.4});
    half.tendon_force.push_back({0.2, 0.4});
    half.actuator_activation.push_back({0.6, 0.7});
    half.actuator_excitation.push_back({0.6, 0.7});
  }
  const GaitCycle c = reconstruct_gait_cycle(sym, half, 1.2, 0.4, 70);
  ASSERT_TRUE(c.heel_strike_found);
  EXPECT_EQ(c.heel_strike_index, 1);
  // Row N − 1 is the half cycle's row 0 mirrored.
  const int r = N - 1;
  EXPECT_DOUBLE_EQ(c.samples.q[r][1], -0.05);
  EXPECT_DOUBLE_EQ(c.samples.q[r][2], -0.1);
  EXPECT_DOUBLE_EQ(c.samples.activation[r][0], 0.4);
  EXPECT_DOUBLE_EQ(c.samples.actuator_activation[r][0], 0.7);
  const FootLoad& right = c.samples.feet[r][0];  // the left foot's, seen in the mirror
  EXPECT_DOUBLE_EQ(right.force.y, 500.0);
  EXPECT_DOUBLE_EQ(right.force.z, 3.0);
  EXPECT_DOUBLE_EQ(right.cop.z, 0.1);
  EXPECT_DOUBLE_EQ(right.torque.y, 1.0);
  // One stride forward, from the heel strike's position (row 1: x = 0.3).
  EXPECT_NEAR(right.cop.x, 1.2 - 0.3, 1e-12);
  EXPECT_NEAR(c.samples.q[r][0], 1.2 - 0.3, 1e-12);
  EXPECT_NEAR(c.stride_length, 2.4, 1e-12);
}

TEST(MuscleDrivenLayout, GuessRowsGoWhereTheLayoutSays) {
  const MuscleDrivenLayout layout(2, 3, 1);
  MuscleDrivenRows rows{{{1, 2, 3}, {4, 5, 6}}, {{7, 8, 9}, {10, 11, 12}}, {{13, 14, 15}, {16, 17, 18}},
                        {}, {}, {}, {}, 0.3, 0.4};
  rows.set_muscles(2, 0.1, 0.01);
  rows.activation[1][1] = 0.9;
  const OcpGuess g = layout.guess_intervals(rows);
  ASSERT_EQ(g.states.size(), 8u);  // 4 points per interval; the final mesh state is the caller's
  ASSERT_EQ(g.controls.size(), 2u);
  EXPECT_EQ(g.states[4], g.states[7]);
  EXPECT_DOUBLE_EQ(g.states[5][layout.x_activation(1)], 0.9);
  EXPECT_DOUBLE_EQ(g.states[4][layout.x_q(2)], 6);
  EXPECT_DOUBLE_EQ(g.states[4][layout.x_qdot(0)], 10);
  EXPECT_DOUBLE_EQ(g.states[0][layout.x_actuator(0)], 0.3);
  EXPECT_DOUBLE_EQ(g.controls[1][layout.u_qddot(1)], 17);
  EXPECT_DOUBLE_EQ(g.controls[0][layout.u_tendon_force_rate(1)], 0.01);
  EXPECT_DOUBLE_EQ(g.controls[0][layout.u_excitation(0)], 0.4);
  EXPECT_EQ(layout.guess_state(rows, 1), g.states[4]);
}

}  // namespace
}  // namespace gaitopt
