#include "core/solve/mumps_activity.hpp"

#include <optional>

namespace gaitopt {
namespace {

std::optional<MumpsInterposer>& registered() {
  static std::optional<MumpsInterposer> interposer;
  return interposer;
}

}  // namespace

void register_mumps_interposer(const MumpsInterposer& interposer) { registered() = interposer; }

const MumpsInterposer* mumps_interposer() {
  return registered() ? &*registered() : nullptr;
}

}  // namespace gaitopt
