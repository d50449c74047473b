#pragma once
// ADOL-C (Debian libadolc-dev 2.7): the same templated kernels taped with `adouble`, evaluated
// by ADOL-C's drivers. Debian's libadolc is built without ColPack, so its sparse drivers
// abort; the Jacobian is compressed with our coloring of the kernel's known structure
// (fov_forward with the seed matrix), the gradient comes from fos_reverse, and the
// Lagrangian Hessian from lagra_hess_vec along the colors of the kernel's Hessian pattern
// (from its expression graph: ADOL-C's hess_pat takes minutes on musculoskeletal kernels).

#include "core/solve/derivative_backend.hpp"

namespace gaitopt {

/// True when gaitopt was built with ADOL-C.
bool adolc_available();

/// The adolc backend; throws gaitopt::Error when gaitopt was built without ADOL-C.
std::unique_ptr<DerivativeBackend> make_adolc_backend(const BackendOptions& options);

}  // namespace gaitopt
