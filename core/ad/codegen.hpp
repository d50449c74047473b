#pragma once
// C code generation for Functions.
//
// Each Function becomes one C signature
//     void NAME(const double* in, double* out, double* w);
// with a companion `int NAME_work(void)` giving the size of the work array w, which carries
// values between chunks. Large graphs are emitted as many functions of at most `chunk_size`
// statements each: gcc's compile time grows much faster than linearly with the size of one
// function (measured: 100k statements take 70–390 s at -O1 as one function, ~9 s split into
// 2k-statement chunks), and the split code runs as fast. The chunks are spread over several
// translation units of at most `unit_statements` statements, which the compiler driver
// compiles in parallel (compiler.hpp).

#include <string>
#include <vector>

#include "core/ad/function.hpp"

namespace gaitopt::ad {

struct CodegenOptions {
  int chunk_size = 2000;          ///< statements per emitted C function
  int unit_statements = 30000;    ///< statements per translation unit (whole chunks)
};

/// Generated C in translation units to be compiled separately and linked into one library:
/// units[0] has the header comment, `gaitopt_kernel_hash` and the entry points; the others
/// hold the chunks they call.
struct GeneratedC {
  std::vector<std::string> units;
  std::size_t lines() const;
};

/// C code defining every function in `functions`, with a header comment naming what it was
/// generated from and its op counts, and `const char* gaitopt_kernel_hash(void)` returning
/// `hash` (used to detect a stale or corrupted cache entry).
GeneratedC generate_c(const std::string& origin, const std::string& hash,
                      const std::vector<const Function*>& functions,
                      const CodegenOptions& options = {});

}  // namespace gaitopt::ad
