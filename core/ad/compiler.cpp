#include "core/common/text_hash.hpp"
#include "core/ad/compiler.hpp"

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

// An exclusive flock on a cache entry's lock file, held until destruction; waiting for it
// gives way to a stop request.
class CacheLock {
 public:
  explicit CacheLock(int fd) : fd_(fd) {}
  CacheLock(const CacheLock&) = delete;
  CacheLock(CacheLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  CacheLock& operator=(CacheLock&& other) noexcept {
    release();
    fd_ = other.fd_;
    other.fd_ = -1;
    return *this;
  }
  ~CacheLock() { release(); }
  bool valid() const { return fd_ >= 0; }
  void acquire() {
    while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      if (errno != EWOULDBLOCK && errno != EINTR) return;  // no locking here: go on unlocked
      if (stop_requested()) throw Interrupted("waiting for another process compiling a kernel");
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }

 private:
  void release() {
    if (fd_ >= 0) ::close(fd_);  // closing releases the lock
    fd_ = -1;
  }
  int fd_;
};

// A cache entry's library, loaded, or why it was not.
struct Loaded {
  void* handle = nullptr;
  std::string why_not;  ///< when handle is null
};

// The library at `so`, if it loads and carries `hash`.
Loaded load_if_valid(const fs::path& so, const std::string& hash) {
  std::error_code ec;
  if (!fs::exists(so, ec)) return {nullptr, "no library"};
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

// A locked cache entry: its folder and library, and the lock that makes this process the one
// that compiles it. One process compiles an entry; the others wait for its lock and load the
// result. flock locks end with their process, so a killed compile never leaves it locked.
struct LockedEntry {
  fs::path dir, so;
  CacheLock lock{-1};
};

// The lock file of an entry folder, created with the folder; -1 when it cannot be.
int open_lock(const fs::path& entry_dir, std::error_code& ec) {
  fs::create_directories(entry_dir, ec);
  return ec ? -1 : ::open((entry_dir / "lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
}

// The entry `entry` of `cache`, or of a private cache when `cache` cannot be written
// (read-only, full, not creatable), locked.
LockedEntry lock_entry(const std::string& cache, const std::string& entry) {
  LockedEntry e;
  e.dir = fs::path(cache) / "kernels" / entry;
  e.so = e.dir / "kernel.so";
  std::error_code ec;
  e.lock = CacheLock(open_lock(e.dir, ec));
  if (!e.lock.valid()) {
    const fs::path private_cache = fs::temp_directory_path() / fmt::format("gaitopt-cache-{}", getpid());
    fmt::print(stderr, "gaitopt: warning: cannot write the kernel cache {} ({}); compiling into "
                       "the private cache {} for this run (set GAITOPT_CACHE_DIR or "
                       "codegen.cache_dir)\n",
               cache, ec ? ec.message() : std::string(std::strerror(errno)), private_cache.string());
    e.dir = private_cache / "kernels" / entry;
    e.so = e.dir / "kernel.so";
    e.lock = CacheLock(open_lock(e.dir, ec));
    if (!e.lock.valid()) {
      throw Error(fmt::format("{}: cannot create a kernel cache folder; set GAITOPT_CACHE_DIR or "
                              "codegen.cache_dir", e.dir.string()));
    }
  }
  e.lock.acquire();
  return e;
}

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
  const std::string cache = options.cache_dir.empty() ? default_cache_dir() : options.cache_dir;
  const std::string entry = hash + "-" + fnv1a_hex(options.compiler + " " + options.flags);
  const fs::path cached = fs::path(cache) / "kernels" / entry / "kernel.so";
  if (void* h = load_if_valid(cached, hash).handle) {
    return std::make_shared<DlLibrary>(h, cached.string(), 0.0, true);
  }
  const LockedEntry e = lock_entry(cache, entry);
  if (void* h = load_if_valid(e.so, hash).handle) {  // compiled by another process meanwhile
    return std::make_shared<DlLibrary>(h, e.so.string(), 0.0, true);
  }

  const std::string tag = fmt::format("{}", getpid());
  std::vector<fs::path> sources;
  for (std::size_t i = 0; i < code.units.size(); ++i) {
    const std::string stem = i == 0 ? "kernel" : fmt::format("kernel_{}", i);
    sources.push_back(e.dir / (stem + ".c"));
    write_file_atomically(sources.back().string(), code.units[i]);
  }
  const fs::path tmp_so = e.so.string() + fmt::format(".{}.tmp", tag);
  if (const std::string why = compiler_flags_problem(options.flags); !why.empty()) {
    throw Error("codegen.flags: " + why);
  }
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
  if (!failure.empty()) {
    throw Error(fmt::format("compiling generated kernel {} failed:\n{}", sources[0].string(), failure));
  }
  if (!fs::exists(tmp_so)) {
    throw Error(fmt::format("the C compiler '{}' reported success but wrote no library {} "
                            "(codegen.compiler must accept cc's -c, -o, -shared and -fPIC)",
                            options.compiler, tmp_so.string()));
  }
  fs::rename(tmp_so, e.so);
  const Loaded loaded = load_if_valid(e.so, hash);
  if (loaded.handle == nullptr) {
    throw Error(fmt::format("{}: the compiled kernel does not load: {}", e.so.string(), loaded.why_not));
  }
  return std::make_shared<DlLibrary>(loaded.handle, e.so.string(), seconds, false);
}

}  // namespace gaitopt::ad
