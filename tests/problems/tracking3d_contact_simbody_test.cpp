// Oracle test: the 3D tracking problem's twelve foot spheres (at random calibrated positions and
// radii) against Simbody's SmoothSphereHalfSpaceForce on the same 29-DOF skeleton, at random
// states near the measured gait: every sphere's force, and the feet's GRF and GRM about the
// ground origin. With the paper's plain min() in the friction law, as Simbody computes it.

#include <gtest/gtest.h>

#include <random>

#include "core/io/model_file.hpp"
#include "core/io/motion_file.hpp"
#include "core/io/surrogate_file.hpp"
#include "core/problems/tracking3d/tracking3d_problem.hpp"
#include "tests/dynamics/simbody_contact_oracle.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

TEST(Tracking3dContactVsSimbody, TwelveCalibratedSpheresAtRandomStates) {
  const std::string dir = testing::source_dir() + "/data/";
  const ModelFile model = read_model_file(dir + "models/subject1_3d.yaml");
  TrialProcessing processing;
  TrackedTrial trial = process_trial(read_motion_table(dir + "tracking3d/ik_gait_1.mot"),
                                     read_motion_table(dir + "tracking3d/id_gait_1.sto"),
                                     read_motion_table(dir + "tracking3d/grf_gait_1.mot"),
                                     Tracking3dProblem::dof_names(model),
                                     Tracking3dProblem::dof_rotational(model), 10, processing);
  Tracking3dOptions options;
  options.spheres = paper_foot_spheres();
  options.contact.paper_friction_min = true;  // Simbody's plain min
  const std::vector<std::vector<double>> samples = trial.q;
  const Tracking3dProblem p(model, read_surrogates_yaml(dir + "surrogates/subject1_3d.yaml", model.model),
                            std::move(trial), options);
  const OcpDescription& d = p.description();
  ASSERT_EQ(d.n_parameters, 18);
  ASSERT_EQ(p.model().contacts.size(), 12u);

  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1, 1);
  int loaded = 0;
  for (int trial_no = 0; trial_no < 10; ++trial_no) {
    // Calibrated parameters anywhere within their bounds.
    std::vector<double> params(d.n_parameters);
    for (int i = 0; i < d.n_parameters; ++i) {
      params[i] = d.p_bounds.lower[i] + (0.5 + 0.5 * u(rng)) * (d.p_bounds.upper[i] - d.p_bounds.lower[i]);
    }
    const std::vector<SphereGeometry<double>> spheres = p.sphere_geometry(params.data());
    // A measured pose, perturbed, lowered so that the feet press into the ground.
    std::vector<double> x(d.nx, 0.0), uu(d.nu, 0.0), q(p.n_dof()), qd(p.n_dof());
    const std::vector<double>& pose = samples[trial_no % samples.size()];
    for (int k = 0; k < p.n_dof(); ++k) {
      q[k] = pose[k] + 0.03 * u(rng);
      if (p.trial().coordinates[k] == "pelvis_ty") q[k] -= 0.02 + 0.01 * u(rng);
      qd[k] = 0.5 * u(rng);
      x[p.x_q(k)] = q[k];
      x[p.x_qdot(k)] = qd[k];
    }
    const TrackingMeshOutputs<double> ours =
        p.evaluate_mesh(x.data(), uu.data(), params.data(), static_cast<const double*>(nullptr),
                        static_cast<double*>(nullptr));

    std::vector<ContactSphere> spheres_now = p.model().contacts;
    for (std::size_t i = 0; i < spheres_now.size(); ++i) {
      spheres_now[i].center = spheres[i].center;
      spheres_now[i].radius = spheres[i].radius;
    }
    const std::vector<testing::OracleContactForce> theirs =
        testing::simbody_contact_forces(p.model().model, spheres_now, q, qd);
    double grf[6] = {0}, grm[6] = {0};
    for (std::size_t i = 0; i < theirs.size(); ++i) {
      const Vec3<double>& f = theirs[i].force_G;
      const double scale = std::max(1.0, std::sqrt(dot(f, f)));
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(ours.contacts[i].force_G[a], f[a], 1e-9 * scale) << "sphere " << i << " axis " << a;
      }
      const int side = p.sphere_is_right(static_cast<int>(i)) ? 0 : 3;
      for (int a = 0; a < 3; ++a) {
        grf[side + a] += f[a];
        grm[side + a] += theirs[i].moment_about_origin_G[a];
      }
      loaded += f[1] > 10;
    }
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR(ours.grf[i], grf[i], 1e-9 * std::max(1.0, std::abs(grf[i]))) << "GRF " << i;
      EXPECT_NEAR(ours.grm[i], grm[i], 1e-9 * std::max(1.0, std::abs(grm[i]))) << "GRM " << i;
    }
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GT(loaded, 20);  // spheres in contact, not a test of zeros
}

}  // namespace
}  // namespace gaitopt
