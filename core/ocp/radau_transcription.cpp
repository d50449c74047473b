#include "core/ocp/radau_transcription.hpp"

#include <algorithm>

namespace gaitopt {
namespace detail {

void place_variables(const OcpDescription& d, const RadauLayout& layout, const OcpGuess& guess,
                     Nlp& nlp) {
  const int N = layout.intervals();
  GAITOPT_ASSERT(static_cast<int>(guess.states.size()) == 4 * N + 1, "guess states");
  GAITOPT_ASSERT(static_cast<int>(guess.controls.size()) == N, "guess controls");
  GAITOPT_ASSERT(static_cast<int>(guess.parameters.size()) == d.n_parameters, "guess parameters");
  GAITOPT_ASSERT(guess.point_controls.empty() || static_cast<int>(guess.point_controls.size()) == 3 * N,
                 "guess point controls");
  nlp.add_variables(layout.n_variables(), 0.0, 0.0, 0.0);
  // Entries [from, from + count) of the physical bounds, scales and values.
  auto place = [&](int first, int count, const std::vector<double>& scale, const Bounds& b,
                   const std::vector<double>& value, int from = 0) {
    for (int i = from; i < from + count; ++i) {
      nlp.set_variable(first + i - from, b.lower[i] / scale[i], b.upper[i] / scale[i],
                       value[i] / scale[i]);
    }
  };
  const int nu_k = d.nu_interval();
  place(layout.mesh_state(0), d.nx, d.x_scale, d.x0_bounds.lower.empty() ? d.x_bounds : d.x0_bounds,
        guess.states[0]);
  for (int k = 0; k < N; ++k) {
    place(layout.control(k), nu_k, d.u_scale, d.u_bounds, guess.controls[k]);
    for (int j = 1; j <= 3; ++j) {
      if (guess.point_controls.empty()) {
        place(layout.point_control(k, j), d.nu_point, d.u_scale, d.u_bounds, guess.controls[k], nu_k);
      } else {
        std::vector<double> u(nu_k, 0.0);  // the interval part is not read
        const std::vector<double>& w = guess.point_controls[3 * k + j - 1];
        GAITOPT_ASSERT(static_cast<int>(w.size()) == d.nu_point, "guess point control size");
        u.insert(u.end(), w.begin(), w.end());
        place(layout.point_control(k, j), d.nu_point, d.u_scale, d.u_bounds, u, nu_k);
      }
    }
    for (int j = 1; j <= 3; ++j) {
      place(layout.collocation_state(k, j), d.nx, d.x_scale, d.x_bounds, guess.states[4 * k + j]);
    }
    place(layout.mesh_state(k + 1), d.nx, d.x_scale, d.x_bounds, guess.states[4 * (k + 1)]);
  }
  for (int i = 0; i < d.n_parameters; ++i) {
    const double s = d.p_scale[i], o = d.parameter_offset(i);
    nlp.set_variable(layout.parameters() + i, (d.p_bounds.lower[i] - o) / s,
                     (d.p_bounds.upper[i] - o) / s, (guess.parameters[i] - o) / s);
  }
  if (d.free_final_time) {
    const double s = d.final_time_scale;
    nlp.set_variable(layout.final_time(), d.final_time_lower / s, d.final_time_upper / s,
                     d.duration / s);
  }
}

void append_trailing_inputs(const OcpDescription& d, const RadauLayout& layout,
                            std::vector<int>& inputs) {
  for (int i = 0; i < d.n_parameters; ++i) inputs.push_back(layout.parameters() + i);
  if (d.free_final_time) inputs.push_back(layout.final_time());
}

}  // namespace detail

Trajectory extract_radau_trajectory(const OcpDescription& d, int intervals,
                                    const std::vector<double>& x, bool mesh_points_only) {
  const RadauLayout layout(d, intervals);
  GAITOPT_ASSERT(static_cast<int>(x.size()) == layout.n_variables(), "solution size");
  Trajectory t;
  t.final_time = d.free_final_time ? x[layout.final_time()] * d.final_time_scale : d.duration;
  for (int i = 0; i < d.n_parameters; ++i) {
    t.parameters.push_back(x[layout.parameters() + i] * d.p_scale[i] + d.parameter_offset(i));
  }
  const double h = t.final_time / intervals;
  const RadauScheme& rs = radau3();
  auto state = [&](int first) {
    std::vector<double> s(d.nx);
    for (int i = 0; i < d.nx; ++i) s[i] = x[first + i] * d.x_scale[i];
    return s;
  };
  // The controls at collocation point j = 1..3 of interval k.
  auto control = [&](int k, int j = 1) {
    const int nu_k = d.nu_interval();
    std::vector<double> u(d.nu);
    for (int i = 0; i < nu_k; ++i) u[i] = x[layout.control(k) + i] * d.u_scale[i];
    for (int i = nu_k; i < d.nu; ++i) {
      u[i] = x[layout.point_control(k, j) + i - nu_k] * d.u_scale[i];
    }
    return u;
  };
  if (mesh_points_only) {
    for (int k = 0; k <= intervals; ++k) {
      t.time.push_back(k * h);
      t.states.push_back(state(layout.mesh_state(k)));
      t.controls.push_back(control(std::min(k, intervals - 1)));
    }
    return t;
  }
  t.time.push_back(0.0);
  t.states.push_back(state(layout.mesh_state(0)));
  t.controls.push_back(control(0));
  for (int k = 0; k < intervals; ++k) {
    for (int j = 1; j <= 3; ++j) {
      t.time.push_back((k + rs.tau[j]) * h);
      t.states.push_back(state(layout.collocation_state(k, j)));
      t.controls.push_back(control(k, j));
    }
  }
  return t;
}

}  // namespace gaitopt
