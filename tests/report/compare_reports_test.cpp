// gaitopt compare's rules (docs/compare.md) on metrics.json files written here.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <tuple>

#include <nlohmann/json.hpp>

#include "core/common/error.hpp"
#include "core/report/compare_reports.hpp"

namespace gaitopt {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using Verdict = MetricDiff::Verdict;

// A converged run's metrics.json, with the keys write_metrics_json writes.
nlohmann::json base_metrics() {
  return nlohmann::json::parse(R"({
    "problem": {"name": "pendulum2", "variables": 504, "fixed_variables": 4, "ipopt_variables": 500,
                "equality_constraints": 458, "inequality_constraints": 0, "jacobian_nonzeros": 2000},
    "solver": {"status": "Solve_Succeeded", "success": true, "iterations": 100, "objective": 1.0,
               "inf_pr": 1e-9, "inf_du": 1e-8, "linear_solver": "mumps", "hessian": "exact"},
    "derivatives": {"backend": "codegen"},
    "timing_s": {"total": 1.0, "ipopt_other": 0.5, "nlp_f": 0.1, "nlp_g": 0.1, "grad_f": 0.1,
                 "jac_g": 0.1, "hess_l": 0.1, "setup": 0.2, "wall": 1.1},
    "results": {"speed_m_per_s": 1.2, "curves": {"hip": {"r2": 0.9, "rmse": 5.0, "unit": "deg"}},
                "tracking": {"r2_mean": 0.95, "r2_sd": 0.17}},
    "spec": "x.yaml", "spec_hash": "abc", "notes": []
  })");
}

std::string dir(const std::string& name) { return (fs::temp_directory_path() / "compare" / name).string(); }

// Writes a report folder holding `m` as its metrics.json; returns the folder.
std::string report(const std::string& name, const nlohmann::json& m) {
  const fs::path d = dir(name);
  fs::create_directories(d);
  std::ofstream(d / "metrics.json") << m.dump(2);
  return d.string();
}

Comparison compare(const nlohmann::json& a, const nlohmann::json& b, const CompareOptions& o = {}) {
  return compare_reports(report("a", a), report("b", b), o);
}

// The keys of the differing metrics with the given verdict.
std::vector<std::string> keys(const Comparison& c, Verdict v) {
  std::vector<std::string> out;
  for (const MetricDiff& m : c.metrics) {
    if (m.verdict == v) out.push_back(m.key);
  }
  return out;
}

TEST(CompareReports, IdenticalReportsShowNoDifference) {
  const Comparison c = compare(base_metrics(), base_metrics());
  EXPECT_FALSE(c.regressed());
  EXPECT_THAT(c.metrics, IsEmpty());
  ASSERT_EQ(c.runs.size(), 1u);
  EXPECT_THAT(c.markdown(), HasSubstr("No metric differs"));
  EXPECT_THAT(c.markdown(), HasSubstr("Within tolerance"));
}

TEST(CompareReports, ObjectiveJustInsideAndJustOutsideItsTolerance) {
  nlohmann::json b = base_metrics();
  b["solver"]["objective"] = 1.0 + 0.99e-4;
  Comparison c = compare(base_metrics(), b);
  EXPECT_FALSE(c.regressed());
  EXPECT_THAT(keys(c, Verdict::kOk), ElementsAre("solver.objective"));  // differs, but within

  b["solver"]["objective"] = 1.0 + 1.01e-4;
  c = compare(base_metrics(), b);
  EXPECT_TRUE(c.regressed());
  EXPECT_THAT(keys(c, Verdict::kRegressed), ElementsAre("solver.objective"));
  EXPECT_NEAR(*c.metrics[0].relative, 1.01e-4, 1e-12);
  // A lower objective is another optimum as well.
  b["solver"]["objective"] = 1.0 - 1.01e-4;
  EXPECT_TRUE(compare(base_metrics(), b).regressed());

  CompareOptions loose;
  set_compare_tolerance(loose, "objective=1e-3");
  EXPECT_FALSE(compare(base_metrics(), b, loose).regressed());
}

TEST(CompareReports, MoreIterationsBeyondTheToleranceRegressFewerNever) {
  nlohmann::json b = base_metrics();
  b["solver"]["iterations"] = 110;  // exactly +10 %: within
  EXPECT_FALSE(compare(base_metrics(), b).regressed());
  b["solver"]["iterations"] = 111;
  const Comparison c = compare(base_metrics(), b);
  EXPECT_THAT(keys(c, Verdict::kRegressed), ElementsAre("solver.iterations"));
  b["solver"]["iterations"] = 20;
  const Comparison fewer = compare(base_metrics(), b);
  EXPECT_FALSE(fewer.regressed());
  EXPECT_THAT(keys(fewer, Verdict::kOk), ElementsAre("solver.iterations"));
}

TEST(CompareReports, SuccessLostOrAnotherStatusAfterSuccessRegresses) {
  nlohmann::json failed = base_metrics();
  failed["solver"]["success"] = false;
  failed["solver"]["status"] = "Maximum_Iterations_Exceeded";
  const Comparison lost = compare(base_metrics(), failed);
  EXPECT_THAT(keys(lost, Verdict::kRegressed), ElementsAre("solver.success", "solver.status"));
  // Converging where A did not is news, not a regression.
  EXPECT_FALSE(compare(failed, base_metrics()).regressed());

  nlohmann::json acceptable = base_metrics();
  acceptable["solver"]["status"] = "Solved_To_Acceptable_Level";
  EXPECT_THAT(keys(compare(base_metrics(), acceptable), Verdict::kRegressed), ElementsAre("solver.status"));
}

TEST(CompareReports, AnyProblemSizeChangeRegresses) {
  for (const char* key : {"variables", "equality_constraints", "inequality_constraints", "jacobian_nonzeros"}) {
    nlohmann::json b = base_metrics();
    b["problem"][key] = b["problem"][key].get<int>() + 1;
    EXPECT_THAT(keys(compare(base_metrics(), b), Verdict::kRegressed),
                ElementsAre(std::string("problem.") + key));
  }
  nlohmann::json b = base_metrics();
  b["problem"]["fixed_variables"] = 6;  // context only
  const Comparison c = compare(base_metrics(), b);
  EXPECT_FALSE(c.regressed());
  EXPECT_THAT(keys(c, Verdict::kNote), ElementsAre("problem.fixed_variables"));
}

TEST(CompareReports, AnR2DropBeyondTheAbsoluteToleranceRegresses) {
  nlohmann::json b = base_metrics();
  b["results"]["curves"]["hip"]["r2"] = 0.895;  // −0.005: within 0.01
  EXPECT_FALSE(compare(base_metrics(), b).regressed());
  b["results"]["curves"]["hip"]["r2"] = 0.885;  // −0.015
  EXPECT_THAT(keys(compare(base_metrics(), b), Verdict::kRegressed), ElementsAre("results.curves.hip.r2"));
  // Absolute, not relative: −0.015 of 0.9 is 1.7 % relative, within r2=0.02 absolute.
  CompareOptions loose;
  set_compare_tolerance(loose, "r2=0.02");
  EXPECT_FALSE(compare(base_metrics(), b, loose).regressed());

  nlohmann::json mean = base_metrics();
  mean["results"]["tracking"]["r2_mean"] = 0.90;
  EXPECT_THAT(keys(compare(base_metrics(), mean), Verdict::kRegressed),
              ElementsAre("results.tracking.r2_mean"));

  // A higher R², a smaller spread of R² and other results are shown but never regress.
  nlohmann::json other = base_metrics();
  other["results"]["curves"]["hip"]["r2"] = 0.99;
  other["results"]["tracking"]["r2_sd"] = 0.05;
  other["results"]["speed_m_per_s"] = 0.6;
  other["results"]["curves"]["hip"]["rmse"] = 50.0;
  const Comparison c = compare(base_metrics(), other);
  EXPECT_FALSE(c.regressed());
  EXPECT_THAT(keys(c, Verdict::kOk), ElementsAre("results.curves.hip.r2"));
  EXPECT_THAT(keys(c, Verdict::kNote), ElementsAre("results.curves.hip.rmse", "results.speed_m_per_s",
                                                   "results.tracking.r2_sd"));
}

TEST(CompareReports, TimingsAreComparedOnlyWithATimingFactor) {
  nlohmann::json slow = base_metrics();
  slow["timing_s"]["total"] = 3.0;
  slow["timing_s"]["ipopt_other"] = 2.5;
  const Comparison ignored = compare(base_metrics(), slow);
  EXPECT_FALSE(ignored.regressed());
  EXPECT_THAT(ignored.metrics, IsEmpty());

  CompareOptions o;
  o.timing = 2.0;
  const Comparison c = compare(base_metrics(), slow, o);
  EXPECT_THAT(keys(c, Verdict::kRegressed), ElementsAre("timing_s.total"));
  EXPECT_THAT(keys(c, Verdict::kNote), ElementsAre("timing_s.ipopt_other"));
  o.timing = 4.0;
  EXPECT_FALSE(compare(base_metrics(), slow, o).regressed());
}

// A sweep folder: runs/<id>/metrics.json for each run.
std::string sweep(const std::string& name, const std::map<std::string, nlohmann::json>& runs) {
  const fs::path d = dir(name);
  fs::create_directories(d / "runs");
  for (const auto& [id, m] : runs) report(name + "/runs/" + id, m);
  std::ofstream(d / "runs.csv") << "id\n";  // a sweep's other files are no runs
  return d.string();
}

TEST(CompareReports, SweepsMatchRunsByIdAndAMissingRunRegresses) {
  nlohmann::json changed = base_metrics();
  changed["solver"]["objective"] = 2.0;
  const std::string a = sweep("sweep_a", {{"r1", base_metrics()}, {"r2", base_metrics()}, {"r3", base_metrics()}});
  const std::string b = sweep("sweep_b", {{"r1", base_metrics()}, {"r3", changed}, {"r4", base_metrics()}});
  const Comparison c = compare_reports(a, b);
  EXPECT_TRUE(c.sweeps);
  ASSERT_EQ(c.runs.size(), 4u);
  EXPECT_EQ(c.runs[0].id, "r1");
  EXPECT_FALSE(c.runs[0].regressed());
  EXPECT_EQ(c.runs[1].presence, RunComparison::Presence::kOnlyA);
  EXPECT_TRUE(c.runs[1].regressed());
  EXPECT_THAT(c.runs[2].regressed_keys, ElementsAre("solver.objective"));
  EXPECT_EQ(c.runs[3].presence, RunComparison::Presence::kOnlyB);
  EXPECT_FALSE(c.runs[3].regressed());
  ASSERT_EQ(c.metrics.size(), 1u);
  EXPECT_EQ(c.metrics[0].run, "r3");
  const std::string md = c.markdown();
  EXPECT_THAT(md, HasSubstr("| r3 | solver.objective | 1 | 2 | +1 | within ±0.0001 | REGRESSED |"));
  EXPECT_THAT(md, HasSubstr("- `r2`: REGRESSED: missing from B"));
  EXPECT_THAT(md, HasSubstr("- `r4`: new in B (noted, not a regression)"));

  // Only a new run: noted, within tolerance.
  const std::string more = sweep("sweep_more", {{"r1", base_metrics()}, {"r2", base_metrics()},
                                                {"r3", base_metrics()}, {"r9", base_metrics()}});
  EXPECT_FALSE(compare_reports(a, more).regressed());
}

TEST(CompareReports, ARunFolderWithoutMetricsInBIsMissing) {
  const std::string a = sweep("unfinished_a", {{"r1", base_metrics()}});
  const std::string b = sweep("unfinished_b", {});
  fs::create_directories(fs::path(b) / "runs" / "r1");  // a solve that never finished
  const Comparison c = compare_reports(a, b);
  ASSERT_EQ(c.runs.size(), 1u);
  EXPECT_TRUE(c.runs[0].regressed());
  EXPECT_THAT(c.markdown(), HasSubstr("its folder in B holds no metrics.json"));
}

TEST(CompareReports, AMetricsFileComparesLikeItsFolder) {
  nlohmann::json b = base_metrics();
  b["solver"]["iterations"] = 200;
  const std::string fa = report("file_a", base_metrics()) + "/metrics.json";
  const Comparison c = compare_reports(fa, report("file_b", b));
  EXPECT_THAT(keys(c, Verdict::kRegressed), ElementsAre("solver.iterations"));
}

// The message of the gaitopt::Error `f` throws ("" when it throws none).
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(CompareReports, BadInputIsAnErrorNamingThePath) {
  const std::string good = report("good", base_metrics());
  const std::string missing = dir("no_such_report");
  EXPECT_THAT(error_of([&] { compare_reports(missing, good); }), HasSubstr(missing + ": no such file or folder"));
  EXPECT_THAT(error_of([&] { compare_reports(good, missing); }), HasSubstr(missing));

  const fs::path broken = dir("broken");
  fs::create_directories(broken);
  std::ofstream(broken / "metrics.json") << "{\"solver\": ";
  EXPECT_THAT(error_of([&] { compare_reports(good, broken.string()); }),
              HasSubstr((broken / "metrics.json").string() + ": not valid JSON"));

  const fs::path array = dir("array");
  fs::create_directories(array);
  std::ofstream(array / "metrics.json") << "[1, 2]";
  EXPECT_THAT(error_of([&] { compare_reports(good, array.string()); }), HasSubstr("not a gaitopt metrics.json"));

  nlohmann::json text_objective = base_metrics();
  text_objective["solver"]["objective"] = "low";
  EXPECT_THAT(error_of([&] { compare_reports(good, report("text_objective", text_objective)); }),
              HasSubstr("solver.objective: expected a number"));

  const std::string neither = dir("empty_folder");
  fs::create_directories(neither);
  EXPECT_THAT(error_of([&] { compare_reports(neither, good); }),
              HasSubstr(neither + ": neither a report folder"));

  const std::string s = sweep("a_sweep", {{"r1", base_metrics()}});
  EXPECT_THAT(error_of([&] { compare_reports(good, s); }), HasSubstr("give two reports or two sweeps"));
}

// Before, a metrics.json with `success: "false"` or `iterations: -1e308` was compared as
// results ("ok"): values of another type or range than gaitopt writes are refused.
TEST(CompareReports, ValuesOfAnotherTypeOrRangeAreRefusedNamingTheKey) {
  const std::string good = report("typed_good", base_metrics());
  const std::vector<std::tuple<std::string, nlohmann::json, std::string>> cases = {
      {"solver.success", "false", "solver.success: expected true or false, got \"false\""},
      {"solver.iterations", -1e308, "solver.iterations: expected a whole number ≥ 0"},
      {"solver.iterations", 12.5, "solver.iterations: expected a whole number ≥ 0"},
      {"solver.status", 0, "solver.status: expected IPOPT's status"},
      {"problem.variables", -4, "problem.variables: expected a whole number ≥ 0"},
      {"timing_s.total", -1.0, "timing_s.total: expected seconds ≥ 0"},
      {"results.tracking.r2_mean", 1.5, "results.tracking.r2_mean: expected an R² within [0, 1]"},
  };
  for (const auto& [key, value, message] : cases) {
    nlohmann::json m = base_metrics();
    nlohmann::json* at = &m;
    for (std::size_t start = 0;;) {
      const std::size_t dot = key.find('.', start);
      at = &(*at)[key.substr(start, dot == std::string::npos ? dot : dot - start)];
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    *at = value;
    EXPECT_THAT(error_of([&] { compare_reports(good, report("typed_bad", m)); }), HasSubstr(message)) << key;
  }
  nlohmann::json no_iterations = base_metrics();
  no_iterations["solver"].erase("iterations");
  EXPECT_THAT(error_of([&] { compare_reports(good, report("typed_missing", no_iterations)); }),
              HasSubstr("solver.iterations: missing"));
}

// Before, two reports of different problems were a table of REGRESSED sizes and objectives.
TEST(CompareReports, ReportsOfDifferentProblemsAreNotCompared) {
  nlohmann::json walk = base_metrics();
  walk["problem"]["name"] = "walk";
  walk["problem"]["variables"] = 13000;
  const std::string a = report("problem_a", base_metrics()), b = report("problem_b", walk);
  EXPECT_THAT(error_of([&] { compare_reports(a, b); }),
              HasSubstr(a + " is a report of \"pendulum2\" and " + b + " of \"walk\": compare reports of one problem"));
  const Comparison c = compare_reports(sweep("problems_a", {{"r1", base_metrics()}, {"r2", base_metrics()}}),
                                       sweep("problems_b", {{"r1", walk}, {"r2", base_metrics()}}));
  EXPECT_FALSE(c.regressed());
  EXPECT_FALSE(c.runs[0].comparable);
  EXPECT_THAT(c.markdown(), HasSubstr("- `r1`: not compared: A is a report of \"pendulum2\" and B of \"walk\""));
  EXPECT_TRUE(c.metrics.empty());
}

TEST(CompareReports, ToleranceAssignmentsNameTheValidKeys) {
  CompareOptions o;
  set_compare_tolerance(o, "iterations=0.5");
  EXPECT_EQ(o.iterations, 0.5);
  set_compare_tolerance(o, "r2=0");
  EXPECT_EQ(o.r2, 0.0);
  EXPECT_THAT(error_of([&] { set_compare_tolerance(o, "objectiv=1e-3"); }),
              HasSubstr("unknown key 'objectiv'; valid keys: objective, iterations, r2"));
  EXPECT_THAT(error_of([&] { set_compare_tolerance(o, "objective=small"); }),
              HasSubstr("'small' is not a number"));
  EXPECT_THAT(error_of([&] { set_compare_tolerance(o, "objective=1e-3x"); }), HasSubstr("not a number"));
  EXPECT_THAT(error_of([&] { set_compare_tolerance(o, "objective=-1"); }), HasSubstr("not a number ≥ 0"));
  EXPECT_THAT(error_of([&] { set_compare_tolerance(o, "objective"); }), HasSubstr("expected KEY=VALUE"));
  EXPECT_EQ(o.objective, 1e-4);  // untouched by the rejected ones
}

TEST(CompareReports, JsonDocumentHoldsTheTableAndTheVerdict) {
  nlohmann::json b = base_metrics();
  b["solver"]["objective"] = 1.5;
  const nlohmann::json j = nlohmann::json::parse(compare(base_metrics(), b).json());
  EXPECT_EQ(j["regressed"], true);
  EXPECT_EQ(j["kind"], "reports");
  ASSERT_EQ(j["metrics"].size(), 1u);
  EXPECT_EQ(j["metrics"][0]["key"], "solver.objective");
  EXPECT_EQ(j["metrics"][0]["a"], 1.0);
  EXPECT_EQ(j["metrics"][0]["b"], 1.5);
  EXPECT_DOUBLE_EQ(j["metrics"][0]["relative_change"].get<double>(), 0.5);
  EXPECT_EQ(j["metrics"][0]["verdict"], "regressed");
  EXPECT_EQ(j["runs"][0]["verdict"], "regressed");
  EXPECT_TRUE(j["tolerances"]["timing"].is_null());
}

}  // namespace
}  // namespace gaitopt
