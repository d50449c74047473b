#pragma once
// The description of an optimal control problem that the Radau transcription consumes.
//
// A problem class provides an `OcpDescription` (dimensions, scaling, bounds, names) and these
// member templates, all in physical (unscaled) units:
//
//   template <class S> void dynamics(const S* x, const S* u, const S* data, S* xdot) const;
//       state derivative (dim nx) at a collocation point
//   template <class S> void path(const S* x, const S* u, const S* data, S* c) const;
//       path constraints (dim n_path) at the mesh point that starts an interval
//   template <class S> S lagrange(const S* x, const S* u, const S* data) const;
//       integrand of the objective, integrated by Radau quadrature
//   template <class S> void boundary(const S* x0, const S* xN, S* c) const;
//       boundary constraints (dim n_boundary) on the first and last mesh states
//   std::vector<double> interval_data(int k, double t_k) const;
//       constant data of interval k (dim n_data), e.g. a measured perturbation at t_k
//
// Controls are piecewise constant per mesh interval.

#include <string>
#include <vector>

namespace gaitopt {

struct Bounds {
  std::vector<double> lower, upper;
};

struct OcpDescription {
  int nx = 0;          ///< states
  int nu = 0;          ///< controls (piecewise constant per interval)
  int n_path = 0;      ///< path constraints per mesh point
  int n_boundary = 0;  ///< boundary constraints
  int n_data = 0;      ///< constant data per interval
  double duration = 1.0;  ///< fixed final time [s]

  std::vector<double> x_scale, u_scale;  ///< physical = scaled · scale (dims nx, nu)
  Bounds x_bounds, u_bounds;             ///< physical units (dims nx, nu)
  Bounds path_bounds, boundary_bounds;   ///< (dims n_path, n_boundary)

  /// Continuity x_{k,3} = x_{k+1} imposed on scaled (true) or physical (false) states.
  bool continuity_in_scaled_units = true;

  std::vector<std::string> state_names, control_names;  ///< for reports
  std::vector<std::string> state_units, control_units;
};

/// A starting point in physical units on the transcription grid: states at the 4N+1 points
/// t_{k,r} = t_k + tau_r·h (index 4k + r, r = 0..3, plus 4N for t_N) and controls per interval.
struct OcpGuess {
  std::vector<std::vector<double>> states;    ///< (4N+1) × nx
  std::vector<std::vector<double>> controls;  ///< N × nu
};

/// A solution trajectory in physical units: the initial mesh point and the 3N collocation
/// points, each with the control of its interval.
struct Trajectory {
  std::vector<double> time;
  std::vector<std::vector<double>> states;    ///< rows × nx
  std::vector<std::vector<double>> controls;  ///< rows × nu
};

}  // namespace gaitopt
