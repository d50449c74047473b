#pragma once
// `gaitopt eval-paths`: muscle–tendon lengths and moment arms at given coordinate values, from
// the path geometry or from fitted surrogates — the check users need on a fit.

#include <string>
#include <vector>

#include "core/io/motion_file.hpp"
#include "core/io/model_file.hpp"
#include "core/muscle/surrogate.hpp"

namespace gaitopt {

struct PathTable {
  std::vector<std::string> columns;  ///< lmt_<muscle> [m], ma_<muscle>_<coordinate> [m]
  std::vector<std::vector<double>> rows;
};

/// One row per input row. Coordinates not in `input` stay at their defaults; rotational ones
/// are converted from degrees when the file says inDegrees=yes. Moment-arm columns: the
/// surrogate's coordinates, or (geometry) every non-base coordinate with a nonzero moment arm
/// in some row. With surrogates, every muscle must have one.
PathTable evaluate_paths(const ModelFile& model, const MotionTable& input,
                         const std::vector<MuscleSurrogate>* surrogates);

void write_path_table_csv(const std::string& path, const PathTable& table);

}  // namespace gaitopt
