// Sweep specs and the comparison arithmetic: grid expansion and run ids, located errors, and
// the seed paper's ratio statistics (docs/formulation.md §4.3–4.4) on runs whose numbers are set here.

#include <gmock/gmock.h>
#include <set>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/common/error.hpp"
#include "core/sweep/sweep_plots.hpp"
#include "core/sweep/sweep_report.hpp"
#include "core/sweep/slurm.hpp"
#include "core/sweep/sweep_definition.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string write_sweep(const std::string& name, const std::string& text) {
  const fs::path path = fs::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

std::string pendulum(int n) {
  return testing::source_dir() + "/specs/pendulum/pendulum" + std::to_string(n) + ".yaml";
}

TEST(SweepSpec, GridTimesSpecsTimesRepeatsWithStableIds) {
  const std::string file = write_sweep("grid.yaml", "specs: [" + pendulum(2) + ", " + pendulum(3) +
                                                        "]\n"
                                                        "set: {solver.tol: 1e-7}\n"
                                                        "grid:\n  derivatives: [fd, codegen]\n"
                                                        "  initial_guess.number: [1, 3]\n"
                                                        "extra:\n  - {initial_guess.number: 1, derivatives: vm}\n"
                                                        "  - {derivatives: fd, initial_guess.number: 3}\n"
                                                        "repeat: 2\n");
  const SweepSpec s = load_sweep_spec(file);
  const std::vector<SweepRun> runs = expand_runs(s);
  // 2 specs × (4 grid + 1 new extra; the second extra is already in the grid) × 2 repeats
  ASSERT_EQ(runs.size(), 20u);
  EXPECT_EQ(runs[0].id, "pendulum2__derivatives=fd__initial_guess.number=1__r1");
  EXPECT_EQ(runs[1].id, "pendulum2__derivatives=fd__initial_guess.number=1__r2");
  EXPECT_EQ(runs[2].id, "pendulum2__derivatives=fd__initial_guess.number=3__r1");
  EXPECT_EQ(runs[4].id, "pendulum2__derivatives=codegen__initial_guess.number=1__r1");
  EXPECT_EQ(runs[8].id, "pendulum2__derivatives=vm__initial_guess.number=1__r1");
  EXPECT_EQ(runs[10].id, "pendulum3__derivatives=fd__initial_guess.number=1__r1");
  EXPECT_THAT(runs[2].overrides, ::testing::ElementsAre("solver.tol=1e-7", "derivatives=fd",
                                                         "initial_guess.number=3"));
  EXPECT_EQ(id_text("a b/c"), "a-b-c");
}

// Before, "a b", "a/b" and "a-b" all gave the id ...output.dir=a-b__r1: three runs shared one
// folder, runs.csv showed one run's result for all three, and a resume never finished.
TEST(SweepSpec, ValuesThatReadAlikeInAnIdGetIdsOfTheirOwn) {
  const std::string file = write_sweep("alike.yaml", "specs: [" + pendulum(2) + "]\n"
                                       "grid:\n  output.dir: ['a b', 'a/b', a-b, 'a=b']\n");
  const std::vector<SweepRun> runs = expand_runs(load_sweep_spec(file));
  ASSERT_EQ(runs.size(), 4u);
  std::set<std::string> ids;
  for (const SweepRun& r : runs) ids.insert(r.id);
  EXPECT_EQ(ids.size(), 4u);
  EXPECT_EQ(runs[2].id, "pendulum2__output.dir=a-b__r1") << "a value an id can hold is kept as it is";
  EXPECT_THAT(runs[0].id, ::testing::MatchesRegex("pendulum2__output\\.dir=a-b~[0-9a-f]{8}__r1"));
  EXPECT_EQ(runs[0].id, "pendulum2__output.dir=" + run_id_part("a b") + "__r1");
  EXPECT_NE(run_id_part("a b"), run_id_part("a/b"));
}

// A sweep's name names its folder and its Slurm jobs: it is one word of [A-Za-z0-9._-] (before,
// a space split sbatch's arguments, a newline the batch script, and ../.. moved the folder).
TEST(SweepSpec, ANameIsOneSafeWord) {
  for (const std::string name : {"'a b'", "\"x\\ny\"", "../..", "/tmp/x", "..", "'a;b'", "'$(id)'"}) {
    const std::string file = write_sweep("named.yaml", "name: " + name + "\nspecs: [" + pendulum(2) + "]\n");
    EXPECT_THAT([&] { load_sweep_spec(file); },
                ::testing::ThrowsMessage<Error>(HasSubstr("named.yaml:1:7: name: got '")))
        << name;
  }
  const std::string ok = write_sweep("named_ok.yaml", "name: walk-2.v1_a\nspecs: [" + pendulum(2) + "]\n");
  EXPECT_EQ(load_sweep_spec(ok).name, "walk-2.v1_a");
  const std::string stem = write_sweep("a stem.yaml", "specs: [" + pendulum(2) + "]\n");
  EXPECT_THAT([&] { load_sweep_spec(stem); },
              ::testing::ThrowsMessage<Error>(HasSubstr("this is the file's name")));
}

TEST(Slurm, OptionsMustBeOneWordAndNoShellRunsThem) {
  const SweepSpec s = load_sweep_spec(write_sweep("slurm_words.yaml", "specs: [" + pendulum(2) + "]\n"));
  SlurmOptions o;
  o.partition = "short\n#SBATCH --uid=0";
  EXPECT_THAT([&] { slurm_array_script(s, {0}, "out", "/bin/gaitopt", o); },
              ::testing::ThrowsMessage<Error>(HasSubstr("--partition 'short")));
  o.partition = "short";
  EXPECT_THAT([&] { slurm_collect_script(s, "out\ndir", "/bin/gaitopt", o); },
              ::testing::ThrowsMessage<Error>(HasSubstr("cannot name a folder with blanks or control")));
  // The collecting job is a script of its own (sbatch gets argument vectors, no --wrap shell
  // string); paths in its command are quoted words.
  const std::string collect = slurm_collect_script(s, "out", "/opt/gait opt/gaitopt", o);
  EXPECT_THAT(collect, HasSubstr("#SBATCH --job-name=gaitopt-slurm_words-collect\n"));
  EXPECT_THAT(collect, HasSubstr("exec '/opt/gait opt/gaitopt' sweep '"));
  EXPECT_THAT(collect, HasSubstr("--collect\n"));
}

TEST(SweepSpec, ErrorsNameTheSweepFileTheRunAndTheKey) {
  const std::string bad_value = write_sweep("bad_value.yaml", "specs: [" + pendulum(2) +
                                                                  "]\ngrid:\n  derivatives: [fd, codegenn]\n");
  EXPECT_THAT([&] { load_sweep_spec(bad_value); },
              ::testing::ThrowsMessage<Error>(::testing::AllOf(
                  HasSubstr("bad_value.yaml: run pendulum2__derivatives=codegenn__r1:"),
                  HasSubstr("derivatives"), HasSubstr("did you mean 'codegen'"))));
  const std::string typo = write_sweep("typo.yaml", "specs: [" + pendulum(2) + "]\ngird: {}\n");
  EXPECT_THAT([&] { load_sweep_spec(typo); },
              ::testing::ThrowsMessage<Error>(::testing::AllOf(HasSubstr("typo.yaml:2:1"), HasSubstr("gird"))));
  const std::string reference = write_sweep(
      "reference.yaml", "specs: [" + pendulum(2) +
                            "]\ngrid:\n  derivatives: [fd, codegen]\ncompare:\n  axis: derivatives\n  reference: adolc\n");
  EXPECT_THAT([&] { load_sweep_spec(reference); },
              ::testing::ThrowsMessage<Error>(::testing::AllOf(HasSubstr("compare.reference"),
                                                               HasSubstr("valid choices: fd, codegen"))));
  // 4^9 = 262 144 runs from nine short lines: refused before anything is expanded.
  std::string huge = "specs: [" + pendulum(2) + "]\ngrid:\n";
  for (int k = 0; k < 9; ++k) huge += "  solver.ipopt.option_" + std::to_string(k) + ": [1, 2, 3, 4]\n";
  EXPECT_THAT([&] { load_sweep_spec(write_sweep("huge.yaml", huge)); },
              ::testing::ThrowsMessage<Error>(HasSubstr("the sweep has 262144 runs, more than gaitopt takes (100000)")));
  const std::string missing = write_sweep("missing.yaml", "specs: [no_such_spec.yaml]\n");
  EXPECT_THAT([&] { load_sweep_spec(missing); },
              ::testing::ThrowsMessage<Error>(HasSubstr("no_such_spec.yaml' does not exist")));
}

// Rows of a made-up derivative sweep over three guesses: totals and objectives set here.
struct Made {
  std::vector<SweepRun> runs;
  std::vector<SweepRow> rows;
  void add(const std::string& backend, int guess, int repeat, double total, double objective,
           bool success = true) {
    SweepRun r;
    r.spec_name = "pendulum2";
    r.id = fmt::format("{}_{}_{}", backend, guess, repeat);
    r.settings = {{"derivatives", backend}, {"initial_guess.number", std::to_string(guess)}};
    r.repeat = repeat;
    runs.push_back(r);
    SweepRow row;
    row.has_report = true;
    row.success = success;
    row.metrics = {{"total", total}, {"iterations", 10.0 * guess}, {"objective", objective}};
    rows.push_back(row);
  }
  std::vector<SweepRow>& finish() {
    for (std::size_t i = 0; i < rows.size(); ++i) rows[i].run = &runs[i];
    return rows;
  }
};

SweepSpec derivative_comparison() {
  SweepSpec s;
  s.grid = {{"derivatives", {"fd", "codegen"}}, {"initial_guess.number", {"1", "2", "3"}}};
  s.has_comparison = true;
  s.compare = {"derivatives", "codegen", "initial_guess.number", {"total", "iterations"}, 1.01};
  return s;
}

TEST(SweepComparison, RatiosPerGuessThenMeanAndSampleSd) {
  Made m;
  m.runs.reserve(16);
  for (int g = 1; g <= 3; ++g) m.add("codegen", g, 1, std::pow(2.0, g - 1), 1.0);
  m.add("fd", 1, 1, 1.8, 1.0);
  m.add("fd", 2, 1, 3.8, 1.0);
  m.add("fd", 3, 1, 7.0, 1.0);
  const auto groups = compare_runs(derivative_comparison(), m.finish());
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(groups[0].label, "pendulum2");
  const std::vector<double>& r = groups[0].ratios.at("fd").at("total");
  ASSERT_EQ(r.size(), 3u);
  EXPECT_DOUBLE_EQ(r[0], 1.8);
  EXPECT_DOUBLE_EQ(r[1], 1.9);
  EXPECT_DOUBLE_EQ(r[2], 1.75);
  const RatioStats s = mean_sd(r);
  EXPECT_EQ(s.n, 3);
  EXPECT_NEAR(s.mean, 1.816666666666667, 1e-12);
  // Σ (r − mean)² = 0.0116667, over n − 1 = 2
  EXPECT_NEAR(s.sd, std::sqrt(0.011666666666666667 / 2), 1e-12);
  EXPECT_TRUE(groups[0].excluded.empty());
  EXPECT_TRUE(groups[0].warnings.empty());
}

TEST(SweepComparison, RunsOnAnotherOptimumAreExcludedAndFailedOnesMissing) {
  Made m;
  m.runs.reserve(16);
  m.add("codegen", 1, 1, 1.0, 1.000);
  m.add("codegen", 2, 1, 2.0, 1.005);  // within 1 % of the setting's best: kept
  m.add("codegen", 3, 1, 4.0, 1.000);
  m.add("fd", 1, 1, 2.0, 1.000);
  m.add("fd", 2, 1, 4.0, 1.000);
  m.add("fd", 3, 1, 8.0, 1.0101);      // > 1.01 × 1.000: excluded
  const auto groups = compare_runs(derivative_comparison(), m.finish());
  ASSERT_EQ(groups.size(), 1u);
  const std::vector<double>& r = groups[0].ratios.at("fd").at("total");
  EXPECT_DOUBLE_EQ(r[0], 2.0);
  EXPECT_DOUBLE_EQ(r[1], 2.0);
  EXPECT_TRUE(std::isnan(r[2]));
  EXPECT_EQ(mean_sd(r).n, 2);
  ASSERT_EQ(groups[0].excluded.size(), 1u);
  EXPECT_THAT(groups[0].excluded[0], HasSubstr("derivatives = fd, initial_guess.number = 3"));

  Made failed;
  failed.runs.reserve(16);
  for (int g = 1; g <= 3; ++g) failed.add("codegen", g, 1, 1.0, 1.0);
  failed.add("fd", 1, 1, 3.0, 1.0);
  failed.add("fd", 2, 1, 3.0, 1.0, false);
  failed.add("fd", 3, 1, 3.0, 1.0);
  EXPECT_EQ(mean_sd(compare_runs(derivative_comparison(), failed.finish())[0].ratios.at("fd").at("total")).n, 2);
}

TEST(SweepComparison, RepeatsAreReducedToTheirMedianAndDistinctOptimaWarned) {
  Made m;
  m.runs.reserve(16);
  for (int g = 1; g <= 3; ++g) m.add("codegen", g, 1, 1.0, 1.0);
  m.add("fd", 1, 1, 1.0, 1.03);
  m.add("fd", 1, 2, 10.0, 1.03);
  m.add("fd", 1, 3, 2.0, 1.03);
  SweepSpec s = derivative_comparison();
  s.grid[1].values = {"1"};
  const auto groups = compare_runs(s, m.finish());
  EXPECT_DOUBLE_EQ(groups[0].ratios.at("fd").at("total")[0], 2.0);  // median of 1, 10, 2
  ASSERT_EQ(groups[0].warnings.size(), 1u);
  EXPECT_THAT(groups[0].warnings[0], HasSubstr("differ by 3.0 %"));
}

// Before, plots/runs.png squeezed its bars into a strip under ids rotated by 60°, drew '_' in
// the ids as subscripts and started the iteration axis at the fewest iterations (14), so runs
// of 14 iterations had no bar.
TEST(SweepPlots, RunsAreRowsWithTheirIdsAsWrittenAndBarsFromZero) {
  Made m;
  m.runs.reserve(40);
  for (int g = 1; g <= 3; ++g) m.add("codegen", g, 1, 0.1 * g, 1.0);
  m.add("fd", 1, 1, 0.2, 1.0);
  m.add("fd", 2, 1, 0.4, 1.0, false);  // not converged
  m.add("fd", 3, 1, 0.6, 1.0);
  std::vector<SweepRow>& rows = m.finish();
  rows[5].has_report = false;  // no report: no bar
  rows[5].success = false;
  rows[5].metrics.clear();
  SweepSpec spec = derivative_comparison();
  spec.name = "made_up";
  const fs::path dir = fs::temp_directory_path() / "gaitopt_sweep_plots";
  fs::remove_all(dir);
  std::vector<std::string> notes;
  const bool drawn = write_sweep_plots(spec, rows, compare_runs(spec, rows), dir.string(), notes);

  const std::string script = testing::read_text(dir / "plots.gp");
  const std::string runs = script.substr(0, script.find("set output 'ratios.png'"));
  const std::string ratios = script.substr(runs.size());
  ASSERT_FALSE(ratios.empty());
  for (const std::string* part : {&runs, &ratios}) {
    EXPECT_THAT(*part, HasSubstr("set termoption noenhanced"));  // 'fd_1_1' is printed as written
  }
  // One row per run (6 × 18 px, at least 320 px), bars from 0 on both axes, ids not rotated.
  EXPECT_THAT(runs, HasSubstr("set terminal pngcairo size 1400,320 "));
  EXPECT_THAT(runs, HasSubstr("set xrange [0:*]"));
  EXPECT_THAT(runs, HasSubstr("set xlabel 'IPOPT iterations'"));
  EXPECT_THAT(runs, HasSubstr("set xlabel 'CPU time of the solve [s]"));
  EXPECT_THAT(runs, HasSubstr(":ytic(2)"));
  EXPECT_THAT(runs, ::testing::Not(HasSubstr("rotate")));
  EXPECT_THAT(ratios, HasSubstr("set yrange [0:*]"));
  EXPECT_THAT(ratios, HasSubstr("set ylabel \"CPU time of the solve (total) relative to codegen\""));
  const std::string dat = testing::read_text(dir / "runs.dat");
  EXPECT_THAT(dat, HasSubstr("0 \"codegen_1_1\" 0.1 10 1\n"));
  EXPECT_THAT(dat, HasSubstr("4 \"fd_2_1\" 0.4 20 0\n"));
  EXPECT_THAT(dat, HasSubstr("5 \"fd_3_1\" NaN NaN -1\n"));
  if (drawn) {
    EXPECT_TRUE(fs::is_regular_file(dir / "runs.png"));
    EXPECT_EQ(testing::read_text(dir / "gnuplot.log"), "");  // no warning from gnuplot either
  }

  // The rows grow with the runs: 40 runs, 18 px each.
  Made many;
  many.runs.reserve(40);
  for (int i = 0; i < 40; ++i) many.add("codegen", i + 1, 1, 0.1, 1.0);
  EXPECT_THAT(sweep_runs_plot_script(spec, many.finish()), HasSubstr("size 1400,850 "));
}

}  // namespace
}  // namespace gaitopt
