#pragma once
// The dynamics core of a musculoskeletal OCP interval, as one kernel: skeleton inverse
// dynamics with smooth foot–ground contact, muscle–tendon lengths and moment arms from the
// polynomial surrogates, and the De Groote 2016 Hill equilibrium of every muscle.
//
// Inputs [q, q̇, q̈ (dim n_dof each), a, F̃_T, dF̃_T/dt (dim n_muscle each)], no parameters.
// Outputs [τ_k − Σ_m r_mk F_T,m − actuator limits… : the generalized-force residual per DOF
// (dim n_dof), the Hill residual per muscle (dim n_muscle)]. Objective Σ a³ (the seed paper's
// effort term), so the kernel also has a gradient and a Lagrangian Hessian.

#include <string>
#include <vector>

#include "core/dynamics/inverse_dynamics.hpp"
#include "core/dynamics/smooth_contact.hpp"
#include "core/io/model_file.hpp"
#include "core/muscle/degroote2016.hpp"
#include "core/muscle/surrogate.hpp"
#include "core/ocp/kernel.hpp"

namespace gaitopt {

class SkeletonMuscleKernel : public KernelFor<SkeletonMuscleKernel> {
 public:
  /// `surrogates` must hold one entry per muscle of `model`, in the same order.
  SkeletonMuscleKernel(std::string name, const ModelFile& model, std::vector<MuscleSurrogate> surrogates);

  std::string name() const override { return name_; }
  int n_in() const override { return 3 * n_dof_ + 3 * n_muscle_; }
  int n_param() const override { return 0; }
  int n_out() const override { return n_dof_ + n_muscle_; }
  bool has_objective() const override { return true; }

  template <class S>
  void compute(const S* in, const S*, S* out, S* objective) const;

 private:
  std::string name_;
  const ModelFile& model_;
  std::vector<MuscleSurrogate> surrogates_;
  std::vector<int> dofs_, dof_of_;
  int n_dof_, n_muscle_;
};

template <class S>
void SkeletonMuscleKernel::compute(const S* in, const S*, S* out, S* objective) const {
  using T = Taylor2<S>;
  const MultibodyModel& m = model_.model;
  const S* q = in;
  const S* qd = in + n_dof_;
  const S* qdd = in + 2 * n_dof_;
  const S* a = in + 3 * n_dof_;
  const S* ft = a + n_muscle_;
  const S* ft_dot = ft + n_muscle_;

  // Contact: body poses and velocities from the coordinates as Taylor series.
  std::vector<PointForce<S>> external;
  if (!model_.contacts.empty()) {
    std::vector<T> c(m.coordinates.size());
    for (std::size_t i = 0; i < m.coordinates.size(); ++i) c[i] = T(m.coordinates[i].default_value);
    for (int k = 0; k < n_dof_; ++k) c[dofs_[k]] = T(q[k], qd[k], qdd[k]);
    std::vector<Mat3<T>> R;
    std::vector<Vec3<T>> p;
    body_poses(m, c, R, p);
    for (const ContactSphere& sphere : model_.contacts) {
      const Mat3<S> Rv = detail::part(R[sphere.body], 0), Rd = detail::part(R[sphere.body], 1);
      const Vec3<S> w = vee(Rd * transpose(Rv));
      const ContactForce<S> f = smooth_sphere_half_space<S>(
          Rv, detail::part(p[sphere.body], 0), w, detail::part(p[sphere.body], 1), sphere.center,
          sphere.radius, sphere.parameters, sphere.normal, sphere.offset);
      external.push_back({sphere.body, f.point_B, f.force_G});
    }
  }
  inverse_dynamics(m, q, qd, qdd, external, out);

  // Muscles: surrogate length, lengthening velocity and moment arms; Hill equilibrium; the
  // tendon forces' generalized forces leave the residual.
  *objective = S(0.0);
  for (int mu = 0; mu < n_muscle_; ++mu) {
    const MuscleSurrogate& s = surrogates_[mu];
    std::vector<S> qs;
    for (int c : s.coordinates) qs.push_back(q[dof_of_[c]]);
    const S l_mt = s.length(qs.data());
    S v_mt(0.0);
    std::vector<S> arm(s.coordinates.size());
    for (std::size_t i = 0; i < s.coordinates.size(); ++i) {
      arm[i] = s.moment_arm(qs.data(), i);
      v_mt -= arm[i] * qd[dof_of_[s.coordinates[i]]];
    }
    const HillState<S> h = de_groote_2016(model_.muscles[mu].parameters, a[mu], l_mt, v_mt, ft[mu], ft_dot[mu]);
    out[n_dof_ + mu] = h.residual;
    for (std::size_t i = 0; i < s.coordinates.size(); ++i) {
      out[dof_of_[s.coordinates[i]]] -= arm[i] * h.tendon_force;
    }
    *objective += a[mu] * a[mu] * a[mu];
  }
}

}  // namespace gaitopt
