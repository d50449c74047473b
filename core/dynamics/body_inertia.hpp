#pragma once
// Which symmetric matrices are a rigid body's inertia, and the closest one that is.
//
// A rigid body's inertia about its COM is I = tr(S)·1 − S, where S = ∫ r rᵀ dm is the second
// moment of its mass about the COM (r from the COM). S is positive semi-definite, and in the
// principal axes its values are S_k = (I_1 + I_2 + I_3)/2 − I_k = ∫ r_k² dm: S_k ≥ 0 is the
// triangle inequality I_k ≤ I_i + I_j, which also makes every I_k ≥ 0.

#include <array>

#include "core/dynamics/spatial.hpp"

namespace gaitopt {

/// The principal moments of a symmetric inertia, ascending [kg·m²].
std::array<double, 3> principal_moments(const Mat3<double>& I);

/// The inertia of the mass distribution closest to the one `I` describes: S = tr(I)/2·1 − I
/// with its negative principal values set to 0 (the body made flat along those principal
/// axes), the others and the principal axes kept. For one violated triangle inequality
/// I_3 > I_1 + I_2 this keeps I_3 and raises I_1 and I_2 by (I_3 − I_1 − I_2)/2 each.
/// Returns `I` unchanged (bit for bit) when every S_k ≥ −tolerance·(|I_1| + |I_2| + |I_3|).
Mat3<double> nearest_rigid_body_inertia(const Mat3<double>& I, double tolerance = 2.5e-10);

}  // namespace gaitopt
