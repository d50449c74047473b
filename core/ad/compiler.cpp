#include "core/ad/compiler.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/common/cpu_timer.hpp"
#include "core/common/error.hpp"

#ifdef GAITOPT_HAVE_LIBTCC
#include <libtcc.h>
#endif

namespace gaitopt::ad {
namespace fs = std::filesystem;

namespace {

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string fnv_hex(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

void write_atomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + fmt::format(".{}.tmp", getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw Error(fmt::format("{}: cannot write to the kernel cache", tmp.string()));
    out << text;
  }
  fs::rename(tmp, path);
}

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

std::shared_ptr<CompiledLibrary> compile_with_libtcc(const std::string& source) {
  const double t0 = wall_seconds();
  TCCState* s = tcc_new();
  std::string errors;
  tcc_set_error_func(s, &errors, collect_tcc_error);
  tcc_set_lib_path(s, GAITOPT_TCC_LIB_PATH);
  tcc_set_output_type(s, TCC_OUTPUT_MEMORY);
  if (tcc_compile_string(s, source.c_str()) != 0 || tcc_add_library(s, "m") != 0 ||
      tcc_relocate(s, TCC_RELOCATE_AUTO) < 0) {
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
  const std::string cmd = shell_quote(compiler) + " --version >/dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

std::shared_ptr<CompiledLibrary> compile_and_load(const std::string& source,
                                                  const std::string& hash,
                                                  const CompilerOptions& options) {
  if (options.compiler == kLibtcc) {
#ifdef GAITOPT_HAVE_LIBTCC
    return compile_with_libtcc(source);
#else
    throw Error("codegen.compiler: libtcc is unavailable: gaitopt was built without libtcc-dev");
#endif
  }
  const std::string cache = options.cache_dir.empty() ? default_cache_dir() : options.cache_dir;
  const fs::path dir =
      fs::path(cache) / "kernels" / (hash + "-" + fnv_hex(options.compiler + " " + options.flags));
  const fs::path so = dir / "kernel.so";
  if (void* h = load_if_valid(so, hash)) {
    return std::make_shared<DlLibrary>(h, so.string(), 0.0, true);
  }

  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    throw Error(fmt::format("{}: cannot create the kernel cache folder ({}); set "
                            "GAITOPT_CACHE_DIR or codegen.cache_dir",
                            dir.string(), ec.message()));
  }
  const fs::path c_file = dir / "kernel.c";
  write_atomically(c_file, source);
  const fs::path tmp_so = so.string() + fmt::format(".{}.tmp", getpid());
  const fs::path log = dir / fmt::format("compile.{}.log", getpid());
  const std::string cmd = fmt::format("{} {} -fPIC -shared -o {} {} -lm > {} 2>&1",
                                      shell_quote(options.compiler), options.flags,
                                      shell_quote(tmp_so.string()), shell_quote(c_file.string()),
                                      shell_quote(log.string()));
  const double t0 = wall_seconds();
  const int rc = std::system(cmd.c_str());
  const double seconds = wall_seconds() - t0;
  if (rc != 0) {
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    throw Error(fmt::format("compiling generated kernel {} failed ({}):\n{}", c_file.string(),
                            cmd, text.str().substr(0, 2000)));
  }
  fs::remove(log, ec);
  fs::rename(tmp_so, so);
  void* h = load_if_valid(so, hash);
  if (h == nullptr) {
    throw Error(fmt::format("{}: compiled kernel does not load: {}", so.string(),
                            dlerror() ? dlerror() : "hash mismatch"));
  }
  return std::make_shared<DlLibrary>(h, so.string(), seconds, false);
}

}  // namespace gaitopt::ad
