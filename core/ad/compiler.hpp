#pragma once
// Compiling generated C at run time and loading it, with a cache keyed by the code's hash.
//
// Layout: <cache>/kernels/<hash>-<flags hash>/{kernel.c, kernel_<i>.c, kernel.so}. The
// translation units of a kernel compile in parallel (one compiler process per unit, at most
// `jobs` at a time) and link into kernel.so. Files are written under temporary names and
// renamed, so parallel runs can share a cache. A cached library is loaded only when its
// fingerprint proves it the one that was written and its embedded hash matches; otherwise it
// is rebuilt (core/ad/kernel_cache.hpp). The compiler runs from an argument vector, never a
// shell.

#include <memory>
#include <string>
#include <vector>

#include "core/ad/codegen.hpp"
#include "core/common/options.hpp"

namespace gaitopt::ad {

/// The spec's `codegen:` section, and how many compilers run at a time.
struct CompilerOptions {
  std::string compiler = "cc";
  std::string flags = "-O1";  ///< gcc -O1: the best compile/run trade-off measured here
  std::string cache_dir;      ///< "" = default_cache_dir()
  int jobs = 0;               ///< compiler processes at a time; 0 = the number of cores (not a key)

  void visit(OptionVisitor& v);
};

/// The words of `codegen.flags`, split on blanks; each becomes one argument of the compiler.
std::vector<std::string> compiler_flag_words(const std::string& flags);

/// Why `flags` cannot be compiler flags ("" when they can): a flag is made of letters, digits
/// and - _ = + , . / : @ %; anything a shell would read (quotes, $, `, ;, |, &, <, >,
/// parentheses, a newline …) is refused, though no flag is ever run by a shell.
std::string compiler_flags_problem(const std::string& flags);

/// GAITOPT_CACHE_DIR, else $XDG_CACHE_HOME/gaitopt, else ~/.cache/gaitopt.
std::string default_cache_dir();

/// True when `compiler` runs (`compiler --version`).
bool compiler_available(const std::string& compiler);

/// Compiled code: a shared library from the cache, or code compiled in memory by libtcc.
class CompiledLibrary {
 public:
  CompiledLibrary(std::string path, double compile_seconds, bool from_cache)
      : path_(std::move(path)), compile_seconds_(compile_seconds), from_cache_(from_cache) {}
  virtual ~CompiledLibrary() = default;
  CompiledLibrary(const CompiledLibrary&) = delete;
  CompiledLibrary& operator=(const CompiledLibrary&) = delete;

  /// The address of an exported symbol; throws InternalError when absent.
  virtual void* symbol(const std::string& name) const = 0;
  const std::string& path() const { return path_; }
  double compile_seconds() const { return compile_seconds_; }
  bool from_cache() const { return from_cache_; }

 private:
  std::string path_;
  double compile_seconds_;
  bool from_cache_;
};

/// The compiler name that selects in-memory compilation with libtcc (no files, no cache).
inline constexpr const char* kLibtcc = "libtcc";
/// True when gaitopt was built with libtcc.
bool libtcc_available();

/// Loads the library for `code` from the cache, compiling it first when absent or corrupt
/// (or compiles it in memory when options.compiler is kLibtcc). `hash` identifies the code
/// (its graph hash); throws gaitopt::Error when compiling fails.
std::shared_ptr<CompiledLibrary> compile_and_load(const GeneratedC& code,
                                                  const std::string& hash,
                                                  const CompilerOptions& options);

}  // namespace gaitopt::ad
