#pragma once
// What gaitopt's own BLAS routines share (reference_dgemm.cpp, reference_dtrsm.cpp): each one
// performs, for every entry, exactly the reference BLAS's floating-point operations in its
// order, only with more of them in flight, so that a solve on the reference BLAS takes the
// same iterates, bit for bit, sooner. Every case they do not cover goes to the library.

namespace gaitopt::reference_blas {

/// True when gaitopt's routines stand in for the library's: the loaded BLAS is the reference
/// one (others round differently and are fast themselves), the CPU has AVX2, and
/// GAITOPT_REFERENCE_BLAS is not "library" (the switch for comparisons).
bool fast_path_enabled();

/// A BLAS character argument: flag_is("n", 'N') is true.
inline bool flag_is(const char* c, char upper) { return *c == upper || *c == upper + ('a' - 'A'); }

}  // namespace gaitopt::reference_blas
