#include "core/ad/compiler.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/common/cpu_timer.hpp"
#include "core/common/error.hpp"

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

}  // namespace

std::string default_cache_dir() {
  if (const char* d = std::getenv("GAITOPT_CACHE_DIR"); d && *d) return d;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return (fs::path(x) / "gaitopt").string();
  if (const char* home = std::getenv("HOME"); home && *home) {
    return (fs::path(home) / ".cache" / "gaitopt").string();
  }
  return (fs::temp_directory_path() / "gaitopt-cache").string();
}

bool compiler_available(const std::string& compiler) {
  const std::string cmd = shell_quote(compiler) + " --version >/dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

CompiledLibrary::~CompiledLibrary() {
  if (handle_ != nullptr) dlclose(handle_);
}

void* CompiledLibrary::symbol(const std::string& name) const {
  void* p = dlsym(handle_, name.c_str());
  if (p == nullptr) throw InternalError(fmt::format("{}: no symbol {}", path_, name));
  return p;
}

std::shared_ptr<CompiledLibrary> compile_and_load(const std::string& source,
                                                  const std::string& hash,
                                                  const CompilerOptions& options) {
  const std::string cache = options.cache_dir.empty() ? default_cache_dir() : options.cache_dir;
  const fs::path dir =
      fs::path(cache) / "kernels" / (hash + "-" + fnv_hex(options.compiler + " " + options.flags));
  const fs::path so = dir / "kernel.so";
  if (void* h = load_if_valid(so, hash)) {
    return std::make_shared<CompiledLibrary>(h, so.string(), 0.0, true);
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
  return std::make_shared<CompiledLibrary>(h, so.string(), seconds, false);
}

}  // namespace gaitopt::ad
