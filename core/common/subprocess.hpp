#pragma once
// Running an external program (the C compiler, gnuplot) so that a stop request ends it.
//
// std::system ignores SIGINT in the calling process while the child runs and waits without
// looking at anything else, so a Ctrl-C during a long compile was lost. run_command starts
// `/bin/sh -c command` in a process group of its own (a Ctrl-C at the terminal reaches gaitopt
// only), polls it, and when a stop is requested ends the whole group (the compiler driver and
// the cc1/as it started) with SIGTERM, then SIGKILL.

#include <string>
#include <vector>

#include <sys/types.h>

namespace gaitopt {

/// `s` as one single-quoted word of /bin/sh.
std::string shell_quoted(const std::string& s);

/// Starts `argv` (argv[0] is the executable's path) in a process group of its own, with the
/// default action for SIGINT/SIGTERM/SIGPIPE and no blocked signals, stdout and stderr to
/// `log_file` (appended, or truncated first with `truncate`). Returns its pid, or -1 with errno.
pid_t spawn_in_own_group(const std::vector<std::string>& argv, const std::string& log_file,
                         bool truncate);

struct CommandResult {
  int exit_code = -1;    ///< the shell's exit status; -1 when it could not start or was ended
  bool stopped = false;  ///< ended because a stop was requested
};

/// Runs `command` through /bin/sh with stdout and stderr appended to `log_file` (none: empty).
/// With `stoppable`, a stop request (core/common/stop_request.hpp) ends it.
CommandResult run_command(const std::string& command, const std::string& log_file, bool stoppable);

}  // namespace gaitopt
