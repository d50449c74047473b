#include "core/common/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>


namespace gaitopt {
namespace fs = std::filesystem;

namespace {

// Writes all of `text` to a new file `tmp`; the system's reason ("" on success).
std::string write_new_file(const std::string& tmp, const std::string& text) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW, 0666);
  if (fd < 0) return std::strerror(errno);
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      // A short write of 0 bytes has no errno; the file-size limit and a full disk set one.
      const std::string why = n < 0 ? std::strerror(errno) : "the disk took no more bytes";
      ::close(fd);
      return why;
    }
    written += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) return std::strerror(errno);  // NFS reports late failures here
  return "";
}

// The process id in a temporary name's `<pid>` part; 0 when it is not one.
long pid_in(const std::string& digits) {
  if (digits.empty() || digits.size() > 9 ||
      !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return 0;
  }
  return std::stol(digits);
}

bool process_runs(long pid) { return pid == ::getpid() || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH; }

}  // namespace

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + fmt::format(".{}.tmp", getpid());
  if (const std::string why = write_new_file(tmp, text); !why.empty()) {
    ::unlink(tmp.c_str());
    throw FileWriteError(fmt::format("{}: cannot write the file: {}", path, why));
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw FileWriteError(fmt::format("{}: cannot write the file: {}", path, why));
  }
}

int remove_stale_temporaries(const fs::path& dir, std::initializer_list<const char*> extensions,
                             const std::vector<std::string>& only) {
  int removed = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_regular_file(ec)) continue;
    const std::string name = entry.path().filename().string();
    const auto ext_dot = name.rfind('.');
    if (ext_dot == std::string::npos || ext_dot == 0) continue;
    const std::string ext = name.substr(ext_dot + 1);
    if (std::none_of(extensions.begin(), extensions.end(), [&](const char* e) { return ext == e; })) continue;
    const auto pid_dot = name.rfind('.', ext_dot - 1);
    if (pid_dot == std::string::npos || pid_dot == 0) continue;
    const long pid = pid_in(name.substr(pid_dot + 1, ext_dot - pid_dot - 1));
    if (pid <= 0 || process_runs(pid)) continue;
    if (!only.empty() && std::find(only.begin(), only.end(), name.substr(0, pid_dot)) == only.end()) continue;
    if (fs::remove(entry.path(), ec)) ++removed;
  }
  return removed;
}

}  // namespace gaitopt
