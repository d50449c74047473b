#pragma once
// The YAML problem spec (documented in docs/spec.md): the keys every problem shares, --set
// overrides, and the hand-over of the problem's own sections to the problem that owns them.
//
// A spec names its problem (`problem: pendulum`); everything else in it is either shared
// (transcription, derivatives, codegen, solver, output), declared in SharedOptions::visit and
// read here, or the problem's own (model, ocp, initial_guess) and read by the problem's
// ProblemSection (core/problems/registry.hpp lists the problems).

#include <memory>
#include <string>
#include <vector>

#include "core/ad/compiler.hpp"
#include "core/common/error.hpp"
#include "core/ocp/transcription_options.hpp"
#include "core/problems/problem_session.hpp"
#include "core/problems/problem_section.hpp"
#include "core/solve/derivative_backend.hpp"
#include "core/solve/solver_options.hpp"

namespace gaitopt {

/// The spec's `output:` section.
struct OutputOptions {
  std::string dir;  ///< the report folder; the spec sets the default, reports/<spec name>
  void visit(OptionVisitor& v);
};

/// The keys every spec shares, each declared once (core/common/options.hpp).
struct SharedOptions {
  TranscriptionOptions transcription;
  DerivativeMethod derivatives = DerivativeMethod::kCodegen;
  ad::CompilerOptions codegen;
  SolverOptions solver;
  OutputOptions output;

  /// transcription, derivatives, codegen and solver, in the effective spec's order, with the
  /// rules between them.
  void visit(OptionVisitor& v);
  /// `output:`, which the effective spec lists after the problem's initial guess.
  void visit_output(OptionVisitor& v);
  /// Both: every shared key (docs, the run record).
  void visit_all(OptionVisitor& v) {
    visit(v);
    visit_output(v);
  }
};

struct Spec : SharedOptions {
  std::string file;     ///< the spec file as given
  std::string name;     ///< its stem, e.g. "pendulum3"
  std::string problem;  ///< the problem's registered name, e.g. "pendulum"
  /// The data files the spec names (model, surrogates, trial, guesses), each once.
  std::vector<std::string> input_files;
  /// The problem's own sections; its type is the problem's (see `section<T>()`).
  std::shared_ptr<const ProblemSection> problem_section;

  /// The problem's sections as the problem's own type. Throws InternalError when the spec is
  /// of another problem.
  template <class T>
  const T& section() const {
    return section_as<T>(*problem_section);
  }
};

/// Parses `file` after applying `overrides` ("key.path=value", YAML values), validates every
/// key and loads the data files it names; `problem:` is one of core/problems/registry.hpp's.
/// Throws gaitopt::Error with file, line, column, key path, expectation and valid choices.
Spec load_spec(const std::string& file, const std::vector<std::string>& overrides = {});

/// The spec with every default filled in, as YAML (echoed into reports).
std::string effective_spec_yaml(const Spec& spec);

/// What a result depends on, as 16 hex digits: the FNV-1a hash of the effective spec and of
/// each input file's path, size and bytes. Sweeps reuse a run only when it is unchanged
/// (before, a changed data file behind the same path reused the old optimum).
std::string spec_hash(const Spec& spec);

/// The session (model, guess, NLP) of `spec.problem`.
std::unique_ptr<ProblemSession> make_session(const Spec& spec);

}  // namespace gaitopt
