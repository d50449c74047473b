#include "core/problems/musculoskeletal/musculoskeletal_files.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/report/trajectory_files.hpp"

namespace gaitopt {

void write_coordinates_mot(const std::string& path, const MusculoskeletalDynamics& dyn,
                           const std::vector<double>& time,
                           const std::vector<std::vector<double>>& q) {
  const MultibodyModel& model = dyn.model().model;
  std::vector<MotColumn> columns;
  for (std::size_t c = 0; c < model.coordinates.size(); ++c) {
    const Coordinate& coord = model.coordinates[c];
    const double unit = coord.rotational ? 180.0 / M_PI : 1.0;
    MotColumn col{coord.name, {}};
    const int k = dyn.dof_of(static_cast<int>(c));
    for (const auto& row : q) col.values.push_back((k >= 0 ? row[k] : coord.default_value) * unit);
    columns.push_back(std::move(col));
  }
  write_mot(path, "motion", time, columns, true);
}

void write_ground_reactions_mot(const std::string& path, const Feet& feet,
                                const std::vector<double>& time,
                                const std::vector<std::vector<FootLoad>>& loads) {
  std::vector<MotColumn> columns;
  const char* axes[] = {"x", "y", "z"};
  auto column = [&](const std::string& name, auto value) {
    MotColumn c{name, {}};
    for (const auto& row : loads) c.values.push_back(value(row));
    columns.push_back(std::move(c));
  };
  for (int f = 0; f < feet.size(); ++f) {
    for (int a = 0; a < 3; ++a) {
      column(fmt::format("ground_force_{}_v{}", feet.sides[f], axes[a]),
             [&](const std::vector<FootLoad>& row) { return row[f].force[a]; });
    }
    for (int a = 0; a < 3; ++a) {
      column(fmt::format("ground_force_{}_p{}", feet.sides[f], axes[a]),
             [&](const std::vector<FootLoad>& row) { return row[f].cop[a]; });
    }
  }
  for (int f = 0; f < feet.size(); ++f) {
    for (int a = 0; a < 3; ++a) {
      column(fmt::format("ground_torque_{}_{}", feet.sides[f], axes[a]),
             [&](const std::vector<FootLoad>& row) { return row[f].torque[a]; });
    }
  }
  write_mot(path, "grf", time, columns, false);
}

}  // namespace gaitopt
