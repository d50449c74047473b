#pragma once
// The pendulum problem's sections of a spec (docs/spec.md): `model:` (links, perturbation),
// `ocp:` (duration, scaling, bounds, scales, weight) and `initial_guess:`.

#include <string>

#include "core/io/data_dirs.hpp"
#include "core/problems/problem_section.hpp"
#include "core/problems/pendulum/pendulum_problem.hpp"

namespace gaitopt {

struct PendulumGuessOptions {
  int number = 1;          ///< 1 = zeros, 2..10 = the paper's frozen random guesses
  std::string file;        ///< the guess table; "" = none found (regenerate)
  bool file_was_default = true;
  unsigned seed = 0;       ///< for regenerated guesses
  double amplitude_deg = 20.0;
};

class PendulumSection : public ProblemSection {
 public:
  PendulumOptions options;  ///< the perturbation filled from perturbation_file
  std::string perturbation_file;
  PendulumGuessOptions guess;

  void read_problem(MapReader& top) override;
  void read_guess(MapReader& top, const TranscriptionOptions& transcription) override;
  /// The paper's mesh per pendulum size (docs/formulation.md §1.3).
  int default_intervals() const override;
  int min_intervals() const override { return 1; }
  /// IPOPT's default, as the paper's pendulum runs (docs/formulation.md §0.2).
  int default_max_iter() const override { return 3000; }
  void emit_problem(YAML::Emitter& e) const override;
  void emit_guess(YAML::Emitter& e) const override;
};

}  // namespace gaitopt
