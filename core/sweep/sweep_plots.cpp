#include "core/sweep/sweep_plots.hpp"

#include <cmath>
#include <algorithm>
#include <filesystem>
#include <map>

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

// What a metric of runs.csv measures, for an axis label.
std::string metric_title(const std::string& metric) {
  static const std::map<std::string, std::string> titles{
      {"total", "CPU time of the solve"},
      {"ipopt_other", "CPU time in IPOPT and the linear solver"},
      {"nlp_f", "CPU time of the objective"},
      {"nlp_g", "CPU time of the constraints"},
      {"grad_f", "CPU time of the objective gradient"},
      {"jac_g", "CPU time of the constraint Jacobian"},
      {"hess_l", "CPU time of the Lagrangian Hessian"},
      {"iterations", "IPOPT iterations"},
      {"time_per_iteration", "CPU time per iteration"},
      {"objective", "objective"},
      {"wall", "wall time of the solve"},
      {"setup", "set-up time"}};
  const auto it = titles.find(metric);
  return it != titles.end() ? fmt::format("{} ({})", it->second, metric) : metric;
}

// A step of 1, 2 or 5 × 10^k giving at most about 8 tics up to `top`, never below 1: iteration
// counts are integers.
int integer_tic_step(double top) {
  int step = 1;
  for (int scale = 1; step * 8 < top; scale *= 10) {
    for (int m : {1, 2, 5}) {
      step = m * scale;
      if (step * 8 >= top) break;
    }
  }
  return step;
}

}  // namespace

std::string sweep_runs_plot_script(const SweepSpec& sweep, const std::vector<SweepRow>& rows) {
  // A row of 18 px per run (room for its id at 9 pt); beyond 440 runs the ids no longer fit
  // and the rows are numbered as in runs.csv.
  const int n = static_cast<int>(rows.size());
  const bool ids = n <= 440;
  const int height = std::max(320, 130 + 18 * std::min(n, 440));
  std::size_t widest = 0;
  double most_iterations = 1;
  for (const SweepRow& r : rows) {
    widest = std::max(widest, r.run->id.size());
    const auto it = r.metrics.find("iterations");
    if (it != r.metrics.end() && std::isfinite(it->second)) most_iterations = std::max(most_iterations, it->second);
  }
  constexpr double kWidth = 1400, kPixelsPerCharacter = 7;  // Sans 9 pt, a wide average letter
  const double left = std::min(0.55, ((ids ? widest * kPixelsPerCharacter : 40.0) + 24) / kWidth);
  const double panel = (0.97 - left - 0.05) / 2;
  return filled(sweep_plots::kRuns,
                {{"HEIGHT", std::to_string(height)},
                 {"Y_MAX", fmt::format("{}", n - 0.4)},
                 {"TOP", fmt::format("{:.4f}", 1 - 60.0 / height)},
                 {"BOTTOM", fmt::format("{:.4f}", 50.0 / height)},
                 {"LEFT", fmt::format("{:.4f}", left)},
                 {"MIDDLE_LEFT", fmt::format("{:.4f}", left + panel)},
                 {"MIDDLE_RIGHT", fmt::format("{:.4f}", left + panel + 0.05)},
                 {"YTIC", ids ? ":ytic(2)" : ""},
                 {"ITERATION_STEP", std::to_string(integer_tic_step(most_iterations))},
                 {"TITLE", gnuplot_string(fmt::format(
                               "sweep {}: {} runs, top to bottom as in runs.csv (purple: converged; "
                               "orange: not converged)",
                               sweep.name, n))}});
}

bool write_sweep_plots(const SweepSpec& sweep, const std::vector<SweepRow>& rows,
                       const std::vector<ComparisonGroup>& groups, const std::string& plots_dir,
                       std::vector<std::string>& notes) {
  const fs::path plots(plots_dir);
  fs::create_directories(plots);
  std::string runs_dat = "# run id cpu_s iterations converged(1)/not(0)/no_report(-1)\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& m = rows[i].metrics;
    runs_dat += fmt::format("{} \"{}\" {} {} {}\n", i, rows[i].run->id, number_or_nan(m, "total"),
                            number_or_nan(m, "iterations"),
                            !rows[i].has_report ? -1 : rows[i].success ? 1 : 0);
  }
  write_file_atomically((plots / "runs.dat").string(), runs_dat);
  std::string script = sweep_runs_plot_script(sweep, rows);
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
    const std::string per = sweep.compare.per.empty() ? "" : " over " + sweep.compare.per;
    const std::string ratios = filled(
        sweep_plots::kRatios,
        {{"X_MAX", fmt::format("{}", k - 0.4)},
         {"XTICS_ROTATION", k > 8 ? "rotate by 30 right" : "norotate"},
         {"TITLE", gnuplot_string(fmt::format("sweep {}: {} against {}, mean ± SD{} (dashed: equal)",
                                            sweep.name, sweep.compare.axis, sweep.compare.reference, per))},
         {"Y_LABEL", gnuplot_string(fmt::format("{} relative to {}", metric_title(metric),
                                              sweep.compare.reference))}});
    const int width = std::max(1000, 200 + 70 * k);
    script += fmt::format("set terminal pngcairo size {},600 font ',10'\nset output 'ratios.png'\n", width) +
              ratios + fmt::format("set terminal svg size {},600\nset output 'ratios.svg'\n", width) + ratios;
  }
  write_file_atomically((plots / "plots.gp").string(), script);
  return run_gnuplot(plots.string(), "plots.gp", notes);
}

}  // namespace gaitopt
