#include "core/ad/kernel_cache.hpp"

#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>

#include <fmt/format.h>

#include "core/common/atomic_file.hpp"
#include "core/common/error.hpp"
#include "core/common/text_hash.hpp"

namespace gaitopt::ad {
namespace fs = std::filesystem;

namespace {

// Why a file or folder of the cache must not be trusted ("" when it may be).
std::string ownership_problem(const fs::path& p, bool folder) {
  struct stat st {};
  if (::lstat(p.c_str(), &st) != 0) return "";  // absent: nothing to trust yet
  if (S_ISLNK(st.st_mode)) return fmt::format("{} is a link", p.string());
  if (folder && !S_ISDIR(st.st_mode)) return fmt::format("{} is not a folder", p.string());
  if (!folder && !S_ISREG(st.st_mode)) return fmt::format("{} is not a regular file", p.string());
  if (st.st_uid != ::geteuid()) {
    return fmt::format("{} belongs to another user (uid {})", p.string(), st.st_uid);
  }
  if ((st.st_mode & (S_IWGRP | S_IWOTH)) != 0) {
    return fmt::format("{} is writable by others (mode {:o})", p.string(), st.st_mode & 07777);
  }
  return "";
}

fs::path fingerprint_file(const fs::path& so) { return so.string() + ".sum"; }

// The lock file of an entry folder, created with the folder; invalid when it cannot be.
FileLock open_lock(const fs::path& entry_dir, std::error_code& ec) {
  fs::create_directories(entry_dir, ec);
  if (ec) return FileLock();
  return FileLock::open(entry_dir / "lock", ec);
}

// Takes an entry's lock and then removes what a killed build left in it (sources and
// libraries under temporary names, objects, compiler logs).
void acquire(LockedEntry& e) {
  e.lock.acquire("waiting for another process compiling a kernel");
  remove_stale_temporaries(e.dir, {"tmp", "o", "log"});
}

LockedEntry entry_in(const fs::path& root, const std::string& entry, std::error_code& ec) {
  LockedEntry e;
  e.dir = root / "kernels" / entry;
  e.so = e.dir / "kernel.so";
  e.lock = open_lock(e.dir, ec);
  return e;
}

std::mutex private_mutex;
std::string private_path;  // guarded by private_mutex

void remove_private_cache() {
  std::lock_guard<std::mutex> lock(private_mutex);
  if (private_path.empty()) return;
  std::error_code ignored;
  fs::remove_all(private_path, ignored);
  private_path.clear();
}

}  // namespace

std::string cache_entry_problem(const fs::path& cache, const std::string& entry) {
  for (const fs::path& p : {cache, cache / "kernels", cache / "kernels" / entry}) {
    if (std::string why = ownership_problem(p, true); !why.empty()) return why;
  }
  return "";
}

fs::path private_cache() {
  std::lock_guard<std::mutex> lock(private_mutex);
  if (private_path.empty()) {
    std::string pattern = (fs::temp_directory_path() / "gaitopt-cache-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw Error(fmt::format("cannot create a private kernel cache under {}: {}",
                              fs::temp_directory_path().string(), std::strerror(errno)));
    }
    private_path = pattern;
    std::atexit(remove_private_cache);
  }
  return private_path;
}

LockedEntry lock_private_entry(const std::string& entry) {
  std::error_code ec;
  LockedEntry e = entry_in(private_cache(), entry, ec);
  if (!e.lock.valid()) {
    throw Error(fmt::format("{}: cannot create a kernel cache folder ({}); set GAITOPT_CACHE_DIR "
                            "or codegen.cache_dir",
                            e.dir.string(), ec.message()));
  }
  e.is_private = true;
  acquire(e);
  return e;
}

LockedEntry lock_entry(const std::string& cache, const std::string& entry) {
  std::string why = cache_entry_problem(cache, entry);
  if (why.empty()) {
    std::error_code ec;
    LockedEntry e = entry_in(cache, entry, ec);
    if (e.lock.valid()) {
      acquire(e);
      return e;
    }
    why = fmt::format("cannot write it: {}", ec.message());
  }
  LockedEntry e = lock_private_entry(entry);
  std::fprintf(stderr,
               "gaitopt: warning: not using the kernel cache %s (%s); compiling into the private "
               "cache %s for this run (set GAITOPT_CACHE_DIR or codegen.cache_dir)\n",
               cache.c_str(), why.c_str(), private_cache().c_str());
  return e;
}

void write_fingerprint(const fs::path& built, const fs::path& so) {
  const std::string f = file_fingerprint(built);
  if (f.empty()) throw Error(fmt::format("{}: cannot read the compiled library", built.string()));
  write_file_atomically(fingerprint_file(so).string(), f + "\n");
}

std::string library_problem(const fs::path& so) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(so, ec))) return "no library";
  if (std::string why = ownership_problem(so, false); !why.empty()) return why;
  std::ifstream in(fingerprint_file(so));
  std::string expected;
  if (!std::getline(in, expected) || expected.empty()) return "it has no fingerprint (kernel.so.sum)";
  const std::string actual = file_fingerprint(so);
  if (actual != expected) {
    return fmt::format("it is not the library that was written (size and hash {}, expected {})",
                       actual.empty() ? "unreadable" : actual, expected);
  }
  return "";
}

}  // namespace gaitopt::ad
