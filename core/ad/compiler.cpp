#include "core/common/text_hash.hpp"
#include "core/ad/compiler.hpp"
#include "core/ad/kernel_cache.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cctype>
#include <cstring>
#include <string_view>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <thread>
#include <fstream>
#include <sstream>

#include "core/common/cpu_timer.hpp"
#include "core/common/atomic_file.hpp"
#include "core/common/error.hpp"
#include "core/common/stop_request.hpp"
#include "core/common/subprocess.hpp"

#ifdef GAITOPT_HAVE_LIBTCC
#include <libtcc.h>
#endif

namespace gaitopt::ad {

void CompilerOptions::visit(OptionVisitor& v) {
  v.option("compiler", compiler,
           "the C compiler of derivatives: codegen (cc, a path, or libtcc: in memory)");
  v.option("flags", flags, "its flags, one argument per word (no shell reads them)");
  v.check(compiler_flags_problem(flags).empty(), "flags",
          [&] { return compiler_flags_problem(flags); });
  v.option("cache_dir", cache_dir, "where compiled kernels are kept",
           {.default_text = "GAITOPT_CACHE_DIR, else $XDG_CACHE_HOME/gaitopt, else ~/.cache/gaitopt",
            .path = true,
            .empty_text = "default"});
}

namespace fs = std::filesystem;

namespace {

// A cache entry's library, loaded, or why it was not.
struct Loaded {
  void* handle = nullptr;
  std::string why_not;  ///< when handle is null
};

// The library at `so`, if its fingerprint proves it the one written (core/ad/kernel_cache.hpp),
// it loads and it carries `hash`.
Loaded load_if_valid(const fs::path& so, const std::string& hash) {
  if (std::string why = library_problem(so); !why.empty()) return {nullptr, why};
  void* h = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (h == nullptr) {
    const char* why = dlerror();  // read once: a second call returns null
    return {nullptr, why != nullptr ? why : "dlopen failed"};
  }
  using HashFn = const char* (*)();
  auto fn = reinterpret_cast<HashFn>(dlsym(h, "gaitopt_kernel_hash"));
  if (fn == nullptr || hash != fn()) {
    const std::string why = fn == nullptr ? std::string("it has no gaitopt_kernel_hash")
                                          : fmt::format("it is of kernel {}, not {}", fn(), hash);
    dlclose(h);
    return {nullptr, why};
  }
  return {h, ""};
}

class DlLibrary : public CompiledLibrary {
 public:
  DlLibrary(void* handle, std::string path, double seconds, bool from_cache)
      : CompiledLibrary(std::move(path), seconds, from_cache), handle_(handle) {}
  ~DlLibrary() override { dlclose(handle_); }
  void* symbol(const std::string& name) const override {
    void* p = dlsym(handle_, name.c_str());
    if (p == nullptr) throw InternalError(fmt::format("{}: no symbol {}", path(), name));
    return p;
  }

 private:
  void* handle_;
};

#ifdef GAITOPT_HAVE_LIBTCC
class TccLibrary : public CompiledLibrary {
 public:
  TccLibrary(TCCState* state, double seconds)
      : CompiledLibrary("(in memory, libtcc)", seconds, false), state_(state) {}
  ~TccLibrary() override { tcc_delete(state_); }
  void* symbol(const std::string& name) const override {
    void* p = tcc_get_symbol(state_, name.c_str());
    if (p == nullptr) throw InternalError(fmt::format("libtcc: no symbol {}", name));
    return p;
  }

 private:
  TCCState* state_;
};

void collect_tcc_error(void* opaque, const char* message) {
  *static_cast<std::string*>(opaque) += std::string(message) + "\n";
}

std::shared_ptr<CompiledLibrary> compile_with_libtcc(const GeneratedC& code) {
  const double t0 = wall_seconds();
  TCCState* s = tcc_new();
  std::string errors;
  tcc_set_error_func(s, &errors, collect_tcc_error);
  tcc_set_lib_path(s, GAITOPT_TCC_LIB_PATH);
  tcc_set_output_type(s, TCC_OUTPUT_MEMORY);
  bool ok = true;
  for (const std::string& unit : code.units) ok = ok && tcc_compile_string(s, unit.c_str()) == 0;
  if (!ok || tcc_add_library(s, "m") != 0 || tcc_relocate(s, TCC_RELOCATE_AUTO) < 0) {
    tcc_delete(s);
    throw Error(fmt::format("compiling a generated kernel with libtcc failed:\n{}",
                            errors.substr(0, 2000)));
  }
  return std::make_shared<TccLibrary>(s, wall_seconds() - t0);
}
#endif

}  // namespace

bool libtcc_available() {
#ifdef GAITOPT_HAVE_LIBTCC
  return true;
#else
  return false;
#endif
}

std::string default_cache_dir() {
  if (const char* d = std::getenv("GAITOPT_CACHE_DIR"); d && *d) return d;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return (fs::path(x) / "gaitopt").string();
  if (const char* home = std::getenv("HOME"); home && *home) {
    return (fs::path(home) / ".cache" / "gaitopt").string();
  }
  return (fs::temp_directory_path() / "gaitopt-cache").string();
}

std::vector<std::string> compiler_flag_words(const std::string& flags) {
  std::vector<std::string> words;
  std::string word;
  for (char c : flags) {
    if (c == ' ' || c == '\t') {
      if (!word.empty()) words.push_back(word);
      word.clear();
    } else {
      word += c;
    }
  }
  if (!word.empty()) words.push_back(word);
  return words;
}

std::string compiler_flags_problem(const std::string& flags) {
  for (char c : flags) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == ' ' || c == '\t' ||
                    std::string_view("-_=+,./:@%").find(c) != std::string_view::npos;
    if (!ok) {
      const std::string shown = c == '\n' ? std::string("a newline")
                                : std::isprint(static_cast<unsigned char>(c)) ? fmt::format("'{}'", c)
                                                                              : fmt::format("byte {}", static_cast<int>(static_cast<unsigned char>(c)));
      return fmt::format("got '{}'; compiler flags are words of letters, digits and - _ = + , . / "
                         ": @ % separated by blanks, and {} is none of these",
                         flags, shown);
    }
  }
  return "";
}

bool compiler_available(const std::string& compiler) {
  if (compiler == kLibtcc) return libtcc_available();
  return run_command({compiler, "--version"}, "", false).exit_code == 0;
}

namespace {

// Runs one compiler command, its output in `log`; "" when it succeeded or was stopped, else
// the command and the start of its output. Called from several threads; a stop request ends
// the compiler.
std::string run_compiler(const std::vector<std::string>& argv, const fs::path& log) {
  std::error_code ignored;
  fs::remove(log, ignored);
  const CommandResult r = run_command(argv, log.string(), true);
  if (r.exit_code == 0 || r.stopped) {
    fs::remove(log, ignored);
    return std::string();
  }
  std::string command;
  for (const std::string& a : argv) command += (command.empty() ? "" : " ") + shell_quoted(a);
  if (!r.started) return fmt::format("{}\ncould not be started: {}", command, std::strerror(errno));
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  return fmt::format("{}\n{}", command, text.str().substr(0, 2000));
}

// The compiler, its flags and -fPIC, then `rest`.
std::vector<std::string> compiler_command(const std::vector<std::string>& cc,
                                          std::initializer_list<std::string> rest) {
  std::vector<std::string> argv = cc;
  argv.insert(argv.end(), rest.begin(), rest.end());
  return argv;
}

// Compiles the sources into the shared library `so`: one unit directly, several in parallel
// (one compiler process per unit, `jobs` at a time) and then linked. Files carry `tag` (the
// process id) until the library is renamed into place, so concurrent first runs never read
// each other's half-written files. Returns the first failure ("" on success).
std::string build_library(const std::vector<fs::path>& sources, const std::vector<std::string>& cc,
                          const fs::path& dir, const std::string& tag, int jobs,
                          const fs::path& so) {
  if (sources.size() == 1) {
    return run_compiler(compiler_command(cc, {"-shared", "-o", so.string(), sources[0].string(), "-lm"}),
                        dir / fmt::format("compile.{}.log", tag));
  }
  std::vector<fs::path> objects;
  for (const fs::path& source : sources) {
    objects.push_back(dir / fmt::format("{}.{}.o", source.stem().string(), tag));
  }
  std::vector<std::string> failures(sources.size());
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> workers;
  for (int j = 0; j < std::min<int>(jobs, static_cast<int>(sources.size())); ++j) {
    workers.emplace_back([&] {
      for (std::size_t i = next++; i < sources.size() && !stop_requested(); i = next++) {
        failures[i] = run_compiler(compiler_command(cc, {"-c", "-o", objects[i].string(), sources[i].string()}),
                                   dir / fmt::format("compile_{}.{}.log", i, tag));
      }
    });
  }
  for (std::thread& w : workers) w.join();
  std::string failure;
  for (const std::string& f : failures) {
    if (failure.empty()) failure = f;
  }
  if (failure.empty() && !stop_requested()) {
    std::vector<std::string> link = compiler_command(cc, {"-shared", "-o", so.string()});
    for (const fs::path& o : objects) link.push_back(o.string());
    link.push_back("-lm");
    failure = run_compiler(link, dir / fmt::format("link.{}.log", tag));
  }
  std::error_code ec;
  for (const fs::path& o : objects) fs::remove(o, ec);
  return failure;
}

}  // namespace

namespace {

// Builds entry `e`'s library from `code` and puts it in place with its fingerprint. Returns the
// compile's wall seconds; throws gaitopt::Error (Interrupted on a stop request). A failure that
// looks like the folder's, not the code's (no space, unwritable, removed meanwhile) is a
// CacheFolderFailure, so that the caller can try the private cache.
struct CacheFolderFailure : Error {
  using Error::Error;
};

bool looks_like_the_folders(const std::string& failure) {
  // run_compiler's failure is the command's line, then what the compiler said; nothing said
  // means its log could not be written either.
  const auto said = failure.find('\n');
  const bool silent = said == std::string::npos ||
                      failure.find_first_not_of(" \t\r\n", said) == std::string::npos;
  return silent || failure.find("No space left on device") != std::string::npos ||
         failure.find("Disk quota exceeded") != std::string::npos ||
         failure.find("Read-only file system") != std::string::npos;
}

// GCC's and Clang's words when an allocation of theirs fails (under ulimit -v, a cgroup limit).
bool compiler_ran_out_of_memory(const std::string& failure) {
  return failure.find("virtual memory exhausted") != std::string::npos ||
         failure.find("Cannot allocate memory") != std::string::npos ||
         failure.find("out of memory") != std::string::npos;
}

double build_entry(const GeneratedC& code, const CompilerOptions& options, const LockedEntry& e) {
  const std::string tag = fmt::format("{}", getpid());
  std::vector<fs::path> sources;
  try {
    for (std::size_t i = 0; i < code.units.size(); ++i) {
      const std::string stem = i == 0 ? "kernel" : fmt::format("kernel_{}", i);
      sources.push_back(e.dir / (stem + ".c"));
      write_file_atomically(sources.back().string(), code.units[i]);
    }
  } catch (const Error& failed) {
    throw CacheFolderFailure(failed.what());
  }
  const fs::path tmp_so = e.so.string() + fmt::format(".{}.tmp", tag);
  std::vector<std::string> cc{options.compiler};
  for (const std::string& f : compiler_flag_words(options.flags)) cc.push_back(f);
  cc.push_back("-fPIC");
  const int jobs = options.jobs > 0 ? options.jobs
                                    : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const double t0 = wall_seconds();
  const std::string failure = build_library(sources, cc, e.dir, tag, jobs, tmp_so);
  const double seconds = wall_seconds() - t0;
  std::error_code ec;
  if (stop_requested()) {  // a compiler run_command ended, or units never started
    fs::remove(tmp_so, ec);
    throw Interrupted("compiling a kernel");
  }
  if (!fs::is_directory(e.dir, ec)) {
    throw CacheFolderFailure(fmt::format("the kernel cache folder {} was removed while the kernel "
                                         "compiled", e.dir.string()));
  }
  if (!failure.empty() && compiler_ran_out_of_memory(failure)) {
    throw Error(fmt::format("out of memory: the C compiler could not allocate the memory to compile "
                            "kernel {} (give gaitopt more memory: ulimit -v, Slurm --mem; once "
                            "compiled, a kernel is cached):\n{}",
                            sources[0].string(), failure));
  }
  if (!failure.empty()) {
    const std::string message =
        fmt::format("compiling generated kernel {} failed:\n{}", sources[0].string(), failure);
    if (looks_like_the_folders(failure)) throw CacheFolderFailure(message);
    throw Error(message);
  }
  if (!fs::exists(tmp_so, ec)) {
    throw Error(fmt::format("the C compiler '{}' reported success but wrote no library {} "
                            "(codegen.compiler must accept cc's -c, -o, -shared and -fPIC)",
                            options.compiler, tmp_so.string()));
  }
  try {
    write_fingerprint(tmp_so, e.so);
  } catch (const Error& failed) {
    fs::remove(tmp_so, ec);
    throw CacheFolderFailure(failed.what());
  }
  if (fs::is_directory(fs::symlink_status(e.so, ec))) {
    fs::remove(tmp_so, ec);
    throw Error(fmt::format("{} is a folder, not a library: remove it (it is gaitopt's kernel "
                            "cache) and run again", e.so.string()));
  }
  fs::rename(tmp_so, e.so, ec);
  if (ec) throw CacheFolderFailure(fmt::format("{}: cannot put the library in place: {}", e.so.string(), ec.message()));
  return seconds;
}

}  // namespace

std::shared_ptr<CompiledLibrary> compile_and_load(const GeneratedC& code,
                                                  const std::string& hash,
                                                  const CompilerOptions& options) {
  GAITOPT_ASSERT(!code.units.empty(), "generated code without units");
  if (options.compiler == kLibtcc) {
#ifdef GAITOPT_HAVE_LIBTCC
    return compile_with_libtcc(code);
#else
    throw Error("codegen.compiler: libtcc is unavailable: gaitopt was built without libtcc-dev");
#endif
  }
  if (const std::string why = compiler_flags_problem(options.flags); !why.empty()) {
    throw Error("codegen.flags: " + why);
  }
  const std::string cache = options.cache_dir.empty() ? default_cache_dir() : options.cache_dir;
  const std::string entry = hash + "-" + fnv1a_hex(options.compiler + " " + options.flags);
  const fs::path cached = fs::path(cache) / "kernels" / entry / "kernel.so";
  if (cache_entry_problem(cache, entry).empty()) {
    if (void* h = load_if_valid(cached, hash).handle) {
      return std::make_shared<DlLibrary>(h, cached.string(), 0.0, true);
    }
  }
  LockedEntry e = lock_entry(cache, entry);
  const Loaded again = load_if_valid(e.so, hash);  // compiled by another process meanwhile?
  if (again.handle != nullptr) return std::make_shared<DlLibrary>(again.handle, e.so.string(), 0.0, true);
  std::error_code ec;
  if (fs::exists(fs::symlink_status(e.so, ec)) && !fs::is_directory(fs::symlink_status(e.so, ec))) {
    std::fprintf(stderr, "gaitopt: warning: the cached kernel %s is not used (%s); compiling it "
                         "again\n", e.so.c_str(), again.why_not.c_str());
    fs::remove(e.so, ec);
  }
  double seconds = 0;
  try {
    seconds = build_entry(code, options, e);
  } catch (const CacheFolderFailure& failed) {
    if (e.is_private) throw Error(failed.what());
    std::fprintf(stderr, "gaitopt: warning: the kernel could not be built in the cache %s (%s); "
                         "compiling into the private cache for this run\n",
                 cache.c_str(), failed.what());
    e = lock_private_entry(entry);
    seconds = build_entry(code, options, e);
  }
  const Loaded loaded = load_if_valid(e.so, hash);
  if (loaded.handle == nullptr) {
    throw Error(fmt::format("{}: the compiled kernel does not load: {}", e.so.string(), loaded.why_not));
  }
  return std::make_shared<DlLibrary>(loaded.handle, e.so.string(), seconds, false);
}

}  // namespace gaitopt::ad
