#pragma once
// The sections of a spec that belong to its problem (docs/spec.md): `model:`, `ocp:` and
// `initial_guess:`. The keys every spec shares are core/run's (core/run/spec.hpp).

#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "core/common/error.hpp"
#include "core/io/yaml_reader.hpp"
#include "core/ocp/transcription_options.hpp"

namespace gaitopt {

/// One subclass per problem; it reads, defaults, validates and echoes its keys, and sets the
/// defaults of the shared keys that depend on it.
class ProblemSection {
 public:
  virtual ~ProblemSection() = default;

  /// Reads the problem's sections that precede the shared ones (`model:`, `ocp:`). Called
  /// once, right after `problem:`, before the shared keys (whose defaults it may decide).
  virtual void read_problem(MapReader& top) = 0;
  /// Reads `initial_guess:` (after the shared keys; the mesh decides what a guess needs).
  virtual void read_guess(MapReader& top, const TranscriptionOptions& transcription) = 0;

  /// Defaults and lower bound of `transcription.intervals`, `solver.max_iter` (known once
  /// read_problem has run).
  virtual int default_intervals() const { return 50; }
  virtual int min_intervals() const { return 3; }
  virtual int default_max_iter() const { return 10000; }

  /// The problem's sections of the effective spec, every default filled in: those before the
  /// shared keys (model, ocp) and the guess after them.
  virtual void emit_problem(YAML::Emitter& e) const = 0;
  virtual void emit_guess(YAML::Emitter& e) const = 0;

  /// `initial_guess.from`: a report folder (or its solution.csv) whose solution replaces the
  /// problem's guess where their variables match ("" = none; core/run/warm_start.hpp).
  std::string guess_from;

 protected:
  /// Reads and writes `from` of the `initial_guess:` map, for every problem alike.
  void read_guess_from(MapReader& guess) {
    guess_from = guess.path("from", "");
    if (guess_from.empty()) return;
    namespace fs = std::filesystem;
    const fs::path csv = fs::is_directory(guess_from) ? fs::path(guess_from) / "solution.csv" : fs::path(guess_from);
    if (!fs::is_regular_file(csv)) {
      guess.fail("from", fmt::format("'{}' is neither a report folder with a solution.csv nor a "
                                     "solution.csv", guess_from));
    }
    guess.uses_file(csv.string());
    const fs::path metrics = csv.parent_path() / "metrics.json";
    if (fs::is_regular_file(metrics)) guess.uses_file(metrics.string());
  }
  void emit_guess_from(YAML::Emitter& e) const {
    if (!guess_from.empty()) e << YAML::Key << "from" << YAML::Value << guess_from;
  }
};

/// The problem's sections as its own type; InternalError when they are another problem's.
template <class T>
const T& section_as(const ProblemSection& section) {
  const T* s = dynamic_cast<const T*>(&section);
  if (s == nullptr) {
    throw InternalError("internal error: the sections of one problem's spec were read as another's");
  }
  return *s;
}

}  // namespace gaitopt
