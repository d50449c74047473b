#include "core/common/file_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

#include <fmt/format.h>

#include "core/common/stop_request.hpp"

namespace gaitopt {

FileLock& FileLock::operator=(FileLock&& other) noexcept {
  release();
  fd_ = other.fd_;
  other.fd_ = -1;
  return *this;
}

FileLock FileLock::open(const std::filesystem::path& path, std::error_code& ec) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0600);
  if (fd < 0) ec = std::error_code(errno, std::generic_category());
  return FileLock(fd);
}

bool FileLock::try_acquire(bool shared) {
  while (::flock(fd_, (shared ? LOCK_SH : LOCK_EX) | LOCK_NB) != 0) {
    if (errno == EINTR) continue;
    if (errno == EWOULDBLOCK) return false;
    return true;  // no locks on this file system: go on unlocked
  }
  write_holder();
  return true;
}

void FileLock::acquire(const char* waiting_for) {
  while (!try_acquire()) {
    if (stop_requested()) throw Interrupted(waiting_for);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

long FileLock::holder() const {
  char text[32] = {};
  const ssize_t n = ::pread(fd_, text, sizeof text - 1, 0);
  return n > 0 ? std::strtol(text, nullptr, 10) : 0;
}

void FileLock::write_holder() {
  const std::string pid = fmt::format("{}\n", ::getpid());
  // Best effort: the id only names the holder in a refusal; the flock is the lock.
  if (::ftruncate(fd_, 0) == 0) {
    [[maybe_unused]] const ssize_t n = ::pwrite(fd_, pid.data(), pid.size(), 0);
  }
}

void FileLock::release() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the lock
  fd_ = -1;
}

}  // namespace gaitopt
