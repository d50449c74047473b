#include "core/problems/tracking3d/tracking_files.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/common/atomic_file.hpp"
#include "core/common/error.hpp"
#include "core/io/motion_file.hpp"
#include "core/ocp/radau_transcription.hpp"
#include "core/problems/musculoskeletal/gait_cycle.hpp"
#include "core/report/trajectory_files.hpp"

namespace gaitopt {
namespace fs = std::filesystem;

namespace {

constexpr double kGravity = 9.81;

int dof_index(const Tracking3dProblem& p, const std::string& name) {
  const auto& names = p.trial().coordinates;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (names[k] == name) return static_cast<int>(k);
  }
  return -1;
}

// A coordinate's or muscle's name in plot titles: "knee_angle_r" → "knee angle (right)".
std::string readable(const std::string& s) { return coordinate_title(s); }

// A CSV file's text, built in memory and written by write_file_atomically.
std::ostringstream csv_text() {
  std::ostringstream out;
  out.precision(10);
  return out;
}

}  // namespace

TrackingSolution evaluate_tracking_solution(const Tracking3dProblem& p, int intervals,
                                            const std::vector<double>& x) {
  const OcpDescription& d = p.description();
  const Trajectory mesh = extract_radau_trajectory(d, intervals, x, true);
  TrackingSolution s;
  for (double t : mesh.time) s.time.push_back(p.trial().window_start + t);
  s.states = mesh.states;
  s.controls = mesh.controls;
  s.parameters = mesh.parameters;
  for (std::size_t k = 0; k < mesh.states.size(); ++k) {
    s.mesh.push_back(p.evaluate_mesh(mesh.states[k].data(), mesh.controls[k].data(),
                                     s.parameters.data(), static_cast<const double*>(nullptr),
                                     static_cast<double*>(nullptr)));
  }
  s.spheres = p.sphere_geometry(s.parameters.data());
  s.generic = p.sphere_geometry(p.generic_parameters().data());
  return s;
}

std::vector<GaitCurve> tracking_curves(const Tracking3dProblem& p, const TrackingSolution& s) {
  const TrackedTrial& t = p.trial();
  const int N = static_cast<int>(t.time.size());
  const double bw = p.model().model.total_mass() * kGravity / 100.0;
  std::vector<GaitCurve> curves;
  auto add = [&](std::string id, std::string title, std::string unit, std::string group,
                 auto simulated, auto tracked) {
    GaitCurve c;
    c.id = std::move(id);
    c.title = std::move(title);
    c.unit = std::move(unit);
    c.group = std::move(group);
    c.measured_label = "tracked trial";
    for (int k = 0; k < N; ++k) {
      c.percent.push_back(s.time[k]);
      c.simulated.push_back(simulated(k));
      c.mean.push_back(tracked(k));
      c.sd.push_back(0.0);
    }
    compare_with_measurement(c);
    curves.push_back(std::move(c));
  };
  // docs/formulation.md §4.2: hip flexion/adduction/rotation right then left, knee, ankle, subtalar
  // right, then left.
  const char* joints[] = {"hip_flexion_r", "hip_adduction_r", "hip_rotation_r",
                          "hip_flexion_l", "hip_adduction_l", "hip_rotation_l",
                          "knee_angle_r",  "ankle_angle_r",   "subtalar_angle_r",
                          "knee_angle_l",  "ankle_angle_l",   "subtalar_angle_l"};
  const double deg = 180.0 / M_PI;
  for (const char* j : joints) {
    const int k = dof_index(p, j);
    if (k < 0) continue;
    add(fmt::format("angle_{}", j), readable(j), "deg", "angles",
        [&](int i) { return s.states[i][p.x_q(k)] * deg; }, [&](int i) { return t.q[i][k] * deg; });
  }
  for (const char* j : joints) {
    const int k = dof_index(p, j);
    if (k < 0) continue;
    add(fmt::format("torque_{}", j), coordinate_title(j, true), "N·m", "torques",
        [&](int i) { return s.mesh[i].generalized_forces[k]; },
        [&](int i) { return t.generalized_force[i][k]; });
  }
  const char* sides[] = {"right", "left"};
  const char* axes[] = {"x", "y", "z"};
  for (int side = 0; side < 2; ++side) {
    for (int a = 0; a < 3; ++a) {
      const int i6 = 3 * side + a;
      add(fmt::format("grf_{}_{}", sides[side], axes[a]), fmt::format("GRF {} ({})", axes[a], sides[side]),
          "%BW", "ground_reactions", [&](int i) { return s.mesh[i].grf[i6] / bw; },
          [&](int i) {
            // The measured vertical force is clipped at 0, as the paper's Fig 5 does.
            const double v = t.grf[i][i6] / bw;
            return a == 1 ? std::max(0.0, v) : v;
          });
    }
  }
  for (int side = 0; side < 2; ++side) {
    for (int a = 0; a < 3; ++a) {
      const int i6 = 3 * side + a;
      add(fmt::format("grm_{}_{}", sides[side], axes[a]), fmt::format("GRM {} ({})", axes[a], sides[side]),
          "N·m", "ground_reactions", [&](int i) { return s.mesh[i].grm[i6]; },
          [&](int i) { return t.grm[i][i6]; });
    }
  }
  return curves;
}

std::vector<GaitCurve> activation_curves(const Tracking3dProblem& p, const TrackingSolution& s,
                                         const std::string& emg_file, std::vector<std::string>& notes) {
  if (emg_file.empty()) {
    notes.push_back("no EMG file (tracking.emg): activations are plotted without EMG");
    return {};
  }
  // The gait cycle on the trial's clock: the first right heel strike after the window's start
  // minus a stride, and the stride time.
  const TrackedTrial& t = p.trial();
  const auto& right = t.heel_strikes[0];
  const auto& left = t.heel_strikes[1];
  double strike = NAN, stride = NAN;
  if (right.size() >= 2) {
    strike = right[0];
    stride = right[1] - right[0];
  } else if (right.size() == 1) {
    for (double l : left) {
      if (l < right[0]) stride = 2 * (right[0] - l);
    }
    strike = right[0];
  }
  if (!std::isfinite(stride) || stride <= 0) {
    notes.push_back("the trial's heel strikes do not give a stride time: activations are "
                    "plotted without EMG");
    return {};
  }
  const MotionTable emg = read_motion_table(emg_file);
  if (emg.column("gc_point") < 0 || emg.rows.empty()) {
    notes.push_back(fmt::format("{}: no gc_point column; activations are plotted without EMG", emg_file));
    return {};
  }
  // The model's right-leg muscles that carry a surface EMG channel of subject1.
  static const std::pair<const char*, const char*> channels[] = {
      {"glut_med2_r", "Gluteus-medialis"},    {"add_long_r", "Adductor-longus"},
      {"tfl_r", "Tensor-fasciae-latae"},      {"semiten_r", "Hamstrings-medialis"},
      {"bifemlh_r", "Hamstrings-lateralis"},  {"rect_fem_r", "Rectus-femoris"},
      {"vas_med_r", "Vastus-medialis"},       {"vas_lat_r", "Vastus-lateralis"},
      {"med_gas_r", "Gastrocnemius-medialis"}, {"lat_gas_r", "Gastrocnemius-lateralis"},
      {"soleus_r", "Soleus"},                 {"tib_ant_r", "Tibialis-anterior"},
      {"per_long_r", "Peroneus-longus"},      {"per_brev_r", "Peroneus-brevis"}};
  const int N = static_cast<int>(t.time.size());
  std::vector<GaitCurve> curves;
  for (const auto& [muscle, channel] : channels) {
    int m = -1;
    for (std::size_t i = 0; i < p.model().muscles.size(); ++i) {
      if (p.model().muscles[i].name == muscle) m = static_cast<int>(i);
    }
    const int mean_col = emg.column(std::string(channel) + "_mean");
    const int sd_col = emg.column(std::string(channel) + "_std");
    if (m < 0 || mean_col < 0 || sd_col < 0) continue;
    const int n = static_cast<int>(emg.rows.size());
    // Periodic linear interpolation of the envelope, sample i at 100·i/n % of the cycle.
    auto at = [&](int col, double time) {
      double percent = std::fmod(100.0 * (time - strike) / stride, 100.0);
      if (percent < 0) percent += 100.0;
      const double pos = percent / 100.0 * n;
      const int i = static_cast<int>(std::floor(pos)) % n;
      const double w = pos - std::floor(pos);
      return (1 - w) * emg.rows[i][col] + w * emg.rows[(i + 1) % n][col];
    };
    GaitCurve c;
    c.id = fmt::format("activation_{}", muscle);
    c.title = readable(muscle);
    c.unit = "-";
    c.group = "activations";
    double peak_sim = 0, peak_emg = 0;
    for (int k = 0; k < N; ++k) {
      c.percent.push_back(s.time[k]);
      c.simulated.push_back(s.states[k][p.x_activation(m)]);
      c.mean.push_back(at(mean_col, s.time[k]));
      c.sd.push_back(at(sd_col, s.time[k]));
      peak_sim = std::max(peak_sim, c.simulated.back());
      if (std::isfinite(c.mean.back())) peak_emg = std::max(peak_emg, c.mean.back());
    }
    // EMG envelopes are in arbitrary units: scale the measured mean to the simulated peak.
    const double scale = peak_emg > 0 ? peak_sim / peak_emg : 1.0;
    for (double& v : c.mean) v *= scale;
    for (double& v : c.sd) v *= scale;
    c.measured_label = fmt::format("EMG {} (scaled to the simulated peak)", channel);
    compare_with_measurement(c);
    curves.push_back(std::move(c));
  }
  notes.push_back(fmt::format("EMG placed on the trial's clock by its measured gait events: right "
                              "heel strike at {:.3f} s, stride {:.3f} s", strike, stride));
  return curves;
}

MeanSd r2_mean_sd(const std::vector<GaitCurve>& curves) {
  std::vector<double> r2;
  for (const GaitCurve& c : curves) r2.push_back(c.r2);
  return mean_sd(r2);
}

std::vector<std::vector<double>> mesh_coordinates(const Tracking3dProblem& p,
                                                  const TrackingSolution& s) {
  std::vector<std::vector<double>> q;
  for (const auto& x : s.states) {
    std::vector<double> row;
    for (int k = 0; k < p.n_dof(); ++k) row.push_back(x[p.x_q(k)]);
    q.push_back(std::move(row));
  }
  return q;
}

std::vector<std::vector<FootLoad>> mesh_foot_loads(const TrackingSolution& s) {
  std::vector<std::vector<FootLoad>> loads;
  for (const auto& m : s.mesh) {
    std::vector<FootLoad> feet;
    for (int f = 0; f < 2; ++f) {
      const double* F = m.grf + 3 * f;
      const double* M = m.grm + 3 * f;
      feet.push_back(foot_load({F[0], F[1], F[2]}, {M[0], M[1], M[2]}));
    }
    loads.push_back(std::move(feet));
  }
  return loads;
}

void write_contact_spheres(const std::string& path, const Tracking3dProblem& p,
                           const TrackingSolution& s) {
  std::ostringstream out = csv_text();
  out << "sphere,body,x,y,z,radius,x_generic,z_generic,radius_generic\n";
  const ModelFile& m = p.model();
  for (std::size_t i = 0; i < m.contacts.size(); ++i) {
    const SphereGeometry<double>& c = s.spheres[i];
    const SphereGeometry<double>& g = s.generic[i];
    out << m.contacts[i].name << ',' << m.model.bodies[m.contacts[i].body].name << ','
        << c.center.x << ',' << c.center.y << ',' << c.center.z << ',' << c.radius << ','
        << g.center.x << ',' << g.center.z << ',' << g.radius << '\n';
  }
  write_file_atomically(path, out.str());
}

void write_tracking_csv(const std::string& path, const std::vector<GaitCurve>& curves,
                        const std::vector<double>& time) {
  std::ostringstream out = csv_text();
  out << "time_s";
  for (const GaitCurve& c : curves) out << ',' << c.id << "_tracked," << c.id << "_simulated";
  out << '\n';
  for (std::size_t k = 0; k < time.size(); ++k) {
    out << time[k];
    for (const GaitCurve& c : curves) out << ',' << c.mean[k] << ',' << c.simulated[k];
    out << '\n';
  }
  write_file_atomically(path, out.str());
}

std::vector<std::string> write_foot_plot(const std::string& dir, const Tracking3dProblem& p,
                                         const TrackingSolution& s, std::vector<std::string>& notes) {
  const ModelFile& m = p.model();
  const fs::path plots = fs::path(dir) / "plots";
  fs::create_directories(plots / "data");
  // Sphere centres in the frame of the foot's first body (calcn) at the default pose: pose
  // every body with all coordinates at their defaults and express the centres in calcn.
  std::vector<double> defaults;
  for (const Coordinate& c : m.model.coordinates) defaults.push_back(c.default_value);
  std::vector<Mat3<double>> R;
  std::vector<Vec3<double>> pos;
  body_poses(m.model, defaults, R, pos);
  const char* sides[] = {"right", "left"};
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};  // x, z extents of the circles
  for (int side = 0; side < 2; ++side) {
    std::ostringstream out;
    out << "# x_forward z_lateral radius (m, calcn frame at the default pose): calibrated, generic\n";
    int reference = -1;
    for (std::size_t i = 0; i < m.contacts.size(); ++i) {
      if (p.sphere_is_right(static_cast<int>(i)) != (side == 0)) continue;
      const int body = m.contacts[i].body;
      if (reference < 0) reference = body;
      for (const SphereGeometry<double>* g : {&s.spheres[i], &s.generic[i]}) {
        const Vec3<double> c_G = pos[body] + R[body] * g->center;
        const Vec3<double> c_F = transpose(R[reference]) * (c_G - pos[reference]);
        out << c_F.x << ' ' << c_F.z << ' ' << g->radius << ' ';
        lo[0] = std::min(lo[0], c_F.x - g->radius);
        hi[0] = std::max(hi[0], c_F.x + g->radius);
        lo[1] = std::min(lo[1], c_F.z - g->radius);
        hi[1] = std::max(hi[1], c_F.z + g->radius);
      }
      out << '\n';
    }
    write_file_atomically((plots / "data" / fmt::format("foot_{}.dat", sides[side])).string(), out.str());
  }
  {
    std::ostringstream gp;
    gp << "# gnuplot script written by gaitopt; run `gnuplot feet.gp` in this folder\n"
          "set size ratio -1\nset grid\nset key outside bottom center horizontal\n"
          "set xlabel 'forward x [m]'\nset ylabel 'lateral z [m]'\n"
       << fmt::format("set xrange [{:.4f}:{:.4f}]\nset yrange [{:.4f}:{:.4f}]\n", lo[0] - 0.01,
                      hi[0] + 0.01, lo[1] - 0.01, hi[1] + 0.01);
    for (const auto& [term, ext] : {std::pair{"pngcairo size 1400,700", "png"}, std::pair{"svg size 1400,700", "svg"}}) {
      gp << "set terminal " << term << " font 'Sans,10'\nset output 'feet." << ext << "'\n"
         << "set multiplot layout 1,2 title 'contact spheres seen from below: generic (dashed) "
            "and calibrated (solid)'\n";
      for (const char* side : sides) {
        gp << "set title '" << side << " foot (calcn frame)'\n"
           << "plot 'data/foot_" << side << ".dat' using 4:5:6 with circles dt 2 lc rgb '#7f8c8d' "
              "title 'generic', '' using 1:2:3 with circles lw 2 lc rgb '#c0392b' title 'calibrated'\n";
      }
      gp << "unset multiplot\nset output\n";
    }
    write_file_atomically((plots / "feet.gp").string(), gp.str());
  }
  if (!run_gnuplot(plots.string(), "feet.gp", notes)) return {"plots/feet.gp — the foot plot's gnuplot script"};
  return {"plots/feet.png, plots/feet.svg — both feet from below, generic and calibrated spheres"};
}

std::vector<double> contact_events(const TrackingSolution& s, int side) {
  std::vector<double> events;
  for (std::size_t k = 1; k < s.mesh.size(); ++k) {
    const double a = s.mesh[k - 1].grf[3 * side + 1], b = s.mesh[k].grf[3 * side + 1];
    if ((a < kContactThreshold) != (b < kContactThreshold)) {
      const double w = (kContactThreshold - a) / (b - a);
      events.push_back(s.time[k - 1] + w * (s.time[k] - s.time[k - 1]));
    }
  }
  return events;
}

}  // namespace gaitopt
