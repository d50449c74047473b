#include "core/ad/op.hpp"

namespace gaitopt::ad {

int arity(Op op) {
  switch (op) {
#define GAITOPT_OP(NAME, SPELLING, ARITY, C, VALUE, D0, D1, D2) \
  case Op::NAME:                                     \
    return ARITY;
#include "core/ad/ops.def"
#undef GAITOPT_OP
    default:
      return 0;
  }
}

const char* op_name(Op op) {
  switch (op) {
    case Op::kConst:
      return "const";
    case Op::kInput:
      return "input";
#define GAITOPT_OP(NAME, SPELLING, ARITY, C, VALUE, D0, D1, D2) \
  case Op::NAME:                                     \
    return SPELLING;
#include "core/ad/ops.def"
#undef GAITOPT_OP
    default:
      return "?";
  }
}

const char* op_c_pattern(Op op) {
  switch (op) {
#define GAITOPT_OP(NAME, SPELLING, ARITY, C, VALUE, D0, D1, D2) \
  case Op::NAME:                                     \
    return C;
#include "core/ad/ops.def"
#undef GAITOPT_OP
    default:
      return "";
  }
}

}  // namespace gaitopt::ad
