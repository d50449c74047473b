#include "core/report/trajectory_files.hpp"

#include <sstream>

#include "core/common/atomic_file.hpp"

namespace gaitopt {

void write_solution_csv(const std::string& path, const OcpDescription& d, const Trajectory& t) {
  std::ostringstream out;
  out.precision(12);
  out << "time [s]";
  for (int i = 0; i < d.nx; ++i) out << ',' << d.state_names[i] << " [" << d.state_units[i] << ']';
  for (int i = 0; i < d.nu; ++i) {
    out << ',' << d.control_names[i] << " [" << d.control_units[i] << ']';
  }
  out << '\n';
  for (std::size_t r = 0; r < t.time.size(); ++r) {
    out << t.time[r];
    for (double v : t.states[r]) out << ',' << v;
    for (double v : t.controls[r]) out << ',' << v;
    out << '\n';
  }
  write_file_atomically(path, out.str());
}

void write_mot(const std::string& path, const std::string& title, const std::vector<double>& time,
               const std::vector<MotColumn>& columns, bool in_degrees) {
  std::ostringstream out;
  out.precision(12);
  out << title << "\nversion=1\nnRows=" << time.size() << "\nnColumns=" << columns.size() + 1
      << "\ninDegrees=" << (in_degrees ? "yes" : "no") << "\nendheader\ntime";
  for (const auto& c : columns) out << '\t' << c.name;
  out << '\n';
  for (std::size_t r = 0; r < time.size(); ++r) {
    out << time[r];
    for (const auto& c : columns) out << '\t' << c.values[r];
    out << '\n';
  }
  write_file_atomically(path, out.str());
}

}  // namespace gaitopt
