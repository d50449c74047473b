#pragma once
// Running an external program (the C compiler, gnuplot, sbatch) so that a stop request ends
// it, so that no value of a spec ever reaches a shell, and so that it never outlives gaitopt:
// programs are started from an argument vector (fork and execve), never through /bin/sh, and
// die with the process that started them (PR_SET_PDEATHSIG: a sweep killed with SIGKILL used
// to leave its solves running, which a resume then solved a second time).
//
// std::system ignores SIGINT in the calling process while the child runs and waits without
// looking at anything else, so a Ctrl-C during a long compile was lost. run_command starts the
// program in a process group of its own (a Ctrl-C at the terminal reaches gaitopt only), polls
// it, and when a stop is requested ends the whole group (the compiler driver and the cc1/as it
// started) with SIGTERM, then SIGKILL.

#include <string>
#include <vector>

#include <sys/types.h>

namespace gaitopt {

/// `s` as one single-quoted word of /bin/sh (for scripts gaitopt writes, e.g. a Slurm batch
/// script, never for running a command).
std::string shell_quoted(const std::string& s);

/// Starts `argv` (argv[0] is the program: a path, or a name looked up on PATH) in a process
/// group of its own, in the folder `cwd` ("" = this process's), with the default action for
/// SIGINT/SIGTERM/SIGPIPE and no blocked signals, stdout and stderr to `log_file` (appended, or
/// truncated first with `truncate`). It receives SIGKILL when the thread that started it ends
/// (the kernel's parent-death signal follows the thread): wait for it on that thread. Returns
/// its pid, or -1 with errno (also when the program was found but could not be executed).
pid_t spawn_in_own_group(const std::vector<std::string>& argv, const std::string& log_file,
                         bool truncate, const std::string& cwd = "");

struct CommandResult {
  bool started = false;  ///< the program could be started (false: not found, not executable)
  int exit_code = -1;    ///< its exit status; -1 when it did not start, died of a signal or was ended
  bool stopped = false;  ///< ended because a stop was requested
};

/// Runs `argv` with stdout and stderr appended to `log_file` (none: empty), in `cwd`. With
/// `stoppable`, a stop request (core/common/stop_request.hpp) ends it.
CommandResult run_command(const std::vector<std::string>& argv, const std::string& log_file,
                          bool stoppable, const std::string& cwd = "");

}  // namespace gaitopt
