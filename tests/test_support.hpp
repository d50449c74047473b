#pragma once
// Helpers shared by the tests: small problems and dense finite differences.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "core/ocp/radau_transcription.hpp"
#include "core/problems/pendulum/pendulum_guess.hpp"
#include "core/problems/pendulum/pendulum_problem.hpp"

namespace gaitopt::testing {

/// A pendulum with the paper's links and a smooth synthetic perturbation.
inline PendulumOptions pendulum_options(int n, PendulumScaling scaling = PendulumScaling::kPaper) {
  PendulumOptions o;
  o.dofs = n;
  o.links = paper_pendulum_links(n);
  o.scaling = scaling;
  for (int i = 0; i <= 100; ++i) {
    o.perturbation_time.push_back(0.01 * i);
    o.perturbation_value.push_back(0.3 * std::sin(7.0 * 0.01 * i));
  }
  return o;
}

/// Central differences of f: R^n → R^m at x (dense, m × n, row-major).
inline std::vector<double> dense_jacobian(
    const std::function<void(const double*, double*)>& f, std::vector<double> x, int m,
    double h = 1e-6) {
  const int n = static_cast<int>(x.size());
  std::vector<double> J(static_cast<std::size_t>(m) * n), plus(m), minus(m);
  for (int c = 0; c < n; ++c) {
    const double x0 = x[c];
    x[c] = x0 + h;
    f(x.data(), plus.data());
    x[c] = x0 - h;
    f(x.data(), minus.data());
    x[c] = x0;
    for (int r = 0; r < m; ++r) J[static_cast<std::size_t>(r) * n + c] = (plus[r] - minus[r]) / (2 * h);
  }
  return J;
}

inline std::vector<double> random_vector(int n, std::mt19937& rng, double lo = -1, double hi = 1) {
  std::uniform_real_distribution<double> d(lo, hi);
  std::vector<double> v(n);
  for (double& x : v) x = d(rng);
  return v;
}

/// gaitopt's source tree (for specs and data) and the shared reference data.
inline std::string source_dir() { return GAITOPT_TEST_SOURCE_DIR; }

/// A file's whole text ("" when it cannot be read).
inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
/// The id of a process that has ended (a child that exited and was reaped): what a killed
/// writer's temporary files are named with.
inline long ended_process_id() {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  int status = 0;
  waitpid(child, &status, 0);
  return child;
}

/// Whether process `pid` has ended (gone, or a zombie no one has reaped yet).
inline bool process_has_ended(long pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!std::getline(stat, text)) return true;
  const auto paren = text.rfind(')');
  return paren != std::string::npos && paren + 2 < text.size() && text[paren + 2] == 'Z';
}

inline std::string shared_data() {
  if (const char* env = std::getenv("GAITOPT_SHARED_DATA")) return env;
  return source_dir() + "/../shared/data";
}

/// True under CI (CI=true), where missing shared data is a failure, not a skip.
inline bool running_under_ci() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string(ci) == "true";
}

/// For shared data needed inside a loop over files: true when `path` exists; otherwise a
/// failure under CI, else a note naming the file, and the loop goes on with the next one.
inline bool shared_file_present(const std::string& path) {
  if (std::filesystem::exists(path)) return true;
  if (running_under_ci()) {
    ADD_FAILURE() << "shared data missing: " << path;
  } else {
    std::printf("note: shared data not found, its checks skipped: %s\n", path.c_str());
  }
  return false;
}

}  // namespace gaitopt::testing

/// Skips the test when `path` (shared reference data) does not exist — fails instead under CI.
#define GAITOPT_REQUIRE_SHARED(path) \
  GAITOPT_REQUIRE(std::filesystem::exists(path), "shared data " + std::string(path))

/// Skips the test when `available` is false (a backend or tool gaitopt was built or set up
/// without) — fails instead under CI, where setup installs everything.
#define GAITOPT_REQUIRE(available, what)                                                    \
  do {                                                                                      \
    if (!(available)) {                                                                     \
      if (::gaitopt::testing::running_under_ci()) FAIL() << "missing under CI: " << (what); \
      GTEST_SKIP() << "not available: " << (what);                                          \
    }                                                                                       \
  } while (0)
