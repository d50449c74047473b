#include "core/report/compare_reports.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "core/common/error.hpp"

namespace gaitopt {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using Verdict = MetricDiff::Verdict;
using Presence = RunComparison::Presence;

// The problem sizes: any change means another transcription, so results are not comparable.
const char* const kSizeKeys[] = {"variables", "equality_constraints", "inequality_constraints",
                                 "jacobian_nonzeros"};
// Context shown when it differs, never a regression: it explains other differences.
const char* const kContextKeys[] = {"problem.name",       "problem.fixed_variables",
                                    "problem.ipopt_variables", "derivatives.backend",
                                    "solver.linear_solver", "solver.hessian",
                                    "solver.lbfgs_system", "spec_hash"};

// One run's metrics.json, and the file it came from for error messages.
struct Metrics {
  Json json;
  std::string file;
};

// A or B: one report, or a sweep's runs by id (nullopt: a run folder without metrics.json).
struct Side {
  bool sweep = false;
  std::map<std::string, std::optional<Metrics>> runs;
};

// The value at a dotted key path, or nullptr.
const Json* find(const Json& j, const std::string& path) {
  const Json* at = &j;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? dot : dot - start);
    if (!at->is_object() || !at->contains(key)) return nullptr;
    at = &(*at)[key];
    if (dot == std::string::npos) return at;
    start = dot + 1;
  }
}

// An R² of the results: a key `r2` (or a map of them), or `r2_<something>` such as r2_mean —
// but not r2_sd, whose drop means a more even fit, not a worse one.
bool is_r2(const std::vector<std::string>& path) {
  for (const std::string& part : path) {
    if (part == "r2") return true;
    if (part.rfind("r2_", 0) == 0 && !part.ends_with("_sd")) return true;
  }
  return false;
}

// The values compare decides by must be what gaitopt writes (docs/reports.md): before, a
// `success: "false"` and `iterations: -1e308` were compared as if they were results.
void check_types(const Json& j, const std::string& file) {
  auto fail = [&](const std::string& key, const Json& v, const char* expected) {
    throw Error(fmt::format("{}: {}: expected {}, got {} (not a metrics.json gaitopt wrote)", file,
                            key, expected, v.dump()));
  };
  auto count = [&](const std::string& key, bool required) {
    const Json* v = find(j, key);
    if (v == nullptr) {
      if (required) throw Error(fmt::format("{}: {}: missing (not a metrics.json gaitopt wrote)", file, key));
      return;
    }
    if (!v->is_number_integer() || v->get<long long>() < 0) fail(key, *v, "a whole number ≥ 0");
  };
  const Json* status = find(j, "solver.status");
  if (status == nullptr || !status->is_string()) fail("solver.status", status ? *status : Json(), "IPOPT's status, a string");
  if (const Json* v = find(j, "solver.success"); v != nullptr && !v->is_boolean()) fail("solver.success", *v, "true or false");
  count("solver.iterations", true);
  for (const char* key : kSizeKeys) count(std::string("problem.") + key, false);
  if (const Json* v = find(j, "solver.objective"); v != nullptr && !v->is_null() && !v->is_number()) {
    fail("solver.objective", *v, "a number (or null for a NaN)");
  }
  if (const Json* t = find(j, "timing_s"); t != nullptr && t->is_object()) {
    for (const auto& [k, v] : t->items()) {
      if (!v.is_null() && (!v.is_number() || v.get<double>() < 0)) fail("timing_s." + k, v, "seconds ≥ 0");
    }
  }
  // R² values: in [0, 1], as gaitopt writes them (a fit worse than the mean is 0).
  std::vector<std::pair<const Json*, std::vector<std::string>>> pending{{find(j, "results"), {"results"}}};
  while (!pending.empty()) {
    auto [v, path] = pending.back();
    pending.pop_back();
    if (v == nullptr) continue;
    if (v->is_object()) {
      for (const auto& [k, sub] : v->items()) {
        auto p = path;
        p.push_back(k);
        pending.emplace_back(&sub, p);
      }
    } else if (is_r2(path) && v->is_number() && !(v->get<double>() >= 0 && v->get<double>() <= 1)) {
      fail(fmt::format("{}", fmt::join(path, ".")), *v, "an R² within [0, 1]");
    }
  }
}

Metrics read_metrics(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(fmt::format("{}: cannot read the file", file.string()));
  Json j;
  try {
    j = Json::parse(in);
  } catch (const Json::exception& e) {
    // nlohmann prefixes its messages with "[json.exception.parse_error.101] ": drop it.
    std::string what = e.what();
    if (const auto end = what.find("] "); what.rfind("[json.", 0) == 0 && end != std::string::npos) {
      what = what.substr(end + 2);
    }
    throw Error(fmt::format("{}: not valid JSON: {}", file.string(), what));
  }
  if (!j.is_object() || !j.contains("solver") || !j["solver"].is_object() ||
      !j.contains("problem") || !j["problem"].is_object()) {
    throw Error(fmt::format("{}: not a gaitopt metrics.json (expected an object with 'problem' and "
                            "'solver' objects, docs/reports.md)",
                            file.string()));
  }
  check_types(j, file.string());
  return {std::move(j), file.string()};
}

Side load_side_unguarded(const std::string& path) {
  const fs::path p(path);
  std::error_code ec;
  const fs::file_status st = fs::status(p, ec);
  if (!fs::exists(st)) throw Error(fmt::format("{}: no such file or folder", path));
  Side side;
  if (fs::is_regular_file(st)) {
    side.runs[""] = read_metrics(p);
    return side;
  }
  if (!fs::is_directory(st)) {
    throw Error(fmt::format("{}: neither a metrics.json file, a report folder nor a sweep folder", path));
  }
  if (fs::exists(p / "metrics.json")) {
    side.runs[""] = read_metrics(p / "metrics.json");
    return side;
  }
  if (!fs::is_directory(p / "runs")) {
    throw Error(fmt::format("{}: neither a report folder (it holds no metrics.json; an unfinished "
                            "solve leaves none) nor a sweep folder (it holds no runs/ folder)",
                            path));
  }
  side.sweep = true;
  for (const fs::directory_entry& e : fs::directory_iterator(p / "runs")) {
    if (!e.is_directory()) continue;  // runs/ may hold other files; runs are folders
    const std::string id = e.path().filename().string();
    if (fs::exists(e.path() / "metrics.json")) {
      side.runs[id] = read_metrics(e.path() / "metrics.json");
    } else {
      side.runs[id] = std::nullopt;
    }
  }
  return side;
}

// A folder that cannot be listed (permissions) is bad input, not a gaitopt bug.
Side load_side(const std::string& path) {
  try {
    return load_side_unguarded(path);
  } catch (const fs::filesystem_error& e) {
    throw Error(fmt::format("{}: cannot read: {}", path, e.code().message()));
  }
}

// A number at `key`: nullopt when absent or null (JSON has no NaN: a NaN objective is written as
// null); anything else is not a gaitopt metrics.json.
std::optional<double> number(const Metrics& m, const std::string& key) {
  const Json* v = find(m.json, key);
  if (v == nullptr || v->is_null()) return std::nullopt;
  if (!v->is_number()) {
    throw Error(fmt::format("{}: {}: expected a number, got {}", m.file, key, v->dump()));
  }
  return v->get<double>();
}

std::string text(const Json* v) { return v == nullptr || v->is_null() ? "" : v->dump(); }

double relative_change(double a, double b) {
  if (a == b) return 0;
  if (a == 0) return b > 0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  return (b - a) / std::abs(a);
}

std::string summary(const std::optional<Metrics>& m) {
  if (!m) return "—";
  const Json* status = find(m->json, "solver.status");
  const Json* it = find(m->json, "solver.iterations");
  const Json* obj = find(m->json, "solver.objective");
  return fmt::format("{}, {} iterations, objective {}",
                     status && status->is_string() ? status->get<std::string>() : "no status",
                     text(it).empty() ? "?" : text(it),
                     obj && obj->is_number() ? fmt::format("{:.10g}", obj->get<double>()) : "?");
}

class RunComparer {
 public:
  RunComparer(const CompareOptions& o, const std::string& id, std::vector<MetricDiff>& out,
              RunComparison& run)
      : options_(o), id_(id), out_(out), run_(run) {}

  void compare(const Metrics& a, const Metrics& b) {
    compare_status(a, b);
    for (const char* key : kSizeKeys) {
      const std::string k = std::string("problem.") + key;
      const std::string ta = text(find(a.json, k)), tb = text(find(b.json, k));
      if (ta != tb) add(k, ta, tb, numbers(a, b, k), "no change", Verdict::kRegressed);
    }
    compare_objective(a, b);
    compare_iterations(a, b);
    compare_results(find(a.json, "results"), find(b.json, "results"), {"results"});
    if (options_.timing) compare_timing(a, b);
    for (const char* key : kContextKeys) {
      const std::string ta = text(find(a.json, key)), tb = text(find(b.json, key));
      if (ta != tb) add(key, ta, tb, std::nullopt, "—", Verdict::kNote);
    }
  }

 private:
  void add(const std::string& key, const std::string& a, const std::string& b,
           std::optional<double> relative, const std::string& tolerance, Verdict verdict) {
    out_.push_back({id_, key, a, b, relative, tolerance, verdict});
    ++run_.differing;
    if (verdict == Verdict::kRegressed) run_.regressed_keys.push_back(key);
  }

  static std::optional<double> numbers(const Metrics& a, const Metrics& b, const std::string& key) {
    const auto x = number(a, key), y = number(b, key);
    if (x && y) return relative_change(*x, *y);
    return std::nullopt;
  }

  void compare_status(const Metrics& a, const Metrics& b) {
    const Json* sa = find(a.json, "solver.success");
    const Json* sb = find(b.json, "solver.success");
    const Json* status_a = find(a.json, "solver.status");
    // A report without `success` (never written so) counts by IPOPT's two success statuses.
    const auto succeeded = [](const Json* success, const Json* status) {
      if (success != nullptr && success->is_boolean()) return success->get<bool>();
      return status != nullptr && (*status == "Solve_Succeeded" || *status == "Solved_To_Acceptable_Level");
    };
    const bool ok_a = succeeded(sa, status_a);
    const bool ok_b = succeeded(sb, find(b.json, "solver.status"));
    if (ok_a != ok_b || text(sa) != text(sb)) {
      add("solver.success", text(sa), text(sb), std::nullopt, "stays true",
          ok_a && !ok_b ? Verdict::kRegressed : Verdict::kOk);
    }
    const std::string ta = text(status_a), tb = text(find(b.json, "solver.status"));
    if (ta != tb) {
      // From a success status any change is a regression (Solve_Succeeded to
      // Solved_To_Acceptable_Level too: a looser convergence); from a failure it is news.
      add("solver.status", ta, tb, std::nullopt, ok_a ? "no change from a success" : "—",
          ok_a ? Verdict::kRegressed : Verdict::kNote);
    }
  }

  void compare_objective(const Metrics& a, const Metrics& b) {
    const std::string key = "solver.objective";
    const auto x = number(a, key), y = number(b, key);
    const std::string tol = fmt::format("within ±{:g}", options_.objective);
    if (x && y) {
      if (*x == *y) return;
      const double rel = relative_change(*x, *y);
      // Either direction: a lower objective is another optimum too, to be looked at.
      add(key, text(find(a.json, key)), text(find(b.json, key)), rel, tol,
          std::abs(rel) <= options_.objective ? Verdict::kOk : Verdict::kRegressed);
    } else if (x || y) {
      add(key, text(find(a.json, key)), text(find(b.json, key)), std::nullopt, tol,
          x ? Verdict::kRegressed : Verdict::kNote);
    }
  }

  void compare_iterations(const Metrics& a, const Metrics& b) {
    const std::string key = "solver.iterations";
    const auto x = number(a, key), y = number(b, key);
    const std::string tol = fmt::format("increase ≤ {:g}", options_.iterations);
    if (x && y) {
      if (*x == *y) return;
      const double rel = relative_change(*x, *y);
      add(key, text(find(a.json, key)), text(find(b.json, key)), rel, tol,
          rel <= options_.iterations ? Verdict::kOk : Verdict::kRegressed);
    } else if (x || y) {
      add(key, text(find(a.json, key)), text(find(b.json, key)), std::nullopt, tol,
          x ? Verdict::kRegressed : Verdict::kNote);
    }
  }

  void compare_results(const Json* a, const Json* b, const std::vector<std::string>& path) {
    const bool obj_a = a != nullptr && a->is_object(), obj_b = b != nullptr && b->is_object();
    if (obj_a || obj_b) {
      if ((a == nullptr || obj_a) && (b == nullptr || obj_b)) {
        std::set<std::string> keys;
        if (obj_a) for (const auto& [k, v] : a->items()) keys.insert(k);
        if (obj_b) for (const auto& [k, v] : b->items()) keys.insert(k);
        for (const std::string& k : keys) {
          auto sub = path;
          sub.push_back(k);
          compare_results(obj_a && a->contains(k) ? &(*a)[k] : nullptr,
                          obj_b && b->contains(k) ? &(*b)[k] : nullptr, sub);
        }
        return;
      }
    }
    const std::string key = fmt::format("{}", fmt::join(path, "."));
    const std::string ta = text(a), tb = text(b);
    if (ta == tb) return;
    const bool num_a = a != nullptr && a->is_number(), num_b = b != nullptr && b->is_number();
    const std::optional<double> rel =
        num_a && num_b ? std::optional(relative_change(a->get<double>(), b->get<double>())) : std::nullopt;
    if (!is_r2(path) || !num_a) {
      add(key, ta, tb, rel, "—", Verdict::kNote);
      return;
    }
    // An R² is within [0, 1], so its tolerance is absolute; a higher R² never regresses.
    const std::string tol = fmt::format("drop ≤ {:g} (absolute)", options_.r2);
    const bool dropped = !num_b || a->get<double>() - b->get<double>() > options_.r2;
    add(key, ta, tb, rel, tol, dropped ? Verdict::kRegressed : Verdict::kOk);
  }

  void compare_timing(const Metrics& a, const Metrics& b) {
    const Json* ta = find(a.json, "timing_s");
    const Json* tb = find(b.json, "timing_s");
    std::set<std::string> keys;
    for (const Json* t : {ta, tb}) {
      if (t != nullptr && t->is_object()) for (const auto& [k, v] : t->items()) keys.insert(k);
    }
    for (const std::string& k : keys) {
      const std::string key = "timing_s." + k;
      const auto x = number(a, key), y = number(b, key);
      const std::string va = text(find(a.json, key)), vb = text(find(b.json, key));
      if (va == vb) continue;
      const std::optional<double> rel = x && y ? std::optional(relative_change(*x, *y)) : std::nullopt;
      if (k != "total") {
        add(key, va, vb, rel, "—", Verdict::kNote);  // the columns explain; the total decides
        continue;
      }
      const bool slower = x && (!y || *y > *options_.timing * *x);
      add(key, va, vb, rel, fmt::format("B ≤ {:g} × A", *options_.timing),
          slower ? Verdict::kRegressed : Verdict::kOk);
    }
  }

  const CompareOptions& options_;
  const std::string& id_;
  std::vector<MetricDiff>& out_;
  RunComparison& run_;
};

// A value for the Markdown table: strings without their JSON quotes, "—" for absent, 10
// significant digits (the JSON document keeps every digit).
std::string cell(const std::string& json_text) {
  if (json_text.empty()) return "—";
  const Json v = Json::parse(json_text);
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float()) return fmt::format("{:.10g}", v.get<double>());
  return json_text;
}

std::string format_relative(const std::optional<double>& r) {
  if (!r) return "—";
  if (std::isinf(*r)) return *r > 0 ? "+inf" : "-inf";
  return fmt::format("{:+.3g}", *r);
}

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::kOk: return "ok";
    case Verdict::kRegressed: return "REGRESSED";
    case Verdict::kNote: return "note";
  }
  return "";
}

const char* presence_name(Presence p) {
  switch (p) {
    case Presence::kBoth: return "both";
    case Presence::kOnlyA: return "only_a";
    case Presence::kOnlyB: return "only_b";
    case Presence::kNeither: return "neither";
  }
  return "";
}

std::string run_line(const RunComparison& r) {
  std::string line;
  switch (r.presence) {
    case Presence::kBoth:
      if (!r.comparable) return "not compared: " + r.note;
      line = r.regressed()
                 ? fmt::format("REGRESSED ({})", fmt::join(r.regressed_keys, ", "))
                 : r.differing == 0 ? std::string("ok, no metric differs")
                                    : fmt::format("ok, {} metric{} differ{}, none beyond tolerance",
                                                  r.differing, r.differing == 1 ? "" : "s",
                                                  r.differing == 1 ? "s" : "");
      line += fmt::format(" — A: {}; B: {}", r.a_summary, r.b_summary);
      break;
    case Presence::kOnlyA:
      line = fmt::format("REGRESSED: missing from B — A: {}", r.a_summary);
      break;
    case Presence::kOnlyB:
      line = fmt::format("new in B (noted, not a regression) — B: {}", r.b_summary);
      break;
    case Presence::kNeither:
      line = "not compared";
      break;
  }
  if (!r.note.empty()) line += " (" + r.note + ")";
  return line;
}

}  // namespace

const std::vector<std::string>& compare_tolerance_keys() {
  static const std::vector<std::string> keys = {"objective", "iterations", "r2"};
  return keys;
}

void set_compare_tolerance(CompareOptions& options, const std::string& assignment) {
  const std::string valid = fmt::format("{}", fmt::join(compare_tolerance_keys(), ", "));
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos) {
    throw Error(fmt::format("--tolerance '{}': expected KEY=VALUE with KEY one of {}", assignment, valid));
  }
  const std::string key = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  double* target = key == "objective" ? &options.objective
                   : key == "iterations" ? &options.iterations
                   : key == "r2"         ? &options.r2
                                         : nullptr;
  if (target == nullptr) {
    throw Error(fmt::format("--tolerance '{}': unknown key '{}'; valid keys: {}", assignment, key, valid));
  }
  double v = 0;
  std::size_t used = 0;
  try {
    v = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (value.empty() || used != value.size() || !std::isfinite(v) || v < 0) {
    throw Error(fmt::format("--tolerance '{}': '{}' is not a number ≥ 0 (valid keys: {})",
                            assignment, value, valid));
  }
  *target = v;
}

bool Comparison::regressed() const {
  for (const RunComparison& r : runs) {
    if (r.regressed()) return true;
  }
  return false;
}

Comparison compare_reports(const std::string& a, const std::string& b, const CompareOptions& options) {
  const Side side_a = load_side(a), side_b = load_side(b);
  if (side_a.sweep != side_b.sweep) {
    throw Error(fmt::format("cannot compare a {} ({}) with a {} ({}): give two reports or two sweeps",
                            side_a.sweep ? "sweep" : "report", a, side_b.sweep ? "sweep" : "report", b));
  }
  Comparison c;
  c.a_path = a;
  c.b_path = b;
  c.sweeps = side_a.sweep;
  c.options = options;
  std::set<std::string> ids;
  for (const auto& [id, m] : side_a.runs) ids.insert(id);
  for (const auto& [id, m] : side_b.runs) ids.insert(id);
  for (const std::string& id : ids) {
    const auto in_a = side_a.runs.find(id), in_b = side_b.runs.find(id);
    const std::optional<Metrics> none;
    const std::optional<Metrics>& ma = in_a == side_a.runs.end() ? none : in_a->second;
    const std::optional<Metrics>& mb = in_b == side_b.runs.end() ? none : in_b->second;
    RunComparison r;
    r.id = id;
    r.a_summary = summary(ma);
    r.b_summary = summary(mb);
    std::vector<std::string> incomplete;
    if (in_a != side_a.runs.end() && !ma) incomplete.push_back("A");
    if (in_b != side_b.runs.end() && !mb) incomplete.push_back("B");
    if (!incomplete.empty()) {
      r.note = fmt::format("its folder in {} holds no metrics.json: an incomplete report",
                           fmt::join(incomplete, " and "));
    }
    const std::string name_a = ma ? text(find(ma->json, "problem.name")) : "";
    const std::string name_b = mb ? text(find(mb->json, "problem.name")) : "";
    if (ma && mb && name_a != name_b) {
      // Different problems have different sizes, objectives and iterations: a table of
      // "regressions" would only mislead.
      if (!c.sweeps) {
        throw Error(fmt::format("{} is a report of {} and {} of {}: compare reports of one problem",
                                a, name_a.empty() ? "an unnamed problem" : name_a, b,
                                name_b.empty() ? "an unnamed problem" : name_b));
      }
      r.comparable = false;
      r.note = fmt::format("A is a report of {} and B of {}: not compared", name_a, name_b);
    } else if (ma && mb) {
      RunComparer(options, r.id, c.metrics, r).compare(*ma, *mb);
    } else if (ma) {
      r.presence = Presence::kOnlyA;
      r.regressed_keys.push_back("missing from B");
    } else {
      r.presence = mb ? Presence::kOnlyB : Presence::kNeither;
    }
    c.runs.push_back(std::move(r));
  }
  return c;
}

std::string Comparison::markdown() const {
  std::string out;
  const char* kind = sweeps ? "sweep" : "report";
  std::size_t in_a = 0, in_b = 0;
  for (const RunComparison& r : runs) {
    in_a += r.presence == Presence::kBoth || r.presence == Presence::kOnlyA;
    in_b += r.presence == Presence::kBoth || r.presence == Presence::kOnlyB;
  }
  out += fmt::format("A: `{}` ({})\nB: `{}` ({})\n", a_path, kind, b_path, kind);
  out += fmt::format("Tolerances: objective {:g} relative, iterations {:g} relative increase, "
                     "r2 {:g} absolute drop, timing {}\n\n",
                     options.objective, options.iterations, options.r2,
                     options.timing ? fmt::format("B's total ≤ {:g} × A's", *options.timing)
                                    : std::string("not compared (--timing)"));
  if (metrics.empty()) {
    out += "No metric differs.\n\n";
  } else {
    out += sweeps ? "| run | metric | A | B | change | tolerance | verdict |\n|---|---|---:|---:|---:|---|---|\n"
                  : "| metric | A | B | change | tolerance | verdict |\n|---|---:|---:|---:|---|---|\n";
    for (const MetricDiff& m : metrics) {
      if (sweeps) out += fmt::format("| {} ", m.run);
      out += fmt::format("| {} | {} | {} | {} | {} | {} |\n", m.key, cell(m.a), cell(m.b),
                         format_relative(m.relative), m.tolerance, verdict_name(m.verdict));
    }
    out += '\n';
  }
  out += sweeps ? fmt::format("Runs ({} in A, {} in B):\n", in_a, in_b) : std::string("Run:\n");
  for (const RunComparison& r : runs) {
    out += sweeps ? fmt::format("- `{}`: {}\n", r.id, run_line(r)) : fmt::format("- {}\n", run_line(r));
  }
  std::size_t bad = 0;
  for (const RunComparison& r : runs) bad += r.regressed();
  out += regressed() ? fmt::format("\nREGRESSED: {} of {} run{} beyond tolerance\n", bad, runs.size(),
                                   runs.size() == 1 ? "" : "s")
                     : std::string("\nWithin tolerance\n");
  return out;
}

std::string Comparison::json() const {
  nlohmann::ordered_json j;
  j["a"] = a_path;
  j["b"] = b_path;
  j["kind"] = sweeps ? "sweeps" : "reports";
  j["tolerances"] = {{"objective", options.objective},
                     {"iterations", options.iterations},
                     {"r2", options.r2},
                     {"timing", options.timing ? nlohmann::ordered_json(*options.timing) : nullptr}};
  j["regressed"] = regressed();
  j["metrics"] = nlohmann::ordered_json::array();
  for (const MetricDiff& m : metrics) {
    nlohmann::ordered_json e;
    if (sweeps) e["run"] = m.run;
    e["key"] = m.key;
    e["a"] = m.a.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json::parse(m.a);
    e["b"] = m.b.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json::parse(m.b);
    // JSON has no infinity: a change from 0 is written as null, like an absent one.
    e["relative_change"] = m.relative && std::isfinite(*m.relative)
                               ? nlohmann::ordered_json(*m.relative)
                               : nlohmann::ordered_json(nullptr);
    e["tolerance"] = m.tolerance;
    e["verdict"] = m.verdict == Verdict::kRegressed ? "regressed" : verdict_name(m.verdict);
    j["metrics"].push_back(e);
  }
  j["runs"] = nlohmann::ordered_json::array();
  for (const RunComparison& r : runs) {
    nlohmann::ordered_json e;
    if (sweeps) e["id"] = r.id;
    e["presence"] = presence_name(r.presence);
    e["verdict"] = r.regressed()                      ? "regressed"
                   : !r.comparable                    ? "not_comparable"
                   : r.presence == Presence::kOnlyB   ? "new"
                   : r.presence == Presence::kNeither ? "not_compared"
                                                      : "ok";
    e["regressed_keys"] = r.regressed_keys;
    e["a"] = r.a_summary;
    e["b"] = r.b_summary;
    e["line"] = run_line(r);
    j["runs"].push_back(e);
  }
  return j.dump(2) + "\n";
}

}  // namespace gaitopt
