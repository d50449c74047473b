#pragma once
// A gait analysis of a simulated half gait cycle, for any musculoskeletal model with a
// left–right symmetry: the quantities at each time sample, heel-strike detection, and the
// full cycle from right heel strike rebuilt by the symmetry (docs/formulation.md §4.1).

#include <string>
#include <vector>

#include "core/problems/musculoskeletal/feet.hpp"

namespace gaitopt {

/// Per row (time sample): kinematics, kinetics and muscle quantities, physical units.
struct GaitSamples {
  std::vector<double> time;
  std::vector<std::vector<double>> q, qdot, qddot;  ///< per DOF (rad, m)
  std::vector<std::vector<double>> torque;          ///< generalized force per DOF (N·m, N)
  std::vector<std::vector<FootLoad>> feet;          ///< per foot (Feet order: right, left)
  std::vector<std::vector<double>> activation, excitation, tendon_force;  ///< per muscle
  std::vector<std::vector<double>> actuator_activation, actuator_excitation;
  std::vector<double> metabolic_rate;  ///< Σ over muscles [W] (empty without metabolic data)
  std::size_t size() const { return time.size(); }
};

/// How a model's half gait cycle maps onto the other half: each DOF, muscle, actuator and foot
/// onto its twin on the other side (itself when it has no side), and the DOF whose coordinate
/// is the forward position.
struct BilateralSymmetry {
  std::vector<int> dof_twin, muscle_twin, foot_twin;
  std::vector<int> actuator_twin;  ///< empty: every actuator is its own twin
  /// −1 for a DOF whose value changes sign in the mirror (a 3D pelvis's list and rotation);
  /// empty: none does.
  std::vector<double> dof_sign;
  int forward_dof = -1;
  /// The mirror also reflects lateral quantities (z → −z) of the foot loads: false for planar
  /// models, whose loads have none.
  bool sagittal_mirror = false;
};

/// The other side's name (x_l ↔ x_r), or the name itself when it has no side.
std::string side_twin(const std::string& name);

/// twin[i]: the index in `names` of side_twin(names[i]). Throws gaitopt::Error, naming
/// `problem` and `what` ("coordinate", "muscle"), for a name without its twin.
std::vector<int> twin_indices(const std::vector<std::string>& names, const std::string& what,
                              const std::string& problem);

/// Vertical GRF threshold for contact events [N] (docs/formulation.md §4.1).
inline constexpr double kContactThreshold = 20.0;

/// The row at which foot `foot` strikes the ground: the last row whose vertical force is below
/// kContactThreshold, plus one; when that is past the end, the first crossing from below. −1
/// when the foot never leaves or never touches the ground.
int heel_strike(const GaitSamples& samples, int foot);

struct GaitCycle {
  GaitSamples samples;          ///< 2N rows, 0 … 100 % from right heel strike
  std::vector<double> percent;  ///< 100·i/(2N)
  bool heel_strike_found = false;
  bool from_left = false;       ///< no right heel strike: found on the left, then swapped
  int heel_strike_index = 0;    ///< row of the half cycle where the cycle starts
  double stride_length = 0;     ///< m
  double stride_time = 0;       ///< s
  double cadence = 0;           ///< steps/min
  double stance_fraction = 0;   ///< right foot, share of the cycle with Fy > threshold
  double speed = 0;             ///< m/s
  double cost_of_transport = -1;  ///< J/(kg·m) from the metabolic model; < 0 when unavailable
  double body_mass = 0;         ///< kg
};

/// The full cycle from the half cycle `half` (N rows, foot 0 the right one) whose final
/// forward position is `distance` and duration `duration`, by `symmetry`.
GaitCycle reconstruct_gait_cycle(const BilateralSymmetry& symmetry, const GaitSamples& half,
                                 double distance, double duration, double body_mass);

/// Linear interpolation of a periodic curve sampled at 100·i/n % (i = 0..n−1) at `percent`.
double periodic_at(const std::vector<double>& y, double percent);

}  // namespace gaitopt
