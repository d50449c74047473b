#include "core/ocp/radau_transcription.hpp"

namespace gaitopt {

Trajectory extract_radau_trajectory(const OcpDescription& d, int intervals,
                                    const std::vector<double>& x) {
  const RadauLayout layout(d.nx, d.nu, intervals);
  GAITOPT_ASSERT(static_cast<int>(x.size()) == layout.n_variables(), "solution size");
  const double h = d.duration / intervals;
  const RadauScheme& rs = radau3();
  Trajectory t;
  auto state = [&](int first) {
    std::vector<double> s(d.nx);
    for (int i = 0; i < d.nx; ++i) s[i] = x[first + i] * d.x_scale[i];
    return s;
  };
  auto control = [&](int k) {
    std::vector<double> u(d.nu);
    for (int i = 0; i < d.nu; ++i) u[i] = x[layout.control(k) + i] * d.u_scale[i];
    return u;
  };
  t.time.push_back(0.0);
  t.states.push_back(state(layout.mesh_state(0)));
  t.controls.push_back(control(0));
  for (int k = 0; k < intervals; ++k) {
    for (int j = 1; j <= 3; ++j) {
      t.time.push_back((k + rs.tau[j]) * h);
      t.states.push_back(state(layout.collocation_state(k, j)));
      t.controls.push_back(control(k));
    }
  }
  return t;
}

}  // namespace gaitopt
