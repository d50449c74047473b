// `gaitopt sweep --slurm` on a real Slurm cluster: Debian's slurm-wlm, a controller and one
// node on 127.0.0.1 that the test configures in a folder of its own, starts and shuts down.
// Skipped, saying why, where that is impossible (no Slurm installed, not root).

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/app/cli_support.hpp"
#include "tests/test_support.hpp"

namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using gaitopt::testing::CliRun;
using gaitopt::testing::read_text;

class LocalSlurm : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* tool : {"/usr/sbin/slurmctld", "/usr/sbin/slurmd", "/usr/bin/sbatch"}) {
      if (!fs::exists(tool)) GTEST_SKIP() << tool << " is missing (Debian: apt-get install slurm-wlm)";
    }
    if (geteuid() != 0) GTEST_SKIP() << "a private Slurm controller and node need root";
    dir_ = fs::temp_directory_path() / "slurm";
    fs::create_directories(dir_ / "state");
    fs::create_directories(dir_ / "spool");
    // Ports of this process's own, so that two test runs on one machine do not meet.
    const int port = 20000 + static_cast<int>(getpid() % 10000) * 2;
    const unsigned cpus = std::max(1u, std::thread::hardware_concurrency());
    const std::string d = dir_.string();
    std::ofstream(dir_ / "slurm.conf")
        << "ClusterName=gaitopttest\nSlurmctldHost=localhost(127.0.0.1)\n"
        << "SlurmctldPort=" << port << "\nSlurmdPort=" << port + 1 << "\n"
        << "AuthType=auth/none\nCredType=cred/none\nSlurmUser=root\nSlurmdUser=root\n"
        << "StateSaveLocation=" << d << "/state\nSlurmdSpoolDir=" << d << "/spool\n"
        << "SlurmctldPidFile=" << d << "/slurmctld.pid\nSlurmdPidFile=" << d << "/slurmd.pid\n"
        << "SlurmctldLogFile=" << d << "/slurmctld.log\nSlurmdLogFile=" << d << "/slurmd.log\n"
        << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\nSelectType=select/cons_tres\n"
        << "SelectTypeParameters=CR_Core\nSchedulerType=sched/builtin\nReturnToService=2\n"
        << "MpiDefault=none\nJobAcctGatherType=jobacct_gather/none\n"
        << "AccountingStorageType=accounting_storage/none\n"
        << "NodeName=localhost NodeAddr=127.0.0.1 CPUs=" << cpus << " RealMemory=2000 State=UNKNOWN\n"
        << "PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP\n";
    env_ = "SLURM_CONF=" + (dir_ / "slurm.conf").string();
    const CliRun up = shell(env_ + " /usr/sbin/slurmctld && " + env_ + " /usr/sbin/slurmd -N localhost && "
                            "for i in $(seq 100); do " + env_ + " sinfo -h -o %T 2>/dev/null | grep -q idle && exit 0; "
                            "sleep 0.2; done; exit 1");
    if (up.code != 0) {
      const std::string log = read_text(dir_ / "slurmctld.log") + read_text(dir_ / "slurmd.log");
      shutdown();
      GTEST_SKIP() << "a local Slurm did not come up here: " << up.output << log.substr(0, 2000);
    }
    started_ = true;
  }
  void TearDown() override {
    if (started_) shutdown();
  }
  // scontrol shutdown, then up to 10 s for the daemons to go, then SIGKILL: no daemon of a
  // test outlives it.
  void shutdown() {
    const std::string d = dir_.string();
    shell(env_ + " scontrol shutdown >/dev/null 2>&1; pids=$(cat " + d + "/slurmctld.pid " + d +
          "/slurmd.pid 2>/dev/null); for i in $(seq 50); do alive=0; for p in $pids; do "
          "kill -0 $p 2>/dev/null && alive=1; done; [ $alive = 0 ] && exit 0; sleep 0.2; done; "
          "for p in $pids; do kill -9 $p 2>/dev/null; done; true");
  }
  CliRun shell(const std::string& script) {
    return gaitopt::testing::run_shell_script(script, (dir_ / "script.sh").string());
  }

  fs::path dir_;
  std::string env_;
  bool started_ = false;
};

TEST_F(LocalSlurm, SweepRunsAsAnArrayJobAndTheCollectingJobWritesTheTables) {
  const std::string src = gaitopt::testing::source_dir();
  const std::string sweep = (dir_ / "pendulums.yaml").string();
  std::ofstream(sweep) << "name: on_slurm\nspecs: [" << src << "/specs/pendulum/pendulum2.yaml]\n"
                       << "grid:\n  derivatives: [fd, codegen]\n  initial_guess.number: [1, 2]\n"
                       << "compare: {axis: derivatives, reference: codegen, per: initial_guess.number}\n";
  const std::string out = (dir_ / "out").string();
  const CliRun submitted = gaitopt::testing::gaitopt(
      "sweep " + sweep + " -o " + out + " --slurm --mem 500M --time 00:10:00 --throttle 2", env_);
  ASSERT_EQ(submitted.code, 0) << submitted.output;
  EXPECT_THAT(submitted.output, HasSubstr("submitted array job"));
  EXPECT_THAT(read_text(out + "/sweep.sbatch"), HasSubstr("#SBATCH --array=0,1,2,3%2"));
  // The collecting job runs after the array, however its tasks ended; summary.md is its last file.
  const CliRun waited = shell("for i in $(seq 600); do [ -f " + out + "/summary.md ] && exit 0; sleep 0.2; done; exit 1");
  ASSERT_EQ(waited.code, 0) << read_text(dir_ / "slurmctld.log").substr(0, 3000);
  const std::string summary = read_text(out + "/summary.md");
  EXPECT_THAT(summary, HasSubstr("4 runs from"));
  EXPECT_THAT(summary, HasSubstr("4 converged"));
  EXPECT_THAT(summary, HasSubstr("fd / codegen"));
  for (const char* id : {"pendulum2__derivatives=fd__initial_guess.number=1__r1",
                         "pendulum2__derivatives=codegen__initial_guess.number=2__r1"}) {
    std::ifstream in(out + "/runs/" + id + "/metrics.json");
    ASSERT_TRUE(in) << id;
    EXPECT_EQ(nlohmann::json::parse(in)["solver"]["status"], "Solve_Succeeded") << id;
    EXPECT_TRUE(fs::exists(out + "/logs/" + id + ".log")) << id;
  }
  // Every run is complete: nothing is submitted again.
  const CliRun again = gaitopt::testing::gaitopt("sweep " + sweep + " -o " + out + " --slurm", env_);
  EXPECT_EQ(again.code, 0) << again.output;
  EXPECT_THAT(again.output, HasSubstr("every run is complete; nothing to submit"));
}

}  // namespace
