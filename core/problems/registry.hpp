#pragma once
// The problems gaitopt solves, by the name a spec gives in `problem:`. Each problem lives in
// its own folder, core/problems/<name>/, and contributes one `ProblemType`: its spec section
// reader and its session (OCP, guesses, result files). Adding a problem adds one entry to
// `problem_types()` and nothing else outside its folder (docs/design.md, "adding a problem").

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/io/spec.hpp"
#include "core/problems/problem_session.hpp"

namespace gaitopt {

struct ProblemType {
  std::string name;     ///< the spec's `problem:` value
  std::string summary;  ///< one line for --help and docs
  std::function<std::unique_ptr<ProblemSpec>()> make_spec;
  /// Builds the model, the guess and the NLP of a spec whose problem is this one.
  std::function<std::unique_ptr<ProblemSession>(const Spec&)> make_session;
};

/// Every registered problem, in the order shown to users.
const std::vector<ProblemType>& problem_types();

/// load_spec with every registered problem.
Spec load_spec(const std::string& file, const std::vector<std::string>& overrides = {});

/// The session of `spec.problem`.
std::unique_ptr<ProblemSession> make_session(const Spec& spec);

}  // namespace gaitopt
