#pragma once
// Reading tables of named columns: OpenSim storage/motion files (.mot/.sto: a header ending
// in `endheader`, tab- or space-separated) and CSV files with a header line.

#include <string>
#include <vector>

namespace gaitopt {

struct MotionTable {
  std::string file;
  std::vector<std::string> columns;        ///< e.g. time, pelvis_tilt, …
  std::vector<std::vector<double>> rows;
  bool in_degrees = false;                 ///< the header's inDegrees=yes
  bool degrees_declared = false;           ///< the header has an inDegrees line
  int column(const std::string& name) const;  ///< -1 when absent
};

/// Throws gaitopt::Error naming the file and line for unreadable content.
MotionTable read_motion_table(const std::string& path);

}  // namespace gaitopt
