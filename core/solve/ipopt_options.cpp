#include "core/solve/ipopt_options.hpp"

#include <charconv>

#include <fmt/ranges.h>

#include <IpoptConfig.h>

#include "core/common/closest_names.hpp"
#include "core/common/error.hpp"

namespace gaitopt {
namespace {

// IPOPT's spellings of gaitopt's modes (the spec's names are gaitopt's: they happen to agree
// today, but only this mapping is IPOPT's).
const char* ipopt_value(LinearSolver s) {
  switch (s) {
    case LinearSolver::kMumps: return "mumps";
    case LinearSolver::kMa27: return "ma27";
    case LinearSolver::kMa57: return "ma57";
    case LinearSolver::kMa77: return "ma77";
    case LinearSolver::kMa86: return "ma86";
    case LinearSolver::kMa97: return "ma97";
    case LinearSolver::kPardiso: return "pardiso";
  }
  throw InternalError("internal error: unknown linear solver");
}

const char* ipopt_value(MuStrategy m) {
  return m == MuStrategy::kMonotone ? "monotone" : "adaptive";
}

const char* ipopt_value(LbfgsSystem l) {
  return l == LbfgsSystem::kShermanMorrison ? "sherman-morrison" : "extended";
}

// An option IPOPT does not know: the registered names nearest to it (an option gaitopt sets
// itself named with the key that sets it) and where IPOPT's options are described.
[[noreturn]] void unknown_option(Ipopt::IpoptApplication& app, const IpoptOption& opt) {
  std::vector<std::string> names;
  for (const auto& [name, registered] : app.RegOptions()->RegisteredOptionsList()) names.push_back(name);
  std::vector<std::string> hints;
  for (const std::string& name : closest_matches(opt.name, names, 3)) {
    std::string hint = "'" + name + "'";
    for (const auto& [option, instead] : ipopt_options_with_own_keys()) {
      if (option == name) hint += " (set through " + instead + ")";
    }
    hints.push_back(hint);
  }
  throw Error(fmt::format("{}: '{}' is not an IPOPT {}.{} option{}; IPOPT's options are "
                          "described at https://coin-or.github.io/Ipopt/OPTIONS.html (the newest "
                          "IPOPT's; gaitopt runs {})",
                          opt.location, opt.name, IPOPT_VERSION_MAJOR, IPOPT_VERSION_MINOR,
                          hints.empty() ? "" : fmt::format(" (did you mean {}?)", fmt::join(hints, " or ")),
                          IPOPT_VERSION));
}

// Sets one pass-through option with the type IPOPT registered for it.
void set_extra_option(Ipopt::IpoptApplication& app, const IpoptOption& opt) {
  auto reg = app.RegOptions()->GetOption(opt.name);
  if (!Ipopt::IsValid(reg)) unknown_option(app, opt);
  auto options = app.Options();
  bool ok = false;
  const char* b = opt.text.data();
  const char* e = b + opt.text.size();
  switch (reg->Type()) {
    case Ipopt::OT_Number: {
      double v = 0;
      const auto r = std::from_chars(b, e, v);
      if (r.ec != std::errc() || r.ptr != e) {
        throw Error(fmt::format("{}: IPOPT option '{}' expects a number, got '{}'", opt.location,
                                opt.name, opt.text));
      }
      ok = options->SetNumericValue(opt.name, v) && reg->IsValidNumberSetting(v);
      break;
    }
    case Ipopt::OT_Integer: {
      int v = 0;
      const auto r = std::from_chars(b, e, v);
      if (r.ec != std::errc() || r.ptr != e) {
        throw Error(fmt::format("{}: IPOPT option '{}' expects an integer, got '{}'",
                                opt.location, opt.name, opt.text));
      }
      ok = options->SetIntegerValue(opt.name, v) && reg->IsValidIntegerSetting(v);
      break;
    }
    case Ipopt::OT_String: {
      if (!reg->IsValidStringSetting(opt.text)) {
        std::vector<std::string> valid;
        for (const auto& s : reg->GetValidStrings()) valid.push_back(s.value_);
        throw Error(fmt::format("{}: IPOPT option '{}' got '{}'; valid: {}", opt.location,
                                opt.name, opt.text, fmt::join(valid, ", ")));
      }
      ok = options->SetStringValue(opt.name, opt.text);
      break;
    }
    default:
      break;
  }
  if (!ok) {
    throw Error(fmt::format("{}: IPOPT rejected '{}' = '{}' (out of its range?)", opt.location,
                            opt.name, opt.text));
  }
}

}  // namespace

Ipopt::SmartPtr<Ipopt::IpoptApplication> configured_application(const SolverOptions& o) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
  auto opts = app->Options();
  opts->SetNumericValue("tol", o.tol);
  opts->SetIntegerValue("max_iter", o.max_iter);
  opts->SetStringValue("mu_strategy", ipopt_value(o.mu_strategy));
  opts->SetStringValue("linear_solver", ipopt_value(o.linear_solver));
  opts->SetStringValue("hessian_approximation",
                       o.hessian == HessianMode::kLimitedMemory ? "limited-memory" : "exact");
  if (o.hessian == HessianMode::kLimitedMemory) {
    opts->SetStringValue("limited_memory_aug_solver", ipopt_value(o.lbfgs_system));
  }
  opts->SetIntegerValue("file_print_level", o.print_level);
  opts->SetIntegerValue("print_level", 0);  // the console shows gaitopt's progress instead
  opts->SetStringValue("sb", "yes");
  for (const auto& extra : o.extra) set_extra_option(*app, extra);
  return app;
}

void check_ipopt_options(const SolverOptions& options) { configured_application(options); }

// Pushing the restart off its bounds by 1e-6 cost the walk's guess 1 32 finish iterations
// instead of 21: the restart then wanders first.
void set_warm_start(Ipopt::IpoptApplication& app, double mu) {
  auto o = app.Options();
  o->SetStringValue("warm_start_init_point", "yes");
  o->SetNumericValue("mu_init", mu);
  for (const char* push : {"warm_start_bound_push", "warm_start_bound_frac",
                           "warm_start_slack_bound_push", "warm_start_slack_bound_frac",
                           "warm_start_mult_bound_push"}) {
    o->SetNumericValue(push, 1e-9);
  }
}

}  // namespace gaitopt
