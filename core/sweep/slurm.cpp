#include "core/sweep/slurm.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/common/error.hpp"
#include "core/common/subprocess.hpp"

namespace gaitopt {
namespace fs = std::filesystem;
namespace {

// Runs a command and returns its output's first line; throws with the output on failure.
std::string first_output_line(const std::string& command, const std::string& log) {
  const CommandResult r = run_command(command, log, true);
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  if (r.exit_code != 0) throw Error(fmt::format("`{}` failed: {}", command, text.str()));
  std::string line;
  std::getline(text, line);
  return line;
}

}  // namespace

std::string slurm_array_script(const SweepSpec& sweep, const std::vector<int>& run_indices,
                               const std::string& out_dir, const std::string& gaitopt_binary,
                               const SlurmOptions& o) {
  const std::string logs = (fs::absolute(out_dir) / "logs").string();
  std::string s = "#!/bin/bash\n";
  s += fmt::format("# gaitopt sweep {}: one task per pending run, written by gaitopt sweep --slurm\n", sweep.name);
  s += fmt::format("#SBATCH --job-name=gaitopt-{}\n", sweep.name);
  s += fmt::format("#SBATCH --array={}{}\n", fmt::join(run_indices, ","),
                   o.throttle > 0 ? fmt::format("%{}", o.throttle) : "");
  if (!o.partition.empty()) s += fmt::format("#SBATCH --partition={}\n", o.partition);
  s += fmt::format("#SBATCH --time={}\n#SBATCH --cpus-per-task={}\n#SBATCH --mem={}\n", o.time,
                   o.cpus_per_task, o.memory);
  s += fmt::format("#SBATCH --output={}/slurm-%A_%a.out\n", logs);
  // Slurm's SIGTERM at the time limit reaches gaitopt, which writes its report before the
  // SIGKILL that follows after KillWait.
  s += fmt::format("exec {} sweep {} -o {} --only \"$SLURM_ARRAY_TASK_ID\"\n", shell_quoted(gaitopt_binary),
                   shell_quoted(fs::absolute(sweep.file).string()), shell_quoted(fs::absolute(out_dir).string()));
  return s;
}

std::pair<std::string, std::string> submit_to_slurm(const SweepSpec& sweep, const std::string& out_dir,
                                                    const std::string& gaitopt_binary, const SlurmOptions& o) {
  const std::string script = (fs::path(out_dir) / "sweep.sbatch").string();
  const std::string log = (fs::path(out_dir) / "logs" / "sbatch.log").string();
  fs::create_directories(fs::path(log).parent_path());
  fs::remove(log);
  const std::string array = first_output_line("sbatch --parsable " + shell_quoted(script), log);
  const std::string array_id = array.substr(0, array.find(';'));
  fs::remove(log);
  std::string collect = fmt::format("sbatch --parsable --job-name=gaitopt-{}-collect --dependency=afterany:{} "
                                    "--output={} --time=00:30:00 --mem=1G",
                                    sweep.name, array_id,
                                    shell_quoted((fs::absolute(out_dir) / "logs" / "slurm-collect-%j.out").string()));
  if (!o.partition.empty()) collect += " --partition=" + shell_quoted(o.partition);
  collect += " --wrap " + shell_quoted(fmt::format("{} sweep {} -o {} --collect", shell_quoted(gaitopt_binary),
                                                   shell_quoted(fs::absolute(sweep.file).string()),
                                                   shell_quoted(fs::absolute(out_dir).string())));
  const std::string collect_line = first_output_line(collect, log);
  return {array_id, collect_line.substr(0, collect_line.find(';'))};
}

}  // namespace gaitopt
