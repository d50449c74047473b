#pragma once
// The kernel cache's files (core/ad/compiler.hpp): where an entry lives, who may use it, the
// lock that lets one process build it while the others wait, and the fingerprint that proves a
// library is the one that was written before it is ever loaded.
//
// Layout: <cache>/kernels/<entry>/{kernel*.c, kernel.so, kernel.so.sum, lock}. kernel.so.sum
// holds the library's size and FNV-1a hash, written before the library is renamed into place;
// a library without it, of another size or hash, a link, or not a regular file is never
// loaded: it is rebuilt. A cache folder owned by another user or writable by others is never
// used: the build goes to this process's private cache instead (mkdtemp, mode 0700, under
// TMPDIR, removed when the process ends).

#include <filesystem>
#include <string>

#include "core/common/file_lock.hpp"

namespace gaitopt::ad {

/// A cache entry this process builds: its folder, its library's path, its lock (held), and
/// whether it is in the private cache.
struct LockedEntry {
  std::filesystem::path dir, so;
  FileLock lock;
  bool is_private = false;
};

/// Why entry `entry` of the cache folder `cache` may not be used ("" when it may): the cache,
/// its kernels/ folder or the entry's folder is a link, not a folder, owned by another user or
/// writable by its group or others. Absent folders may be (they are created).
std::string cache_entry_problem(const std::filesystem::path& cache, const std::string& entry);

/// Entry `entry` of `cache`, locked; or of the private cache, with a warning on stderr, when
/// `cache` cannot be written or may not be used. Throws gaitopt::Error when neither can.
LockedEntry lock_entry(const std::string& cache, const std::string& entry);

/// Entry `entry` of this process's private cache, locked.
LockedEntry lock_private_entry(const std::string& entry);

/// This process's private cache folder, created on first use, removed when the process ends.
std::filesystem::path private_cache();

/// Records the fingerprint of the library `built` (not yet in place) for its final path `so`.
void write_fingerprint(const std::filesystem::path& built, const std::filesystem::path& so);

/// Why the library at `so` must not be loaded ("" when it may): absent, not a regular file, a
/// link, owned by another user or writable by others, without a fingerprint, or not the
/// library the fingerprint describes (truncated, changed).
std::string library_problem(const std::filesystem::path& so);

}  // namespace gaitopt::ad
