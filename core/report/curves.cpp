#include "core/report/curves.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "core/common/atomic_file.hpp"
#include "core/common/subprocess.hpp"

namespace gaitopt {
namespace fs = std::filesystem;

void compare_with_measurement(GaitCurve& c) {
  if (!c.has_measurement()) return;
  double mean_y = 0;
  int n = 0;
  for (double y : c.mean) {
    if (std::isfinite(y)) {
      mean_y += y;
      ++n;
    }
  }
  if (n == 0) {
    c.mean.clear();
    c.sd.clear();
    return;
  }
  mean_y /= n;
  double ss_res = 0, ss_tot = 0;
  for (std::size_t i = 0; i < c.mean.size(); ++i) {
    if (!std::isfinite(c.mean[i])) continue;
    ss_res += (c.mean[i] - c.simulated[i]) * (c.mean[i] - c.simulated[i]);
    ss_tot += (c.mean[i] - mean_y) * (c.mean[i] - mean_y);
  }
  c.r2 = ss_tot > 0 ? std::max(0.0, 1.0 - ss_res / ss_tot) : 0.0;
  c.rmse = std::sqrt(ss_res / n);
}

bool run_gnuplot(const std::string& plots_dir, const std::string& script,
                 std::vector<std::string>& notes) {
  // Not stoppable: a first Ctrl-C lets the report finish (gnuplot takes a moment), a second
  // ends gaitopt, which std::system would have ignored while gnuplot ran.
  const std::string log = (fs::path(plots_dir) / "gnuplot.log").string();
  std::error_code ec;
  fs::remove(log, ec);
  const CommandResult r = run_command({"gnuplot", script}, log, false, plots_dir);
  if (!r.started) {
    notes.push_back("gnuplot not found (Debian: apt-get install gnuplot-nox): no PNG/SVG plots; "
                    "the plot data and script are in plots/");
    return false;
  }
  if (r.exit_code != 0) {
    notes.push_back("gnuplot failed (see plots/gnuplot.log); the plot data and script are in plots/");
    return false;
  }
  return true;
}

CurveSheet emg_activation_sheet() {
  return {"muscle activations",
          "EMG envelopes, mean ± 2 SD scaled to the simulated peak (grey band, dashed mean; not "
          "tracked)",
          "activation (0–1)", true};
}

std::string axis_label(const std::string& unit) {
  // The units of gaitopt's curves (core/problems/*: angles, joint moments, ground reactions).
  static const std::map<std::string, std::string> quantities{
      {"deg", "angle [deg]"},         {"rad", "angle [rad]"},
      {"N·m", "moment [N·m]"},        {"N·m/kg", "moment [N·m/kg]"},
      {"N", "force [N]"},             {"%BW", "force [% body weight]"},
      {"m", "position [m]"},          {"m/s", "velocity [m/s]"}};
  const auto it = quantities.find(unit);
  return it != quantities.end() ? it->second : "[" + unit + "]";
}

std::string coordinate_title(const std::string& coordinate, bool moment) {
  std::string name = coordinate, side;
  if (name.ends_with("_r")) side = " (right)";
  if (name.ends_with("_l")) side = " (left)";
  if (!side.empty()) name.resize(name.size() - 2);
  for (char& ch : name) ch = ch == '_' ? ' ' : ch;
  if (moment) {
    if (name.ends_with(" angle")) name.resize(name.size() - 6);
    name += " moment";
  }
  return name + side;
}

std::string gnuplot_string(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '\\' || c == '"') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::vector<std::string> write_gait_plots(const std::string& dir, const std::vector<GaitCurve>& curves,
                                          std::vector<std::string>& notes,
                                          const CurvePlotLayout& layout) {
  const fs::path plots = fs::path(dir) / "plots";
  fs::create_directories(plots / "data");
  std::map<std::string, std::vector<const GaitCurve*>> sheets;
  for (const GaitCurve& c : curves) {
    sheets[c.group].push_back(&c);
    std::ostringstream out;
    out << "# percent simulated measured_mean measured_minus_2sd measured_plus_2sd\n";
    for (std::size_t i = 0; i < c.percent.size(); ++i) {
      out << c.percent[i] << ' ' << c.simulated[i];
      if (c.has_measurement() && std::isfinite(c.mean[i])) {
        out << ' ' << c.mean[i] << ' ' << c.mean[i] - 2 * c.sd[i] << ' ' << c.mean[i] + 2 * c.sd[i];
      } else {
        out << " NaN NaN NaN";
      }
      out << '\n';
    }
    write_file_atomically((plots / "data" / (c.id + ".dat")).string(), out.str());
  }
  std::vector<std::string> files;
  {
    // Titles and labels are printed as written (noenhanced): '_' and '^' are no sub- or
    // superscripts.
    std::ostringstream gp;
    gp << "# gnuplot script written by gaitopt; run `gnuplot " << layout.script
       << "` in this folder\n"
          "set datafile missing 'NaN'\nset key off\nset grid\nset xrange ["
       << layout.x_min << ':' << layout.x_max << "]\n"
          "set style fill transparent solid 0.35 noborder\n"
       << "set xlabel " << gnuplot_string(layout.x_label) << "\n";
    for (double x : layout.vertical_lines) {
      gp << "set arrow from " << x << ", graph 0 to " << x << ", graph 1 nohead dt 3 lc rgb '#2c3e50'\n";
    }
    for (const auto& [sheet, members] : sheets) {
      const auto style = layout.sheets.find(sheet);
      const CurveSheet look = style != layout.sheets.end() ? style->second : CurveSheet{};
      std::string name = look.title.empty() ? sheet : look.title;
      for (char& ch : name) ch = ch == '_' ? ' ' : ch;
      const std::string title =
          fmt::format("gaitopt {} (red) vs {}{}", name, look.against.empty() ? layout.against : look.against,
                      layout.caption.empty() ? "" : "; " + layout.caption);
      const int n = static_cast<int>(members.size());
      const int cols = 3, rows = (n + cols - 1) / cols;
      for (const auto& [term, ext] : {std::pair{"pngcairo size 1500," , "png"}, std::pair{"svg size 1500,", "svg"}}) {
        gp << "set terminal " << term << 330 * rows << " noenhanced font 'Sans,10'\n";
        gp << "set output '" << sheet << '.' << ext << "'\n";
        gp << (look.y_from_zero ? "set yrange [0:*]\n" : "set yrange [*:*]\n");
        gp << "set multiplot layout " << rows << ',' << cols << " title " << gnuplot_string(title)
           << "\n";
        for (const GaitCurve* c : members) {
          std::string plot_title = c->title;
          if (c->has_measurement()) plot_title += fmt::format("  R² = {:.2f}", c->r2);
          gp << "set title " << gnuplot_string(plot_title) << "\nset ylabel "
             << gnuplot_string(look.y_label.empty() ? axis_label(c->unit) : look.y_label) << "\n";
          gp << "plot 'data/" << c->id << ".dat' ";
          if (c->has_measurement()) {  // else no band: gnuplot warns of a file without points
            gp << "using 1:4:5 with filledcurves lc rgb '#888888', "
               << "'' using 1:3 with lines dt 2 lc rgb '#444444', '' ";
          }
          gp << "using 1:2 with lines lw 2 lc rgb '#c0392b'\n";
        }
        gp << "unset multiplot\nset output\n";
      }
    }
    write_file_atomically((plots / layout.script).string(), gp.str());
  }
  files.push_back(fmt::format("plots/{} — the gnuplot script (data in plots/data/)", layout.script));
  if (!run_gnuplot(plots.string(), layout.script, notes)) return files;
  for (const auto& [sheet, members] : sheets) {
    files.push_back(fmt::format("plots/{0}.png, plots/{0}.svg — {1} curves", sheet, members.size()));
  }
  return files;
}

std::string gait_curves_table(const std::vector<GaitCurve>& curves) {
  std::string s =
      "| curve | unit | R² | RMSE | simulated range | measured |\n|---|---|---:|---:|---|---|\n";
  for (const GaitCurve& c : curves) {
    double lo = INFINITY, hi = -INFINITY;
    for (double v : c.simulated) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    if (c.has_measurement()) {
      s += fmt::format("| {} | {} | {:.3f} | {:.3g} | {:.3g} … {:.3g} | {} |\n", c.title, c.unit,
                       c.r2, c.rmse, lo, hi, c.measured_label.empty() ? "mean of 11 trials" : c.measured_label);
    } else {
      s += fmt::format("| {} | {} | – | – | {:.3g} … {:.3g} | none |\n", c.title, c.unit, lo, hi);
    }
  }
  return s;
}

}  // namespace gaitopt
