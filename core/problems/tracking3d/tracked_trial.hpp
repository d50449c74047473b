#pragma once
// The measured walking trial a 3D tracking simulation follows (docs/formulation.md §3.6–3.7): inverse
// kinematics, inverse dynamics and ground reaction forces of one trial, processed as the seed
// paper's code does — IK rotations in radians, low-pass filtered over the whole trial and
// interpolated at the tracking samples; ID interpolated unfiltered; GRF interpolated at
// sample times rounded to 0.1 ms, and ground reaction moments about the ground origin from
// the centre of pressure and the free torque — plus the bounds and scale factors the paper
// derives from the whole trial.

#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "core/common/linear_interpolation.hpp"
#include "core/io/motion_file.hpp"

namespace gaitopt {

/// Where the tracking samples lie in the window [start, end].
enum class TrackingSampling {
  kMesh,   ///< t_k = start + k·(end − start)/N, k = 0..N−1: sample k at mesh point k
  kPaper,  ///< t_k = start + k·(end − start)/(N − 1): the seed paper's code, which pairs sample
           ///< k with mesh point k by index although the mesh spacing is (end − start)/N
};

struct TrialProcessing {
  double window_start = 3.45, window_end = 4.25;  ///< [s]
  TrackingSampling sampling = TrackingSampling::kMesh;
  double ik_cutoff_hz = 6.0;            ///< 2nd-order Butterworth, forward–backward, whole trial
  double acceleration_cutoff_hz = 10.0;  ///< the same on q̈ of the bounds and of guess 2
  /// Column prefixes of each foot's plate in the GRF file: <prefix>force_v{x,y,z},
  /// <prefix>force_p{x,y,z}, <prefix>torque_{x,y,z}.
  std::string grf_prefix_right = "1_ground_", grf_prefix_left = "ground_";
  /// IK and ID columns of coordinates whose names differ in the files (model name → the IK
  /// column; the ID column is that name with _moment or _force, or the name itself).
  std::map<std::string, std::string> columns;
};

/// A coordinate whose filtered range over the trial is below this is near-constant (an mtp
/// angle or a lumbar rotation set to 0 by the IK): a range widened by its own width would be
/// empty and its scale zero, so its q, q̇ and q̈ bounds are its range ± the margins below. The
/// paper's subject moves every coordinate by 4.4° (pelvis tilt) or 3.3 cm (pelvis_tz) at least.
struct ConstantCoordinateRule {
  double below;            ///< range under which a coordinate is near-constant [m or rad]
  double q, qdot, qddot;   ///< margins [m, m/s, m/s²] or [rad, rad/s, rad/s²]
};
inline constexpr ConstantCoordinateRule kConstantTranslation{0.005, 0.02, 0.2, 2.0};
inline constexpr ConstantCoordinateRule kConstantRotation{M_PI / 180, 10 * M_PI / 180, 1.0, 10.0};

/// Bounds and scale of one coordinate, its speed and acceleration (physical units).
struct TrackedCoordinateBounds {
  double q_lower = 0, q_upper = 0, q_scale = 1;
  double qdot_lower = 0, qdot_upper = 0, qdot_scale = 1;
  double qddot_lower = 0, qddot_upper = 0, qddot_scale = 1;
};

/// The trial on a model's coordinates, at the tracking samples.
struct TrackedTrial {
  std::vector<std::string> coordinates;  ///< in the caller's order
  std::vector<bool> rotational;          ///< per coordinate
  double window_start = 0, window_end = 0;  ///< the tracked window [s]
  std::vector<double> time;              ///< the N sample times [s]
  std::vector<std::vector<double>> q;    ///< N × n, filtered [rad, m]
  std::vector<std::vector<double>> generalized_force;  ///< N × n, ID [N·m, N]
  std::vector<std::array<double, 6>> grf;  ///< N × [right x y z, left x y z] [N]
  std::vector<std::array<double, 6>> grm;  ///< N × the same, about the ground origin [N·m]

  /// §3.7: from the whole filtered trial (q, its spline q̇ and q̈, q̈ filtered again); the
  /// two sides of a bilateral coordinate share the wider range; every range is widened by
  /// its own width on both sides; scale = max(|lower|, |upper|).
  std::vector<TrackedCoordinateBounds> bounds;
  std::array<double, 6> grf_scale{};  ///< from the whole GRF file, widened likewise
  std::array<double, 6> grm_scale{};  ///< from the N resampled GRM, widened likewise

  /// Times [s] at which each foot's measured vertical GRF rises through 20 N (heel strikes),
  /// over the whole GRF file: [0] right, [1] left.
  std::array<std::vector<double>, 2> heel_strikes;

  /// Coordinates held near-constant in the trial and the margins they got, for the report.
  std::vector<std::string> notes;

  /// The filtered IK over the whole trial (for guesses that sample it elsewhere).
  std::vector<double> trial_time;
  std::vector<std::vector<double>> trial_q;  ///< trial rows × n
};

/// Reads and processes the trial for `coordinates` (with `rotational` saying which are
/// rotations) at `samples` tracking samples. Throws gaitopt::Error naming the file and what is
/// missing (a coordinate's column, a window outside the data).
TrackedTrial process_trial(const MotionTable& ik, const MotionTable& id, const MotionTable& grf,
                           const std::vector<std::string>& coordinates,
                           const std::vector<bool>& rotational, int samples,
                           const TrialProcessing& options);

/// Ground reaction moment about the ground origin of a force F applied at p with free torque
/// T_y about the vertical: p × F + (0, T_y, 0).
std::array<double, 3> moment_about_origin(const std::array<double, 3>& force,
                                          const std::array<double, 3>& point, double free_torque_y);

}  // namespace gaitopt
