#pragma once
// DependencyScalar: a scalar that records which kernel inputs a value depends on.
//
// Evaluating a templated kernel with it yields the exact structural sparsity of the kernel's
// Jacobian (an entry is structurally nonzero when the output's expression involves the input),
// without tracing a graph. Every operation returns the union of its operands' sets; constants
// have the empty set. The numeric value is not tracked: kernels must not branch on values
// (they use smooth functions or if_else), so structure does not depend on the point.

#include <algorithm>
#include <iterator>
#include <vector>

namespace gaitopt {

class DependencyScalar {
 public:
  DependencyScalar() = default;
  DependencyScalar(double) {}  // NOLINT(google-explicit-constructor): constants mix freely

  static DependencyScalar input(int index) {
    DependencyScalar s;
    s.deps_.push_back(index);
    return s;
  }

  const std::vector<int>& dependencies() const { return deps_; }

  friend DependencyScalar merge(const DependencyScalar& a, const DependencyScalar& b) {
    if (a.deps_.empty()) return b;
    if (b.deps_.empty()) return a;
    DependencyScalar out;
    out.deps_.reserve(a.deps_.size() + b.deps_.size());
    std::set_union(a.deps_.begin(), a.deps_.end(), b.deps_.begin(), b.deps_.end(),
                   std::back_inserter(out.deps_));
    return out;
  }

  DependencyScalar& operator+=(const DependencyScalar& o) { return *this = merge(*this, o); }
  DependencyScalar& operator-=(const DependencyScalar& o) { return *this = merge(*this, o); }
  DependencyScalar& operator*=(const DependencyScalar& o) { return *this = merge(*this, o); }
  DependencyScalar& operator/=(const DependencyScalar& o) { return *this = merge(*this, o); }

 private:
  std::vector<int> deps_;  // sorted, unique
};

using Dep = DependencyScalar;

inline Dep operator+(const Dep& a, const Dep& b) { return merge(a, b); }
inline Dep operator-(const Dep& a, const Dep& b) { return merge(a, b); }
inline Dep operator*(const Dep& a, const Dep& b) { return merge(a, b); }
inline Dep operator/(const Dep& a, const Dep& b) { return merge(a, b); }
inline Dep operator+(const Dep& a) { return a; }
inline Dep operator-(const Dep& a) { return a; }

// Unary functions keep the operand's dependencies; binary ones merge them.
#define GAITOPT_DEP_UNARY(name) \
  inline Dep name(const Dep& a) { return a; }
GAITOPT_DEP_UNARY(sin)
GAITOPT_DEP_UNARY(cos)
GAITOPT_DEP_UNARY(tan)
GAITOPT_DEP_UNARY(asin)
GAITOPT_DEP_UNARY(acos)
GAITOPT_DEP_UNARY(atan)
GAITOPT_DEP_UNARY(exp)
GAITOPT_DEP_UNARY(log)
GAITOPT_DEP_UNARY(sqrt)
GAITOPT_DEP_UNARY(tanh)
GAITOPT_DEP_UNARY(sinh)
GAITOPT_DEP_UNARY(cosh)
GAITOPT_DEP_UNARY(abs)
GAITOPT_DEP_UNARY(fabs)
#undef GAITOPT_DEP_UNARY

inline Dep pow(const Dep& a, const Dep& b) { return merge(a, b); }
inline Dep atan2(const Dep& a, const Dep& b) { return merge(a, b); }
inline Dep fmin(const Dep& a, const Dep& b) { return merge(a, b); }
inline Dep fmax(const Dep& a, const Dep& b) { return merge(a, b); }
/// Either branch may be taken: the result depends on both (the condition has zero derivative).
inline Dep select_less(const Dep&, const Dep&, const Dep& a, const Dep& b) { return merge(a, b); }

}  // namespace gaitopt
