// The seed paper's Table 1 and optima (FORMULATION.md §1.8), reproduced by solving the shipped
// specs: sizes for n = 2..10, optimum J* for n = 2..5 (6..10 in scripts/pendulum_table.sh).

#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "core/io/spec.hpp"
#include "core/run/solve_spec.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

namespace fs = std::filesystem;

struct PaperRow {
  int n, variables, equalities;
  double optimum;
};
const PaperRow kTable1[] = {{2, 504, 458, 0.0051309220},   {3, 756, 687, 0.017456555},
                            {4, 1008, 916, 0.053808532},   {5, 1260, 1145, 0.14309353},
                            {6, 1512, 1374, 0.33108517},   {7, 3514, 3178, 0.65160606},
                            {8, 4016, 3632, 1.2247838},    {9, 4518, 4086, 2.1223233},
                            {10, 10020, 9040, 3.5742278}};

std::string spec_path(int n) {
  return testing::source_dir() + "/specs/pendulum/pendulum" + std::to_string(n) + ".yaml";
}

std::string out_dir(const std::string& name) {
  return (fs::temp_directory_path() / "gaitopt_table_test" / name).string();
}

TEST(PaperTable1, ProblemSizes) {
  for (const PaperRow& row : kTable1) {
    const Spec spec = load_spec(spec_path(row.n), {"solver.max_iter=0"});
    const RunOutcome o = solve_spec(spec, out_dir("size" + std::to_string(row.n)), {});
    EXPECT_EQ(o.record.variables, row.variables) << "n=" << row.n;
    EXPECT_EQ(o.record.equality_constraints, row.equalities) << "n=" << row.n;
    EXPECT_EQ(o.record.inequality_constraints, 0);
  }
}

class PaperOptimum : public ::testing::TestWithParam<int> {};

TEST_P(PaperOptimum, FromGuessOne) {
  const PaperRow& row = kTable1[GetParam() - 2];
  const Spec spec = load_spec(spec_path(row.n));
  const std::string dir = out_dir("opt" + std::to_string(row.n));
  const RunOutcome o = solve_spec(spec, dir, {});
  ASSERT_TRUE(o.record.result.success) << o.record.result.status;
  EXPECT_NEAR(o.record.result.objective, row.optimum, 1e-5 * row.optimum);

  // The report exists and carries the stable metrics keys.
  std::ifstream in(fs::path(dir) / "metrics.json");
  const nlohmann::json m = nlohmann::json::parse(in);
  EXPECT_EQ(m["problem"]["variables"], row.variables);
  EXPECT_EQ(m["problem"]["equality_constraints"], row.equalities);
  EXPECT_EQ(m["solver"]["status"], "Solve_Succeeded");
  EXPECT_EQ(m["solver"]["success"], true);
  EXPECT_EQ(m["derivatives"]["backend"], "fd");
  for (const char* key : {"total", "ipopt_other", "nlp_f", "nlp_g", "grad_f", "jac_g", "hess_l", "setup"}) {
    EXPECT_TRUE(m["timing_s"].contains(key)) << key;
  }
  EXPECT_NEAR(m["solver"]["objective"].get<double>(), row.optimum, 1e-5 * row.optimum);
  for (const char* f : {"summary.md", "solution.csv", "coordinates.mot", "ipopt.log"}) {
    EXPECT_TRUE(fs::exists(fs::path(dir) / f)) << f;
  }
}

INSTANTIATE_TEST_SUITE_P(SmallPendulums, PaperOptimum, ::testing::Values(2, 3, 4, 5));

TEST(PaperOptimum, SameOptimumFromThePapersRandomGuesses) {
  const std::string table = testing::shared_data() + "/pendulum/initial_guesses/Pendulum_2dofs_IG.csv";
  if (!fs::exists(table)) GTEST_SKIP() << "shared data not found: " << table;
  for (int guess : {2, 7}) {
    const Spec spec = load_spec(spec_path(2), {"initial_guess.number=" + std::to_string(guess)});
    ASSERT_EQ(spec.guess.file, fs::path(table).lexically_normal().string());
    const RunOutcome o = solve_spec(spec, out_dir("ig" + std::to_string(guess)), {});
    ASSERT_TRUE(o.record.result.success);
    EXPECT_NEAR(o.record.result.objective, kTable1[0].optimum, 1e-5 * kTable1[0].optimum);
  }
}

TEST(PaperOptimum, IntendedScalingReachesTheSameOptimumWhenBoundsAreInactive) {
  // For n <= 8 the quirky bounds are inactive (FORMULATION §1.5): scaling changes only the
  // conditioning, so the optimum is the same.
  const Spec spec = load_spec(spec_path(4), {"ocp.scaling=intended"});
  const RunOutcome o = solve_spec(spec, out_dir("intended4"), {});
  ASSERT_TRUE(o.record.result.success);
  EXPECT_NEAR(o.record.result.objective, kTable1[2].optimum, 1e-5 * kTable1[2].optimum);
}

}  // namespace
}  // namespace gaitopt
