#pragma once
// The interface of a problem class (core/ocp/ocp.hpp) as a C++20 concept: the transcription
// takes only classes that satisfy it, so a class that lacks a member is refused by a message
// that names the requirement it fails. (A header of its own: the Simbody oracle tests, compiled
// as C++17, include ocp.hpp.)

#include <concepts>
#include <string>
#include <vector>

#include "core/ocp/ocp.hpp"

namespace gaitopt {

/// What the transcription needs of a problem class (core/ocp/ocp.hpp), checked with the
/// plain scalar: its name and description, the dynamics, the objective's integrand, the
/// boundary constraints, the interval data, and the path constraints either alone or with a
/// mesh-point integrand (path_and_mesh_lagrange).
template <class P>
concept OcpProblem = requires(const P& problem, const double* x, const double* u,
                              const double* p, const double* data, double* out,
                              const double& T, int k, double t) {
  { problem.name() } -> std::convertible_to<std::string>;
  { problem.description() } -> std::convertible_to<const OcpDescription&>;
  problem.dynamics(x, u, p, data, out);
  { problem.lagrange(x, u, p, data) } -> std::convertible_to<double>;
  problem.boundary(x, x, p, T, out);
  { problem.interval_data(k, t) } -> std::convertible_to<std::vector<double>>;
} && (requires(const P& problem, const double* x, const double* u, const double* p,
               const double* data, double* c) { problem.path(x, u, p, data, c); } ||
      requires(const P& problem, const double* x, const double* u, const double* p,
               const double* data, double* c) {
        { problem.path_and_mesh_lagrange(x, u, p, data, c) } -> std::convertible_to<double>;
      });

}  // namespace gaitopt
