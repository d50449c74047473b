#pragma once
// An exclusive lock on a folder for as long as a process works in it (a report folder, a
// sweep folder, a kernel cache entry): an flock on a lock file in the folder, which the kernel
// releases when the process ends however it ends, so a killed run never leaves a folder locked.
// The lock file holds the holder's process id, so that a process refused can say who holds it.
// The file stays when the lock is released (removing it would let two processes lock two
// different files of the same name).

#include <filesystem>
#include <system_error>

namespace gaitopt {

class FileLock {
 public:
  FileLock() = default;
  FileLock(const FileLock&) = delete;
  FileLock(FileLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  FileLock& operator=(FileLock&& other) noexcept;
  ~FileLock() { release(); }

  /// Opens the lock file `path` (created with mode 0600, never through a link), unlocked;
  /// invalid, with the reason in `ec`, when it cannot be.
  static FileLock open(const std::filesystem::path& path, std::error_code& ec);

  bool valid() const { return fd_ >= 0; }
  /// Takes the lock when no other process holds it (true), and writes this process's id into
  /// the file. A `shared` lock may be held by several processes at once, never beside an
  /// exclusive one.
  bool try_acquire(bool shared = false);
  /// Waits for the lock, giving way to a stop request (gaitopt::Interrupted saying
  /// `waiting_for`). Where the file system has no locks, goes on unlocked.
  void acquire(const char* waiting_for);
  /// The process id the lock file names: while the lock is held by another process, its
  /// holder's; 0 when the file names none.
  long holder() const;

 private:
  explicit FileLock(int fd) : fd_(fd) {}
  void write_holder();
  void release();
  int fd_ = -1;
};

}  // namespace gaitopt
