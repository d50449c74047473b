#pragma once
// Operation codes of the expression graph, expanded from ops.def, and their double rules.

#include <cmath>
#include <cstdint>

namespace gaitopt::ad {

enum class Op : std::uint8_t {
  kConst,  ///< a constant (Node::value)
  kInput,  ///< an input (Node::value holds its input number)
#define GAITOPT_OP(NAME, SPELLING, ARITY, C, VALUE, D0, D1, D2) NAME,
#include "core/ad/ops.def"
#undef GAITOPT_OP
  kCount
};

int arity(Op op);
const char* op_name(Op op);
/// fmt pattern of the C expression ({0}, {1}, {2} = operands).
const char* op_c_pattern(Op op);

// Helpers the table uses, for doubles (Sym has its own).
inline double sign_of(double x) { return std::copysign(1.0, x); }
inline double if_else(double c, double a, double b) { return c != 0 ? a : b; }
inline double cmp_lt(double a, double b) { return a < b ? 1.0 : 0.0; }
inline double cmp_le(double a, double b) { return a <= b ? 1.0 : 0.0; }
inline double cmp_ge(double a, double b) { return a >= b ? 1.0 : 0.0; }
inline double cmp_eq(double a, double b) { return a == b ? 1.0 : 0.0; }

/// The value of op on double operands (unused operands ignored).
inline double eval_op(Op op, double x, double y, double z) {
  using std::acos, std::asin, std::atan, std::atan2, std::cos, std::cosh, std::exp,
      std::fabs, std::fmax, std::fmin, std::log, std::pow, std::sin, std::sinh, std::sqrt,
      std::tan, std::tanh;
  using T = double;
  (void)y;
  (void)z;
  switch (op) {
#define GAITOPT_OP(NAME, SPELLING, ARITY, C, VALUE, D0, D1, D2) \
  case Op::NAME:                                     \
    return VALUE;
#include "core/ad/ops.def"
#undef GAITOPT_OP
    default:
      return 0.0;
  }
}

}  // namespace gaitopt::ad
