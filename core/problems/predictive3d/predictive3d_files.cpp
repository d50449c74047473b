#include "core/problems/predictive3d/predictive3d_files.hpp"

#include <cmath>

#include "core/common/error.hpp"
#include "core/io/motion_file.hpp"

namespace gaitopt {

ReferenceCycle read_reference_cycle(const std::string& file, const std::string& label,
                                    const Predictive3dProblem& problem) {
  const MotionTable t = read_motion_table(file);
  if (t.rows.size() < 3) throw Error(fmt::format("{}: {} rows; a gait cycle needs more", file, t.rows.size()));
  ReferenceCycle r;
  r.file = file;
  r.label = label;
  const std::size_t n = t.rows.size();
  for (std::size_t i = 0; i < n; ++i) r.percent.push_back(100.0 * i / n);
  const MultibodyModel& model = problem.dynamics_model().model().model;
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    const std::string& name = t.columns[c];
    double scale = 1.0;
    for (const Coordinate& coord : model.coordinates) {
      if (coord.name == name && coord.rotational && !t.in_degrees) scale = 180.0 / M_PI;
    }
    std::vector<double> v;
    for (const auto& row : t.rows) v.push_back(row[c] * scale);
    r.columns[name] = std::move(v);
  }
  return r;
}

std::vector<GaitCurve> predictive3d_curves(const Predictive3dProblem& p, const GaitCycle& cycle,
                                           const ReferenceCycle* reference) {
  const MusculoskeletalDynamics& dyn = p.dynamics_model();
  const MultibodyModel& model = dyn.model().model;
  const GaitSamples& s = cycle.samples;
  std::vector<GaitCurve> curves;
  auto add = [&](std::string id, std::string title, std::string unit, std::string group,
                 const std::vector<double>& values, const std::string& reference_column) {
    GaitCurve c;
    c.id = std::move(id);
    c.title = std::move(title);
    c.unit = std::move(unit);
    c.group = std::move(group);
    const bool measured = reference != nullptr && reference->columns.count(reference_column) > 0;
    c.percent = measured ? reference->percent : cycle.percent;
    for (double g : c.percent) c.simulated.push_back(periodic_at(values, g));
    if (measured) {
      c.mean = reference->columns.at(reference_column);
      c.sd.assign(c.mean.size(), 0.0);
      c.measured_label = reference->label;
      compare_with_measurement(c);
    }
    curves.push_back(std::move(c));
  };
  for (int k = 0; k < p.n_dof(); ++k) {
    const Coordinate& c = model.coordinates[dyn.dofs()[k]];
    if (k == p.forward_dof()) continue;  // the forward position grows over the cycle
    std::vector<double> v;
    for (const auto& row : s.q) v.push_back(row[k] * (c.rotational ? 180.0 / M_PI : 1.0));
    add("angle_" + c.name, c.rotational ? coordinate_title(c.name) : c.name, c.rotational ? "deg" : "m",
        "kinematics", v, c.name);
  }
  const double bw = cycle.body_mass * 9.81;
  const char* axes[] = {"anterior–posterior", "vertical", "medio-lateral"};
  for (int a = 0; a < 3; ++a) {
    std::vector<double> v;
    for (const auto& feet : s.feet) v.push_back(100 * feet[0].force[a] / bw);
    add(fmt::format("grf_{}", "xyz"[a]), fmt::format("right foot GRF, {}", axes[a]), "%BW", "grf", v, "");
  }
  for (int m = 0; m < p.n_muscle(); ++m) {
    const std::string& name = dyn.model().muscles[m].name;
    if (name.ends_with("_l")) continue;  // the right leg's and the trunk's (both sides)
    std::vector<double> v;
    for (const auto& row : s.activation) v.push_back(row[m]);
    add("activation_" + name, name, "-", "activations", v, name + "/activation");
  }
  return curves;
}

}  // namespace gaitopt
