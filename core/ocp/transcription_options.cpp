#include "core/ocp/transcription_options.hpp"

namespace gaitopt {

void TranscriptionOptions::visit(OptionVisitor& v) {
  v.option("scheme", scheme, "the collocation scheme");
  v.option("intervals", intervals, "mesh intervals N (at least 3 for predictive2d and tracking3d)",
           {.min = static_cast<double>(min_intervals), .max = 100000,
            .default_text = "the problem's: 25, 50 or 100 for pendulum (by size, as the seed "
                            "paper), 50 otherwise"});
}

}  // namespace gaitopt
