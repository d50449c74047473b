#pragma once
// The exit codes every gaitopt command shares (README, "Exit codes").

namespace gaitopt_app {

constexpr int kSolved = 0;         ///< done: solved, valid, within tolerance
constexpr int kNotConverged = 1;   ///< the solver did not converge, or a check failed
constexpr int kBadInput = 2;       ///< spec, data file, option or missing library
constexpr int kInternalError = 3;  ///< a bug in gaitopt

/// The last lines of a command's --help: "3  internal error ..." after its own codes.
inline constexpr const char* kInternalErrorLine =
    "  3  internal error in gaitopt (please report it)\n";

}  // namespace gaitopt_app
