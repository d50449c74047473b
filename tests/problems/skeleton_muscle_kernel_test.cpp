// The 2D subject's skeleton + contact + muscle kernel: every backend agrees (codegen = vm
// exactly, adolc to round-off, fd to its truncation error), including the Lagrangian Hessian.

#include <gtest/gtest.h>

#include <random>

#include "core/io/model_file.hpp"
#include "core/io/surrogate_file.hpp"
#include "core/ocp/kernel_structure.hpp"
#include "core/problems/musculoskeletal/skeleton_muscle_kernel.hpp"
#include "core/solve/adolc_backend.hpp"
#include "core/solve/derivative_backend.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

// One prepared KernelDerivatives per backend name (fd always with default options).
struct PreparedBackends {
  std::vector<std::unique_ptr<DerivativeBackend>> backends;
  std::vector<std::unique_ptr<KernelDerivatives>> d;
  PreparedBackends(const std::vector<std::string>& names, const Kernel& kernel,
                   const KernelStructure& s, const BackendOptions& o) {
    for (const auto& n : names) {
      backends.push_back(make_derivative_backend(*enum_from_name<DerivativeMethod>(n),
                                                 n == "fd" ? BackendOptions{} : o));
      EXPECT_EQ(backends.back()->name(), n) << n << " ran as " << backends.back()->name();
      d.push_back(backends.back()->prepare(kernel, s));
    }
  }
  /// Every backend's outputs g[b] and Jacobian nonzeros j[b] at x.
  void evaluate(const std::vector<double>& x, int n_out, int nnz,
                std::vector<std::vector<double>>& g, std::vector<std::vector<double>>& j) {
    g.assign(d.size(), std::vector<double>(n_out));
    j.assign(d.size(), std::vector<double>(nnz));
    for (std::size_t b = 0; b < d.size(); ++b) {
      double f;
      d[b]->values(x.data(), nullptr, g[b].data(), &f);
      d[b]->jacobian(x.data(), nullptr, j[b].data());
    }
  }
};

/// Outputs within 1e-10 relative of backend `ref`; Jacobians within tolerance(name),
/// normwise against the reference's largest entry.
template <class Tolerance>
void expect_agreement(const std::vector<std::string>& names, std::size_t ref,
                      const std::vector<std::vector<double>>& g,
                      const std::vector<std::vector<double>>& j, Tolerance tolerance) {
  double jscale = 1;
  for (double v : j[ref]) jscale = std::max(jscale, std::abs(v));
  for (std::size_t b = 0; b < names.size(); ++b) {
    if (b == ref) continue;
    for (std::size_t i = 0; i < g[ref].size(); ++i) {
      EXPECT_NEAR(g[b][i], g[ref][i], 1e-10 * std::max(1.0, std::abs(g[ref][i]))) << names[b] << " out " << i;
    }
    double worst = 0;
    for (std::size_t k = 0; k < j[ref].size(); ++k) worst = std::max(worst, std::abs(j[b][k] - j[ref][k]));
    EXPECT_LT(worst / jscale, tolerance(names[b])) << names[b] << " jacobian (normwise)";
  }
}

TEST(SkeletonMuscleKernel, Gait2dBackendsAgree) {
  const ModelFile model = read_model_file(testing::source_dir() + "/data/models/gait2d.yaml");
  const SkeletonMuscleKernel kernel(
      "gait2d_dynamics", model,
      read_surrogates_yaml(testing::source_dir() + "/data/surrogates/gait2d.yaml", model.model));
  EXPECT_EQ(kernel.n_in(), 3 * 10 + 3 * 18);
  EXPECT_EQ(kernel.n_out(), 10 + 18);
  const KernelStructure s = analyze_structure(kernel);
  BackendOptions o;
  o.exact_hessian = true;
  o.codegen.cache_dir = (std::filesystem::temp_directory_path() / "gaitopt_msk_cache").string();
  std::vector<std::string> names{"codegen", "vm", "fd"};
  if (adolc_available()) names.push_back("adolc");
  PreparedBackends prepared(names, kernel, s, o);
  auto& d = prepared.d;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 3; ++trial) {
    // A plausible state: pelvis about 0.9 m up so that the feet are near the ground.
    std::vector<double> x(kernel.n_in());
    for (int k = 0; k < 30; ++k) x[k] = 0.3 * u(rng);
    x[1] = 0.5 * u(rng);   // pelvis_tx
    x[2] = 0.9 + 0.05 * u(rng);  // pelvis_ty
    for (int k = 30; k < 30 + 18; ++k) x[k] = 0.5 + 0.4 * u(rng);       // activations
    for (int k = 48; k < 48 + 18; ++k) x[k] = 0.5 + 0.4 * u(rng);       // tendon forces
    for (int k = 66; k < 66 + 18; ++k) x[k] = 2 * u(rng);               // their rates
    std::vector<std::vector<double>> g, j;
    prepared.evaluate(x, kernel.n_out(), s.jacobian.nnz(), g, j);
    expect_agreement(names, 1, g, j, [](const std::string& n) {
      return n == "fd" ? 1e-5 : (n == "codegen" ? 1e-13 : 1e-11);
    });
    // Lagrangian Hessians of the exact backends.
    std::vector<double> lambda(kernel.n_out());
    for (double& l : lambda) l = u(rng);
    const Sparsity& hp = *d[0]->hessian_structure();
    std::vector<double> h0(hp.nnz()), h1(hp.nnz());
    d[0]->hessian(x.data(), nullptr, 1.0, lambda.data(), h0.data());
    d[1]->hessian(x.data(), nullptr, 1.0, lambda.data(), h1.data());
    for (int k = 0; k < hp.nnz(); ++k) EXPECT_NEAR(h0[k], h1[k], 1e-12 * std::max(1.0, std::abs(h1[k])));
    if (names.size() > 3) {
      ASSERT_EQ(d[3]->hessian_structure()->nnz(), hp.nnz());
      std::vector<double> ha(hp.nnz());
      d[3]->hessian(x.data(), nullptr, 1.0, lambda.data(), ha.data());
      double scale = 1, worst = 0;
      for (int k = 0; k < hp.nnz(); ++k) scale = std::max(scale, std::abs(h1[k])), worst = std::max(worst, std::abs(ha[k] - h1[k]));
      EXPECT_LT(worst / scale, 1e-10) << "adolc hessian (normwise)";
    }
  }
  for (const auto& b : prepared.backends) {
    for (const auto& note : b->notes()) RecordProperty(b->name(), note);
  }
}

// The 3D subject (29 DOF, 92 muscles) with two contact spheres per foot borrowed from the 2D
// model: codegen (compiled in memory by libtcc, seconds instead of gcc's half minute) and ADOL-C
// equal the interpreter, forward differences agree to their truncation error.
TEST(SkeletonMuscleKernel, Subject3dWithContactBackendsAgree) {
  ModelFile model = read_model_file(testing::source_dir() + "/data/models/subject1_3d.yaml");
  const ModelFile gait2d = read_model_file(testing::source_dir() + "/data/models/gait2d.yaml");
  auto body_index = [](const MultibodyModel& m, const std::string& name) {
    for (std::size_t b = 0; b < m.bodies.size(); ++b) {
      if (m.bodies[b].name == name) return static_cast<int>(b);
    }
    return -1;
  };
  for (ContactSphere c : gait2d.contacts) {
    c.body = body_index(model.model, gait2d.model.bodies[c.body].name);
    ASSERT_GE(c.body, 0);
    model.contacts.push_back(c);
  }
  const SkeletonMuscleKernel kernel(
      "subject1_3d_dynamics", model,
      read_surrogates_yaml(testing::source_dir() + "/data/surrogates/subject1_3d.yaml", model.model));
  const int nd = static_cast<int>(model.model.dofs().size()), nm = static_cast<int>(model.muscles.size());
  ASSERT_EQ(nd, 29);
  ASSERT_EQ(nm, 92);
  const KernelStructure s = analyze_structure(kernel);
  BackendOptions o;
  o.codegen.compiler = "libtcc";
  o.codegen.cache_dir = (std::filesystem::temp_directory_path() / "gaitopt_msk_cache").string();
  std::vector<std::string> names{"vm", "codegen", "fd"};
  if (adolc_available()) names.push_back("adolc");
  PreparedBackends prepared(names, kernel, s, o);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> x(kernel.n_in());
  for (int k = 0; k < 3 * nd; ++k) x[k] = 0.2 * u(rng);
  for (int k = 0; k < nd; ++k) {
    if (model.model.coordinates[model.model.dofs()[k]].name == "pelvis_ty") x[k] = 0.93;
  }
  for (int k = 3 * nd; k < 3 * nd + 2 * nm; ++k) x[k] = 0.5 + 0.4 * u(rng);  // a, F̃_T
  for (int k = 3 * nd + 2 * nm; k < kernel.n_in(); ++k) x[k] = 2 * u(rng);     // dF̃_T/dt
  std::vector<std::vector<double>> g, j;
  prepared.evaluate(x, kernel.n_out(), s.jacobian.nnz(), g, j);
  double contact_load = 0;
  for (int i = 0; i < nd; ++i) contact_load = std::max(contact_load, std::abs(g[0][i]));
  EXPECT_GT(contact_load, 10.0);  // forces and torques of a loaded skeleton, not zeros
  expect_agreement(names, 0, g, j, [](const std::string& n) { return n == "fd" ? 1e-5 : 1e-11; });
}

}  // namespace
}  // namespace gaitopt
