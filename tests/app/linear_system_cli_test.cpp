// The KKT system as the report shows it: MUMPS's factorizations and solves counted through
// gaitopt's dmumps_c, the METIS ordering handed to MUMPS, the BLAS chosen per run, and the
// Hessian modes.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "tests/app/cli_support.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::CliRun;
using testing::gaitopt;

std::string pendulum(int n) {
  return testing::source_dir() + "/specs/pendulum/pendulum" + std::to_string(n) + ".yaml";
}
std::string tmp(const std::string& name) {
  return (fs::temp_directory_path() / "gaitopt_linear_system_test" / name).string();
}
using testing::metrics;

const std::string kOpenblasFolder = "/usr/lib/x86_64-linux-gnu/openblas-serial";

TEST(LinearSystem, FactorizationsAndSolvesAreCountedInTheReport) {
  const std::string out = tmp("counts");
  const CliRun r = gaitopt("solve " + pendulum(4) + " -q -o " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json m = metrics(out);
  const nlohmann::json& ls = m["linear_system"];
  const int iterations = m["solver"]["iterations"];
  // One analysis for the one structure; IPOPT factorizes at least once per iteration (and at
  // the start) and solves at least once per factorization.
  EXPECT_EQ(ls["analyses"], 1);
  EXPECT_GE(ls["factorizations"].get<int>(), iterations + 1);
  EXPECT_LE(ls["factorizations"].get<int>(), 10 * (iterations + 1));
  EXPECT_GE(ls["solves"].get<int>(), ls["factorizations"].get<int>());
  EXPECT_NEAR(ls["factorizations_per_iteration"].get<double>(),
              ls["factorizations"].get<double>() / iterations, 1e-12);
  // Factors hold at least the matrix's diagonal: the KKT rows of the 4-DOF pendulum.
  const int kkt_rows = m["problem"]["ipopt_variables"].get<int>() +
                       m["problem"]["equality_constraints"].get<int>();
  EXPECT_GE(ls["factor_entries"].get<long long>(), kkt_rows);
  EXPECT_GT(ls["factor_flops"].get<double>(), 0);
  // The MUMPS parts are parts of IPOPT's own time.
  const double parts = ls["analysis_cpu_s"].get<double>() + ls["factorization_cpu_s"].get<double>() +
                       ls["solve_cpu_s"].get<double>();
  EXPECT_LE(parts, m["timing_s"]["ipopt_other"].get<double>() + 1e-3);
  EXPECT_NE(ls["ordering"], "metis");
  const std::string md = testing::read_text((fs::path(out) / "summary.md").string());
  EXPECT_THAT(md, HasSubstr(fmt::format("| {} |", ls["factorizations"].get<int>())));
  EXPECT_THAT(md, HasSubstr("KKT factorizations: "));
  EXPECT_THAT(md, HasSubstr("| KKT ordering | automatic |"));
}

TEST(LinearSystem, MetisOrderingReachesMumpsAndTheSameOptimum) {
  std::map<std::string, nlohmann::json> runs;
  for (const std::string ordering : {"automatic", "metis"}) {
    const std::string out = tmp("ordering_" + ordering);
    const CliRun r =
        gaitopt("solve " + pendulum(5) + " -q -o " + out + " --set solver.ordering=" + ordering);
    ASSERT_EQ(r.code, 0) << r.output;
    runs[ordering] = metrics(out);
  }
  // MUMPS reports the user-given ordering as used, and its factors differ from SCOTCH's/AMF's.
  EXPECT_EQ(runs["metis"]["linear_system"]["ordering"], "metis");
  EXPECT_EQ(runs["metis"]["solver"]["ordering"], "metis");
  EXPECT_NE(runs["automatic"]["linear_system"]["ordering"], "metis");
  EXPECT_NE(runs["metis"]["linear_system"]["factor_entries"],
            runs["automatic"]["linear_system"]["factor_entries"]);
  const double a = runs["automatic"]["solver"]["objective"], b = runs["metis"]["solver"]["objective"];
  EXPECT_NEAR(a, b, 1e-6 * a);
}

TEST(LinearSystem, TheReportNamesTheBlasThatRan) {
  const std::string out = tmp("blas_reference");
  // A process started on OpenBLAS restarts itself on the reference BLAS (the default).
  const std::string env =
      fs::exists(kOpenblasFolder) ? "LD_LIBRARY_PATH=" + kOpenblasFolder : std::string();
  const CliRun r = gaitopt("solve " + pendulum(2) + " -q -o " + out, env);
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json b = metrics(out)["solver"]["blas"];
  EXPECT_EQ(b["requested"], "reference");
  EXPECT_EQ(b["family"], "reference");
  EXPECT_THAT(b["library"].get<std::string>(), HasSubstr("/blas/libblas.so"));
  EXPECT_EQ(b["threads"], 1);
  EXPECT_THAT(testing::read_text((fs::path(out) / "summary.md").string()),
              HasSubstr("| BLAS | reference BLAS (Netlib), 1 thread"));
}

TEST(LinearSystem, OpenblasIsOneSettingAwayAndReachesTheSameOptimum) {
  if (!fs::exists(kOpenblasFolder)) {
    const CliRun r = gaitopt("solve " + pendulum(2) + " -q -o " + tmp("blas_missing") +
                             " --set solver.blas=openblas");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr("solver.blas: 'openblas' needs Debian's libopenblas0-serial"));
  }
  GAITOPT_REQUIRE(fs::exists(kOpenblasFolder), "OpenBLAS (libopenblas0-serial)");
  std::map<std::string, double> objective;
  for (const std::string blas : {"reference", "openblas"}) {
    const std::string out = tmp("blas_" + blas + "_4");
    const CliRun r =
        gaitopt("solve " + pendulum(4) + " -q -o " + out + " --set solver.blas=" + blas);
    ASSERT_EQ(r.code, 0) << r.output;
    const nlohmann::json m = metrics(out);
    EXPECT_EQ(m["solver"]["blas"]["family"], blas);
    objective[blas] = m["solver"]["objective"];
  }
  EXPECT_NEAR(objective["openblas"], objective["reference"], 1e-6 * objective["reference"]);
  // blas: system takes what the loader gives: no restart.
  const std::string out = tmp("blas_system");
  const CliRun r = gaitopt("solve " + pendulum(2) + " -q -o " + out + " --set solver.blas=system",
                           "LD_LIBRARY_PATH=" + kOpenblasFolder);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(metrics(out)["solver"]["blas"]["family"], "openblas");
}

TEST(LinearSystem, HessianModesReachTheSameOptimum) {
  // hessian: objective hands IPOPT the objective's exact Hessian without the constraints'
  // curvature: a different Newton matrix (other iterates) that still converges on the
  // pendulum, whose optimum it must not change.
  std::map<std::string, nlohmann::json> runs;
  for (const std::string mode : {"exact", "objective"}) {
    const std::string out = tmp("hessian_" + mode);
    const CliRun r = gaitopt("solve " + pendulum(4) + " -q -o " + out + " --set solver.hessian=" +
                             mode + " --set solver.ipopt.print_user_options=yes");
    ASSERT_EQ(r.code, 0) << r.output;
    runs[mode] = metrics(out);
    EXPECT_GT(runs[mode]["calls"]["hess_l"].get<int>(), 0) << mode;
    EXPECT_THAT(testing::read_text((fs::path(out) / "ipopt.log").string()),
                HasSubstr("hessian_approximation = exact")) << mode;
  }
  const double a = runs["exact"]["solver"]["objective"], b = runs["objective"]["solver"]["objective"];
  EXPECT_NEAR(a, b, 1e-6 * a);
  EXPECT_NE(runs["exact"]["solver"]["iterations"], runs["objective"]["solver"]["iterations"]);
}

}  // namespace
}  // namespace gaitopt
