#pragma once
// A stable 64-bit FNV-1a hash of a text, as 16 hex digits: the same on every run and machine
// (kernel cache entries, the effective spec a report was solved from).

#include <cstdint>
#include <string>

#include <fmt/format.h>

namespace gaitopt {

inline std::string fnv1a_hex(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

}  // namespace gaitopt
