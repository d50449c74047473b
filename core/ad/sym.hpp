#pragma once
// Sym: the recording scalar. Every operation on Syms adds a node to the current graph
// (GraphScope), so running a model templated on its scalar with Sym records its expression
// graph. Branch on values with if_else(cond, a, b), which is recorded as a node, so the graph
// stays valid on both sides of the branch.

#include "core/ad/graph.hpp"

namespace gaitopt::ad {

class Sym {
 public:
  Sym() : id_(current_graph().zero()) {}
  Sym(double v) : id_(current_graph().constant(v)) {}  // NOLINT: constants mix freely
  static Sym from_id(int id) {
    Sym s(Tag{});
    s.id_ = id;
    return s;
  }
  int id() const { return id_; }

  Sym& operator+=(const Sym& o);
  Sym& operator-=(const Sym& o);
  Sym& operator*=(const Sym& o);
  Sym& operator/=(const Sym& o);

 private:
  struct Tag {};
  explicit Sym(Tag) {}
  int id_ = -1;
};

inline Sym make_sym(Op op, const Sym& a) { return Sym::from_id(current_graph().make(op, a.id())); }
inline Sym make_sym(Op op, const Sym& a, const Sym& b) {
  return Sym::from_id(current_graph().make(op, a.id(), b.id()));
}
inline Sym make_sym(Op op, const Sym& a, const Sym& b, const Sym& c) {
  return Sym::from_id(current_graph().make(op, a.id(), b.id(), c.id()));
}

inline Sym operator+(const Sym& a, const Sym& b) { return make_sym(Op::kAdd, a, b); }
inline Sym operator-(const Sym& a, const Sym& b) { return make_sym(Op::kSub, a, b); }
inline Sym operator*(const Sym& a, const Sym& b) { return make_sym(Op::kMul, a, b); }
inline Sym operator/(const Sym& a, const Sym& b) { return make_sym(Op::kDiv, a, b); }
inline Sym operator-(const Sym& a) { return make_sym(Op::kNeg, a); }
inline Sym operator+(const Sym& a) { return a; }
inline Sym& Sym::operator+=(const Sym& o) { return *this = *this + o; }
inline Sym& Sym::operator-=(const Sym& o) { return *this = *this - o; }
inline Sym& Sym::operator*=(const Sym& o) { return *this = *this * o; }
inline Sym& Sym::operator/=(const Sym& o) { return *this = *this / o; }

// Comparisons are recorded too: they return 1 or 0 as a Sym, for if_else.
inline Sym operator<(const Sym& a, const Sym& b) { return make_sym(Op::kLt, a, b); }
inline Sym operator<=(const Sym& a, const Sym& b) { return make_sym(Op::kLe, a, b); }
inline Sym operator>(const Sym& a, const Sym& b) { return make_sym(Op::kGt, a, b); }
inline Sym operator>=(const Sym& a, const Sym& b) { return make_sym(Op::kGe, a, b); }
inline Sym operator==(const Sym& a, const Sym& b) { return make_sym(Op::kEq, a, b); }
inline Sym operator!=(const Sym& a, const Sym& b) { return make_sym(Op::kNe, a, b); }

#define GAITOPT_SYM_UNARY(fn, OP) \
  inline Sym fn(const Sym& a) { return make_sym(Op::OP, a); }
GAITOPT_SYM_UNARY(sin, kSin)
GAITOPT_SYM_UNARY(cos, kCos)
GAITOPT_SYM_UNARY(tan, kTan)
GAITOPT_SYM_UNARY(asin, kAsin)
GAITOPT_SYM_UNARY(acos, kAcos)
GAITOPT_SYM_UNARY(atan, kAtan)
GAITOPT_SYM_UNARY(exp, kExp)
GAITOPT_SYM_UNARY(log, kLog)
GAITOPT_SYM_UNARY(sqrt, kSqrt)
GAITOPT_SYM_UNARY(tanh, kTanh)
GAITOPT_SYM_UNARY(sinh, kSinh)
GAITOPT_SYM_UNARY(cosh, kCosh)
GAITOPT_SYM_UNARY(abs, kAbs)
GAITOPT_SYM_UNARY(fabs, kAbs)
GAITOPT_SYM_UNARY(square, kSquare)
GAITOPT_SYM_UNARY(sign_of, kSign)
#undef GAITOPT_SYM_UNARY

inline Sym pow(const Sym& a, const Sym& b) { return make_sym(Op::kPow, a, b); }
inline Sym atan2(const Sym& a, const Sym& b) { return make_sym(Op::kAtan2, a, b); }
inline Sym fmin(const Sym& a, const Sym& b) { return make_sym(Op::kFmin, a, b); }
inline Sym fmax(const Sym& a, const Sym& b) { return make_sym(Op::kFmax, a, b); }
inline Sym if_else(const Sym& c, const Sym& a, const Sym& b) { return make_sym(Op::kIfElse, c, a, b); }
inline Sym cmp_lt(const Sym& a, const Sym& b) { return a < b; }
inline Sym cmp_le(const Sym& a, const Sym& b) { return a <= b; }
inline Sym cmp_ge(const Sym& a, const Sym& b) { return a >= b; }
inline Sym cmp_eq(const Sym& a, const Sym& b) { return a == b; }

/// x < t ? a : b, recorded as a node (see core/common/select.hpp).
inline Sym select_less(const Sym& x, const Sym& t, const Sym& a, const Sym& b) {
  return if_else(x < t, a, b);
}

/// ∂ op(x, y, z) / ∂ operand k, as a Sym, from the operands and the result r (ops.def).
Sym partial(Op op, int k, const Sym& x, const Sym& y, const Sym& z, const Sym& r);

}  // namespace gaitopt::ad
