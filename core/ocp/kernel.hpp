#pragma once
// Kernels: the small functions an NLP is assembled from (DESIGN.md "The NLP is made of kernels").
//
// A kernel maps differentiable inputs `in` (dim n_in) and constant per-instance data `param`
// (dim n_param, e.g. the mesh-interval duration or a measured signal at that interval) to
// constraint outputs `out` (dim n_out) and an objective contribution `objective` (a scalar,
// left at zero by kernels without one). One kernel serves many instances: the N mesh
// intervals share one interval kernel and differ only in which NLP variables they read and
// which data they get.
//
// Kernels are written once as a member template `compute<Scalar>`; KernelFor<Derived> expands
// it into the virtual overloads for every supported scalar, listed here once.

#include <string>

#ifdef GAITOPT_HAVE_ADOLC
#include <adolc/adouble.h>

/// x < t ? a : b taped as a condassign (see core/common/select.hpp); found by ADL.
inline adouble select_less(const adouble& x, const adouble& t, const adouble& a, const adouble& b) {
  adouble r;
  condassign(r, adouble(t - x), a, b);  // r = (t − x > 0) ? a : b
  return r;
}
#endif

#include "core/ad/sym.hpp"
#include "core/ocp/dependency_scalar.hpp"

namespace gaitopt {

class Kernel {
 public:
  virtual ~Kernel() = default;

  virtual std::string name() const = 0;
  virtual int n_in() const = 0;
  virtual int n_param() const = 0;
  virtual int n_out() const = 0;
  virtual bool has_objective() const = 0;

  /// What input i and output k are, for messages ("x_k,2 soleus_r activation",
  /// "hill_equilibrium soleus_r"); the physical value of input i is its value times
  /// input_scale(i). Kernels that say nothing more are named by index.
  virtual std::string input_name(int i) const { return "input " + std::to_string(i); }
  virtual std::string output_name(int k) const { return "output " + std::to_string(k); }
  virtual double input_scale(int) const { return 1.0; }

  virtual void eval(const double* in, const double* param, double* out,
                    double* objective) const = 0;
  virtual void eval(const Dep* in, const Dep* param, Dep* out, Dep* objective) const = 0;
  virtual void eval(const ad::Sym* in, const ad::Sym* param, ad::Sym* out,
                    ad::Sym* objective) const = 0;
#ifdef GAITOPT_HAVE_ADOLC
  virtual void eval(const adouble* in, const adouble* param, adouble* out,
                    adouble* objective) const = 0;
#endif
};

/// Implements the virtual evaluation overloads of Kernel by forwarding to
/// `Derived::compute<Scalar>(in, param, out, objective)`.
template <class Derived>
class KernelFor : public Kernel {
 public:
  void eval(const double* in, const double* param, double* out,
            double* objective) const override {
    run(in, param, out, objective);
  }
  void eval(const Dep* in, const Dep* param, Dep* out, Dep* objective) const override {
    run(in, param, out, objective);
  }
  void eval(const ad::Sym* in, const ad::Sym* param, ad::Sym* out,
            ad::Sym* objective) const override {
    run(in, param, out, objective);
  }
#ifdef GAITOPT_HAVE_ADOLC
  void eval(const adouble* in, const adouble* param, adouble* out,
            adouble* objective) const override {
    run(in, param, out, objective);
  }
#endif

 private:
  template <class S>
  void run(const S* in, const S* param, S* out, S* objective) const {
    *objective = S(0.0);
    static_cast<const Derived*>(this)->template compute<S>(in, param, out, objective);
  }
};

}  // namespace gaitopt
