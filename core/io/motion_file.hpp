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
  int degrees_line = 0;                    ///< its line (1-based), 0 when none
  int column(const std::string& name) const;  ///< -1 when absent
};

/// Throws gaitopt::Error naming the file and line for unreadable content.
MotionTable read_motion_table(const std::string& path);

/// Why the values of a table read in degrees look like radians, or "": every value of the
/// `rotational` columns it has (a model's rotational coordinates) within ±π while one of them
/// ranges over 0.2 or more. As degrees, no joint of such a motion moves more than 6.3°; a gait
/// trial in degrees spans tens (knee flexion about 60°), the same trial in radians about 1.
/// A nearly still motion (every range under 0.2) says nothing and is not flagged.
std::string radians_read_as_degrees(const MotionTable& t, const std::vector<std::string>& rotational);

/// radians_read_as_degrees as a warning (printed once, see core/common/warning.hpp) and, when
/// given, a note for the report; the message, or "".
std::string warn_if_radians_read_as_degrees(const MotionTable& t,
                                            const std::vector<std::string>& rotational,
                                            std::vector<std::string>* notes = nullptr);

}  // namespace gaitopt
