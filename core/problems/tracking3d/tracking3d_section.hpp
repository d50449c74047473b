#pragma once
// The 3D tracking problem's sections of a spec (docs/spec.md, docs/formulation.md §3): `model:` (model,
// surrogates, gravity, contact spheres and force law, passive torques, arm actuators),
// `tracking:` (the trial's files and how they are processed), `ocp:` (weights, calibration) and
// `initial_guess:`.

#include <string>

#include "core/io/data_dirs.hpp"
#include "core/problems/musculoskeletal/coordinate_locks.hpp"
#include "core/problems/problem_section.hpp"
#include "core/problems/tracking3d/tracked_trial.hpp"
#include "core/problems/tracking3d/tracking3d_guess.hpp"
#include "core/problems/tracking3d/tracking3d_problem.hpp"

namespace gaitopt {

struct Tracking3dFiles {
  std::string model, surrogates;
  std::string ik, id, grf;
  std::string emg;  ///< mean EMG over the gait cycle, for the report ("" = none)
  /// Guess 3's muscle-redundancy solution, one table per quantity.
  std::string activation, tendon_force, activation_rate, tendon_force_rate;
};

class Tracking3dSection : public ProblemSection {
 public:
  Tracking3dFiles files;
  Tracking3dOptions options;  ///< spheres, contact, passive torques, weights, calibration
  TrialProcessing processing;
  Tracking3dGuessOptions guess;
  std::vector<CoordinateLock> locks;  ///< model.lock: coordinates the spec holds fixed
  bool paper_subject = false;  ///< the model is the seed paper's subject1 (its figures compare)

  void read_problem(MapReader& top) override;
  void read_guess(MapReader& top, const TranscriptionOptions& transcription) override;
  void emit_problem(YAML::Emitter& e) const override;
  void emit_guess(YAML::Emitter& e) const override;
};

}  // namespace gaitopt
