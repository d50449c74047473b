// The gaitopt command with test hooks, for the tests that must reach a moment of a solve they
// could not reach from outside without racing it. Only the tests build this program; the
// gaitopt users run takes no hooks and reads none of these variables.
//
//   GAITOPT_TEST_HOLD_AT_ITERATION=K  the solve waits at iteration K until a stop is requested
//                                     (a signal), saying so on stderr
//   GAITOPT_TEST_FAIL_FINISH=1        every Hessian evaluation of an exact-Hessian finish fails

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "app/cli.hpp"
#include "core/common/stop_request.hpp"

namespace {

gaitopt::SolveHooks hooks_from_environment() {
  gaitopt::SolveHooks hooks;
  if (const char* k = std::getenv("GAITOPT_TEST_HOLD_AT_ITERATION"); k != nullptr && *k) {
    const int hold = std::atoi(k);
    hooks.after_iteration = [hold](int iteration) {
      if (iteration != hold) return;
      std::fprintf(stderr, "gaitopt: holding at iteration %d (GAITOPT_TEST_HOLD_AT_ITERATION) "
                           "until interrupted\n", iteration);
      while (!gaitopt::stop_requested()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    };
  }
  const char* fail = std::getenv("GAITOPT_TEST_FAIL_FINISH");
  hooks.fail_finish_hessian = fail != nullptr && std::string(fail) == "1";
  return hooks;
}

}  // namespace

int main(int argc, char** argv) { return gaitopt_app::run_cli(argc, argv, hooks_from_environment()); }
