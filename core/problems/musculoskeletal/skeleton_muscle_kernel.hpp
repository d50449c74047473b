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

#include "core/ocp/kernel.hpp"
#include "core/problems/musculoskeletal/musculoskeletal_dynamics.hpp"

namespace gaitopt {

class SkeletonMuscleKernel : public KernelFor<SkeletonMuscleKernel> {
 public:
  /// `surrogates` must hold one entry per muscle of `model`, in the same order.
  SkeletonMuscleKernel(std::string name, const ModelFile& model, std::vector<MuscleSurrogate> surrogates)
      : name_(name), dynamics_(std::move(name), model, std::move(surrogates)),
        n_dof_(dynamics_.n_dof()), n_muscle_(dynamics_.n_muscle()) {}

  std::string name() const override { return name_; }
  int n_in() const override { return 3 * n_dof_ + 3 * n_muscle_; }
  int n_param() const override { return 0; }
  int n_out() const override { return n_dof_ + n_muscle_; }
  bool has_objective() const override { return true; }

  template <class S>
  void compute(const S* in, const S*, S* out, S* objective) const {
    const S* a = in + 3 * n_dof_;
    dynamics_.evaluate(in, in + n_dof_, in + 2 * n_dof_, a, a + n_muscle_, a + 2 * n_muscle_,
                       out, out + n_dof_);
    *objective = S(0.0);
    for (int mu = 0; mu < n_muscle_; ++mu) *objective += a[mu] * a[mu] * a[mu];
  }

 private:
  std::string name_;
  MusculoskeletalDynamics dynamics_;
  int n_dof_, n_muscle_;
};

}  // namespace gaitopt
