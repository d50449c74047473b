#include "core/sweep/sweep_definition.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/common/error.hpp"
#include "core/common/text_hash.hpp"
#include "core/io/yaml_reader.hpp"
#include "core/run/spec.hpp"

namespace gaitopt {
namespace fs = std::filesystem;

std::string sweep_name_problem(const std::string& name) {
  if (name.empty()) return "expected a name";
  if (name.front() == '.') {
    return fmt::format("got '{}'; a sweep's name names its folder (reports/sweeps/<name>) and "
                       "its Slurm jobs, so it must not start with '.'", name);
  }
  for (char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-') {
      return fmt::format("got '{}'; a sweep's name names its folder (reports/sweeps/<name>) and its "
                         "Slurm jobs: use letters, digits, '.', '_' and '-' only",
                         name);
    }
  }
  return "";
}

const std::vector<std::string>& sweep_metric_names() {
  static const std::vector<std::string> names{
      "total", "ipopt_other", "nlp_f", "nlp_g", "grad_f", "jac_g", "hess_l",
      "iterations", "time_per_iteration", "objective", "wall", "setup"};
  return names;
}

std::string id_text(const std::string& value) {
  std::string out;
  for (char c : value) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' ||
                      c == '+' || c == '-';
    out += keep ? c : '-';
  }
  return out.empty() ? "-" : out;
}

std::string run_id_part(const std::string& value) {
  const std::string text = id_text(value);
  // A text that is not the value itself could be another value's too ("a b", "a/b" and "a-b"
  // all read a-b): it carries the value's hash, after a '~' that no kept text holds.
  return text == value ? text : text + "~" + fnv1a_hex(value).substr(0, 8);
}

namespace {

std::vector<Setting> settings_of(MapReader& map) {
  std::vector<Setting> out;
  for (const auto& [key, text, where] : map.scalar_entries()) {
    if (key.empty()) map.fail(key, "empty key");
    out.emplace_back(key, text);
  }
  return out;
}

void read_comparison(MapReader& c, SweepSpec& s) {
  SweepComparison& cmp = s.compare;
  std::vector<std::string> axes;
  for (const SweepAxis& a : s.grid) axes.push_back(a.key);
  std::vector<std::string> with_spec = axes;
  with_spec.insert(with_spec.begin(), "spec");
  if (!c.has("axis")) c.fail("axis", "required: the grid key whose values are compared");
  cmp.axis = c.choice("axis", "", with_spec);
  const auto& values = cmp.axis == "spec" ? s.specs : std::find_if(s.grid.begin(), s.grid.end(), [&](const SweepAxis& a) {
    return a.key == cmp.axis;
  })->values;
  std::vector<std::string> reference_choices = values;
  if (cmp.axis == "spec") {
    reference_choices.clear();
    for (const auto& f : s.specs) reference_choices.push_back(fs::path(f).stem().string());
  }
  if (!c.has("reference")) c.fail("reference", "required: the value the others are divided by");
  cmp.reference = c.choice("reference", "", reference_choices);
  std::vector<std::string> per_choices;
  for (const auto& a : with_spec) {
    if (a != cmp.axis) per_choices.push_back(a);
  }
  per_choices.push_back("repeat");
  cmp.per = c.choice("per", "initial_guess.number", per_choices);
  if (c.has("metrics")) {
    cmp.metrics = c.strings("metrics");
    for (const std::string& m : cmp.metrics) {
      if (std::find(sweep_metric_names().begin(), sweep_metric_names().end(), m) == sweep_metric_names().end()) {
        c.fail("metrics", fmt::format("'{}' is not a metric; valid: {}", m, fmt::join(sweep_metric_names(), ", ")));
      }
    }
  } else {
    cmp.metrics = {"total", "iterations", "time_per_iteration"};
  }
  cmp.exclusion = c.number("exclusion", 1.01, 1.0, 10.0);
  c.finish();
}

}  // namespace

SweepSpec load_sweep_spec(const std::string& file) {
  const YAML::Node root = load_yaml_file(file, "sweep spec", kSpecLimits);
  auto source = std::make_shared<SpecSource>();
  source->file = file;
  source->base_dir = fs::path(file).parent_path().string();
  MapReader top(root, "", source);
  SweepSpec s;
  s.file = file;
  s.name = top.string("name", fs::path(file).stem().string());
  if (const std::string why = sweep_name_problem(s.name); !why.empty()) {
    top.fail("name", fmt::format("{}{}", why,
                                 top.has("name") ? "" : " (this is the file's name; set name: to another)"));
  }
  if (!top.has("specs")) top.fail("specs", "required key missing: expected a list of problem spec files");
  const std::vector<std::string> listed = top.strings("specs");
  if (listed.empty()) top.fail("specs", "expected at least one problem spec file");
  std::set<std::string> stems;
  for (const std::string& f : listed) {
    fs::path p(f);
    if (p.is_relative()) p = fs::path(source->base_dir) / p;
    if (!fs::is_regular_file(p)) top.fail("specs", fmt::format("file '{}' does not exist", p.string()));
    s.specs.push_back(fs::weakly_canonical(p).string());
    if (!stems.insert(p.stem().string()).second) {
      top.fail("specs", fmt::format("two specs named '{}': run ids start with the spec's name", p.stem().string()));
    }
  }
  MapReader fixed = top.map("set");
  s.fixed = settings_of(fixed);
  MapReader grid = top.map("grid");
  for (const std::string& key : grid.keys()) {
    SweepAxis axis{key, grid.strings(key)};
    if (axis.values.empty()) grid.fail(key, "expected at least one value");
    std::set<std::string> distinct(axis.values.begin(), axis.values.end());
    if (distinct.size() != axis.values.size()) grid.fail(key, "a value is listed twice");
    s.grid.push_back(std::move(axis));
  }
  MapReader per_spec = top.map("per_spec");
  for (const std::string& name : per_spec.keys()) {
    if (!stems.count(name)) {
      per_spec.fail(name, fmt::format("'{}' is not the name of one of the specs", name));
    }
    MapReader axes = per_spec.map(name);
    std::vector<SweepAxis> own;
    std::vector<Setting> fixed_here;
    for (const std::string& key : axes.keys()) {
      if (std::any_of(s.grid.begin(), s.grid.end(), [&](const SweepAxis& a) { return a.key == key; })) {
        own.push_back({key, axes.strings(key)});
        if (own.back().values.empty()) axes.fail(key, "expected at least one value");
      } else {
        fixed_here.emplace_back(key, axes.string(key, ""));
      }
    }
    axes.finish();
    s.per_spec.emplace_back(name, std::move(own));
    s.per_spec_fixed.emplace_back(name, std::move(fixed_here));
  }
  for (MapReader e : top.list_of_maps("extra")) {
    std::vector<Setting> combo = settings_of(e);
    for (const Setting& setting : combo) {
      const std::string& key = setting.first;
      if (std::none_of(s.grid.begin(), s.grid.end(), [&](const SweepAxis& a) { return a.key == key; })) {
        e.fail(key, "extra combinations set grid keys only (add the key to grid: with its values)");
      }
    }
    s.extra.push_back(std::move(combo));
  }
  s.repeat = top.integer("repeat", 1, 1, 1000);
  s.run_timeout_s = top.number("run_timeout", 0, 0, 1e7);
  if (top.has("compare")) {
    MapReader c = top.map("compare");
    s.has_comparison = true;
    read_comparison(c, s);
  }
  top.finish();

  // Bounded before anything is expanded: a few lines of grid can name billions of runs.
  double count = static_cast<double>(s.specs.size()) * s.repeat;
  for (const SweepAxis& a : s.grid) {
    std::size_t most = a.values.size();
    for (const auto& [name, axes] : s.per_spec) {
      for (const SweepAxis& own : axes) {
        if (own.key == a.key) most = std::max(most, own.values.size());
      }
    }
    count *= static_cast<double>(most);
  }
  count += static_cast<double>(s.extra.size() * s.specs.size()) * s.repeat;
  constexpr double kMaxRuns = 100000;
  if (count > kMaxRuns) {
    throw Error(fmt::format("{}: the sweep has {:.0f} runs, more than gaitopt takes ({:.0f}); split it",
                            file, count, kMaxRuns));
  }
  // Every run must be a valid solve: load each spec with its overrides now, before anything
  // is solved, and say which run and which sweep key a failure comes from. Beyond 500 runs
  // (0.3 s of loading) only the first run with each value of each key is loaded; a
  // combination that is invalid only jointly then fails as its own run, with the reason.
  const std::vector<SweepRun> runs = expand_runs(s);
  std::set<std::string> checked;
  for (const SweepRun& run : runs) {
    bool new_value = runs.size() <= 500 || checked.insert(run.spec).second;
    for (const auto& [key, value] : run.settings) new_value = checked.insert(run.spec + " " + key + "=" + value).second || new_value;
    if (!new_value) continue;
    try {
      (void)load_spec(run.spec, run.overrides);
    } catch (const Error& e) {
      throw Error(fmt::format("{}: run {}: {}", file, run.id, e.what()));
    }
  }
  return s;
}

namespace {

std::vector<std::vector<Setting>> combinations(const SweepSpec& sweep, const std::string& spec_name) {
  std::vector<std::vector<Setting>> combos{{}};
  for (const SweepAxis& axis : sweep.grid) {
    const std::vector<std::string>* values = &axis.values;
    for (const auto& [name, axes] : sweep.per_spec) {
      for (const SweepAxis& own : axes) {
        if (name == spec_name && own.key == axis.key) values = &own.values;
      }
    }
    std::vector<std::vector<Setting>> next;
    for (const auto& combo : combos) {
      for (const std::string& v : *values) {
        auto c = combo;
        c.emplace_back(axis.key, v);
        next.push_back(std::move(c));
      }
    }
    combos = std::move(next);
  }
  for (const auto& extra : sweep.extra) {
    // In axis order, so that an extra run's id reads like the grid's.
    std::vector<Setting> ordered;
    for (const SweepAxis& axis : sweep.grid) {
      for (const auto& kv : extra) {
        if (kv.first == axis.key) ordered.push_back(kv);
      }
    }
    if (std::find(combos.begin(), combos.end(), ordered) == combos.end()) combos.push_back(ordered);
  }
  return combos;
}

}  // namespace

std::vector<SweepRun> expand_runs(const SweepSpec& sweep) {
  std::vector<SweepRun> runs;
  for (const std::string& spec : sweep.specs) {
    const std::string stem = fs::path(spec).stem().string();
    for (const auto& combo : combinations(sweep, stem)) {
      for (int r = 1; r <= sweep.repeat; ++r) {
        SweepRun run;
        run.spec = spec;
        run.spec_name = stem;
        run.settings = combo;
        run.repeat = r;
        run.id = run_id_part(stem);
        for (const auto& [key, value] : combo) run.id += "__" + run_id_part(key) + "=" + run_id_part(value);
        run.id += "__r" + std::to_string(r);
        for (const auto& [key, value] : sweep.fixed) run.overrides.push_back(key + "=" + value);
        for (const auto& [name, settings] : sweep.per_spec_fixed) {
          if (name != stem) continue;
          for (const auto& [key, value] : settings) run.overrides.push_back(key + "=" + value);
        }
        for (const auto& [key, value] : combo) run.overrides.push_back(key + "=" + value);
        runs.push_back(std::move(run));
      }
    }
  }
  // Run ids name folders: two runs with one id would share a report. Injective by the rule
  // above unless two hashes collide, which is said rather than solved into one folder.
  std::map<std::string, const SweepRun*> seen;
  for (const SweepRun& run : runs) {
    const auto [at, fresh] = seen.emplace(run.id, &run);
    if (!fresh) {
      throw Error(fmt::format("{}: two runs would share the id {} ({} and {}): change one of the "
                              "values", sweep.file, run.id, fmt::join(at->second->overrides, " "),
                              fmt::join(run.overrides, " ")));
    }
  }
  return runs;
}

}  // namespace gaitopt
