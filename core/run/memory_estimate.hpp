#pragma once
// How much memory a solve will need, known before the problem is built: a spec with
// `transcription.intervals: 1000000` must be refused with the estimate, not take the machine
// down while it allocates.

#include <cstdint>
#include <optional>
#include <string>

#include "core/run/spec.hpp"

namespace gaitopt {

struct MemoryEstimate {
  std::int64_t variables = 0;
  std::int64_t constraints = 0;
  std::int64_t jacobian_bound = 0;  ///< Σ over kernel instances of inputs × outputs
  double bytes = 0;                 ///< peak resident memory expected for the solve
};

/// Builds the spec's problem on two small meshes (no derivatives, no solver), extrapolates its
/// sizes linearly to spec.transcription.intervals (every problem's sizes are affine in the interval count)
/// and turns them into bytes with the per-entry costs measured in docs/design.md.
MemoryEstimate estimate_solve_memory(const Spec& spec);

/// Memory this process may still use: MemAvailable of /proc/meminfo, lowered by a cgroup
/// limit (Slurm's --mem, containers) and by an address-space limit (ulimit -v, less what the
/// process has mapped) when one is set. nullopt when none can be read.
std::optional<double> available_memory_bytes();

/// An amount of memory as people read it: "1.5 GiB", "312 MiB".
std::string memory_text(double bytes);

/// Throws gaitopt::Error (exit 2) naming the estimate and what is available when a spec's
/// mesh is too large for this machine. Meshes of at most 4 × the problem's default intervals
/// are not probed (every such shipped problem needs well under 2 GiB).
void refuse_if_too_large(const Spec& spec);

}  // namespace gaitopt
