#include "core/problems/predictive2d/gait_files.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "core/common/atomic_file.hpp"
#include "core/common/error.hpp"
#include "core/io/motion_file.hpp"

namespace gaitopt {
namespace fs = std::filesystem;

namespace {

constexpr double kGravity = 9.81;

std::string strip_side(const std::string& name) {
  return name.size() > 2 && (name.ends_with("_r") || name.ends_with("_l"))
             ? name.substr(0, name.size() - 2)
             : name;
}

/// A measured table: columns <name>_mean, <name>_std over gc_point (percent).
struct Measured {
  MotionTable table;
  bool ok = false;
  bool has(const std::string& name) const { return ok && table.column(name + "_mean") >= 0; }
  std::vector<double> column(const std::string& name) const {
    std::vector<double> v;
    const int c = table.column(name);
    for (const auto& row : table.rows) v.push_back(row[c]);
    return v;
  }
};

Measured read_measured(const std::string& dir, const std::string& file,
                       std::vector<std::string>& notes) {
  Measured m;
  const std::string path = (fs::path(dir) / file).string();
  if (!fs::is_regular_file(path)) {
    notes.push_back(fmt::format("measured gait data {} not found: no comparison for its curves", path));
    return m;
  }
  m.table = read_motion_table(path);
  m.ok = m.table.column("gc_point") >= 0;
  if (!m.ok) notes.push_back(fmt::format("{}: no gc_point column; not used", path));
  return m;
}

GaitCurve make_curve(std::string id, std::string title, std::string unit, std::string group) {
  GaitCurve c;
  c.id = std::move(id);
  c.title = std::move(title);
  c.unit = std::move(unit);
  c.group = std::move(group);
  return c;
}

// Measured EMG channels of the 2D model's muscle types (subject1's EMG; the hamstrings
// compartment of the model is mostly semimembranosus/semitendinosus, bifemsh the biceps).
const std::map<std::string, std::string>& emg_channels() {
  static const std::map<std::string, std::string> m{
      {"hamstrings", "Hamstrings-medialis"}, {"bifemsh", "Hamstrings-lateralis"},
      {"rect_fem", "Rectus-femoris"},        {"vasti", "Vastus-lateralis"},
      {"gastroc", "Gastrocnemius-medialis"}, {"soleus", "Soleus"},
      {"tib_ant", "Tibialis-anterior"}};
  return m;
}

}  // namespace

std::vector<GaitCurve> gait_curves(const Predictive2dProblem& p, const GaitCycle& cycle,
                                   const std::string& experimental_dir,
                                   std::vector<std::string>& notes) {
  const MusculoskeletalDynamics& dyn = p.dynamics_model();
  const MultibodyModel& model = dyn.model().model;
  const GaitSamples& s = cycle.samples;
  const bool have_dir = fs::is_directory(experimental_dir);
  if (!have_dir) {
    notes.push_back(fmt::format("measured gait data not found in {}: the curves are written "
                                "without comparison",
                                experimental_dir));
  }
  std::vector<std::string> quiet;
  auto& read_notes = have_dir ? notes : quiet;
  const Measured qs = have_dir ? read_measured(experimental_dir, "Qs_mean_std.csv", read_notes) : Measured{};
  const Measured torques = have_dir ? read_measured(experimental_dir, "Torques_mean_std.csv", read_notes) : Measured{};
  const Measured grfs = have_dir ? read_measured(experimental_dir, "GRFs_mean_std.csv", read_notes) : Measured{};
  const Measured emg = have_dir ? read_measured(experimental_dir, "EMG_mean_std.csv", read_notes) : Measured{};

  std::vector<GaitCurve> curves;
  auto add = [&](GaitCurve c, const std::vector<double>& cycle_values, const Measured& m,
                 const std::string& column, double measured_scale) {
    std::vector<double> grid;
    if (m.has(column)) {
      for (double g : m.column("gc_point")) grid.push_back(g);
      c.mean = m.column(column + "_mean");
      c.sd = m.column(column + "_std");
      for (double& v : c.mean) v *= measured_scale;
      for (double& v : c.sd) v *= std::abs(measured_scale);
    } else {
      grid = cycle.percent;
    }
    c.percent = grid;
    for (double g : grid) c.simulated.push_back(periodic_at(cycle_values, g));
    curves.push_back(std::move(c));
  };
  auto dof_series = [&](const std::vector<std::vector<double>>& rows, int k, double scale) {
    std::vector<double> v;
    for (const auto& r : rows) v.push_back(r[k] * scale);
    return v;
  };

  // Right-leg joint angles and torques with a measured counterpart of the same base name.
  for (int pass = 0; pass < 2; ++pass) {
    for (int k = 0; k < p.n_dof(); ++k) {
      const Coordinate& c = model.coordinates[dyn.dofs()[k]];
      if (!c.rotational || !c.name.ends_with("_r")) continue;
      const std::string base = strip_side(c.name);
      if (pass == 0) {
        add(make_curve("angle_" + c.name, coordinate_title(base), "deg", "kinematics"),
            dof_series(s.q, k, 180.0 / M_PI), qs, base, 1.0);
      } else {
        add(make_curve("torque_" + c.name, coordinate_title(base, true), "N·m/kg", "kinematics"),
            dof_series(s.torque, k, 1.0 / cycle.body_mass), torques, base,
            1.0 / cycle.body_mass);
      }
    }
  }
  const double bw = cycle.body_mass * kGravity / 100.0;
  std::vector<double> fx, fy;
  for (const auto& feet : s.feet) {
    fx.push_back(feet[0].force.x / bw);
    fy.push_back(feet[0].force.y / bw);
  }
  add(make_curve("grf_fore_aft_r", "GRF fore-aft (right)", "%BW", "kinematics"), fx, grfs, "Fore-aft", 1.0);
  add(make_curve("grf_vertical_r", "GRF vertical (right)", "%BW", "kinematics"), fy, grfs, "Vertical", 1.0);

  for (int m = 0; m < p.n_muscle(); ++m) {
    const std::string& name = dyn.model().muscles[m].name;
    if (!name.ends_with("_r")) continue;
    std::vector<double> a;
    for (const auto& row : s.activation) a.push_back(row[m]);
    const auto channel = emg_channels().find(strip_side(name));
    std::string title = strip_side(name);
    for (char& ch : title) ch = ch == '_' ? ' ' : ch;  // '_' would be a subscript in gnuplot
    GaitCurve c = make_curve("activation_" + name, title, "-", "activations");
    if (channel != emg_channels().end() && emg.has(channel->second)) {
      // EMG envelopes are in arbitrary units: scale the measured mean to the simulated peak.
      const std::vector<double> mean = emg.column(channel->second + "_mean");
      double peak_emg = 0, peak_sim = 0;
      for (double v : mean) peak_emg = std::isfinite(v) ? std::max(peak_emg, v) : peak_emg;
      for (double v : a) peak_sim = std::max(peak_sim, v);
      c.measured_label = fmt::format("EMG {} (scaled to the simulated peak)", channel->second);
      add(std::move(c), a, emg, channel->second, peak_emg > 0 ? peak_sim / peak_emg : 1.0);
    } else {
      add(std::move(c), a, Measured{}, "", 1.0);
    }
  }
  for (GaitCurve& c : curves) compare_with_measurement(c);
  return curves;
}

void write_gait_cycle_csv(const std::string& path, const Predictive2dProblem& p,
                          const GaitCycle& cycle) {
  const MusculoskeletalDynamics& dyn = p.dynamics_model();
  const MultibodyModel& model = dyn.model().model;
  const GaitSamples& s = cycle.samples;
  std::ostringstream out;
  out.precision(10);
  out << "percent,time_s";
  auto coord_unit = [&](int k, const char* rot, const char* lin) {
    return model.coordinates[dyn.dofs()[k]].rotational ? rot : lin;
  };
  for (int k = 0; k < p.n_dof(); ++k) out << ',' << model.coordinates[dyn.dofs()[k]].name << '_' << coord_unit(k, "deg", "m");
  for (int k = 0; k < p.n_dof(); ++k) out << ',' << model.coordinates[dyn.dofs()[k]].name << "_speed_" << coord_unit(k, "deg_per_s", "m_per_s");
  for (int k = 0; k < p.n_dof(); ++k) out << ",force_" << model.coordinates[dyn.dofs()[k]].name << '_' << coord_unit(k, "Nm_per_kg", "N_per_kg");
  out << ",grf_x_r_pctBW,grf_y_r_pctBW,grf_x_l_pctBW,grf_y_l_pctBW";
  for (const auto& prefix : {"activation_", "excitation_", "tendon_force_N_"}) {
    for (const Muscle& m : dyn.model().muscles) out << ',' << prefix << m.name;
  }
  for (const auto& act : dyn.model().actuators) out << ",activation_" << act.name << ",excitation_" << act.name;
  if (!s.metabolic_rate.empty()) out << ",metabolic_rate_W";
  out << '\n';
  const double bw = cycle.body_mass * kGravity / 100.0;
  for (std::size_t r = 0; r < s.size(); ++r) {
    out << cycle.percent[r] << ',' << s.time[r];
    for (int k = 0; k < p.n_dof(); ++k) out << ',' << s.q[r][k] * (model.coordinates[dyn.dofs()[k]].rotational ? 180 / M_PI : 1.0);
    for (int k = 0; k < p.n_dof(); ++k) out << ',' << s.qdot[r][k] * (model.coordinates[dyn.dofs()[k]].rotational ? 180 / M_PI : 1.0);
    for (int k = 0; k < p.n_dof(); ++k) out << ',' << s.torque[r][k] / cycle.body_mass;
    for (const FootLoad& f : s.feet[r]) out << ',' << f.force.x / bw << ',' << f.force.y / bw;
    for (const auto* v : {&s.activation[r], &s.excitation[r], &s.tendon_force[r]}) {
      for (double x : *v) out << ',' << x;
    }
    for (std::size_t j = 0; j < s.actuator_activation[r].size(); ++j) {
      out << ',' << s.actuator_activation[r][j] << ',' << s.actuator_excitation[r][j];
    }
    if (!s.metabolic_rate.empty()) out << ',' << s.metabolic_rate[r];
    out << '\n';
  }
  write_file_atomically(path, out.str());
}

}  // namespace gaitopt
