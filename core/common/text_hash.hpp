#pragma once
// A stable 64-bit FNV-1a hash of a text or a file's bytes, as 16 hex digits: the same on every
// run and machine (kernel cache entries and their libraries, the effective spec a report was
// solved from and the data files it names).

#include <cstdint>
#include <filesystem>
#include <fstream>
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

/// A file's size and the FNV-1a hash of its bytes, "size hash"; "" when it cannot be read.
inline std::string file_fingerprint(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "";
  std::uint64_t h = 1469598103934665603ull, size = 0;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    const std::streamsize n = in.gcount();
    for (std::streamsize i = 0; i < n; ++i) {
      h ^= static_cast<unsigned char>(buffer[i]);
      h *= 1099511628211ull;
    }
    size += static_cast<std::uint64_t>(n);
  }
  return fmt::format("{} {:016x}", size, h);
}

}  // namespace gaitopt
