#include "core/sweep/slurm.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>
#include <cctype>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/common/atomic_file.hpp"
#include "core/common/error.hpp"
#include "core/common/subprocess.hpp"

namespace gaitopt {
namespace fs = std::filesystem;
namespace {

// Runs `argv` (no shell) and returns its output's first line; throws with the output on failure.
std::string first_output_line(const std::vector<std::string>& argv, const std::string& log) {
  const CommandResult r = run_command(argv, log, true);
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  std::string command;
  for (const std::string& a : argv) command += (command.empty() ? "" : " ") + a;
  if (!r.started) throw Error(fmt::format("`{}` could not be started: is Slurm installed?", command));
  if (r.exit_code != 0) throw Error(fmt::format("`{}` failed: {}", command, text.str()));
  std::string line;
  std::getline(text, line);
  return line;
}

// Throws when an option would not be one word of an #SBATCH line.
void require_slurm_word(const std::string& value, const char* option) {
  for (char c : value) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && std::string_view("._:+-=,%").find(c) == std::string_view::npos) {
      throw Error(fmt::format("{} '{}': expected letters, digits and . _ : + - = , % (a Slurm "
                              "value); got a '{}'",
                              option, value, c == '\n' ? std::string("newline") : std::string(1, c)));
    }
  }
}

// Throws for a path an #SBATCH line cannot hold (a control character would end the line, a blank
// the value).
void require_directive_path(const std::string& path, const char* what) {
  for (char c : path) {
    if (std::iscntrl(static_cast<unsigned char>(c)) || c == ' ' || c == '\t') {
      throw Error(fmt::format("{} '{}': a Slurm batch script cannot name a folder with blanks or "
                              "control characters in an #SBATCH line; choose another folder",
                              what, path));
    }
  }
}

void require_slurm_words(const SlurmOptions& o) {
  require_slurm_word(o.partition, "--partition");
  require_slurm_word(o.time, "--time");
  require_slurm_word(o.memory, "--mem");
}

// The #SBATCH lines both jobs share.
std::string common_directives(const SlurmOptions& o) {
  std::string s;
  if (!o.partition.empty()) s += fmt::format("#SBATCH --partition={}\n", o.partition);
  return s;
}

}  // namespace

std::string slurm_array_script(const SweepSpec& sweep, const std::vector<int>& run_indices,
                               const std::string& out_dir, const std::string& gaitopt_binary,
                               const SlurmOptions& o) {
  require_slurm_words(o);
  const std::string logs = (fs::absolute(out_dir) / "logs").string();
  std::string s = "#!/bin/bash\n";
  s += fmt::format("# gaitopt sweep {}: one task per pending run, written by gaitopt sweep --slurm\n", sweep.name);
  // The sweep's name is a word of letters, digits, . _ - (sweep_definition.cpp).
  s += fmt::format("#SBATCH --job-name=gaitopt-{}\n", sweep.name);
  s += fmt::format("#SBATCH --array={}{}\n", fmt::join(run_indices, ","),
                   o.throttle > 0 ? fmt::format("%{}", o.throttle) : "");
  s += common_directives(o);
  s += fmt::format("#SBATCH --time={}\n#SBATCH --cpus-per-task={}\n#SBATCH --mem={}\n", o.time,
                   o.cpus_per_task, o.memory);
  require_directive_path(logs, "the sweep folder");
  s += fmt::format("#SBATCH --output={}/slurm-%A_%a.out\n", logs);
  // Slurm's SIGTERM at the time limit reaches gaitopt, which writes its report before the
  // SIGKILL that follows after KillWait.
  s += fmt::format("exec {} sweep {} -o {} --only \"$SLURM_ARRAY_TASK_ID\"\n", shell_quoted(gaitopt_binary),
                   shell_quoted(fs::absolute(sweep.file).string()), shell_quoted(fs::absolute(out_dir).string()));
  return s;
}

std::string slurm_collect_script(const SweepSpec& sweep, const std::string& out_dir,
                                 const std::string& gaitopt_binary, const SlurmOptions& o) {
  require_slurm_words(o);
  std::string s = "#!/bin/bash\n";
  s += fmt::format("# gaitopt sweep {}: collects the runs' reports, written by gaitopt sweep --slurm\n", sweep.name);
  s += fmt::format("#SBATCH --job-name=gaitopt-{}-collect\n", sweep.name);
  s += common_directives(o);
  s += "#SBATCH --time=00:30:00\n#SBATCH --mem=1G\n";
  const std::string logs = (fs::absolute(out_dir) / "logs").string();
  require_directive_path(logs, "the sweep folder");
  s += fmt::format("#SBATCH --output={}/slurm-collect-%j.out\n", logs);
  s += fmt::format("exec {} sweep {} -o {} --collect\n", shell_quoted(gaitopt_binary),
                   shell_quoted(fs::absolute(sweep.file).string()), shell_quoted(fs::absolute(out_dir).string()));
  return s;
}

std::pair<std::string, std::string> submit_to_slurm(const SweepSpec& sweep, const std::string& out_dir,
                                                    const std::string& gaitopt_binary, const SlurmOptions& o) {
  const std::string script = (fs::path(out_dir) / "sweep.sbatch").string();
  const std::string collect_script = (fs::path(out_dir) / "sweep_collect.sbatch").string();
  const std::string log = (fs::path(out_dir) / "logs" / "sbatch.log").string();
  fs::create_directories(fs::path(log).parent_path());
  write_file_atomically(collect_script, slurm_collect_script(sweep, out_dir, gaitopt_binary, o));
  fs::remove(log);
  const std::string array = first_output_line({"sbatch", "--parsable", script}, log);
  const std::string array_id = array.substr(0, array.find(';'));
  fs::remove(log);
  const std::string collect_line = first_output_line(
      {"sbatch", "--parsable", "--dependency=afterany:" + array_id, collect_script}, log);
  return {array_id, collect_line.substr(0, collect_line.find(';'))};
}

}  // namespace gaitopt
