#pragma once
// Direct collocation with 3rd-order Radau, docs/formulation.md §0.1, for any problem that follows
// the interface in ocp.hpp.
//
// NLP variables (all scaled), in this order: X_0 (nx); then for each interval k:
// U_k (the nu − nu_point interval controls), W_{k,1}, W_{k,2}, W_{k,3} (the nu_point per-point
// controls at each collocation point), X_{k,1}, X_{k,2}, X_{k,3} (collocation states, nx each),
// X_{k+1} (mesh state); then the static parameters P (n_parameters) and, when free, the final
// time T. Constraints: the boundary kernel first, then per interval the interval kernel's
// collocation defects (3·nx), path constraints (n_path), collocation-point constraints
// (3·n_point_path) and continuity (nx).

#include <algorithm>
#include <memory>
#include <vector>

#include "core/common/error.hpp"
#include "core/common/scratch.hpp"
#include "core/ocp/kernel.hpp"
#include "core/ocp/nlp.hpp"
#include "core/ocp/ocp.hpp"
#include "core/ocp/ocp_problem.hpp"
#include "core/ocp/radau.hpp"

namespace gaitopt {

/// Where the variables of a transcribed problem live in the NLP vector.
class RadauLayout {
 public:
  RadauLayout(const OcpDescription& d, int intervals)
      : nx_(d.nx), nu_(d.nu_interval()), nw_(d.nu_point), np_(d.n_parameters),
        free_t_(d.free_final_time), n_(intervals) {}
  int intervals() const { return n_; }
  int n_variables() const { return parameters() + np_ + (free_t_ ? 1 : 0); }
  /// First variable of mesh state X_k, k = 0..N.
  int mesh_state(int k) const { return k == 0 ? 0 : block(k - 1) + nu_ + 3 * nw_ + 3 * nx_; }
  /// First variable of collocation state X_{k,j}, j = 1..3.
  int collocation_state(int k, int j) const { return block(k) + nu_ + 3 * nw_ + (j - 1) * nx_; }
  /// First interval control of interval k (nu − nu_point of them).
  int control(int k) const { return block(k); }
  /// First per-point control at collocation point j = 1..3 of interval k (nu_point of them).
  int point_control(int k, int j) const { return block(k) + nu_ + (j - 1) * nw_; }
  int parameters() const { return block(n_); }
  /// The final time variable, or -1 when the horizon is fixed.
  int final_time() const { return free_t_ ? parameters() + np_ : -1; }

 private:
  int block(int k) const { return nx_ + k * (nu_ + 3 * nw_ + 4 * nx_); }
  int nx_, nu_, nw_, np_;
  bool free_t_;
  int n_;
};

namespace detail {
/// names[i], or "<kind> i" when the problem gave no names.
inline std::string entry_name(const std::vector<std::string>& names, const char* kind, int i) {
  return i < static_cast<int>(names.size()) ? names[i] : std::string(kind) + " " + std::to_string(i);
}
/// The trailing inputs after the states and controls: [P, T?, E0?, EN?].
inline std::string trailing_input_name(const OcpDescription& d, int i) {
  if (i < d.n_parameters) return entry_name(d.parameter_names, "parameter", i);
  if (d.free_final_time && i == d.n_parameters) return "final time";
  return "objective endpoint state " + std::to_string(i - d.n_parameters - (d.free_final_time ? 1 : 0));
}
inline double trailing_input_scale(const OcpDescription& d, int i) {
  if (i < d.n_parameters) return d.p_scale[i];
  if (d.free_final_time && i == d.n_parameters) return d.final_time_scale;
  const int n_ends = static_cast<int>(d.objective_endpoint_states.size());
  const int e = i - d.n_parameters - (d.free_final_time ? 1 : 0);
  return d.x_scale[d.objective_endpoint_states[e % n_ends]];
}
}  // namespace detail

/// Unscaling shared by the kernels: the trailing inputs [P (n_parameters), T (if free)].
template <class S>
struct TrailingInputs {
  S* p;  ///< physical parameters (dim n_parameters), in the caller's scratch frame
  S final_time;
  TrailingInputs(const OcpDescription& d, const S* in, Scratch<S>& scratch)
      : p(scratch.take(d.n_parameters)) {
    for (int i = 0; i < d.n_parameters; ++i) {
      p[i] = d.p_offset.empty() ? in[i] * d.p_scale[i] : in[i] * d.p_scale[i] + d.p_offset[i];
    }
    final_time = d.free_final_time ? in[d.n_parameters] * d.final_time_scale : S(d.duration);
  }
  static int count(const OcpDescription& d) { return d.n_parameters + (d.free_final_time ? 1 : 0); }
};

/// The interval kernel: inputs [X_k, U_k, W_{k,1..3}, X_{k,1}, X_{k,2}, X_{k,3}, X_{k+1}, P, T?,
/// E0?, EN?] (scaled; W = the per-point controls; E0/EN = the objective endpoint states of X_0
/// and X_N), param [share of the horizon (1/N), data...], so h = T·param[0]; outputs
/// [collocation defects (3·nx), path (n_path), collocation-point constraints (3·n_point_path),
/// continuity (nx)]; objective factor·(Σ_j B_j·h·L(X_{k,j}, [U_k, W_{k,j}], P) +
/// h·L_mesh(X_k, [U_k, W_{k,1}], P)).
template <OcpProblem Problem>
class RadauIntervalKernel : public KernelFor<RadauIntervalKernel<Problem>> {
 public:
  explicit RadauIntervalKernel(const Problem& problem)
      : problem_(problem), description_(problem.description()) {}

  std::string name() const override { return problem_.name() + "_interval"; }
  int n_in() const override {
    return trailing_offset() + TrailingInputs<double>::count(description_) +
           2 * static_cast<int>(description_.objective_endpoint_states.size());
  }
  int n_param() const override { return 1 + description_.n_data; }
  int n_out() const override {
    return 4 * description_.nx + description_.n_path + 3 * description_.n_point_path;
  }
  bool has_objective() const override { return true; }

  std::string input_name(int i) const override {
    const int nx = description_.nx, nu = description_.nu_interval(), nw = description_.nu_point;
    const int xc = collocation_offset();
    if (i < nx) return "x_k " + detail::entry_name(description_.state_names, "state", i);
    if (i < nx + nu) return "u_k " + detail::entry_name(description_.control_names, "control", i - nx);
    if (i < xc) {
      const int j = (i - nx - nu) / nw + 1;
      return "u_k," + std::to_string(j) + " " +
             detail::entry_name(description_.control_names, "control", nu + (i - nx - nu) % nw);
    }
    if (i < xc + 3 * nx) {
      const int j = (i - xc) / nx + 1;
      return "x_k," + std::to_string(j) + " " + detail::entry_name(description_.state_names, "state", (i - xc) % nx);
    }
    if (i < trailing_offset()) return "x_k+1 " + detail::entry_name(description_.state_names, "state", i - xc - 3 * nx);
    return detail::trailing_input_name(description_, i - trailing_offset());
  }
  std::string output_name(int k) const override {
    const int nx = description_.nx, n_path = description_.n_path, n_point = description_.n_point_path;
    if (k < 3 * nx) {
      return "collocation of " + detail::entry_name(description_.state_names, "state", k % nx) +
             " at point " + std::to_string(k / nx + 1);
    }
    k -= 3 * nx;
    if (k < n_path) return detail::entry_name(description_.path_names, "path constraint", k);
    k -= n_path;
    if (k < 3 * n_point) {
      return detail::entry_name(description_.point_path_names, "collocation-point constraint", k % n_point) +
             " at point " + std::to_string(k / n_point + 1);
    }
    return "continuity of " + detail::entry_name(description_.state_names, "state", k - 3 * n_point);
  }
  double input_scale(int i) const override {
    const int nx = description_.nx, nu = description_.nu_interval(), nw = description_.nu_point;
    const int xc = collocation_offset();
    if (i < nx) return description_.x_scale[i];
    if (i < nx + nu) return description_.u_scale[i - nx];
    if (i < xc) return description_.u_scale[nu + (i - nx - nu) % nw];
    if (i < trailing_offset()) return description_.x_scale[(i - xc) % nx];
    return detail::trailing_input_scale(description_, i - trailing_offset());
  }

  template <class S>
  void compute(const S* in, const S* param, S* out, S* objective) const {
    const int nx = description_.nx, nu = description_.nu, nu_k = description_.nu_interval();
    const int nw = description_.nu_point;
    const RadauScheme& rs = radau3();
    // Physical values: X[r] for r = 0..3 (mesh start + collocation points); U[r] the controls
    // in force at point r (the interval's, with the per-point ones of point max(r, 1)); X_next.
    Scratch<S> scratch;
    S* X = scratch.take(4 * nx);
    S* U = scratch.take(4 * nu);
    S* X_next = scratch.take(nx);
    S* f = scratch.take(nx);
    const S* in_x0 = in;
    const S* in_u = in + nx;
    const S* in_w = in + nx + nu_k;  // W_{k,1..3}
    const S* in_xc = in + collocation_offset();  // X_{k,1..3}
    const S* in_xn = in_xc + 3 * nx;
    const TrailingInputs<S> trailing(description_, in + trailing_offset(), scratch);
    const S* p = trailing.p;
    for (int i = 0; i < nx; ++i) {
      X[i] = in_x0[i] * description_.x_scale[i];
      for (int j = 1; j <= 3; ++j) X[j * nx + i] = in_xc[(j - 1) * nx + i] * description_.x_scale[i];
      X_next[i] = in_xn[i] * description_.x_scale[i];
    }
    for (int r = 0; r <= 3; ++r) {
      for (int i = 0; i < nu_k; ++i) U[r * nu + i] = in_u[i] * description_.u_scale[i];
      const S* w = in_w + (std::max(r, 1) - 1) * nw;
      for (int i = 0; i < nw; ++i) U[r * nu + nu_k + i] = w[i] * description_.u_scale[nu_k + i];
    }
    const S h = trailing.final_time * param[0];
    const S* data = param + 1;

    S integral(0.0);
    S* point_path = out + 3 * nx + description_.n_path;
    for (int j = 1; j <= 3; ++j) {
      const S* Xj = &X[j * nx];
      const S* Uj = &U[j * nu];
      problem_.dynamics(Xj, Uj, p, data, f);
      for (int i = 0; i < nx; ++i) {
        S slope = rs.C[0][j] * X[i];
        for (int b = 1; b < RadauScheme::kNodes; ++b) slope += rs.C[b][j] * X[b * nx + i];
        out[(j - 1) * nx + i] = (h * f[i] - slope) / description_.x_scale[i];
      }
      S* cj = point_path + (j - 1) * description_.n_point_path;
      if constexpr (requires { problem_.point_path_and_lagrange(Xj, Uj, p, data, cj); }) {
        integral += rs.B[j] * h * problem_.point_path_and_lagrange(Xj, Uj, p, data, cj);
      } else {
        if constexpr (requires { problem_.point_path(Xj, Uj, p, data, cj); }) {
          problem_.point_path(Xj, Uj, p, data, cj);
        } else {
          GAITOPT_ASSERT(description_.n_point_path == 0, "{}: n_point_path without point_path", name());
        }
        integral += rs.B[j] * h * problem_.lagrange(Xj, Uj, p, data);
      }
    }
    S* path = out + 3 * nx;
    constexpr bool combined =
        requires { problem_.path_and_mesh_lagrange(X, U, p, data, path); };
    if constexpr (combined) {
      integral += h * problem_.path_and_mesh_lagrange(X, U, p, data, path);
    } else if constexpr (requires { problem_.mesh_lagrange(X, U, p, data); }) {
      integral += h * problem_.mesh_lagrange(X, U, p, data);
    }
    const int n_ends = static_cast<int>(description_.objective_endpoint_states.size());
    if (n_ends > 0) {
      if constexpr (requires { problem_.objective_factor(X, X, p, h); }) {
        const S* in_ends = in + trailing_offset() + TrailingInputs<S>::count(description_);
        S* ends = scratch.take(2 * n_ends);
        for (int e = 0; e < 2 * n_ends; ++e) {
          ends[e] = in_ends[e] * description_.x_scale[description_.objective_endpoint_states[e % n_ends]];
        }
        integral *= problem_.objective_factor(ends, ends + n_ends, p, trailing.final_time);
      } else {
        GAITOPT_ASSERT(false, "{}: objective endpoint states without objective_factor", name());
      }
    }
    *objective += integral;
    if constexpr (!combined) problem_.path(X, U, p, data, path);
    S* continuity = point_path + 3 * description_.n_point_path;
    for (int i = 0; i < nx; ++i) {
      continuity[i] = description_.continuity_in_scaled_units ? in_xc[2 * nx + i] - in_xn[i]
                                                    : X[3 * nx + i] - X_next[i];
    }
  }

 private:
  /// Where X_{k,1} and the trailing inputs begin among the inputs.
  int collocation_offset() const {
    return description_.nx + description_.nu_interval() + 3 * description_.nu_point;
  }
  int trailing_offset() const { return collocation_offset() + 4 * description_.nx; }

  const Problem& problem_;
  const OcpDescription& description_;
};

/// The boundary kernel: inputs [X_0, X_N, P, T?] (scaled), outputs problem.boundary(...).
template <OcpProblem Problem>
class RadauBoundaryKernel : public KernelFor<RadauBoundaryKernel<Problem>> {
 public:
  explicit RadauBoundaryKernel(const Problem& problem)
      : problem_(problem), description_(problem.description()) {}

  std::string name() const override { return problem_.name() + "_boundary"; }
  int n_in() const override { return 2 * description_.nx + TrailingInputs<double>::count(description_); }
  int n_param() const override { return 0; }
  int n_out() const override { return description_.n_boundary; }
  bool has_objective() const override { return false; }

  std::string input_name(int i) const override {
    if (i < description_.nx) return "x_0 " + detail::entry_name(description_.state_names, "state", i);
    if (i < 2 * description_.nx) return "x_N " + detail::entry_name(description_.state_names, "state", i - description_.nx);
    return detail::trailing_input_name(description_, i - 2 * description_.nx);
  }
  std::string output_name(int k) const override {
    return detail::entry_name(description_.boundary_names, "boundary constraint", k);
  }
  double input_scale(int i) const override {
    if (i < 2 * description_.nx) return description_.x_scale[i % description_.nx];
    return detail::trailing_input_scale(description_, i - 2 * description_.nx);
  }

  template <class S>
  void compute(const S* in, const S*, S* out, S*) const {
    Scratch<S> scratch;
    S* x0 = scratch.take(description_.nx);
    S* xN = scratch.take(description_.nx);
    for (int i = 0; i < description_.nx; ++i) {
      x0[i] = in[i] * description_.x_scale[i];
      xN[i] = in[description_.nx + i] * description_.x_scale[i];
    }
    const TrailingInputs<S> trailing(description_, in + 2 * description_.nx, scratch);
    problem_.boundary(x0, xN, trailing.p, trailing.final_time, out);
  }

 private:
  const Problem& problem_;
  const OcpDescription& description_;
};

namespace detail {
/// Sets bounds and start of the NLP's variables from the description and the guess.
void place_variables(const OcpDescription& d, const RadauLayout& layout, const OcpGuess& guess,
                     Nlp& nlp);
/// Appends the trailing inputs [P, T?] of a kernel instance.
void append_trailing_inputs(const OcpDescription& d, const RadauLayout& layout,
                            std::vector<int>& inputs);
}  // namespace detail

/// Transcribes `problem` on `intervals` mesh intervals. The problem must outlive the NLP.
template <OcpProblem Problem>
Nlp transcribe_radau(const Problem& problem, int intervals, const OcpGuess& guess) {
  const OcpDescription& d = problem.description();
  GAITOPT_ASSERT(d.path_names.empty() || static_cast<int>(d.path_names.size()) == d.n_path,
                 "{} path names for {} path constraints", d.path_names.size(), d.n_path);
  GAITOPT_ASSERT(d.boundary_names.empty() || static_cast<int>(d.boundary_names.size()) == d.n_boundary,
                 "{} boundary names for {} boundary constraints", d.boundary_names.size(), d.n_boundary);
  GAITOPT_ASSERT(d.point_path_names.empty() || static_cast<int>(d.point_path_names.size()) == d.n_point_path,
                 "{} collocation-point constraint names for {}", d.point_path_names.size(), d.n_point_path);
  GAITOPT_ASSERT(d.nu_point >= 0 && d.nu_point <= d.nu, "{} per-point controls of {}", d.nu_point, d.nu);
  const RadauLayout layout(d, intervals);
  const int N = intervals;
  Nlp nlp;
  detail::place_variables(d, layout, guess, nlp);

  auto range = [](int first, int count, std::vector<int>& into) {
    for (int i = 0; i < count; ++i) into.push_back(first + i);
  };

  if (d.n_boundary > 0) {  // a problem without boundary constraints has no boundary kernel
    const int boundary = nlp.add_kernel(std::make_unique<RadauBoundaryKernel<Problem>>(problem));
    std::vector<int> inputs;
    range(layout.mesh_state(0), d.nx, inputs);
    range(layout.mesh_state(N), d.nx, inputs);
    detail::append_trailing_inputs(d, layout, inputs);
    nlp.add_instance(boundary, std::move(inputs), {}, d.boundary_bounds.lower,
                     d.boundary_bounds.upper, "boundary");
  }

  const int interval = nlp.add_kernel(std::make_unique<RadauIntervalKernel<Problem>>(problem));
  std::vector<double> lower(4 * d.nx + d.n_path + 3 * d.n_point_path, 0.0), upper = lower;
  for (int i = 0; i < d.n_path; ++i) {
    lower[3 * d.nx + i] = d.path_bounds.lower[i];
    upper[3 * d.nx + i] = d.path_bounds.upper[i];
  }
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < d.n_point_path; ++i) {
      lower[3 * d.nx + d.n_path + j * d.n_point_path + i] = d.point_path_bounds.lower[i];
      upper[3 * d.nx + d.n_path + j * d.n_point_path + i] = d.point_path_bounds.upper[i];
    }
  }
  for (int k = 0; k < N; ++k) {
    std::vector<int> inputs;
    range(layout.mesh_state(k), d.nx, inputs);
    range(layout.control(k), d.nu_interval(), inputs);
    for (int j = 1; j <= 3; ++j) range(layout.point_control(k, j), d.nu_point, inputs);
    for (int j = 1; j <= 3; ++j) range(layout.collocation_state(k, j), d.nx, inputs);
    range(layout.mesh_state(k + 1), d.nx, inputs);
    detail::append_trailing_inputs(d, layout, inputs);
    for (int end : {0, N}) {
      for (int i : d.objective_endpoint_states) inputs.push_back(layout.mesh_state(end) + i);
    }
    std::vector<double> param{1.0 / N};
    const std::vector<double> data = problem.interval_data(k, k * d.duration / N);
    GAITOPT_ASSERT(static_cast<int>(data.size()) == d.n_data, "interval data size");
    param.insert(param.end(), data.begin(), data.end());
    nlp.add_instance(interval, std::move(inputs), std::move(param), lower, upper,
                     fmt::format("mesh interval {} of {}", k, N));
  }
  return nlp;
}

/// The solution in physical units at t_0 and at the 3N collocation points, or (when
/// `mesh_points_only`) at the N + 1 mesh points, each with the control of the interval it
/// starts (the last with the last interval's).
Trajectory extract_radau_trajectory(const OcpDescription& d, int intervals,
                                    const std::vector<double>& x_scaled,
                                    bool mesh_points_only = false);

}  // namespace gaitopt
