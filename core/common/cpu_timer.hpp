#pragma once
// Process CPU time, the quantity the seed paper reports (t_proc), and wall time.

#include <chrono>
#include <ctime>

namespace gaitopt {

/// CPU seconds used by this process so far (all threads).
inline double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

inline double wall_seconds() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

/// Adds the CPU time of its lifetime to an accumulator.
class ScopedCpuTimer {
 public:
  explicit ScopedCpuTimer(double& accumulator)
      : accumulator_(accumulator), start_(process_cpu_seconds()) {}
  ~ScopedCpuTimer() { accumulator_ += process_cpu_seconds() - start_; }
  ScopedCpuTimer(const ScopedCpuTimer&) = delete;
  ScopedCpuTimer& operator=(const ScopedCpuTimer&) = delete;

 private:
  double& accumulator_;
  double start_;
};

}  // namespace gaitopt
