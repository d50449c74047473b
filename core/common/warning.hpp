#pragma once
// Warnings about input that gaitopt reads but doubts (a model's gravity, a motion file's
// units): printed on stderr as "gaitopt: warning: ...", each distinct one once per process, so
// a file read by a spec's check and again by the solve is reported once.

#include <string>

namespace gaitopt {

/// Prints "gaitopt: warning: <message>" on stderr unless this process printed it already.
/// Returns true when it printed.
bool warn_once(const std::string& message);

}  // namespace gaitopt
