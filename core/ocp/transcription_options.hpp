#pragma once
// The spec's `transcription:` section: the collocation scheme and the mesh.

#include <array>

#include "core/common/options.hpp"

namespace gaitopt {

enum class TranscriptionScheme { kRadau3 };
template <>
struct EnumTable<TranscriptionScheme> {
  static constexpr std::array<EnumValue<TranscriptionScheme>, 1> values{{
      {TranscriptionScheme::kRadau3, "radau3",
       "3rd-order Radau direct collocation, implicit dynamics (docs/formulation.md §0.1)"},
  }};
};

struct TranscriptionOptions {
  TranscriptionScheme scheme = TranscriptionScheme::kRadau3;
  int intervals = 25;     ///< mesh intervals N; the problem sets the spec's default
  int min_intervals = 1;  ///< the problem's lower bound of `intervals` (not a key)

  void visit(OptionVisitor& v);
};

}  // namespace gaitopt
