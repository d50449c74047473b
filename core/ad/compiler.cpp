#include "core/common/text_hash.hpp"
#include "core/ad/compiler.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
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
  v.option("flags", flags, "its flags");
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

// The library at `so`, if it loads and carries `hash`; else nullptr.
void* load_if_valid(const fs::path& so, const std::string& hash) {
  if (!fs::exists(so)) return nullptr;
  void* h = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (h == nullptr) return nullptr;
  using HashFn = const char* (*)();
  auto fn = reinterpret_cast<HashFn>(dlsym(h, "gaitopt_kernel_hash"));
  if (fn == nullptr || hash != fn()) {
    dlclose(h);
    return nullptr;
  }
  return h;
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

bool compiler_available(const std::string& compiler) {
  if (compiler == kLibtcc) return libtcc_available();
  const std::string cmd = shell_quoted(compiler) + " --version >/dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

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
  fs::path dir = fs::path(cache) / "kernels" / entry;
  fs::path so = dir / "kernel.so";
  if (void* h = load_if_valid(so, hash)) {
    return std::make_shared<DlLibrary>(h, so.string(), 0.0, true);
  }

  // One process compiles an entry; the others wait for its lock and load the result. flock
  // locks end with their process, so a killed compile never leaves the entry locked.
  std::error_code ec;
  // The lock file of an entry folder, created with the folder; -1 when it cannot be.
  auto open_lock = [&ec](const fs::path& entry_dir) {
    fs::create_directories(entry_dir, ec);
    return ec ? -1 : ::open((entry_dir / "lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  };
  CacheLock lock(open_lock(dir));
  if (!lock.valid()) {
    // A cache that cannot be written (read-only, full, not creatable): a private one.
    const fs::path private_cache = fs::temp_directory_path() / fmt::format("gaitopt-cache-{}", getpid());
    fmt::print(stderr, "gaitopt: warning: cannot write the kernel cache {} ({}); compiling into "
                       "the private cache {} for this run (set GAITOPT_CACHE_DIR or "
                       "codegen.cache_dir)\n",
               cache, ec ? ec.message() : std::string(std::strerror(errno)), private_cache.string());
    dir = private_cache / "kernels" / entry;
    so = dir / "kernel.so";
    lock = CacheLock(open_lock(dir));
    if (!lock.valid()) {
      throw Error(fmt::format("{}: cannot create a kernel cache folder; set GAITOPT_CACHE_DIR or "
                              "codegen.cache_dir", dir.string()));
    }
  }
  lock.acquire();
  if (void* h = load_if_valid(so, hash)) {  // compiled by another process meanwhile
    return std::make_shared<DlLibrary>(h, so.string(), 0.0, true);
  }
  // Sources and objects carry the process id until the library is renamed into place, so
  // concurrent first runs never read each other's half-written files.
  const std::string tag = fmt::format("{}", getpid());
  std::vector<fs::path> sources, objects;
  for (std::size_t i = 0; i < code.units.size(); ++i) {
    const std::string stem = i == 0 ? "kernel" : fmt::format("kernel_{}", i);
    sources.push_back(dir / (stem + ".c"));
    objects.push_back(dir / fmt::format("{}.{}.o", stem, tag));
    write_file_atomically(sources.back().string(), code.units[i]);
  }
  const fs::path tmp_so = so.string() + fmt::format(".{}.tmp", tag);
  // Called from several threads; a stop request ends the compiler (Interrupted below).
  auto run = [](const std::string& cmd, const fs::path& log) {
    std::error_code ignored;
    fs::remove(log, ignored);
    const CommandResult r = run_command(cmd, log.string(), true);
    if (r.exit_code == 0 || r.stopped) {
      fs::remove(log, ignored);
      return std::string();
    }
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    return fmt::format("{}\n{}", cmd, text.str().substr(0, 2000));
  };
  const std::string cc = shell_quoted(options.compiler) + " " + options.flags + " -fPIC";
  const double t0 = wall_seconds();
  std::string failure;
  if (code.units.size() == 1) {
    failure = run(fmt::format("{} -shared -o {} {} -lm", cc, shell_quoted(tmp_so.string()),
                              shell_quoted(sources[0].string())),
                  dir / fmt::format("compile.{}.log", tag));
  } else {
    // One compiler process per unit, `jobs` at a time, then one link.
    const int jobs = options.jobs > 0 ? options.jobs
                                      : std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::string> failures(code.units.size());
    std::atomic<std::size_t> next{0};
    std::vector<std::thread> workers;
    for (int j = 0; j < std::min<int>(jobs, static_cast<int>(code.units.size())); ++j) {
      workers.emplace_back([&] {
        for (std::size_t i = next++; i < code.units.size() && !stop_requested(); i = next++) {
          failures[i] = run(fmt::format("{} -c -o {} {}", cc, shell_quoted(objects[i].string()),
                                        shell_quoted(sources[i].string())),
                            dir / fmt::format("compile_{}.{}.log", i, tag));
        }
      });
    }
    for (std::thread& w : workers) w.join();
    for (const std::string& f : failures) {
      if (failure.empty()) failure = f;
    }
    if (failure.empty() && !stop_requested()) {
      std::string link = fmt::format("{} -shared -o {}", cc, shell_quoted(tmp_so.string()));
      for (const fs::path& o : objects) link += " " + shell_quoted(o.string());
      failure = run(link + " -lm", dir / fmt::format("link.{}.log", tag));
    }
    for (const fs::path& o : objects) fs::remove(o, ec);
  }
  const double seconds = wall_seconds() - t0;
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
  fs::rename(tmp_so, so);
  void* h = load_if_valid(so, hash);
  if (h == nullptr) {
    throw Error(fmt::format("{}: compiled kernel does not load: {}", so.string(),
                            dlerror() ? dlerror() : "hash mismatch"));
  }
  return std::make_shared<DlLibrary>(h, so.string(), seconds, false);
}

}  // namespace gaitopt::ad
