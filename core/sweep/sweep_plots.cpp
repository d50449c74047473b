#include "core/sweep/sweep_plots.hpp"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "core/common/atomic_file.hpp"
#include "core/report/curves.hpp"
#include "core/sweep/plot_templates.hpp"

namespace gaitopt {
namespace fs = std::filesystem;
namespace {

std::string number_or_nan(const std::map<std::string, double>& m, const std::string& key) {
  const auto it = m.find(key);
  return it != m.end() && std::isfinite(it->second) ? fmt::format("{:.6g}", it->second) : "NaN";
}

// The template with every %NAME% replaced by its value.
std::string filled(std::string text, const std::vector<std::pair<std::string, std::string>>& values) {
  for (const auto& [name, value] : values) {
    const std::string placeholder = "%" + name + "%";
    for (auto at = text.find(placeholder); at != std::string::npos; at = text.find(placeholder, at)) {
      text.replace(at, placeholder.size(), value);
      at += value.size();
    }
  }
  return text;
}

}  // namespace

bool write_sweep_plots(const SweepSpec& sweep, const std::vector<SweepRow>& rows,
                       const std::vector<ComparisonGroup>& groups, const std::string& plots_dir,
                       std::vector<std::string>& notes) {
  const fs::path plots(plots_dir);
  fs::create_directories(plots);
  std::string runs_dat = "# run cpu_s iterations\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& m = rows[i].metrics;
    runs_dat += fmt::format("{} \"{}\" {} {}\n", i, rows[i].run->id, number_or_nan(m, "total"),
                            number_or_nan(m, "iterations"));
  }
  write_file_atomically((plots / "runs.dat").string(), runs_dat);
  std::string script = sweep_plots::kRuns;
  if (sweep.has_comparison && !sweep.compare.metrics.empty()) {
    const std::string metric = sweep.compare.metrics.front();
    std::string dat = "# bar label mean sd\n";
    int k = 0;
    for (const ComparisonGroup& g : groups) {
      for (const auto& [v, per_metric] : g.ratios) {
        const RatioStats s = mean_sd(per_metric.at(metric));
        if (s.n > 0) {
          dat += fmt::format("{} \"{} {}/{}\" {} {}\n", k++, g.label, v, sweep.compare.reference,
                             s.mean, s.sd);
        }
      }
    }
    write_file_atomically((plots / "ratios.dat").string(), dat);
    const std::string ratios =
        filled(sweep_plots::kRatios, {{"METRIC", metric}, {"X_MAX", fmt::format("{}", k - 0.4)}});
    script += "set terminal pngcairo size 1000,600 font ',10'\nset output 'ratios.png'\n" + ratios +
              "set terminal svg size 1000,600\nset output 'ratios.svg'\n" + ratios;
  }
  write_file_atomically((plots / "plots.gp").string(), script);
  return run_gnuplot(plots.string(), "plots.gp", notes);
}

}  // namespace gaitopt
