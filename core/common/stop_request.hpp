#pragma once
// A request to stop the running command (from the SIGINT/SIGTERM handler): a solve stops after
// its current iteration (IPOPT returns User_Requested_Stop), the set-up stops at its next
// check or ends the compiler it is waiting for (Interrupted), and the report is written with
// the status saying where it stopped.

#include <atomic>
#include <stdexcept>
#include <string>

namespace gaitopt {

inline std::atomic<bool>& stop_request_flag() {
  static std::atomic<bool> flag{false};
  return flag;
}

/// Async-signal-safe (a lock-free atomic store).
inline void request_stop() { stop_request_flag().store(true); }
inline bool stop_requested() { return stop_request_flag().load(); }
inline void clear_stop_request() { stop_request_flag().store(false); }

/// Thrown where a stop request ends work before a solve starts; `phase` names that work
/// ("compiling tracking3d_interval"), what() says "interrupted while <phase>".
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(const std::string& phase) : std::runtime_error("interrupted while " + phase) {}
};

inline void throw_if_stop_requested(const std::string& phase) {
  if (stop_requested()) throw Interrupted(phase);
}

}  // namespace gaitopt
