#pragma once
// Running the gaitopt executable from tests.

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

namespace gaitopt::testing {

struct CliRun {
  int code;
  std::string output;  // stdout and stderr
};

/// Runs a bash script (written to `file`), stdout and stderr captured.
inline CliRun run_shell_script(const std::string& script, const std::string& file) {
  std::FILE* out_file = std::fopen(file.c_str(), "w");
  std::fputs(script.c_str(), out_file);
  std::fputs("\n", out_file);
  std::fclose(out_file);
  FILE* pipe = popen(("bash " + file + " 2>&1").c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), pipe) != nullptr) out += buf.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

/// Runs `binary args` with `env` (assignments before the command), stdout and stderr captured.
inline CliRun run_binary(const std::string& binary, const std::string& args,
                         const std::string& env) {
  const std::string cmd = env + " " + binary + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), pipe) != nullptr) out += buf.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

/// The gaitopt command users run.
inline CliRun gaitopt(const std::string& args, const std::string& env = "") {
  return run_binary(GAITOPT_BINARY, args, env);
}

/// The same command built with test hooks (tests/app/gaitopt_with_test_hooks.cpp), which reads
/// GAITOPT_TEST_* from `env`.
inline CliRun gaitopt_with_test_hooks(const std::string& args, const std::string& env) {
  return run_binary(GAITOPT_HOOKED_BINARY, args, env);
}

/// The metrics.json of the report in `dir` (an empty value when there is none).
inline nlohmann::json metrics(const std::string& dir) {
  std::ifstream in(std::filesystem::path(dir) / "metrics.json");
  return in ? nlohmann::json::parse(in) : nlohmann::json{};
}

/// The whole text of a file ("" when it cannot be read).
inline std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace gaitopt::testing
