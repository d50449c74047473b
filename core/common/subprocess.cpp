#include "core/common/subprocess.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <thread>

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/common/stop_request.hpp"

extern char** environ;

namespace gaitopt {
namespace {

// Ends the child's process group: SIGTERM, then SIGKILL if it has not gone within 2 s.
void end_group(pid_t pid) {
  kill(-pid, SIGTERM);
  for (int i = 0; i < 200; ++i) {
    if (waitpid(pid, nullptr, WNOHANG) == pid) {
      kill(-pid, SIGKILL);  // what the shell left behind
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(-pid, SIGKILL);
  waitpid(pid, nullptr, 0);
}

}  // namespace

std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

namespace {

// The program `name` as execve takes it: itself when it holds a '/', else the first
// executable file of that name on PATH; "" when there is none (errno ENOENT or EACCES).
std::string program_path(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  const char* env = std::getenv("PATH");
  const std::string path = env != nullptr ? env : "/usr/local/bin:/usr/bin:/bin";
  for (std::size_t start = 0; start <= path.size();) {
    const std::size_t end = std::min(path.find(':', start), path.size());
    const std::string dir = end > start ? path.substr(start, end - start) : ".";
    const std::string candidate = dir + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  errno = ENOENT;
  return "";
}

// The child's failure before or in exec: errno to the parent through `report`, then exit.
[[noreturn]] void child_failed(int report) {
  const int e = errno;
  [[maybe_unused]] const ssize_t n = ::write(report, &e, sizeof e);
  _exit(127);
}

// In the child between fork and exec: only async-signal-safe calls. Reports errno on `report`
// (close-on-exec: nothing is read when the exec succeeds) and exits.
[[noreturn]] void exec_child(const char* program, char* const* argv, const char* log, int log_flags,
                             const char* cwd, pid_t parent, int report) {
  auto fail = [report]() { child_failed(report); };
  ::setpgid(0, 0);
  // Die with the process that started it: a sweep or solve killed by SIGKILL leaves no solve
  // or compiler running. The check after prctl catches a parent that died before it.
  if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0) fail();
  if (::getppid() != parent) _exit(127);
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  for (int sig : {SIGINT, SIGTERM, SIGPIPE}) ::sigaction(sig, &dfl, nullptr);
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  const int fd = ::open(log, log_flags, 0644);
  if (fd < 0 || ::dup2(fd, STDOUT_FILENO) < 0 || ::dup2(fd, STDERR_FILENO) < 0) fail();
  if (fd > STDERR_FILENO) ::close(fd);
  if (cwd[0] != '\0' && ::chdir(cwd) != 0) fail();
  ::execve(program, argv, environ);
  child_failed(report);
}

}  // namespace

pid_t spawn_in_own_group(const std::vector<std::string>& args, const std::string& log_file,
                         bool truncate, const std::string& cwd) {
  if (args.empty()) {
    errno = EINVAL;
    return -1;
  }
  const std::string program = program_path(args[0]);
  if (program.empty()) return -1;
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const char* log = log_file.empty() ? "/dev/null" : log_file.c_str();
  const int log_flags = O_WRONLY | O_CREAT | O_CLOEXEC | (truncate ? O_TRUNC : O_APPEND);
  int report[2];
  if (::pipe2(report, O_CLOEXEC) != 0) return -1;
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(report[0]);
    exec_child(program.c_str(), argv.data(), log, log_flags, cwd.c_str(), parent, report[1]);
  }
  ::close(report[1]);
  if (pid < 0) {
    const int e = errno;
    ::close(report[0]);
    errno = e;
    return -1;
  }
  ::setpgid(pid, pid);  // also here, so that the group exists before anyone signals it
  int child_errno = 0;
  ssize_t n;
  do {
    n = ::read(report[0], &child_errno, sizeof child_errno);
  } while (n < 0 && errno == EINTR);
  ::close(report[0]);
  if (n == static_cast<ssize_t>(sizeof child_errno)) {  // the exec failed: the child has exited
    ::waitpid(pid, nullptr, 0);
    errno = child_errno;
    return -1;
  }
  return pid;
}

CommandResult run_command(const std::vector<std::string>& argv, const std::string& log_file,
                          bool stoppable, const std::string& cwd) {
  const pid_t pid = spawn_in_own_group(argv, log_file, false, cwd);
  CommandResult result;
  if (pid < 0) return result;
  result.started = true;
  int status = 0;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) return result;
    if (stoppable && stop_requested()) {
      end_group(pid);
      result.stopped = true;
      return result;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  return result;
}

}  // namespace gaitopt
