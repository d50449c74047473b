#include "core/sweep/sweep_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "core/common/atomic_file.hpp"
#include "core/sweep/sweep_plots.hpp"

namespace gaitopt {
namespace fs = std::filesystem;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Numbers of `results` down to two levels (results.speed_m_per_s, results.tracking.r2_mean);
// maps of many entries (per-curve tables) stay in the runs' own reports.
void flatten_results(const nlohmann::json& j, const std::string& prefix, int depth,
                     std::map<std::string, double>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix + "." + it.key();
    if (it->is_number()) {
      out[key] = it->get<double>();
    } else if (it->is_boolean()) {
      out[key] = it->get<bool>() ? 1.0 : 0.0;
    } else if (it->is_object() && depth < 2 && it->size() <= 12) {
      flatten_results(*it, key, depth + 1, out);
    }
  }
}

std::string value_of(const SweepRun& run, const std::string& axis) {
  if (axis == "spec") return run.spec_name;
  if (axis == "repeat") return std::to_string(run.repeat);
  for (const auto& [key, value] : run.settings) {
    if (key == axis) return value;
  }
  return "";
}

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string number(double v) {
  if (!std::isfinite(v)) return "";
  return fmt::format("{:.6g}", v);
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string stats_text(const RatioStats& s) {
  if (s.n == 0) return "—";
  if (s.n == 1) return fmt::format("{:.2f} (n=1)", s.mean);
  return fmt::format("{:.2f} ± {:.2f} (n={})", s.mean, s.sd, s.n);
}

}  // namespace

std::vector<SweepRow> collect_rows(const std::vector<SweepRun>& runs, const std::vector<RunState>& states,
                                   const std::string& out_dir) {
  std::vector<SweepRow> rows;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    SweepRow row;
    row.run = &runs[i];
    row.state = states[i];
    std::ifstream in(fs::path(run_dir(out_dir, runs[i])) / "metrics.json");
    if (in) {
      try {
        const nlohmann::json m = nlohmann::json::parse(in);
        row.has_report = true;
        row.status = m["solver"].value("status", "");
        row.success = m["solver"].value("success", false);
        const auto& t = m["timing_s"];
        for (const char* k : {"total", "ipopt_other", "nlp_f", "nlp_g", "grad_f", "jac_g", "hess_l", "setup", "wall"}) {
          row.metrics[k] = t.value(k, kNaN);
        }
        row.metrics["iterations"] = m["solver"].value("iterations", 0);
        row.metrics["objective"] = m["solver"].value("objective", kNaN);
        row.metrics["time_per_iteration"] =
            row.metrics["total"] / std::max(1.0, row.metrics["iterations"]);
        const auto& p = m["problem"];
        row.metrics["variables"] = p.value("variables", 0);
        row.metrics["constraints"] = p.value("equality_constraints", 0) + p.value("inequality_constraints", 0);
        if (m.contains("results") && m["results"].is_object()) flatten_results(m["results"], "results", 1, row.metrics);
      } catch (const std::exception&) {
        row.has_report = false;
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<ComparisonGroup> compare_runs(const SweepSpec& sweep, const std::vector<SweepRow>& rows) {
  std::vector<ComparisonGroup> groups;
  if (!sweep.has_comparison) return groups;
  const SweepComparison& c = sweep.compare;
  // Group label: the spec and every setting but the compared axis, `per` and the repeat.
  auto label_of = [&](const SweepRun& run) {
    std::vector<std::string> parts;
    if (c.axis != "spec" && c.per != "spec") parts.push_back(run.spec_name);
    for (const auto& [key, value] : run.settings) {
      if (key != c.axis && key != c.per) parts.push_back(key + "=" + value);
    }
    return parts.empty() ? std::string("all runs") : fmt::format("{}", fmt::join(parts, ", "));
  };
  std::vector<std::string> labels;
  for (const SweepRow& r : rows) {
    if (value_of(*r.run, c.axis).empty()) continue;
    const std::string l = label_of(*r.run);
    if (std::find(labels.begin(), labels.end(), l) == labels.end()) labels.push_back(l);
  }
  std::vector<std::string> metrics = c.metrics;
  for (const std::string& label : labels) {
    ComparisonGroup g;
    g.label = label;
    // cell[value][per] = the repeats' rows
    std::map<std::string, std::map<std::string, std::vector<const SweepRow*>>> cells;
    std::vector<std::string> values;
    for (const SweepRow& r : rows) {
      const std::string v = value_of(*r.run, c.axis);
      if (v.empty() || label_of(*r.run) != label) continue;
      const std::string p = value_of(*r.run, c.per);
      if (std::find(g.per_values.begin(), g.per_values.end(), p) == g.per_values.end()) g.per_values.push_back(p);
      if (std::find(values.begin(), values.end(), v) == values.end()) values.push_back(v);
      cells[v][p].push_back(&r);
    }
    // Medians over repeats of the successful runs; failed cells are missing.
    std::map<std::string, std::map<std::string, std::map<std::string, double>>> med;
    for (const auto& v : values) {
      for (const auto& p : g.per_values) {
        std::map<std::string, std::vector<double>> samples;
        for (const SweepRow* r : cells[v][p]) {
          if (!r->success) continue;
          for (const std::string& m : metrics) samples[m].push_back(r->metrics.at(m));
          samples["objective"].push_back(r->metrics.at("objective"));
        }
        for (auto& [m, s] : samples) med[v][p][m] = median(s);
      }
      double best = kNaN;
      for (const auto& p : g.per_values) {
        if (med[v][p].count("objective") && std::isfinite(med[v][p]["objective"])) {
          best = std::isfinite(best) ? std::min(best, med[v][p]["objective"]) : med[v][p]["objective"];
        }
      }
      g.best_objective[v] = best;
      for (const auto& p : g.per_values) {
        if (!med[v][p].count("objective")) continue;
        const double j = med[v][p]["objective"];
        if (std::isfinite(best) && j > c.exclusion * best) {
          g.excluded.push_back(fmt::format("{} = {}, {} = {}: objective {:.6g} > {} × best {:.6g}",
                                           c.axis, v, c.per, p, j, c.exclusion, best));
          med[v][p].clear();
        }
      }
    }
    for (std::size_t a = 0; a < values.size(); ++a) {
      for (std::size_t b = a + 1; b < values.size(); ++b) {
        const double x = g.best_objective[values[a]], y = g.best_objective[values[b]];
        if (std::isfinite(x) && std::isfinite(y) && std::abs(x - y) > (c.exclusion - 1) * std::min(x, y)) {
          g.warnings.push_back(fmt::format("the best objectives of {} = {} ({:.6g}) and {} ({:.6g}) differ by "
                                           "{:.1f} %: not the same optimum", c.axis, values[a], x, values[b], y,
                                           100 * std::abs(x - y) / std::min(x, y)));
        }
      }
    }
    for (const auto& v : values) {
      if (v == c.reference) continue;
      for (const std::string& m : metrics) {
        std::vector<double> ratios;
        for (const auto& p : g.per_values) {
          const auto& num = med[v][p];
          const auto& den = med[c.reference][p];
          const bool ok = num.count(m) && den.count(m) && std::isfinite(num.at(m)) &&
                          std::isfinite(den.at(m)) && den.at(m) != 0;
          ratios.push_back(ok ? num.at(m) / den.at(m) : kNaN);
        }
        g.ratios[v][m] = ratios;
      }
    }
    groups.push_back(std::move(g));
  }
  return groups;
}

namespace {

std::string runs_csv(const SweepSpec& sweep, const std::vector<SweepRow>& rows) {
  std::vector<std::string> axes;
  for (const SweepAxis& a : sweep.grid) axes.push_back(a.key);
  const std::vector<std::string> base_metrics = sweep_metric_names();
  std::set<std::string> result_keys;
  for (const SweepRow& r : rows) {
    for (const auto& [k, v] : r.metrics) {
      if (k.rfind("results.", 0) == 0) result_keys.insert(k);
    }
  }
  std::string csv = "id,spec";
  for (const auto& a : axes) csv += "," + csv_cell(a);
  csv += ",repeat,state,status,success";
  for (const auto& m : base_metrics) csv += "," + m;
  csv += ",variables,constraints,concurrent_runs";
  for (const auto& k : result_keys) csv += "," + csv_cell(k);
  csv += "\n";
  for (const SweepRow& r : rows) {
    csv += csv_cell(r.run->id) + "," + csv_cell(r.run->spec_name);
    for (const auto& a : axes) csv += "," + csv_cell(value_of(*r.run, a));
    csv += fmt::format(",{},{},{},{}", r.run->repeat, csv_cell(r.state.state), r.status,
                       r.has_report ? (r.success ? "true" : "false") : "");
    auto metric = [&](const std::string& k) { return r.metrics.count(k) ? number(r.metrics.at(k)) : ""; };
    for (const auto& m : base_metrics) csv += "," + metric(m);
    csv += "," + metric("variables") + "," + metric("constraints") + "," + std::to_string(r.state.concurrent_runs);
    for (const auto& k : result_keys) csv += "," + metric(k);
    csv += "\n";
  }
  return csv;
}

// summary.md without its closing lines (plots, notes).
std::string summary_markdown(const SweepSpec& sweep, const std::vector<SweepRow>& rows,
                             const std::vector<ComparisonGroup>& groups) {
  int solved = 0, reused = 0, not_solved = 0, succeeded = 0;
  for (const SweepRow& r : rows) {
    solved += r.state.state == "solved";
    reused += r.state.state == "reused";
    not_solved += r.state.state != "solved" && r.state.state != "reused";
    succeeded += r.success;
  }
  std::string md = fmt::format("# Sweep `{}`\n\n{} runs from `{}`: {} solved now, {} reused from earlier, {} not "
                               "solved; {} converged.\n\n",
                               sweep.name, rows.size(), sweep.file, solved, reused, not_solved, succeeded);
  md += "## Runs\n\n| run | state | status | iterations | objective | CPU s | s/iteration | beside |\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (const SweepRow& r : rows) {
    auto metric = [&](const std::string& k) { return r.metrics.count(k) ? number(r.metrics.at(k)) : "—"; };
    const std::string state = r.state.note.empty() ? r.state.state : r.state.state + ": " + r.state.note;
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", r.run->id, state,
                      r.has_report ? r.status : "no report", metric("iterations"), metric("objective"),
                      metric("total"), metric("time_per_iteration"), r.state.concurrent_runs - 1);
  }
  md += "\n\"beside\": how many other runs of the sweep ran at the same time (timings of runs that "
        "shared the machine are comparable only with each other).\n";
  if (!sweep.has_comparison) return md;
  const SweepComparison& c = sweep.compare;
  md += fmt::format("\n## Ratios of {} to {} = {}\n\nFormed per {} (repeats reduced to their median), "
                    "then mean ± SD (n − 1) over the {} values; a run is excluded when its objective "
                    "exceeds {} × the best of its setting (docs/formulation.md §4.3–4.4).\n",
                    c.axis, c.axis, c.reference, c.per, c.per, c.exclusion);
  for (const ComparisonGroup& g : groups) {
    md += fmt::format("\n### {}\n\n| {} |", g.label, c.axis);
    for (const auto& m : c.metrics) md += " " + m + " |";
    md += "\n|---|";
    for (std::size_t i = 0; i < c.metrics.size(); ++i) md += "---|";
    md += "\n";
    for (const auto& [v, per_metric] : g.ratios) {
      md += fmt::format("| {} / {} |", v, c.reference);
      for (const auto& m : c.metrics) md += " " + stats_text(mean_sd(per_metric.at(m))) + " |";
      md += "\n";
    }
    md += "\nBest objective per setting: ";
    std::vector<std::string> bests;
    for (const auto& [v, best] : g.best_objective) bests.push_back(fmt::format("{} {}", v, number(best)));
    md += fmt::format("{}.\n", fmt::join(bests, ", "));
    if (!g.excluded.empty()) md += fmt::format("\nExcluded: {}.\n", fmt::join(g.excluded, "; "));
    for (const auto& w : g.warnings) md += "\n**Warning:** " + w + ".\n";
  }
  return md;
}

nlohmann::ordered_json sweep_json(const SweepSpec& sweep, const std::vector<SweepRow>& rows,
                                  const std::vector<ComparisonGroup>& groups) {
  nlohmann::ordered_json j;
  j["name"] = sweep.name;
  j["file"] = sweep.file;
  j["runs"] = nlohmann::ordered_json::array();
  for (const SweepRow& r : rows) {
    nlohmann::ordered_json run{{"id", r.run->id}, {"spec", r.run->spec}, {"repeat", r.run->repeat},
                               {"state", r.state.state}, {"status", r.status}, {"success", r.success},
                               {"concurrent_runs", r.state.concurrent_runs}};
    for (const auto& [k, v] : r.run->settings) run["settings"][k] = v;
    for (const auto& [k, v] : r.metrics) {
      if (std::isfinite(v)) run["metrics"][k] = v;
    }
    j["runs"].push_back(run);
  }
  if (!sweep.has_comparison) return j;
  const SweepComparison& c = sweep.compare;
  j["comparison"] = {{"axis", c.axis}, {"reference", c.reference}, {"per", c.per}, {"exclusion", c.exclusion}};
  for (const ComparisonGroup& g : groups) {
    nlohmann::ordered_json gj{{"label", g.label}, {"per_values", g.per_values}, {"excluded", g.excluded},
                              {"warnings", g.warnings}};
    for (const auto& [v, per_metric] : g.ratios) {
      for (const auto& [m, ratios] : per_metric) {
        const RatioStats s = mean_sd(ratios);
        nlohmann::ordered_json values = nlohmann::ordered_json::array();
        for (double x : ratios) values.push_back(std::isfinite(x) ? nlohmann::ordered_json(x) : nullptr);
        gj["ratios"][v][m] = {{"mean", s.mean}, {"sd", s.sd}, {"n", s.n}, {"values", values}};
      }
    }
    j["comparison"]["groups"].push_back(gj);
  }
  return j;
}

}  // namespace

std::vector<std::string> write_sweep_report(const SweepSpec& sweep, const std::vector<SweepRow>& rows,
                                            const std::string& out_dir) {
  std::vector<std::string> notes;
  fs::create_directories(out_dir);
  write_file_atomically((fs::path(out_dir) / "runs.csv").string(), runs_csv(sweep, rows));
  const std::vector<ComparisonGroup> groups = compare_runs(sweep, rows);
  std::string md = summary_markdown(sweep, rows, groups);
  write_file_atomically((fs::path(out_dir) / "sweep.json").string(),
                        sweep_json(sweep, rows, groups).dump(2) + "\n");
  if (write_sweep_plots(sweep, rows, groups, (fs::path(out_dir) / "plots").string(), notes)) {
    md += "\nPlots: `plots/runs.png` (CPU time and iterations per run)";
    md += sweep.has_comparison ? ", `plots/ratios.png` and `.svg` (the first metric's ratios).\n" : ".\n";
  }
  for (const auto& n : notes) md += "\n- Note: " + n + "\n";
  write_file_atomically((fs::path(out_dir) / "summary.md").string(), md);
  return notes;
}

}  // namespace gaitopt
