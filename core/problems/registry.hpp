#pragma once
// The problems gaitopt solves, by the name a spec gives in `problem:`. Each problem lives in
// its own folder, core/problems/<name>/, and contributes one `ProblemType`: its spec section
// reader and its session (OCP, guesses, result files). Adding a problem adds one entry to
// `problem_types()` and nothing else outside its folder (docs/design.md, "adding a problem").

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/ocp/transcription_options.hpp"
#include "core/problems/problem_session.hpp"
#include "core/problems/problem_section.hpp"

namespace gaitopt {

struct ProblemType {
  std::string name;     ///< the spec's `problem:` value
  std::string summary;  ///< one line for --help and docs
  std::function<std::unique_ptr<ProblemSection>()> make_spec;
  /// Builds the model, the guess and the NLP of a spec whose problem sections are `section`
  /// (made by make_spec) on the mesh `transcription`.
  std::function<std::unique_ptr<ProblemSession>(const ProblemSection& section,
                                                const TranscriptionOptions& transcription)>
      make_session;
};

/// Every registered problem, in the order shown to users.
const std::vector<ProblemType>& problem_types();

}  // namespace gaitopt
