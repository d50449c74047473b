#pragma once
// Error types shared by every layer.
//
// gaitopt::Error is for anything a user can fix (spec, model or data files, CLI arguments):
// its message names the file, the key path and line, what was expected and the valid choices.
// gaitopt::InternalError marks a broken invariant of gaitopt itself (exit code 3).

#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace gaitopt {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace gaitopt

/// Check an internal invariant; failure is a bug in gaitopt, never a user error.
#define GAITOPT_ASSERT(cond, ...)                                                         \
  do {                                                                                    \
    if (!(cond))                                                                          \
      throw ::gaitopt::InternalError(fmt::format("internal error at {}:{}: {} ({})",      \
                                                 __FILE__, __LINE__, #cond,               \
                                                 fmt::format(__VA_ARGS__)));              \
  } while (0)
