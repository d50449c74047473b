#pragma once
// The description of an optimal control problem that the Radau transcription consumes.
//
// A problem class provides an `OcpDescription` (dimensions, scaling, bounds, names) and these
// member templates, all in physical (unscaled) units; `p` are the static parameters
// (dim n_parameters, constant over time, decided by the optimizer). The concept OcpProblem
// (core/ocp/ocp_problem.hpp) states the required ones, so that a class that lacks one is
// refused with a message naming it:
//
//   template <class S> void dynamics(const S* x, const S* u, const S* p, const S* data,
//                                    S* xdot) const;
//       state derivative (dim nx) at a collocation point
//   template <class S> void path(const S* x, const S* u, const S* p, const S* data, S* c) const;
//       path constraints (dim n_path) at the mesh point that starts an interval
//   template <class S> void point_path(const S* x, const S* u, const S* p, const S* data,
//                                      S* c) const;
//       optional (required when n_point_path > 0): constraints (dim n_point_path) at each of
//       the three collocation points of every interval
//   template <class S> S point_path_and_lagrange(const S* x, const S* u, const S* p,
//                                                 const S* data, S* c) const;
//       optional, replaces point_path and lagrange: both from one evaluation (an integrand
//       built from what the collocation-point constraints compute: metabolic energy)
//   template <class S> S lagrange(const S* x, const S* u, const S* p, const S* data) const;
//       integrand of the objective, integrated by Radau quadrature
//   template <class S> void boundary(const S* x0, const S* xN, const S* p, const S& T,
//                                    S* c) const;
//       boundary constraints (dim n_boundary) on the first and last mesh states, the
//       parameters and the final time T (periodicity, average speed, …)
//   template <class S> S mesh_lagrange(const S* x, const S* u, const S* p, const S* data) const;
//       optional: an integrand evaluated at the mesh point that starts each interval (terms of
//       mesh states and controls; it enters the objective as h·L, docs/formulation.md §0.1)
//   template <class S> S path_and_mesh_lagrange(const S* x, const S* u, const S* p,
//                                                const S* data, S* c) const;
//       optional, replaces path and mesh_lagrange: both from one evaluation, for objectives
//       that track quantities the path constraints compute (joint torques, contact forces)
//   template <class S> S objective_factor(const S* x0, const S* xN, const S* p, const S& T) const;
//       optional, used when OcpDescription::objective_endpoint_states is not empty: the whole
//       integral is multiplied by it (e.g. 1/distance travelled); x0, xN hold only the listed
//       states of the first and last mesh points
//   std::vector<double> interval_data(int k, double t_k) const;
//       constant data of interval k (dim n_data), e.g. a measured perturbation at t_k (with a
//       free final time, t_k is computed from OcpDescription::duration, the guess)
//
// Controls are piecewise constant per mesh interval, except the last `nu_point` of them, which
// take a value of their own at each collocation point ("slack controls": q̈ and dF̃_T/dt of a
// formulation that imposes the dynamics at the collocation points, docs/formulation.md §6.1).
// Every u a problem receives holds all nu controls; at a mesh point (path, mesh_lagrange) the
// per-point ones are those of the interval's first collocation point.

#include <string>
#include <vector>

namespace gaitopt {

struct Bounds {
  std::vector<double> lower, upper;
};

struct OcpDescription {
  int nx = 0;          ///< states
  int nu = 0;          ///< controls (piecewise constant per interval but the last nu_point)
  int nu_point = 0;    ///< of the nu controls, the last ones: one value per collocation point
  int n_path = 0;      ///< path constraints per mesh point
  int n_point_path = 0;  ///< constraints at each collocation point (point_path)
  int n_boundary = 0;  ///< boundary constraints
  int n_data = 0;      ///< constant data per interval
  int n_parameters = 0;   ///< static parameters (decision variables constant in time)
  double duration = 1.0;  ///< the final time [s] when fixed; its initial guess when free

  /// The final time T is a decision variable with these bounds and scale.
  bool free_final_time = false;
  double final_time_lower = 0, final_time_upper = 0, final_time_scale = 1;

  std::vector<double> x_scale, u_scale;  ///< physical = scaled · scale (dims nx, nu)
  std::vector<double> p_scale;           ///< (dim n_parameters)
  /// Parameters only: physical = scaled · p_scale + p_offset (empty = no offset), so that a
  /// parameter can be centred on its range (the seed paper's [−0.5, 0.5] contact parameters).
  std::vector<double> p_offset;
  Bounds x_bounds, u_bounds, p_bounds;   ///< physical units (dims nx, nu, n_parameters)
  Bounds x0_bounds;  ///< bounds of the first mesh state when they differ (empty = x_bounds)
  Bounds path_bounds, boundary_bounds;   ///< (dims n_path, n_boundary)
  Bounds point_path_bounds;              ///< (dim n_point_path)

  /// States of X_0 and X_N passed to objective_factor (empty: the factor is 1).
  std::vector<int> objective_endpoint_states;

  /// Continuity x_{k,3} = x_{k+1} imposed on scaled (true) or physical (false) states.
  bool continuity_in_scaled_units = true;

  std::vector<std::string> state_names, control_names;  ///< for reports
  std::vector<std::string> state_units, control_units;
  std::vector<std::string> parameter_names, parameter_units;
  /// Names of the path and boundary constraints (empty: named by index), for messages.
  std::vector<std::string> path_names, boundary_names, point_path_names;

  /// Controls constant over an interval (the first nu − nu_point).
  int nu_interval() const { return nu - nu_point; }

  double parameter_offset(int i) const { return p_offset.empty() ? 0.0 : p_offset[i]; }
};

/// A starting point in physical units on the transcription grid: states at the 4N+1 points
/// t_{k,r} = t_k + tau_r·h (index 4k + r, r = 0..3, plus 4N for t_N) and controls per interval.
struct OcpGuess {
  std::vector<std::vector<double>> states;    ///< (4N+1) × nx
  std::vector<std::vector<double>> controls;  ///< N × nu (the per-point ones: see below)
  /// 3N × nu_point: the per-point controls at collocation point j of interval k (row 3k + j − 1);
  /// empty: each interval's row of `controls` at all three points.
  std::vector<std::vector<double>> point_controls;
  std::vector<double> parameters;             ///< n_parameters
};

/// A solution trajectory in physical units: the initial mesh point and the 3N collocation
/// points, each with the control of its interval (per-point controls: the point's own; at the
/// initial mesh point those of the first collocation point).
struct Trajectory {
  std::vector<double> time;
  std::vector<std::vector<double>> states;    ///< rows × nx
  std::vector<std::vector<double>> controls;  ///< rows × nu
  std::vector<double> parameters;             ///< n_parameters
  double final_time = 0;
};

}  // namespace gaitopt
