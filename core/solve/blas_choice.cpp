#include "core/solve/blas_choice.hpp"

#include <dlfcn.h>
#include <link.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>

#include "core/common/error.hpp"

namespace gaitopt {
namespace fs = std::filesystem;
namespace {

// The file of the first loaded shared object whose name contains `needle` ("" if none).
std::string loaded_object(const char* needle) {
  struct Search {
    const char* needle;
    std::string found;
  } search{needle, {}};
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* data) {
        auto* s = static_cast<Search*>(data);
        if (info->dlpi_name != nullptr && std::strstr(info->dlpi_name, s->needle) != nullptr) {
          s->found = info->dlpi_name;
          return 1;
        }
        return 0;
      },
      &search);
  return search.found;
}

std::string resolved(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::canonical(path, ec);
  return ec ? path : p.string();
}

// Debian's multiarch library folder, e.g. /usr/lib/x86_64-linux-gnu.
fs::path multiarch_folder() {
  const std::string blas = loaded_object("libblas.so");
  if (!blas.empty()) return fs::path(resolved(blas)).parent_path().parent_path();
  return "/usr/lib/x86_64-linux-gnu";
}

}  // namespace

BlasLibrary loaded_blas() {
  BlasLibrary b;
  std::string file = loaded_object("libblas.so");
  if (file.empty()) file = loaded_object("libopenblas");
  b.path = file.empty() ? "(no BLAS loaded)" : resolved(file);
  // OpenBLAS and BLIS answer to their own entry points; the reference BLAS has neither.
  using ConfigFunction = char* (*)();
  using ThreadsFunction = int (*)();
  if (auto* config = reinterpret_cast<ConfigFunction>(dlsym(RTLD_DEFAULT, "openblas_get_config"))) {
    b.family = "openblas";
    const std::string kind = b.path.find("pthread") != std::string::npos  ? "pthreads"
                             : b.path.find("openmp") != std::string::npos ? "OpenMP"
                                                                          : "serial";
    b.name = fmt::format("{} ({})", config(), kind);
    if (auto* threads =
            reinterpret_cast<ThreadsFunction>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"))) {
      b.threads = threads();
    }
  } else if (dlsym(RTLD_DEFAULT, "bli_info_get_version_str") != nullptr) {
    b.family = "blis";
    b.name = "BLIS";
  } else if (b.path.find("/blas/") != std::string::npos) {
    b.family = "reference";
    b.name = "reference BLAS (Netlib)";
  } else {
    b.family = "unknown";
    b.name = "unknown BLAS";
  }
  return b;
}

bool blas_choice_met(BlasChoice choice, const BlasLibrary& loaded) {
  return choice == BlasChoice::kSystem || enum_name(choice) == loaded.family;
}

std::vector<std::string> blas_folders(BlasChoice choice, const std::string& where) {
  const fs::path lib = multiarch_folder();
  std::vector<std::string> folders;
  std::string package;
  if (choice == BlasChoice::kReference) {
    folders = {(lib / "blas").string(), (lib / "lapack").string()};
    package = "libblas3 liblapack3";
  } else if (choice == BlasChoice::kOpenblas) {
    folders = {(lib / "openblas-serial").string()};
    package = "libopenblas0-serial";
  } else {
    return {};
  }
  for (const std::string& f : folders) {
    std::error_code ec;
    if (!fs::exists(fs::path(f) / "libblas.so.3", ec) &&
        !fs::exists(fs::path(f) / "liblapack.so.3", ec)) {
      throw Error(fmt::format(
          "{}: '{}' needs Debian's {} ({} has no libblas.so.3); install it with "
          "'apt-get install {}', or use blas: system (the library the system selects)",
          where, enum_name(choice), package, f, package));
    }
  }
  return folders;
}

}  // namespace gaitopt
