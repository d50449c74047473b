#pragma once
// A request to stop the running solve at the next iteration (e.g. from a Ctrl-C handler):
// IPOPT then returns User_Requested_Stop and the report is written with the last iterate.

#include <atomic>

namespace gaitopt {

inline std::atomic<bool>& stop_request_flag() {
  static std::atomic<bool> flag{false};
  return flag;
}

/// Async-signal-safe (a lock-free atomic store).
inline void request_stop() { stop_request_flag().store(true); }
inline bool stop_requested() { return stop_request_flag().load(); }
inline void clear_stop_request() { stop_request_flag().store(false); }

}  // namespace gaitopt
