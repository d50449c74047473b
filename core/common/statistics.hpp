#pragma once
// Summary statistics the reports share.

#include <vector>

namespace gaitopt {

/// Mean ± sample standard deviation (n − 1) of the finite values; n = how many (0: mean and
/// SD 0; one value: SD 0).
struct MeanSd {
  double mean = 0, sd = 0;
  int n = 0;
};
MeanSd mean_sd(const std::vector<double>& values);

}  // namespace gaitopt
