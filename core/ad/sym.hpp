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

inline Sym operator+(const Sym& a, const Sym& b) { return make_sym(Op::ADD, a, b); }
inline Sym operator-(const Sym& a, const Sym& b) { return make_sym(Op::SUB, a, b); }
inline Sym operator*(const Sym& a, const Sym& b) { return make_sym(Op::MUL, a, b); }
inline Sym operator/(const Sym& a, const Sym& b) { return make_sym(Op::DIV, a, b); }
inline Sym operator-(const Sym& a) { return make_sym(Op::NEG, a); }
inline Sym operator+(const Sym& a) { return a; }
inline Sym& Sym::operator+=(const Sym& o) { return *this = *this + o; }
inline Sym& Sym::operator-=(const Sym& o) { return *this = *this - o; }
inline Sym& Sym::operator*=(const Sym& o) { return *this = *this * o; }
inline Sym& Sym::operator/=(const Sym& o) { return *this = *this / o; }

// Comparisons are recorded too: they return 1 or 0 as a Sym, for if_else.
inline Sym operator<(const Sym& a, const Sym& b) { return make_sym(Op::LT, a, b); }
inline Sym operator<=(const Sym& a, const Sym& b) { return make_sym(Op::LE, a, b); }
inline Sym operator>(const Sym& a, const Sym& b) { return make_sym(Op::GT, a, b); }
inline Sym operator>=(const Sym& a, const Sym& b) { return make_sym(Op::GE, a, b); }
inline Sym operator==(const Sym& a, const Sym& b) { return make_sym(Op::EQ, a, b); }
inline Sym operator!=(const Sym& a, const Sym& b) { return make_sym(Op::NE, a, b); }

#define GAITOPT_SYM_UNARY(fn, OP) \
  inline Sym fn(const Sym& a) { return make_sym(Op::OP, a); }
GAITOPT_SYM_UNARY(sin, SIN)
GAITOPT_SYM_UNARY(cos, COS)
GAITOPT_SYM_UNARY(tan, TAN)
GAITOPT_SYM_UNARY(asin, ASIN)
GAITOPT_SYM_UNARY(acos, ACOS)
GAITOPT_SYM_UNARY(atan, ATAN)
GAITOPT_SYM_UNARY(exp, EXP)
GAITOPT_SYM_UNARY(log, LOG)
GAITOPT_SYM_UNARY(sqrt, SQRT)
GAITOPT_SYM_UNARY(tanh, TANH)
GAITOPT_SYM_UNARY(sinh, SINH)
GAITOPT_SYM_UNARY(cosh, COSH)
GAITOPT_SYM_UNARY(abs, ABS)
GAITOPT_SYM_UNARY(fabs, ABS)
GAITOPT_SYM_UNARY(square, SQUARE)
GAITOPT_SYM_UNARY(sign_of, SIGN)
#undef GAITOPT_SYM_UNARY

inline Sym pow(const Sym& a, const Sym& b) { return make_sym(Op::POW, a, b); }
inline Sym atan2(const Sym& a, const Sym& b) { return make_sym(Op::ATAN2, a, b); }
inline Sym fmin(const Sym& a, const Sym& b) { return make_sym(Op::FMIN, a, b); }
inline Sym fmax(const Sym& a, const Sym& b) { return make_sym(Op::FMAX, a, b); }
inline Sym if_else(const Sym& c, const Sym& a, const Sym& b) { return make_sym(Op::IF_ELSE, c, a, b); }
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
