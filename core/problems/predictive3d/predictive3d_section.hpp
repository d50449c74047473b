#pragma once
// The 3D predictive walking problem's sections of a spec (docs/spec.md, docs/formulation.md §6):
// `model:` (model, surrogates, forward coordinate), `ocp:` (speed, duration, coordinate bounds,
// passive torques, distances, muscle bounds, metabolics, weights), `reference:` (a gait cycle
// to compare with) and `initial_guess:`.

#include <string>

#include "core/problems/musculoskeletal/motion_guess.hpp"
#include "core/problems/predictive3d/predictive3d_problem.hpp"
#include "core/problems/problem_section.hpp"

namespace gaitopt {

class Predictive3dSection : public ProblemSection {
 public:
  std::string model_file, surrogate_file;
  std::string bounds_file, limit_torques_file, metabolics_file;
  /// ocp.pelvis_height: the vertical coordinate whose bounds are `relative` × the model's
  /// reference pelvis height (empty coordinate: the bounds file's).
  std::string height_coordinate;
  std::vector<double> height_relative;
  Predictive3dOptions options;  ///< limits, limit torques and metabolics filled from the files
  std::string guess_file;
  MotionGuessOptions guess_motion;
  /// `reference:` a gait cycle to compare the solution with (empty: none), and what it is.
  std::string reference_file, reference_label;

  /// The model as the spec names it.
  ModelFile model() const;

  void read_problem(MapReader& top) override;
  void read_guess(MapReader& top, const TranscriptionOptions& transcription) override;
  void emit_problem(YAML::Emitter& e) const override;
  void emit_guess(YAML::Emitter& e) const override;
};

}  // namespace gaitopt
