#include "core/run/memory_estimate.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "core/problems/registry.hpp"
#include "core/run/spec.hpp"

namespace gaitopt {
namespace {

// Peak resident bytes per unit of size, fitted to measured solves (docs/design.md, "Memory
// estimate": walking at 50 and 200 intervals, 3D tracking at 50 and 150; 1 250 bytes per row
// and 0.32 per Jacobian-bound entry fit them) and rounded up, so the estimate errs high by
// 1.3–1.6×: IPOPT's vectors and the KKT matrix grow with the variables and constraints,
// MUMPS's factors with the Jacobian's entries.
constexpr double kBytesPerRow = 1500;           // per variable and per constraint
constexpr double kBytesPerJacobianBound = 0.5;  // per entry of the dense kernel blocks
constexpr double kBaseBytes = 100e6;            // libraries, kernels, model data

struct Sizes {
  double variables = 0, constraints = 0, jacobian_bound = 0;
};

Sizes sizes_at(const Spec& spec, int intervals) {
  Spec probe = spec;
  probe.transcription.intervals = intervals;
  const auto session = make_session(probe);
  const Nlp& nlp = session->nlp();
  Sizes s;
  s.variables = nlp.n_variables();
  s.constraints = nlp.n_constraints();
  for (const KernelInstance& inst : nlp.instances()) {
    const Kernel& k = *nlp.kernels()[inst.kernel];
    s.jacobian_bound += static_cast<double>(k.n_in()) * k.n_out();
  }
  return s;
}

std::optional<double> read_number_file(const std::string& path) {
  std::ifstream in(path);
  std::string text;
  if (!(in >> text) || text == "max") return std::nullopt;
  try {
    return std::stod(text);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace

std::string memory_text(double bytes) {
  constexpr double kMiB = 1024.0 * 1024.0, kGiB = 1024.0 * kMiB;
  return bytes >= kGiB ? fmt::format("{:.1f} GiB", bytes / kGiB) : fmt::format("{:.0f} MiB", bytes / kMiB);
}

MemoryEstimate estimate_solve_memory(const Spec& spec) {
  const int n1 = std::max(spec.problem_section->min_intervals(), 10);
  const int n2 = 2 * n1;
  const Sizes a = sizes_at(spec, n1), b = sizes_at(spec, n2);
  const double t = static_cast<double>(spec.transcription.intervals - n1) / (n2 - n1);
  auto extrapolate = [t](double at1, double at2) { return at1 + t * (at2 - at1); };
  MemoryEstimate e;
  e.variables = static_cast<std::int64_t>(extrapolate(a.variables, b.variables));
  e.constraints = static_cast<std::int64_t>(extrapolate(a.constraints, b.constraints));
  e.jacobian_bound = static_cast<std::int64_t>(extrapolate(a.jacobian_bound, b.jacobian_bound));
  e.bytes = kBaseBytes + kBytesPerRow * static_cast<double>(e.variables + e.constraints) +
            kBytesPerJacobianBound * static_cast<double>(e.jacobian_bound);
  return e;
}

std::optional<double> available_memory_bytes() {
  std::optional<double> available;
  std::ifstream meminfo("/proc/meminfo");
  for (std::string line; std::getline(meminfo, line);) {
    std::istringstream fields(line);
    std::string key;
    double kib = 0;
    if (fields >> key >> kib && key == "MemAvailable:") available = kib * 1024.0;
  }
  // cgroup v2: the limit of this process's group minus what the group already uses.
  std::ifstream cgroup("/proc/self/cgroup");
  std::string entry;
  if (std::getline(cgroup, entry) && entry.rfind("0::", 0) == 0) {
    const std::string dir = "/sys/fs/cgroup" + entry.substr(3);
    const auto limit = read_number_file(dir + "/memory.max");
    const auto used = read_number_file(dir + "/memory.current");
    if (limit && used) {
      const double left = std::max(0.0, *limit - *used);
      available = available ? std::min(*available, left) : left;
    }
  }
  // An address-space limit (ulimit -v, some batch systems): what this process has not mapped
  // yet. Mapped is more than resident (libraries, reserved arenas), so this errs on the safe side.
  struct rlimit as {};
  if (::getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY) {
    std::ifstream status("/proc/self/status");
    double mapped = 0;
    for (std::string line; std::getline(status, line);) {
      std::istringstream fields(line);
      std::string key;
      double kib = 0;
      if (fields >> key >> kib && key == "VmSize:") mapped = kib * 1024.0;
    }
    const double left = std::max(0.0, static_cast<double>(as.rlim_cur) - mapped);
    available = available ? std::min(*available, left) : left;
  }
  return available;
}

void refuse_if_too_large(const Spec& spec) {
  if (spec.transcription.intervals <= 4 * spec.problem_section->default_intervals()) return;
  const std::optional<double> available = available_memory_bytes();
  if (!available) return;
  const MemoryEstimate e = estimate_solve_memory(spec);
  if (e.bytes <= *available) return;
  throw Error(fmt::format(
      "{}: transcription.intervals: {} intervals make {} variables and {} constraints; the solve "
      "would need about {} of memory and {} is available. Use fewer intervals (the problem's "
      "default is {}) or a machine (or Slurm --mem) with more memory",
      spec.file, spec.transcription.intervals, e.variables, e.constraints, memory_text(e.bytes), memory_text(*available),
      spec.problem_section->default_intervals()));
}

}  // namespace gaitopt
