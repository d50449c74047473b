#include "core/sweep/sweep_runner.hpp"

#include <array>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/common/atomic_file.hpp"
#include "core/common/error.hpp"
#include "core/common/stop_request.hpp"
#include "core/common/subprocess.hpp"
#include "core/run/spec.hpp"

namespace gaitopt {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

// The running children's process groups, for the second-signal handler (async-signal-safe:
// lock-free atomics and kill()).
constexpr std::size_t kMaxChildren = 256;
std::array<std::atomic<pid_t>, kMaxChildren> g_children{};

extern "C" void on_second_signal(int) {
  for (auto& c : g_children) {
    const pid_t pid = c.load();
    if (pid > 0) kill(-pid, SIGKILL);
  }
  _exit(130);
}

extern "C" void on_first_signal(int) {
  request_stop();
  std::signal(SIGINT, on_second_signal);
  std::signal(SIGTERM, on_second_signal);
}

void remember_child(pid_t pid) {
  for (auto& c : g_children) {
    pid_t empty = 0;
    if (c.compare_exchange_strong(empty, pid)) return;
  }
}
void forget_child(pid_t pid) {
  for (auto& c : g_children) {
    pid_t p = pid;
    if (c.compare_exchange_strong(p, 0)) return;
  }
}

std::string state_file(const std::string& out_dir, const SweepRun& run) {
  return (fs::path(out_dir) / "state" / (run.id + ".json")).string();
}

void write_state(const std::string& out_dir, const SweepRun& run, const RunState& s) {
  nlohmann::ordered_json j{{"id", s.id},
                           {"state", s.state},
                           {"exit_code", s.exit_code},
                           {"wall_s", s.wall_s},
                           {"concurrent_runs", s.concurrent_runs},
                           {"note", s.note}};
  fs::create_directories(fs::path(state_file(out_dir, run)).parent_path());
  write_file_atomically(state_file(out_dir, run), j.dump(2) + "\n");
}

std::string effective_spec_hash(const SweepRun& run) {
  return spec_hash(load_spec(run.spec, run.overrides));
}

// Starts `gaitopt solve` for one run in a process group of its own (a Ctrl-C at the terminal
// reaches the sweep only, which passes one SIGTERM on), output to DIR/logs/<id>.log.
pid_t spawn_run(const SweepRun& run, const SweepOptions& o) {
  const std::string dir = run_dir(o.out_dir, run);
  const std::string log = (fs::path(o.out_dir) / "logs" / (run.id + ".log")).string();
  fs::create_directories(fs::path(log).parent_path());
  std::vector<std::string> args{o.gaitopt_binary, "solve", run.spec, "-o", dir, "-q", "--overwrite"};
  for (const std::string& s : run.overrides) {
    args.push_back("--set");
    args.push_back(s);
  }
  const pid_t pid = spawn_in_own_group(args, log, true);
  if (pid < 0) throw Error(fmt::format("cannot start {}: {}", o.gaitopt_binary, std::strerror(errno)));
  return pid;
}

std::string metrics_status(const std::string& dir) {
  std::ifstream in(fs::path(dir) / "metrics.json");
  if (!in) return "";
  try {
    return nlohmann::json::parse(in).at("solver").at("status").get<std::string>();
  } catch (const std::exception&) {
    return "";
  }
}

bool is_interruption(const std::string& status) {
  return status == "User_Requested_Stop" || status == "Interrupted_During_Setup";
}

struct Active {
  std::size_t index;
  pid_t pid;
  Clock::time_point start;
  std::optional<Clock::time_point> term_sent;
  bool timed_out = false;
  int concurrent = 1;
};

std::string duration_text(double s) {
  const int t = static_cast<int>(s + 0.5);
  return t >= 3600 ? fmt::format("{}:{:02}:{:02}", t / 3600, t / 60 % 60, t % 60)
                   : fmt::format("{}:{:02}", t / 60, t % 60);
}

}  // namespace

std::string run_dir(const std::string& out_dir, const SweepRun& run) {
  return (fs::path(out_dir) / "runs" / run.id).string();
}

bool run_is_complete(const SweepRun& run, const std::string& out_dir, std::string* why) {
  auto no = [&](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  std::ifstream in(fs::path(run_dir(out_dir, run)) / "metrics.json");
  if (!in) return no("no metrics.json");
  nlohmann::json m;
  try {
    m = nlohmann::json::parse(in);
  } catch (const std::exception&) {
    return no("metrics.json unreadable");
  }
  if (is_interruption(m["solver"].value("status", ""))) return no("interrupted");
  if (m.value("spec_hash", "") != effective_spec_hash(run)) return no("its spec or a data file it names changed");
  return true;
}

std::vector<RunState> read_run_states(const std::vector<SweepRun>& runs, const std::string& out_dir) {
  std::vector<RunState> states;
  for (const SweepRun& run : runs) {
    RunState s;
    s.id = run.id;
    s.state = "not_run";
    std::ifstream in(state_file(out_dir, run));
    if (in) {
      try {
        const nlohmann::json j = nlohmann::json::parse(in);
        s.state = j.value("state", "not_run");
        s.exit_code = j.value("exit_code", -1);
        s.wall_s = j.value("wall_s", 0.0);
        s.concurrent_runs = j.value("concurrent_runs", 1);
        s.note = j.value("note", "");
      } catch (const std::exception&) {
      }
    }
    states.push_back(s);
  }
  return states;
}

std::vector<RunState> run_sweep(const std::vector<SweepRun>& runs, const SweepOptions& o) {
  std::vector<RunState> states = read_run_states(runs, o.out_dir);
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (o.only && static_cast<int>(i) != *o.only) continue;
    if (!o.force && run_is_complete(runs[i], o.out_dir)) {
      states[i].state = "reused";  // its state file tells how it was solved then
      continue;
    }
    pending.push_back(i);
  }
  const std::size_t total = pending.size();
  if (o.message) {
    o.message(fmt::format("sweep: {} runs, {} to solve ({} complete), {} at a time", runs.size(),
                          total, runs.size() - total, o.jobs));
  }
  std::vector<Active> running;
  std::size_t next = 0, done = 0, failed = 0;
  double solved_wall = 0;
  bool stop_forwarded = false;
  // After a stop request no run starts; the loop ends when the running ones have.
  while ((next < pending.size() && !stop_requested()) || !running.empty()) {
    while (!stop_requested() && next < pending.size() && static_cast<int>(running.size()) < o.jobs) {
      const std::size_t i = pending[next++];
      const pid_t pid = spawn_run(runs[i], o);
      remember_child(pid);
      running.push_back({i, pid, Clock::now(), std::nullopt});
    }
    if (stop_requested() && !stop_forwarded) {
      for (Active& a : running) {
        kill(-a.pid, SIGTERM);
        a.term_sent = Clock::now();
      }
      stop_forwarded = true;
    }
    for (Active& a : running) a.concurrent = std::max(a.concurrent, static_cast<int>(running.size()));
    for (auto it = running.begin(); it != running.end();) {
      Active& a = *it;
      const double elapsed = std::chrono::duration<double>(Clock::now() - a.start).count();
      if (o.run_timeout_s > 0 && elapsed > o.run_timeout_s && !a.term_sent) {
        kill(-a.pid, SIGTERM);  // stops after its iteration and writes its report
        a.term_sent = Clock::now();
        a.timed_out = true;
      }
      if (a.term_sent && std::chrono::duration<double>(Clock::now() - *a.term_sent).count() > 30) {
        kill(-a.pid, SIGKILL);
      }
      int status = 0;
      const pid_t r = waitpid(a.pid, &status, WNOHANG);
      if (r == 0 || (r < 0 && errno == EINTR)) {
        ++it;
        continue;
      }
      forget_child(a.pid);
      const SweepRun& run = runs[a.index];
      RunState& s = states[a.index];
      s.wall_s = elapsed;
      s.concurrent_runs = a.concurrent;
      s.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      const std::string st = metrics_status(run_dir(o.out_dir, run));
      if (a.timed_out) {
        s.state = "timed_out";
      } else if (WIFSIGNALED(status)) {
        s.state = fmt::format("crashed (signal {})", WTERMSIG(status));
      } else if (s.exit_code >= 2) {
        s.state = fmt::format("failed (exit {})", s.exit_code);
        std::ifstream log(fs::path(o.out_dir) / "logs" / (run.id + ".log"));
        for (std::string line; std::getline(log, line);) {
          if (line.rfind("gaitopt: ", 0) == 0 && line.find("error") != std::string::npos) s.note = line.substr(9);
        }
      } else if (is_interruption(st)) {
        s.state = "interrupted";
      } else {
        s.state = "solved";
        solved_wall += elapsed;
      }
      write_state(o.out_dir, run, s);
      ++done;
      if (s.state != "solved") ++failed;
      if (o.message) {
        const std::size_t left = total - done;
        const double per_run = done > failed ? solved_wall / static_cast<double>(done - failed) : 0;
        const std::string eta =
            per_run > 0 && left > 0
                ? ", ETA " + duration_text(per_run * static_cast<double>(left) / o.jobs)
                : "";
        o.message(fmt::format("sweep: {}/{} done ({} not solved), {} running{}  [{}: {}{}, {:.1f} s]",
                              done, total, failed, running.size() - 1, eta, run.id, s.state,
                              st.empty() ? "" : " " + st, elapsed));
      }
      it = running.erase(it);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  for (std::size_t k = next; k < pending.size(); ++k) states[pending[k]].state = "not_run";
  return states;
}

void install_sweep_signal_handlers() {
  std::signal(SIGINT, on_first_signal);
  std::signal(SIGTERM, on_first_signal);
}

}  // namespace gaitopt
