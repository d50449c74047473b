#include "core/problems/musculoskeletal/muscle_driven_layout.hpp"

namespace gaitopt {

void MuscleDrivenRows::set_muscles(int muscles, double value, double rate) {
  const std::size_t rows = q.size();
  activation.assign(rows, std::vector<double>(muscles, value));
  tendon_force = activation;
  activation_rate.assign(rows, std::vector<double>(muscles, rate));
  tendon_force_rate = activation_rate;
}

std::vector<double> MuscleDrivenLayout::guess_state(const MuscleDrivenRows& rows, int r) const {
  std::vector<double> x(nx(), 0.0);
  for (int m = 0; m < muscles_; ++m) {
    x[x_activation(m)] = rows.activation[r][m];
    x[x_tendon_force(m)] = rows.tendon_force[r][m];
  }
  for (int k = 0; k < dofs_; ++k) {
    x[x_q(k)] = rows.q[r][k];
    x[x_qdot(k)] = rows.qdot[r][k];
  }
  for (int j = 0; j < actuators_; ++j) x[x_actuator(j)] = rows.actuator_activation;
  return x;
}

OcpGuess MuscleDrivenLayout::guess_intervals(const MuscleDrivenRows& rows) const {
  OcpGuess g;
  for (int r = 0; r < static_cast<int>(rows.q.size()); ++r) {
    const std::vector<double> x = guess_state(rows, r);
    for (int j = 0; j < 4; ++j) g.states.push_back(x);
    std::vector<double> u(nu(), 0.0);
    for (int m = 0; m < muscles_; ++m) {
      u[u_activation_rate(m)] = rows.activation_rate[r][m];
      u[u_tendon_force_rate(m)] = rows.tendon_force_rate[r][m];
    }
    for (int k = 0; k < dofs_; ++k) u[u_qddot(k)] = rows.qddot[r][k];
    for (int j = 0; j < actuators_; ++j) u[u_excitation(j)] = rows.actuator_excitation;
    g.controls.push_back(std::move(u));
  }
  return g;
}

void MuscleDrivenLayout::describe_muscles(OcpDescription& d, const std::vector<Muscle>& muscles,
                                          const MuscleVariableScaling& s) const {
  d.nx = nx();
  d.nu = nu();
  d.nu_point = nu_point();
  d.x_scale.assign(d.nx, 1.0);
  d.u_scale.assign(d.nu, 1.0);
  d.x_bounds.lower.assign(d.nx, 0.0);
  d.x_bounds.upper.assign(d.nx, 0.0);
  d.u_bounds.lower.assign(d.nu, 0.0);
  d.u_bounds.upper.assign(d.nu, 0.0);
  d.state_names.resize(d.nx);
  d.state_units.resize(d.nx);
  d.control_names.resize(d.nu);
  d.control_units.resize(d.nu);
  const ActivationDynamics& act = s.activation;
  for (int m = 0; m < muscles_; ++m) {
    const std::string& name = muscles[m].name;
    set_state(d, x_activation(m), 0, 1, 1, "a_" + name, "-");
    set_state(d, x_tendon_force(m), 0, s.tendon_force_max, s.tendon_force_max, "Ft_" + name, "-");
    set_control(d, u_activation_rate(m), -1 / act.deactivation_time, 1 / act.activation_time,
                s.activation_rate_scale, "adot_" + name, "1/s");
    set_control(d, u_tendon_force_rate(m), -s.tendon_force_rate_max, s.tendon_force_rate_max,
                s.tendon_force_rate_max, "Ftdot_" + name, "1/s");
  }
}

void MuscleDrivenLayout::set_activation_rate_bounds(OcpDescription& d, int first,
                                                    const ActivationDynamics& a) const {
  constexpr double kInf = 1e20;  // beyond IPOPT's nlp_upper_bound_inf: no bound
  for (int m = 0; m < muscles_; ++m) {
    d.path_bounds.lower[first + m] = 0.0;
    d.path_bounds.upper[first + m] = kInf;
    d.path_bounds.lower[first + muscles_ + m] = -kInf;
    d.path_bounds.upper[first + muscles_ + m] = 1 / a.activation_time;
  }
}

void MuscleDrivenLayout::name_path_constraints(OcpDescription& d,
                                               const std::vector<std::string>& dof_names,
                                               const std::vector<Muscle>& muscles) const {
  d.path_names.clear();
  for (const std::string& dof : dof_names) d.path_names.push_back("force_balance " + dof);
  for (const Muscle& m : muscles) d.path_names.push_back("hill_equilibrium " + m.name);
  for (const Muscle& m : muscles) d.path_names.push_back("deactivation_rate_bound " + m.name);
  for (const Muscle& m : muscles) d.path_names.push_back("activation_rate_bound " + m.name);
}

void MuscleDrivenLayout::set_state(OcpDescription& d, int i, double lower, double upper,
                                   double scale, std::string name, std::string unit) {
  d.x_bounds.lower[i] = lower;
  d.x_bounds.upper[i] = upper;
  d.x_scale[i] = scale;
  d.state_names[i] = std::move(name);
  d.state_units[i] = std::move(unit);
}

void MuscleDrivenLayout::set_control(OcpDescription& d, int i, double lower, double upper,
                                     double scale, std::string name, std::string unit) {
  d.u_bounds.lower[i] = lower;
  d.u_bounds.upper[i] = upper;
  d.u_scale[i] = scale;
  d.control_names[i] = std::move(name);
  d.control_units[i] = std::move(unit);
}

}  // namespace gaitopt
