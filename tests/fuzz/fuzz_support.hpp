#pragma once
// Shared by the fuzz harnesses. gaitopt's readers take file paths, so each input is written
// to a file in a folder of this process first. A gaitopt::Error is the expected answer to bad
// input; any other exception (InternalError, std::out_of_range, a YAML or XML library's own
// exception, std::bad_alloc) escapes the harness and is a finding, as are crashes, leaks,
// sanitizer reports, slow inputs and large allocations (limits in scripts/fuzz.sh).

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/common/error.hpp"

#ifndef GAITOPT_TEST_SOURCE_DIR
#error "GAITOPT_TEST_SOURCE_DIR must name gaitopt's source tree"
#endif

namespace gaitopt::fuzz {

inline std::string source_dir() { return GAITOPT_TEST_SOURCE_DIR; }

/// A folder of this process, removed at exit.
inline const std::filesystem::path& work_dir() {
  static const std::filesystem::path dir = [] {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base && *base ? base : "/tmp") + "/gaitopt-fuzz-XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) {
      std::perror("gaitopt fuzz: cannot create a temporary folder");
      std::abort();
    }
    static const std::string removed_at_exit = pattern;
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(removed_at_exit, ignored);
    });
    return std::filesystem::path(pattern);
  }();
  return dir;
}

/// Writes the input to `relative` (inside work_dir()) and returns its path.
inline std::string write_input(const std::uint8_t* data, std::size_t size, const std::string& relative) {
  const std::filesystem::path path = work_dir() / relative;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::fprintf(stderr, "gaitopt fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path.string();
}

/// Runs one reader; only gaitopt::Error counts as a handled input.
template <class Reader>
int read_or_reject(Reader&& reader) {
  try {
    reader();
  } catch (const gaitopt::Error&) {
  }
  return 0;
}

}  // namespace gaitopt::fuzz
