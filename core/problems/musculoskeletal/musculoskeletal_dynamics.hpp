#pragma once
// The dynamics of a musculoskeletal model at one instant, templated on the scalar: skeleton
// inverse dynamics with smooth foot–ground contact, muscle–tendon lengths, velocities and
// moment arms from the polynomial surrogates, and the De Groote 2016 Hill equilibrium of every
// muscle. Kernels (SkeletonMuscleKernel) and OCPs (Predictive2dProblem) compose it.

#include <string>
#include <vector>

#include "core/dynamics/inverse_dynamics.hpp"
#include "core/dynamics/smooth_contact.hpp"
#include "core/io/model_file.hpp"
#include "core/muscle/bhargava2004.hpp"
#include "core/muscle/degroote2016.hpp"
#include "core/muscle/surrogate.hpp"

namespace gaitopt {

/// What one evaluation can report besides the residuals (all optional).
template <class S>
struct MusculoskeletalDetails {
  std::vector<HillState<S>> hill;         ///< per muscle
  std::vector<ContactForce<S>> contacts;  ///< per contact sphere, model order
  std::vector<S> muscle_torques;          ///< Σ_m r_mk F_T,m per DOF
  std::vector<S> generalized_forces;      ///< τ_k of the inverse dynamics with contact, per DOF
};

/// Centre (in its body) and radius of a contact sphere given at evaluation time, for contact
/// models whose geometry is a decision variable (calibration).
template <class S>
struct SphereGeometry {
  Vec3<S> center;
  S radius;
};

class MusculoskeletalDynamics {
 public:
  /// `surrogates` must hold one entry per muscle of `model`, in the same order. `model` must
  /// outlive this object. `paper_friction_min` selects the seed paper's plain min() in the
  /// contact friction instead of the smooth default (docs/formulation.md §2.2).
  MusculoskeletalDynamics(std::string name, const ModelFile& model,
                          std::vector<MuscleSurrogate> surrogates, bool paper_friction_min = false);

  int n_dof() const { return n_dof_; }
  int n_muscle() const { return n_muscle_; }
  const ModelFile& model() const { return model_; }
  /// Model coordinate index of each DOF (unlocked coordinates, model order).
  const std::vector<int>& dofs() const { return dofs_; }
  /// DOF index of a model coordinate, or -1 when locked.
  int dof_of(int coordinate) const { return dof_of_[coordinate]; }
  const std::vector<MuscleSurrogate>& surrogates() const { return surrogates_; }

  /// residual[k] = τ_k (inverse dynamics with contact) − Σ_m r_mk F_T,m for every DOF k;
  /// hill[m] = the Hill equilibrium residual of muscle m. Inputs per DOF (q, q̇, q̈) and per
  /// muscle (a, F̃_T, dF̃_T/dt). `spheres`, when given, replaces the centre and radius of every
  /// contact sphere of the model (one entry per sphere, model order).
  template <class S>
  void evaluate(const S* q, const S* qd, const S* qdd, const S* a, const S* ft, const S* ft_dot,
                S* residual, S* hill, MusculoskeletalDetails<S>* details = nullptr,
                const SphereGeometry<S>* spheres = nullptr) const;

 private:
  std::string name_;
  const ModelFile& model_;
  std::vector<MuscleSurrogate> surrogates_;
  std::vector<ContactSphere> contacts_;  ///< the model's, with the friction option applied
  std::vector<int> dofs_, dof_of_;
  int n_dof_, n_muscle_;
};

template <class S>
void MusculoskeletalDynamics::evaluate(const S* q, const S* qd, const S* qdd, const S* a,
                                       const S* ft, const S* ft_dot, S* residual, S* hill,
                                       MusculoskeletalDetails<S>* details,
                                       const SphereGeometry<S>* spheres) const {
  using T = Taylor2<S>;
  const MultibodyModel& m = model_.model;

  // Contact: body poses and velocities from the coordinates as Taylor series.
  std::vector<PointForce<S>> external;
  if (!contacts_.empty()) {
    std::vector<T> c(m.coordinates.size());
    for (std::size_t i = 0; i < m.coordinates.size(); ++i) c[i] = T(m.coordinates[i].default_value);
    for (int k = 0; k < n_dof_; ++k) c[dofs_[k]] = T(q[k], qd[k], qdd[k]);
    std::vector<Mat3<T>> R;
    std::vector<Vec3<T>> p;
    body_poses(m, c, R, p);
    for (std::size_t i = 0; i < contacts_.size(); ++i) {
      const ContactSphere& sphere = contacts_[i];
      const Mat3<S> Rv = detail::part(R[sphere.body], 0), Rd = detail::part(R[sphere.body], 1);
      const Vec3<S> w = vee(Rd * transpose(Rv));
      const ContactForce<S> f =
          spheres ? smooth_sphere_half_space<S>(Rv, detail::part(p[sphere.body], 0), w,
                                                detail::part(p[sphere.body], 1), spheres[i].center,
                                                spheres[i].radius, sphere.parameters,
                                                sphere.normal, sphere.offset)
                  : smooth_sphere_half_space<S>(Rv, detail::part(p[sphere.body], 0), w,
                                                detail::part(p[sphere.body], 1), sphere.center,
                                                sphere.radius, sphere.parameters, sphere.normal,
                                                sphere.offset);
      external.push_back({sphere.body, f.point_B, f.force_G});
      if (details) details->contacts.push_back(f);
    }
  }
  inverse_dynamics(m, q, qd, qdd, external, residual);
  if (details) {
    details->generalized_forces.assign(residual, residual + n_dof_);
    details->muscle_torques.assign(n_dof_, S(0.0));
  }

  // Muscles: surrogate length, lengthening velocity and moment arms; Hill equilibrium; the
  // tendon forces' generalized forces leave the residual.
  std::vector<S> qs, arm;
  for (int mu = 0; mu < n_muscle_; ++mu) {
    const MuscleSurrogate& s = surrogates_[mu];
    qs.clear();
    for (int c : s.coordinates) qs.push_back(q[dof_of_[c]]);
    const S l_mt = s.length(qs.data());
    S v_mt(0.0);
    arm.resize(s.coordinates.size());
    for (std::size_t i = 0; i < s.coordinates.size(); ++i) {
      arm[i] = s.moment_arm(qs.data(), i);
      v_mt -= arm[i] * qd[dof_of_[s.coordinates[i]]];
    }
    const HillState<S> h =
        de_groote_2016(model_.muscles[mu].parameters, a[mu], l_mt, v_mt, ft[mu], ft_dot[mu]);
    hill[mu] = h.residual;
    for (std::size_t i = 0; i < s.coordinates.size(); ++i) {
      const int k = dof_of_[s.coordinates[i]];
      residual[k] -= arm[i] * h.tendon_force;
      if (details) details->muscle_torques[k] += arm[i] * h.tendon_force;
    }
    if (details) details->hill.push_back(h);
  }
}

/// The Bhargava 2004 energy rate of muscle `p` at activation `a` and Hill state `h`, with
/// excitation := activation as the seed paper and PredSim evaluate it (docs/formulation.md §2.8,
/// §6.9): the active force F_ce includes the fiber damping, the passive force is separate.
template <class S>
MetabolicRate<S> muscle_energy_rate(const MuscleParameters& p, const HillState<S>& h, const S& a,
                                    double mass, double slow_twitch_fraction) {
  const DeGroote2016Curves curves;
  const S active = S(p.max_isometric_force) *
                   (a * h.active_force_length * h.force_velocity +
                    S(curves.fiber_damping) * h.fiber_velocity_normalized);
  const S passive = S(p.max_isometric_force) * h.passive_force;
  return bhargava2004_smooth(a, a, h.fiber_length_normalized, h.fiber_velocity, active, passive,
                             h.active_force_length, p.max_isometric_force, mass, slow_twitch_fraction);
}

}  // namespace gaitopt
