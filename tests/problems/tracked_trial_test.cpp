// The 3D tracking trial (docs/formulation.md §3.6–3.7): sample times, interpolation, ground reaction
// moments by hand, the data-derived bounds and scales against the reference table, and the
// shipped copy of the trial against the shared original.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "core/io/model_file.hpp"
#include "core/problems/tracking3d/tracked_trial.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

struct Coordinates {
  std::vector<std::string> names;
  std::vector<bool> rotational;
};

Coordinates model_coordinates() {
  const ModelFile m = read_model_file(testing::source_dir() + "/data/models/subject1_3d.yaml");
  Coordinates c;
  for (int i : m.model.dofs()) {
    c.names.push_back(m.model.coordinates[i].name);
    c.rotational.push_back(m.model.coordinates[i].rotational);
  }
  return c;
}

std::string data(const std::string& file) {
  return testing::source_dir() + "/data/tracking3d/" + file;
}

TrackedTrial shipped_trial(TrackingSampling sampling, int samples = 50) {
  const Coordinates c = model_coordinates();
  TrialProcessing o;
  o.sampling = sampling;
  return process_trial(read_motion_table(data("ik_gait_1.mot")), read_motion_table(data("id_gait_1.sto")),
                       read_motion_table(data("grf_gait_1.mot")), c.names, c.rotational, samples, o);
}

int index_of(const TrackedTrial& t, const std::string& name) {
  for (std::size_t i = 0; i < t.coordinates.size(); ++i) {
    if (t.coordinates[i] == name) return static_cast<int>(i);
  }
  ADD_FAILURE() << "no coordinate " << name;
  return 0;
}

/// Raw rows of a table by time (to the nearest 0.1 ms).
std::vector<double> row_at(const MotionTable& t, double time) {
  for (const auto& r : t.rows) {
    if (std::abs(r[0] - time) < 5e-5) return r;
  }
  ADD_FAILURE() << t.file << " has no row at " << time;
  return std::vector<double>(t.columns.size());
}

TEST(TrackedTrial, SampleTimesFollowTheChosenSpacing) {
  const TrackedTrial paper = shipped_trial(TrackingSampling::kPaper);
  const TrackedTrial mesh = shipped_trial(TrackingSampling::kMesh);
  ASSERT_EQ(paper.time.size(), 50u);
  ASSERT_EQ(mesh.time.size(), 50u);
  EXPECT_DOUBLE_EQ(paper.time.front(), 3.45);
  EXPECT_NEAR(paper.time.back(), 4.25, 1e-12);            // 0.8/49 spacing reaches the end
  EXPECT_NEAR(paper.time[1] - paper.time[0], 0.8 / 49, 1e-12);
  EXPECT_NEAR(mesh.time[1] - mesh.time[0], 0.016, 1e-12);  // the mesh spacing, h = 0.8/50
  EXPECT_NEAR(mesh.time.back(), 4.25 - 0.016, 1e-12);
}

TEST(TrackedTrial, GeneralizedForcesAreTheInverseDynamicsInterpolatedLinearly) {
  const MotionTable id = read_motion_table(data("id_gait_1.sto"));
  const TrackedTrial mesh = shipped_trial(TrackingSampling::kMesh);
  const TrackedTrial paper = shipped_trial(TrackingSampling::kPaper);
  const int knee = index_of(mesh, "knee_angle_r"), ty = index_of(mesh, "pelvis_ty");
  const int knee_col = id.column("knee_angle_r_moment"), ty_col = id.column("pelvis_ty_force");
  // Mesh sample 5 is t = 3.53 s, a row of the file (to round-off in 3.45 + 5·0.016).
  EXPECT_NEAR(mesh.generalized_force[5][knee], row_at(id, 3.53)[knee_col], 1e-12);
  // Paper sample 1 is t = 3.45 + 0.8/49 = 3.466327 s, between the rows at 3.46 and 3.47.
  const double t = 3.45 + 0.8 / 49, w = (t - 3.46) / 0.01;
  const std::vector<double> a = row_at(id, 3.46), b = row_at(id, 3.47);
  EXPECT_NEAR(paper.generalized_force[1][ty], (1 - w) * a[ty_col] + w * b[ty_col], 1e-9);
  EXPECT_NEAR(paper.generalized_force[1][knee], (1 - w) * a[knee_col] + w * b[knee_col], 1e-12);
}

TEST(TrackedTrial, GroundReactionMomentsAboutTheOriginByHand) {
  const MotionTable grf = read_motion_table(data("grf_gait_1.mot"));
  const TrackedTrial mesh = shipped_trial(TrackingSampling::kMesh);
  // Mesh sample 30: t = 3.93 s (right mid-stance), a row of the 1 kHz file; the right plate
  // is '1_ground_'.
  const std::vector<double> r = row_at(grf, 3.93);
  auto v = [&](const std::string& c) { return r[grf.column(c)]; };
  const double fx = v("1_ground_force_vx"), fy = v("1_ground_force_vy"), fz = v("1_ground_force_vz");
  const double px = v("1_ground_force_px"), py = v("1_ground_force_py"), pz = v("1_ground_force_pz");
  const double ty = v("1_ground_torque_y");
  ASSERT_GT(fy, 500.0) << "the right foot should be loaded at 3.93 s";
  EXPECT_DOUBLE_EQ(mesh.grf[30][0], fx);
  EXPECT_DOUBLE_EQ(mesh.grf[30][1], fy);
  EXPECT_DOUBLE_EQ(mesh.grf[30][2], fz);
  EXPECT_NEAR(mesh.grm[30][0], py * fz - pz * fy, 1e-9);
  EXPECT_NEAR(mesh.grm[30][1], pz * fx - px * fz + ty, 1e-9);
  EXPECT_NEAR(mesh.grm[30][2], px * fy - py * fx, 1e-9);
  EXPECT_GT(std::abs(mesh.grm[30][0]), 10.0);  // a moment arm of the COP, not zeros
  // The left plate is 'ground_' (index 3..5).
  EXPECT_DOUBLE_EQ(mesh.grf[30][4], v("ground_force_vy"));
}

TEST(TrackedTrial, CoordinatesAreFilteredRadians) {
  const MotionTable ik = read_motion_table(data("ik_gait_1.mot"));
  const TrackedTrial mesh = shipped_trial(TrackingSampling::kMesh);
  const int hip = index_of(mesh, "hip_flexion_r"), tx = index_of(mesh, "pelvis_tx");
  const std::vector<double> r = row_at(ik, 3.69);  // mesh sample 15
  // A 6 Hz low-pass of a 100 Hz walking trial stays within a fraction of a degree of the data.
  EXPECT_NEAR(mesh.q[15][hip], r[ik.column("hip_flexion_r")] * M_PI / 180, 0.5 * M_PI / 180);
  EXPECT_NE(mesh.q[15][hip], r[ik.column("hip_flexion_r")] * M_PI / 180);  // but it is filtered
  EXPECT_NEAR(mesh.q[15][tx], r[ik.column("pelvis_tx")], 1e-3);            // metres, not radians
}

TEST(TrackedTrial, BoundsAndScalesMatchTheReferenceTable) {
  const std::string file = testing::shared_data() + "/tracking3d/bounds_scaling.csv";
  GAITOPT_REQUIRE_SHARED(file);
  const TrackedTrial t = shipped_trial(TrackingSampling::kPaper);
  std::ifstream in(file);
  int compared = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#' || line.rfind("quantity", 0) == 0) continue;
    std::stringstream ss(line);
    std::string quantity, index, name, lo, hi, scale;
    std::getline(ss, quantity, ',');
    std::getline(ss, index, ',');
    std::getline(ss, name, ',');
    std::getline(ss, lo, ',');
    std::getline(ss, hi, ',');
    std::getline(ss, scale, ',');
    const double L = std::stod(lo), U = std::stod(hi), S = std::stod(scale);
    if (quantity == "GRF" || quantity == "GRM") {
      const int i = std::stoi(index) - 1;
      const double ours = quantity == "GRF" ? t.grf_scale[i] : t.grm_scale[i];
      EXPECT_NEAR(ours, S, 1e-6 * S) << quantity << " " << name;
      ++compared;
      continue;
    }
    const TrackedCoordinateBounds& b = t.bounds[index_of(t, name)];
    // q and q̇ to 1e-6 of the scale; q̈ (differentiated twice, then filtered) to 1e-3.
    const double tol = quantity == "Qdotdots" ? 1e-3 : 1e-6;
    if (quantity == "Qs") {
      EXPECT_NEAR(b.q_lower, L, tol * S) << name;
      EXPECT_NEAR(b.q_upper, U, tol * S) << name;
      EXPECT_NEAR(b.q_scale, S, tol * S) << name;
    } else if (quantity == "Qdots") {
      EXPECT_NEAR(b.qdot_lower, L, tol * S) << name;
      EXPECT_NEAR(b.qdot_upper, U, tol * S) << name;
      EXPECT_NEAR(b.qdot_scale, S, tol * S) << name;
    } else if (quantity == "Qdotdots") {
      EXPECT_NEAR(b.qddot_lower, L, tol * S) << name;
      EXPECT_NEAR(b.qddot_upper, U, tol * S) << name;
      EXPECT_NEAR(b.qddot_scale, S, tol * S) << name;
    } else {
      ADD_FAILURE() << "unknown quantity " << quantity;
    }
    ++compared;
  }
  EXPECT_EQ(compared, 3 * 29 + 12);
}

TEST(TrackedTrial, ShippedCopyGivesTheSameNumbersAsTheSharedTrial) {
  const std::string dir = testing::shared_data() + "/experimental/subject1/";
  GAITOPT_REQUIRE_SHARED(dir + "GRF_gait_1.mot");
  const Coordinates c = model_coordinates();
  TrialProcessing o;
  o.sampling = TrackingSampling::kPaper;
  const TrackedTrial theirs = process_trial(
      read_motion_table(dir + "IK_gait_1.mot"), read_motion_table(dir + "ID_gait_1.sto"),
      read_motion_table(dir + "GRF_gait_1.mot"), c.names, c.rotational, 50, o);
  const TrackedTrial ours = shipped_trial(TrackingSampling::kPaper);
  EXPECT_EQ(ours.q, theirs.q);
  EXPECT_EQ(ours.generalized_force, theirs.generalized_force);
  EXPECT_EQ(ours.grf, theirs.grf);
  EXPECT_EQ(ours.grm, theirs.grm);
  EXPECT_EQ(ours.grf_scale, theirs.grf_scale);  // the trimmed GRF rows hold the file's extremes
}

TEST(TrackedTrial, ErrorsNameTheFileAndWhatIsMissing) {
  const Coordinates c = model_coordinates();
  const MotionTable ik = read_motion_table(data("ik_gait_1.mot"));
  const MotionTable id = read_motion_table(data("id_gait_1.sto"));
  const MotionTable grf = read_motion_table(data("grf_gait_1.mot"));
  TrialProcessing late;
  late.window_start = 4.0;
  late.window_end = 5.0;
  try {
    process_trial(ik, id, grf, c.names, c.rotational, 50, late);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("ik_gait_1.mot: the tracking window [4, 5] s is not inside"),
              std::string::npos) << e.what();
  }
  std::vector<std::string> names = c.names;
  names[3] = "pelvis_txx";
  try {
    process_trial(ik, id, grf, names, c.rotational, 50, TrialProcessing{});
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no column for pelvis_txx"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gaitopt

namespace gaitopt {
namespace {

// A coordinate the IK holds constant (lumbar_rotation at 0 in every row; mtp, commonly) gets
// bounds and scales from its value and the stated margins, never a zero range and a NaN
// scale. Before: bounds [−0, 0], scale 0, and IPOPT stopped at iteration 0 on NaN.
TEST(TrackedTrial, AConstantCoordinateGetsItsValuePlusTheMarginNotAnEmptyRange) {
  const Coordinates c = model_coordinates();
  MotionTable ik = read_motion_table(data("ik_gait_1.mot"));
  const int col = ik.column("lumbar_rotation");
  ASSERT_GE(col, 0);
  for (auto& row : ik.rows) row[col] = 0.0;
  const TrackedTrial t = process_trial(ik, read_motion_table(data("id_gait_1.sto")),
                                       read_motion_table(data("grf_gait_1.mot")), c.names,
                                       c.rotational, 10, TrialProcessing{});
  const TrackedCoordinateBounds& b = t.bounds[index_of(t, "lumbar_rotation")];
  EXPECT_NEAR(b.q_lower, -kConstantRotation.q, 1e-12);
  EXPECT_NEAR(b.q_upper, kConstantRotation.q, 1e-12);
  EXPECT_NEAR(b.q_scale, kConstantRotation.q, 1e-12);
  EXPECT_NEAR(b.qdot_upper - b.qdot_lower, 2 * kConstantRotation.qdot, 1e-9);
  EXPECT_NEAR(b.qddot_upper - b.qddot_lower, 2 * kConstantRotation.qddot, 1e-9);
  for (const TrackedCoordinateBounds& any : t.bounds) {
    for (double v : {any.q_lower, any.q_upper, any.q_scale, any.qdot_scale, any.qddot_scale}) {
      EXPECT_TRUE(std::isfinite(v));
    }
    EXPECT_GT(any.q_scale, 0);
    EXPECT_GT(any.qdot_scale, 0);
    EXPECT_GT(any.qddot_scale, 0);
  }
  ASSERT_EQ(t.notes.size(), 1u);
  EXPECT_NE(t.notes[0].find("lumbar_rotation is near-constant"), std::string::npos) << t.notes[0];

  // A moving coordinate keeps the paper's rule: its range widened by its own width.
  const TrackedTrial shipped = shipped_trial(TrackingSampling::kMesh, 10);
  EXPECT_TRUE(shipped.notes.empty());
  const TrackedCoordinateBounds& moving = shipped.bounds[index_of(shipped, "lumbar_rotation")];
  EXPECT_GT(moving.q_upper - moving.q_lower, 3 * 4 * M_PI / 180);
}

// A NaN in a column the problem uses names the file, the row and the column.
TEST(TrackedTrial, ANotANumberInTheDataNamesItsRowAndColumn) {
  const Coordinates c = model_coordinates();
  MotionTable ik = read_motion_table(data("ik_gait_1.mot"));
  ik.rows[4][ik.column("knee_angle_r")] = NAN;
  try {
    process_trial(ik, read_motion_table(data("id_gait_1.sto")), read_motion_table(data("grf_gait_1.mot")),
                  c.names, c.rotational, 10, TrialProcessing{});
    FAIL() << "accepted a NaN";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("row 5 of column 'knee_angle_r' is nan"), std::string::npos) << e.what();
  }
}

// tracking.columns: a coordinate read from a column of another name, in the IK and the ID.
TEST(TrackedTrial, AMappedColumnIsReadForItsCoordinate) {
  const Coordinates c = model_coordinates();
  MotionTable ik = read_motion_table(data("ik_gait_1.mot")), id = read_motion_table(data("id_gait_1.sto"));
  const TrackedTrial plain = shipped_trial(TrackingSampling::kMesh, 10);
  for (auto& name : ik.columns) {
    if (name == "knee_angle_r") name = "knee_r_flexion";
  }
  for (auto& name : id.columns) {
    if (name == "knee_angle_r_moment") name = "knee_r_flexion_moment";
  }
  TrialProcessing o;
  EXPECT_THROW(process_trial(ik, id, read_motion_table(data("grf_gait_1.mot")), c.names, c.rotational, 10, o),
               Error);
  o.columns["knee_angle_r"] = "knee_r_flexion";
  const TrackedTrial mapped =
      process_trial(ik, id, read_motion_table(data("grf_gait_1.mot")), c.names, c.rotational, 10, o);
  const int k = index_of(mapped, "knee_angle_r");
  for (int s = 0; s < 10; ++s) {
    EXPECT_EQ(mapped.q[s][k], plain.q[s][k]);
    EXPECT_EQ(mapped.generalized_force[s][k], plain.generalized_force[s][k]);
  }
}

}  // namespace
}  // namespace gaitopt
