#pragma once
// SolverOptions as IPOPT's options: the mapping of gaitopt's modes onto IPOPT's strings, the
// pass-through options checked against IPOPT's registry, and the options of a warm restart.

#include <IpIpoptApplication.hpp>

#include "core/solve/solver_options.hpp"

namespace gaitopt {

/// An IpoptApplication with `options` set; throws gaitopt::Error naming the spec location of a
/// pass-through option IPOPT does not know or rejects.
Ipopt::SmartPtr<Ipopt::IpoptApplication> configured_application(const SolverOptions& options);

/// Checks options against IPOPT's registry (names, types, valid strings) without solving;
/// throws gaitopt::Error naming the spec location. Used by `gaitopt validate` and by solve.
void check_ipopt_options(const SolverOptions& options);

/// Options for a restart from a primal–dual point at barrier parameter `mu`: IPOPT takes the
/// point's multipliers and moves it off its bounds by almost nothing.
void set_warm_start(Ipopt::IpoptApplication& app, double mu);

}  // namespace gaitopt
