#pragma once
// Curves of a simulation against measurements: R² and RMSE (docs/formulation.md §4.2), a Markdown
// table, and plots drawn by gnuplot against the measured mean ± 2 SD.

#include <map>
#include <string>
#include <vector>

namespace gaitopt {

/// One simulated curve over the gait cycle and, when available, its measured counterpart
/// (mean ± SD over trials on the same percent grid).
struct GaitCurve {
  std::string id;      ///< file-safe name, e.g. angle_knee_angle_r
  std::string title;   ///< for plots, e.g. "knee angle"
  std::string unit;    ///< e.g. "deg"
  std::string group;   ///< plot sheet: "kinematics" or "activations"
  std::vector<double> simulated;  ///< on the measured grid (or the cycle's own when none)
  std::vector<double> percent;
  std::vector<double> mean, sd;   ///< measured; empty when not available
  std::string measured_label;     ///< e.g. "EMG Soleus (scaled to the simulated peak)"
  double r2 = 0, rmse = 0;        ///< docs/formulation.md §4.2: R² = max(0, 1 − SS_res/SS_tot)
  bool has_measurement() const { return !mean.empty(); }
};

/// Fills c.r2 and c.rmse from c.simulated and c.mean (NaN samples of the measurement are
/// skipped); a measurement with no finite sample is dropped.
void compare_with_measurement(GaitCurve& c);

/// One sheet of plots (the curves of one GaitCurve::group).
struct CurveSheet {
  std::string title = {};    ///< what it shows, e.g. "joint angles"; empty: the group's name
  std::string against = {};  ///< what the grey band is; empty: CurvePlotLayout::against
  std::string y_label = {};  ///< every plot's y axis, e.g. "activation (0–1)"; empty: from the unit
  bool y_from_zero = false;  ///< the y axes start at 0 (activations)
};

/// What the plots' axes and titles say. The defaults are those of a gait cycle. A sheet's
/// title reads "gaitopt <sheet title> (red) vs <against>; <caption>".
struct CurvePlotLayout {
  std::string x_label = "% gait cycle";
  double x_min = 0, x_max = 100;
  std::string against = "measured mean ± 2 SD (grey band, dashed mean)";
  std::string caption = "% gait cycle from right heel strike";
  std::map<std::string, CurveSheet> sheets;  ///< by group; a group not listed: its name
  std::vector<double> vertical_lines;  ///< e.g. heel strikes and toe offs, at x
  std::string script = "gait.gp";
};

/// The sheet of muscle activations against EMG, as both walking problems draw it: EMG
/// envelopes are not activations (nor tracked); they are scaled to the simulated peak.
CurveSheet emg_activation_sheet();

/// A y axis for a curve's unit: its quantity and the unit ("deg" → "angle [deg]", "%BW" →
/// "force [% body weight]"); an unknown unit in brackets.
std::string axis_label(const std::string& unit);

/// A coordinate's name as a plot title: "knee_angle_r" → "knee angle (right)"; for its
/// generalized force, `moment`: "knee moment (right)" (" angle" dropped, as gait papers say).
std::string coordinate_title(const std::string& coordinate, bool moment = false);

/// Writes plots/<sheet>.{png,svg} with gnuplot (and the data and script it used). Returns the
/// files written; when gnuplot is missing or fails, a note says so and only the data and the
/// script are written.
std::vector<std::string> write_gait_plots(const std::string& dir,
                                          const std::vector<GaitCurve>& curves,
                                          std::vector<std::string>& notes,
                                          const CurvePlotLayout& layout = {});

/// `text` as a gnuplot string: in double quotes, its backslashes and quotes escaped.
std::string gnuplot_string(const std::string& text);

/// Runs `script` with gnuplot in `plots_dir`; false (and a note) when gnuplot is missing or
/// fails, its messages in plots_dir/gnuplot.log.
bool run_gnuplot(const std::string& plots_dir, const std::string& script,
                 std::vector<std::string>& notes);

/// The R² / RMSE table (Markdown).
std::string gait_curves_table(const std::vector<GaitCurve>& curves);

}  // namespace gaitopt
