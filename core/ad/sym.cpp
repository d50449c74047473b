#include "core/ad/sym.hpp"

namespace gaitopt::ad {

Sym partial(Op op, int k, const Sym& x, const Sym& y, const Sym& z, const Sym& r) {
  using T = Sym;
  (void)x;
  (void)y;
  (void)z;
  (void)r;
  switch (op) {
#define GAITOPT_OP(NAME, SPELLING, ARITY, C, VALUE, D0, D1, D2) \
  case Op::NAME:                                     \
    return k == 0 ? T(D0) : (k == 1 ? T(D1) : T(D2));
#include "core/ad/ops.def"
#undef GAITOPT_OP
    default:
      return T(0.0);
  }
}

}  // namespace gaitopt::ad
