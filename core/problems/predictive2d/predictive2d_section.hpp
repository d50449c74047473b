#pragma once
// The 2D predictive walking problem's sections of a spec (docs/spec.md, docs/formulation.md §2):
// `model:` (model, surrogates, contact friction), `ocp:` (speed, duration, weights,
// metabolics) and `initial_guess:`.

#include <string>

#include "core/io/data_dirs.hpp"
#include "core/problems/musculoskeletal/coordinate_locks.hpp"
#include "core/problems/musculoskeletal/foot_contact_keys.hpp"
#include "core/problems/problem_section.hpp"
#include "core/problems/predictive2d/predictive2d_guess.hpp"
#include "core/problems/predictive2d/predictive2d_problem.hpp"

namespace gaitopt {

struct Predictive2dGuessSpec {
  int number = 2;    ///< 1 = quasi-random, 2 = walking data, 3 = running data
  std::string file;  ///< the motion of guesses 2 and 3
  bool file_was_default = true;
  MotionGuessOptions motion;
};

class Predictive2dSection : public ProblemSection {
 public:
  std::string model_file, surrogate_file;
  std::string metabolics_file;  ///< specific tensions and slow-twitch fractions per muscle type
  Predictive2dOptions options;  ///< metabolics filled from metabolics_file
  double metabolic_weight = 1e-4;  ///< ocp.metabolics.weight (options.weights.metabolic is 0 when off)
  Predictive2dGuessSpec guess;
  std::vector<CoordinateLock> locks;  ///< model.lock: coordinates the spec holds fixed
  /// model.contact.spheres: the right foot's spheres the spec gives (empty: the model's own),
  /// with the force law of every sphere.
  std::vector<FootSphere> spheres;
  SmoothContactParameters contact_law;
  int model_spheres = 0;  ///< the model file's own contact spheres (for the report's note)
  /// model.actuators: torque actuators the spec adds to the model (e.g. the lumbar joint's),
  /// each with the name of the coordinate it drives.
  struct SpecActuator {
    std::string coordinate;
    CoordinateActuatorSpec actuator;
  };
  std::vector<SpecActuator> actuators;

  /// The model as the spec makes it: the file, its locks, spheres and actuators applied.
  ModelFile model() const;
  /// `file` (the model file as loaded) with them applied.
  ModelFile model_from(ModelFile file) const;

  void read_problem(MapReader& top) override;
  void read_guess(MapReader& top, const TranscriptionOptions& transcription) override;
  void emit_problem(YAML::Emitter& e) const override;
  void emit_guess(YAML::Emitter& e) const override;
};

}  // namespace gaitopt
