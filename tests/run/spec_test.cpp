// Spec parsing: defaults, --set overrides and the error messages users see (by pattern).

#include <filesystem>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>

#include "core/problems/pendulum/pendulum_section.hpp"
#include "core/io/option_emitter.hpp"
#include "core/io/option_reader.hpp"
#include "core/report/option_listing.hpp"
#include "core/run/spec.hpp"
#include "core/solve/ipopt_options.hpp"
#include "tests/test_support.hpp"

namespace gaitopt {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;
using ::testing::Not;

std::string write_spec(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "gaitopt_spec_test";
  fs::create_directories(dir);
  const fs::path file = dir / (name + ".yaml");
  std::ofstream(file) << text;
  return file.string();
}

std::string error_of(const std::string& file, const std::vector<std::string>& sets = {}) {
  try {
    load_spec(file, sets);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kMinimal = "problem: pendulum\nmodel:\n  dofs: 3\n";

TEST(Spec, DefaultsFollowThePaper) {
  const Spec s = load_spec(write_spec("minimal", kMinimal));
  EXPECT_EQ(s.problem, "pendulum");
  EXPECT_EQ(s.section<PendulumSection>().options.dofs, 3);
  EXPECT_EQ(s.transcription.intervals, 25);
  EXPECT_EQ(s.derivatives, DerivativeMethod::kCodegen);
  EXPECT_EQ(s.solver.linear_solver, LinearSolver::kMumps);
  EXPECT_EQ(s.solver.hessian, HessianMode::kLimitedMemory);
  EXPECT_DOUBLE_EQ(s.solver.tol, 1e-6);
  EXPECT_EQ(s.solver.mu_strategy, MuStrategy::kAdaptive);
  EXPECT_EQ(s.solver.lbfgs_system, LbfgsSystem::kExtended);  // gaitopt's; the paper's specs pin IPOPT's
  EXPECT_EQ(s.section<PendulumSection>().options.perturbation_time.size(), 100u);
  EXPECT_DOUBLE_EQ(s.section<PendulumSection>().options.links[1].mass, 46.0);
  EXPECT_EQ(s.output.dir, "reports/minimal");
}

TEST(Spec, SetOverridesAnyKey) {
  const Spec s = load_spec(write_spec("override", kMinimal),
                           {"solver.tol=1e-8", "transcription.intervals=10",
                            "initial_guess.number=4", "ocp.bounds.q=1.0"});
  EXPECT_DOUBLE_EQ(s.solver.tol, 1e-8);
  EXPECT_EQ(s.transcription.intervals, 10);
  EXPECT_EQ(s.section<PendulumSection>().guess.number, 4);
  EXPECT_DOUBLE_EQ(s.section<PendulumSection>().options.q_max, 1.0);
}

TEST(SpecErrors, UnknownKeyNamesLineColumnPathAndSuggestion) {
  const std::string f = write_spec("unknown", "problem: pendulum\nmodel:\n  dofs: 3\nsolver:\n  tool: 1e-6\n");
  EXPECT_THAT(error_of(f), MatchesRegex(".*unknown\\.yaml:5:3: solver\\.tool: unknown key 'tool'; "
                                        "valid keys here: .*\\(did you mean 'tol'\\?\\).*"));
}

TEST(SpecErrors, WrongTypeSaysWhatWasExpected) {
  const std::string f = write_spec("wrongtype", "problem: pendulum\nmodel:\n  dofs: three\n");
  EXPECT_THAT(error_of(f), MatchesRegex(".*wrongtype\\.yaml:3:9: model\\.dofs: expected an "
                                        "integer, got 'three'.*"));
  const std::string g = write_spec("wrongtype2", "problem: pendulum\nmodel:\n  dofs: 2\nsolver: fast\n");
  EXPECT_THAT(error_of(g), HasSubstr("solver: expected a map of keys, got 'fast'"));
}

TEST(SpecErrors, OutOfRange) {
  const std::string f = write_spec("range", "problem: pendulum\nmodel:\n  dofs: 2\nsolver:\n  tol: -1\n");
  EXPECT_THAT(error_of(f), HasSubstr("range.yaml:5:8: solver.tol: expected a number in [1e-16, 1000], got -1"));
}

TEST(SpecErrors, BadLinearSolverListsTheChoices) {
  const std::string f = write_spec("solver", "problem: pendulum\nmodel:\n  dofs: 2\nsolver:\n  linear_solver: mumsp\n");
  EXPECT_THAT(error_of(f), HasSubstr("solver.yaml:5:18: solver.linear_solver: got 'mumsp'; valid "
                                     "choices: mumps, ma27, ma57, ma77, ma86, ma97, pardiso "
                                     "(did you mean 'mumps'?)"));
}

TEST(SpecErrors, MissingFilesAreNamed) {
  EXPECT_THAT(error_of("/nonexistent/spec.yaml"), HasSubstr("/nonexistent/spec.yaml: spec file not found"));
  const std::string f = write_spec(
      "missing", "problem: pendulum\nmodel:\n  dofs: 2\n  perturbation: no_such_file.csv\n");
  EXPECT_THAT(error_of(f), MatchesRegex(".*missing\\.yaml:4:17: model\\.perturbation: file "
                                        "'.*no_such_file\\.csv' does not exist.*"));
  const std::string g = write_spec(
      "missing_guess", "problem: pendulum\nmodel:\n  dofs: 2\ninitial_guess:\n  file: nope.csv\n");
  EXPECT_THAT(error_of(g), HasSubstr("initial_guess.file: file"));
}

TEST(SpecErrors, RequiredKeysAndProblemChoice) {
  EXPECT_THAT(error_of(write_spec("noproblem", "model:\n  dofs: 2\n")),
              HasSubstr("problem: required key missing; valid choices: pendulum"));
  EXPECT_THAT(error_of(write_spec("nodofs", "problem: pendulum\n")),
              HasSubstr("model.dofs: required key missing"));
  EXPECT_THAT(error_of(write_spec("badproblem", "problem: pendullum\nmodel:\n  dofs: 2\n")),
              HasSubstr("got 'pendullum'; valid choices: pendulum, predictive2d, tracking3d, predictive3d (did you mean 'pendulum'?)"));
}

TEST(SpecErrors, ExactHessianNeedsSecondDerivatives) {
  const std::string f = write_spec("exact", "problem: pendulum\nmodel:\n  dofs: 2\nderivatives: fd\nsolver:\n  hessian: exact\n");
  EXPECT_THAT(error_of(f), HasSubstr("solver.hessian: 'exact' needs second derivatives"));
}

TEST(SpecErrors, ObjectiveHessianNeedsSecondDerivatives) {
  const std::string f = write_spec("objhess", "problem: pendulum\nmodel:\n  dofs: 2\nderivatives: fd\nsolver:\n  hessian: objective\n");
  EXPECT_THAT(error_of(f), HasSubstr("solver.hessian: 'objective' needs second derivatives"));
}

TEST(Spec, FinishIsOffUnlessAskedForAndItsTolFollowsSolverTol) {
  const std::string f = write_spec("finish_keys", kMinimal);
  const Spec off = load_spec(f);
  EXPECT_FALSE(off.solver.finish.enabled());
  // Off, it is not in the effective spec: earlier reports keep their spec hashes.
  EXPECT_THAT(effective_spec_yaml(off), Not(HasSubstr("finish:")));
  const Spec on = load_spec(f, {"solver.finish.hessian=exact", "solver.tol=1e-5"});
  EXPECT_TRUE(on.solver.finish.enabled());
  EXPECT_DOUBLE_EQ(on.solver.finish.mu, 1e-7);
  EXPECT_DOUBLE_EQ(on.solver.finish.error, 1e-2);
  EXPECT_DOUBLE_EQ(on.solver.finish.tol, 1e-7);  // solver.tol / 100
  EXPECT_THAT(effective_spec_yaml(on),
              HasSubstr("finish: {hessian: exact, mu: 1e-07, error: 0.01, tol: 1e-07}"));
  const Spec set = load_spec(f, {"solver.finish.hessian=exact", "solver.finish.tol=1e-9",
                                 "solver.finish.mu=1e-5", "solver.finish.error=0.1"});
  EXPECT_DOUBLE_EQ(set.solver.finish.tol, 1e-9);
  EXPECT_DOUBLE_EQ(set.solver.finish.mu, 1e-5);
  EXPECT_DOUBLE_EQ(set.solver.finish.error, 0.1);
}

TEST(SpecErrors, FinishChoicesAndWhatItNeeds) {
  const std::string f = write_spec("finish_errors", kMinimal);
  EXPECT_THAT(error_of(f, {"solver.finish.hessian=exakt"}),
              HasSubstr("valid choices: none, exact (did you mean 'exact'?)"));
  EXPECT_THAT(error_of(f, {"solver.finish.hessian=exact", "solver.hessian=exact"}),
              HasSubstr("solver.finish.hessian: a finish with the exact Hessian follows an "
                        "L-BFGS solve; solver.hessian is already 'exact'"));
  EXPECT_THAT(error_of(f, {"solver.finish.hessian=exact", "derivatives=fd"}),
              HasSubstr("solver.finish.hessian: 'exact' needs second derivatives"));
  EXPECT_THAT(error_of(f, {"solver.finish.mu=-1"}), HasSubstr("solver.finish.mu"));
  EXPECT_THAT(error_of(f, {"solver.finish.when=1"}), HasSubstr("solver.finish.when"));
}

TEST(SpecErrors, OrderingAndBlasChoices) {
  const std::string f = write_spec("ordering", kMinimal);
  EXPECT_THAT(error_of(f, {"solver.ordering=metiss"}),
              HasSubstr("got 'metiss'; valid choices: automatic, metis"));
  EXPECT_THAT(error_of(f, {"solver.ordering=metis", "solver.linear_solver=ma57"}),
              HasSubstr("solver.ordering: 'metis' is an ordering for MUMPS; linear_solver: ma57"));
  EXPECT_THAT(error_of(f, {"solver.blas=open"}),
              HasSubstr("valid choices: reference, openblas, system"));
}

TEST(SpecErrors, SetErrorsPointAtTheCommandLine) {
  const std::string f = write_spec("seterr", kMinimal);
  EXPECT_THAT(error_of(f, {"solver.tol=abc"}),
              HasSubstr("--set 'solver.tol=abc': solver.tol: expected a number, got 'abc'"));
  EXPECT_THAT(error_of(f, {"solver.tolerance=1"}),
              HasSubstr("--set 'solver.tolerance=1': solver.tolerance: unknown key 'tolerance'"));
  EXPECT_THAT(error_of(f, {"solver"}), HasSubstr("expected key.path=value"));
  EXPECT_THAT(error_of(f, {"model.dofs.x=1"}), HasSubstr("'model.dofs' is a single value"));
}

// Before, a value inside a list given with --set was located in the spec file at the line and
// column it has in the --set text ("seterr_list.yaml:1:9: model.links[0].mass"), and a map that
// only --set created was located in the spec file without a line.
TEST(SpecErrors, SetErrorsInsideListsAndNewMapsPointAtTheCommandLine) {
  const std::string f = write_spec("seterr_list", "problem: pendulum\nmodel:\n  dofs: 2\n");
  const std::string in_list = error_of(f, {"model.links=[{mass: abc}, {mass: 1}]"});
  EXPECT_THAT(in_list, HasSubstr("--set 'model.links=[{mass: abc}, {mass: 1}]': "
                                 "model.links[0].mass: expected a number, got 'abc'"));
  EXPECT_THAT(in_list, Not(HasSubstr("seterr_list.yaml")));
  const std::string new_map = error_of(f, {"solver.tol=1e-7", "solver.nosuch.x=1"});
  EXPECT_THAT(new_map, HasSubstr("--set 'solver.nosuch.x=1': solver.nosuch: unknown key 'nosuch'"));
  EXPECT_THAT(new_map, Not(HasSubstr("seterr_list.yaml")));
  // A map of the spec file on the way to a --set key stays located in the file.
  const std::string g = write_spec("seterr_file", "problem: pendulum\nmodel:\n  dofs: 2\nsolver:\n  tool: 1\n");
  EXPECT_THAT(error_of(g, {"solver.tol=1e-7"}), HasSubstr("seterr_file.yaml:5:3: solver.tool: unknown key 'tool'"));
  // A value with a quote is quoted as a shell would take it back.
  EXPECT_THAT(error_of(f, {"output.dir=[it's]"}), HasSubstr("--set 'output.dir=[it'\\''s]': output.dir"));
}

TEST(SpecErrors, ManagedIpoptOptionsHaveTheirOwnKeys) {
  const std::string f = write_spec("reserved", kMinimal);
  EXPECT_THAT(error_of(f, {"solver.ipopt.linear_solver=ma27"}),
              HasSubstr("'linear_solver' is set through solver.linear_solver, not solver.ipopt"));
  EXPECT_THAT(error_of(f, {"solver.ipopt.output_file=x.log"}), HasSubstr("gaitopt solve -o"));
}

std::string ipopt_error_of(const std::string& file, const std::vector<std::string>& sets) {
  try {
    check_ipopt_options(load_spec(file, sets).solver);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// Before: "'acceptible_tol' is not an IPOPT 3.11 option (see `gaitopt solve --help` or IPOPT's
// option list)", and that help lists no IPOPT option.
TEST(SpecErrors, AMisspelledIpoptOptionGetsTheNearestNamesAndWhereTheyAreListed) {
  const std::string f = write_spec("ipopt_typo", kMinimal);
  const std::string typo = ipopt_error_of(f, {"solver.ipopt.acceptible_tol=1e-4"});
  EXPECT_THAT(typo, HasSubstr("--set 'solver.ipopt.acceptible_tol=1e-4': solver.ipopt.acceptible_tol: "
                              "'acceptible_tol' is not an IPOPT 3.11 option (did you mean "
                              "'acceptable_tol'?)"));
  EXPECT_THAT(typo, HasSubstr("https://coin-or.github.io/Ipopt/OPTIONS.html"));
  // A part of a name finds the options that hold it.
  EXPECT_THAT(ipopt_error_of(f, {"solver.ipopt.print_timing=yes"}),
              HasSubstr("did you mean 'print_timing_statistics'?"));
  // An option gaitopt sets itself is suggested with the key that sets it.
  EXPECT_THAT(ipopt_error_of(f, {"solver.ipopt.max_iters=5"}),
              HasSubstr("'max_iter' (set through solver.max_iter)"));
  // Nothing near: no guess, still the list.
  const std::string far = ipopt_error_of(f, {"solver.ipopt.zzzz=1"});
  EXPECT_THAT(far, AllOf(Not(HasSubstr("did you mean")), HasSubstr("OPTIONS.html")));
  EXPECT_EQ(ipopt_error_of(f, {"solver.ipopt.acceptable_tol=1e-4"}), "(no error)");
}

TEST(SpecErrors, LbfgsSystemIsAChoiceWithItsOwnKey) {
  const std::string f = write_spec("lbfgs", kMinimal);
  EXPECT_THAT(error_of(f, {"solver.lbfgs_system=woodbury"}),
              AllOf(HasSubstr("solver.lbfgs_system"), HasSubstr("extended"),
                    HasSubstr("sherman-morrison")));
  EXPECT_THAT(error_of(f, {"solver.ipopt.limited_memory_aug_solver=extended"}),
              HasSubstr("set through solver.lbfgs_system"));
  EXPECT_EQ(load_spec(f, {"solver.lbfgs_system=sherman-morrison"}).solver.lbfgs_system,
            LbfgsSystem::kShermanMorrison);
}

TEST(Spec, ThePaperSpecsKeepIpoptsSolverPathAndTheDefaultRunDoesNot) {
  // The paper ran IPOPT's defaults; gaitopt's walking run changes the L-BFGS linear system, the
  // multiplier step, the barrier update's centrality and the corrector, the iterative
  // refinement, and finishes with the exact Hessian (docs/design.md). A spec that loses one of these lines fails here.
  const std::string dir = testing::source_dir() + "/specs/";
  const Spec walk = load_spec(dir + "predictive2d/walk.yaml");
  EXPECT_EQ(walk.solver.lbfgs_system, LbfgsSystem::kExtended);
  EXPECT_EQ(walk.solver.finish.hessian, FinishHessian::kExact);
  for (const auto& [name, text] : {std::pair{"alpha_for_y", "bound-mult"},
                                   std::pair{"quality_function_centrality", "log"},
                                   std::pair{"corrector_type", "affine"},
                                   std::pair{"min_refinement_steps", "0"},
                                   std::pair{"residual_ratio_max", "1e-8"}}) {
    const auto option = std::find_if(walk.solver.extra.begin(), walk.solver.extra.end(),
                                     [&](const IpoptOption& o) { return o.name == name; });
    ASSERT_NE(option, walk.solver.extra.end()) << "walk.yaml has no solver.ipopt." << name;
    EXPECT_EQ(option->text, text);
  }
  for (int g = 1; g <= 3; ++g) {
    const Spec paper = load_spec(dir + "predictive2d/walk_ig" + std::to_string(g) + ".yaml");
    EXPECT_EQ(paper.solver.lbfgs_system, LbfgsSystem::kShermanMorrison);
    EXPECT_TRUE(paper.solver.extra.empty()) << "walk_ig" << g << ".yaml";
    EXPECT_FALSE(paper.solver.finish.enabled()) << "walk_ig" << g << ".yaml";
  }
  for (int n = 2; n <= 10; ++n) {
    EXPECT_EQ(load_spec(dir + "pendulum/pendulum" + std::to_string(n) + ".yaml")
                  .solver.lbfgs_system,
              LbfgsSystem::kShermanMorrison);
  }
}

// Before, yaml-cpp kept the first of two equal keys and the second was silently ignored:
// appending `derivatives: fd` to a spec changed nothing.
TEST(SpecErrors, AKeyGivenTwiceIsRefusedWithBothPlaces) {
  const std::string top = write_spec("twice", "problem: pendulum\nderivatives: codegen\nmodel: {dofs: 2}\nderivatives: fd\n");
  EXPECT_THAT(error_of(top), HasSubstr("twice.yaml:4:1: derivatives: the key 'derivatives' is given twice in this map "
                                       "(first at line 2, column 1)"));
  const std::string nested = write_spec("twice_nested", "problem: pendulum\nsolver:\n  tol: 1e-6\n  max_iter: 5\n  tol: 1e-8\n");
  EXPECT_THAT(error_of(nested), HasSubstr("twice_nested.yaml:5:3: solver.tol: the key 'tol' is given twice"));
  const std::string ok = write_spec("once", "problem: pendulum\nmodel: {dofs: 2}\n");
  EXPECT_THAT(error_of(ok, {"solver.ipopt={print_level: 3, print_level: 5}"}),
              HasSubstr("the key 'print_level' is given twice"));
}

// Before, a 48 MB spec holding one list took 61 s and 3.9 GB before it was refused (exit 3).
TEST(SpecErrors, ASpecBeyondItsBoundsIsRefusedBeforeItIsRead) {
  std::string big = "problem: pendulum\nnotes: \"";
  big.append(1100000, 'x');
  EXPECT_THAT(error_of(write_spec("big", big + "\"\n")),
              HasSubstr("big.yaml: the spec file is 1.0 MiB; gaitopt reads one of at most 1 MiB"));
  std::string list = "problem: pendulum\nmodel:\n  dofs: 2\n  lengths: [";
  for (int i = 0; i < 20000; ++i) list += "1, ";
  EXPECT_THAT(error_of(write_spec("long_list", list + "1]\n")),
              HasSubstr("long_list.yaml:4:12: model.lengths: a list of 20001 items; gaitopt reads lists of at most 10000"));
  // Nine levels of nine aliases: 387 million values once expanded.
  std::string laughs = "problem: pendulum\na0: &a0 [x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level < 9; ++level) {
    laughs += fmt::format("a{0}: &a{0} [", level);
    for (int k = 0; k < 9; ++k) laughs += fmt::format("{}*a{}", k ? ", " : "", level - 1);
    laughs += "]\n";
  }
  EXPECT_THAT(error_of(write_spec("laughs", laughs)), HasSubstr("values (an alias counts at each use)"));
}

TEST(SpecErrors, InvalidYamlReportsItsPosition) {
  const std::string f = write_spec("badyaml", "problem: pendulum\nmodel: [dofs: 2\n");
  EXPECT_THAT(error_of(f), MatchesRegex(".*badyaml\\.yaml:[0-9]+:[0-9]+: not valid YAML.*"));
}

TEST(Spec, ShippedPerturbationMatchesTheSharedData) {
  const std::string shared = testing::shared_data() + "/pendulum/perturbation.csv";
  GAITOPT_REQUIRE_SHARED(shared);
  const Spec ours = load_spec(write_spec("pert", kMinimal));
  const Spec theirs = load_spec(write_spec("pert2", std::string(kMinimal) + "  perturbation: " + shared + "\n"));
  const PendulumOptions& a = ours.section<PendulumSection>().options;
  const PendulumOptions& b = theirs.section<PendulumSection>().options;
  ASSERT_EQ(a.perturbation_value.size(), b.perturbation_value.size());
  for (std::size_t i = 0; i < a.perturbation_value.size(); ++i) {
    EXPECT_DOUBLE_EQ(a.perturbation_value[i], b.perturbation_value[i]);
    EXPECT_NEAR(a.perturbation_time[i], 0.01 * i, 1e-12);
  }
}

TEST(Spec, PaperSpecsValidate) {
  for (int n = 2; n <= 10; ++n) {
    const std::string file = testing::source_dir() + "/specs/pendulum/pendulum" + std::to_string(n) + ".yaml";
    const Spec s = load_spec(file);
    const PendulumOptions& p = s.section<PendulumSection>().options;
    EXPECT_EQ(p.dofs, n);
    EXPECT_EQ(p.scaling, PendulumScaling::kPaper);
    EXPECT_NEAR(p.q_max, n == 3 ? 3 * M_PI : M_PI / 2, 1e-12);
  }
}


// The declarations are the one source of the shared keys: docs/spec.md's table is theirs.
TEST(SharedOptions, TheDocsHoldTheTableTheDeclarationsGive) {
  std::ifstream in(testing::source_dir() + "/docs/spec.md");
  const std::string docs((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string begin = "<!-- shared-options:begin -->\n", end = "<!-- shared-options:end -->";
  const auto b = docs.find(begin), e = docs.find(end);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  SharedOptions defaults;
  EXPECT_EQ(docs.substr(b + begin.size(), e - b - begin.size()),
            options_markdown([&](OptionVisitor& v) { defaults.visit_all(v); }))
      << "docs/spec.md's table of shared keys is stale: replace it with `gaitopt options`";
}

// Collects every enum option a declaration makes.
class ChoiceCollector : public OptionVisitor {
 public:
  std::vector<std::pair<std::string, ChoiceOption>> choices;

 protected:
  void number(const NumberOption&) override {}
  void integer(const IntegerOption&) override {}
  void boolean(const BooleanOption&) override {}
  void text(const TextOption&) override {}
  void choice(const ChoiceOption& o) override { choices.emplace_back(std::string(o.info.key), o); }
  void pass_through(const PassThroughOption&) override {}
  void section(const OptionInfo&, const SectionStyle&,
               const std::function<void(OptionVisitor&)>& visit_inner) override {
    visit_inner(*this);
  }
};

TEST(SharedOptions, EveryModeHasDistinctNamesThatSelectIt) {
  SharedOptions options;
  ChoiceCollector collector;
  options.visit_all(collector);
  ASSERT_GE(collector.choices.size(), 9u);  // scheme, derivatives and the solver's seven
  for (const auto& [key, c] : collector.choices) {
    std::set<std::string_view> names;
    for (std::size_t i = 0; i < c.choices.size(); ++i) {
      EXPECT_TRUE(names.insert(c.choices[i].first).second) << key << ": " << c.choices[i].first;
      EXPECT_FALSE(c.choices[i].second.empty()) << key << ": " << c.choices[i].first << " has no doc";
      c.set(static_cast<int>(i));
      EXPECT_EQ(c.current(), static_cast<int>(i)) << key << ": " << c.choices[i].first;
    }
  }
}

// What the effective spec writes reads back as the same options, for every shipped spec: the
// reader and the writer come from one declaration.
TEST(SharedOptions, TheEffectiveSpecReadsBackToTheSameOptions) {
  for (const auto& entry : fs::recursive_directory_iterator(testing::source_dir() + "/specs")) {
    if (entry.path().extension() != ".yaml" || entry.path().parent_path().filename() == "sweeps") {
      continue;
    }
    const Spec spec = load_spec(entry.path().string());
    SharedOptions written = spec;
    YAML::Emitter e;
    e.SetDoublePrecision(17);
    e << YAML::BeginMap;
    OptionEmitter emitter(e);
    written.visit_all(emitter);
    e << YAML::EndMap;
    auto source = std::make_shared<SpecSource>();
    source->file = "(effective spec)";
    MapReader top(YAML::Load(e.c_str()), "", source);
    SharedOptions read;
    read.transcription.min_intervals = spec.transcription.min_intervals;
    OptionReader reader(top);
    read.visit_all(reader);
    top.finish();
    auto json = [](SharedOptions o) { return options_json([&](OptionVisitor& v) { o.visit_all(v); }); };
    EXPECT_EQ(json(read).dump(), json(written).dump()) << entry.path();
  }
}

TEST(SharedOptions, TheRunRecordHasEveryOptionByName) {
  const Spec walk = load_spec(testing::source_dir() + "/specs/predictive2d/walk.yaml");
  SharedOptions shared = walk;
  const auto j = options_json([&](OptionVisitor& v) { shared.visit_all(v); });
  EXPECT_EQ(j["transcription"]["intervals"], 50);
  EXPECT_EQ(j["derivatives"], "codegen");
  EXPECT_EQ(j["solver"]["lbfgs_system"], "extended");
  EXPECT_EQ(j["solver"]["finish"]["hessian"], "exact");
  EXPECT_DOUBLE_EQ(j["solver"]["finish"]["tol"].get<double>(), 1e-8);
  EXPECT_EQ(j["solver"]["ipopt"]["alpha_for_y"], "bound-mult");
  EXPECT_EQ(j["codegen"]["cache_dir"], "");
  EXPECT_EQ(j["output"]["dir"], "reports/walk");
}

TEST(SharedOptions, AnEmptyPathWrittenAsDefaultReadsBackAsTheDefault) {
  const std::string f = write_spec("cache_default", kMinimal);
  EXPECT_EQ(load_spec(f, {"codegen.cache_dir=default"}).codegen.cache_dir, "");
  // A folder named default is a path, made absolute like every path a spec gives.
  EXPECT_EQ(load_spec(f, {"codegen.cache_dir=./default"}).codegen.cache_dir,
            std::filesystem::absolute("default").string());
}

// A mode this build lacks (adolc without ADOL-C) is refused with the reason and the others.
struct OneMethod {
  DerivativeMethod method = DerivativeMethod::kCodegen;
  void visit(OptionVisitor& v) {
    v.option("derivatives", method, "", {}, [](DerivativeMethod m) {
      return m == DerivativeMethod::kVm ? std::string("vm is switched off here") : std::string();
    });
  }
};

TEST(SpecErrors, AnUnavailableModeSaysWhyAndListsTheAvailableOnes) {
  auto source = std::make_shared<SpecSource>();
  source->file = "x.yaml";
  OneMethod o;
  MapReader ok(YAML::Load("derivatives: fd"), "", source);
  read_options(ok, o);
  EXPECT_EQ(o.method, DerivativeMethod::kFd);
  MapReader off(YAML::Load("derivatives: vm"), "", source);
  try {
    read_options(off, o);
    ADD_FAILURE() << "vm was accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("x.yaml:1:14: derivatives: vm is switched off here; available: "
                                    "codegen, adolc, fd"));
  }
  MapReader typo(YAML::Load("derivatives: vn"), "", source);
  try {
    read_options(typo, o);
    ADD_FAILURE() << "vn was accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("valid choices: codegen, adolc, fd"));
  }
}

// A result depends on the data files a spec names as much as on its text: each is listed, and
// a changed byte in one changes spec_hash (sweeps reuse a run only under the same hash).
TEST(Spec, TheDataFilesItNamesAreListedAndHashed) {
  const std::string root = testing::source_dir();
  auto names = [](const Spec& s) {
    std::set<std::string> out;
    for (const std::string& f : s.input_files) out.insert(fs::path(f).filename().string());
    return out;
  };
  EXPECT_THAT(names(load_spec(root + "/specs/pendulum/pendulum3.yaml")), ::testing::Contains("perturbation.csv"));
  const Spec walk = load_spec(root + "/specs/predictive2d/walk.yaml");
  EXPECT_THAT(names(walk), ::testing::IsSupersetOf({"gait2d.yaml", "gait2d_metabolics.csv"}));
  EXPECT_EQ(std::set<std::string>(walk.input_files.begin(), walk.input_files.end()).size(),
            walk.input_files.size()) << "each file once";
  EXPECT_EQ(walk.input_files.size(), 4u) << "model, surrogates (also gait2d.yaml), metabolics, guess";
  const Spec track = load_spec(root + "/specs/tracking3d/track.yaml");
  EXPECT_THAT(names(track), ::testing::IsSupersetOf({"subject1_3d.yaml", "ik_gait_1.mot", "id_gait_1.sto",
                                                      "grf_gait_1.mot"}));
  // The same spec text over a changed file: another hash.
  const std::string csv = (fs::temp_directory_path() / "gaitopt_spec_test" / "perturbation.csv").string();
  fs::create_directories(fs::path(csv).parent_path());
  fs::copy_file(root + "/data/pendulum/perturbation.csv", csv, fs::copy_options::overwrite_existing);
  const std::vector<std::string> sets{"model.perturbation=" + csv};
  const std::string before = spec_hash(load_spec(root + "/specs/pendulum/pendulum2.yaml", sets));
  EXPECT_EQ(spec_hash(load_spec(root + "/specs/pendulum/pendulum2.yaml", sets)), before);
  std::string text = testing::read_text(csv);
  text[text.find_last_of("0123456789")] ^= 1;  // one digit of the last row
  std::ofstream(csv, std::ios::trunc) << text;
  EXPECT_NE(spec_hash(load_spec(root + "/specs/pendulum/pendulum2.yaml", sets)), before);
}

}  // namespace
}  // namespace gaitopt
