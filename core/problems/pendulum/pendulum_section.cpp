#include "core/problems/pendulum/pendulum_section.hpp"

#include <cmath>
#include <filesystem>

#include "core/common/numeric_table.hpp"

namespace gaitopt {
namespace fs = std::filesystem;

int PendulumSection::default_intervals() const {
  return options.dofs <= 6 ? 25 : (options.dofs <= 9 ? 50 : 100);
}

void PendulumSection::read_problem(MapReader& top) {
  MapReader model = top.map("model");
  PendulumOptions& p = options;
  p.dofs = model.required_integer("dofs", 1, 50);
  const auto links = model.list_of_maps("links");
  const std::vector<PlanarLink> paper = paper_pendulum_links(p.dofs);
  if (links.empty()) {
    p.links = paper;
  } else {
    if (static_cast<int>(links.size()) != p.dofs) {
      model.fail("links", fmt::format("expected {} links (one per DOF, model.dofs), got {}",
                                      p.dofs, links.size()));
    }
    for (std::size_t i = 0; i < links.size(); ++i) {
      MapReader l = links[i];
      const PlanarLink& d = paper[i];
      p.links.push_back({l.number("mass", d.mass, 1e-9, 1e6), l.number("com", d.com, -100, 100),
                         l.number("inertia", d.inertia, 0, 1e6),
                         l.number("length", d.length, 0, 100)});
      l.finish();
    }
  }
  perturbation_file = model.existing_file(
      "perturbation", (fs::path(gaitopt_data_dir()) / "pendulum" / "perturbation.csv").string());
  model.finish();

  const NumericTable table = read_numeric_table(perturbation_file);
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    if (row.size() != 2) {
      model.fail("perturbation", fmt::format("'{}' must have 2 columns (time [s], p [g]), has {}",
                                             perturbation_file, row.size()));
    }
    if (r > 0 && row[0] <= p.perturbation_time.back()) {
      model.fail("perturbation",
                 fmt::format("'{}': times must increase (row {})", perturbation_file, r + 1));
    }
    p.perturbation_time.push_back(row[0]);
    p.perturbation_value.push_back(row[1]);
  }
  if (p.perturbation_time.empty()) {
    model.fail("perturbation", fmt::format("'{}' has no data rows", perturbation_file));
  }

  MapReader ocp = top.map("ocp");
  p.duration = ocp.number("duration", 1.0, 1e-6, 1e4);
  p.scaling = ocp.choice("scaling", "intended", {"paper", "intended"}) == "paper"
                  ? PendulumScaling::kPaper
                  : PendulumScaling::kIntended;
  MapReader bounds = ocp.map("bounds");
  p.q_max = bounds.number("q", M_PI / 2, 1e-9, 1e3);
  p.qdot_max = bounds.number("qdot", 20.0, 1e-9, 1e6);
  p.qddot_max = bounds.number("qddot", 500.0, 1e-9, 1e9);
  p.torque_max = bounds.number("torque", 1000.0, 1e-9, 1e9);
  bounds.finish();
  MapReader scale = ocp.map("scale");
  p.q_scale = scale.number("q", 3.0, 1e-9, 1e9);
  p.qdot_scale = scale.number("qdot", 15.0, 1e-9, 1e9);
  p.qddot_scale = scale.number("qddot", 75.0, 1e-9, 1e9);
  p.torque_scale = scale.number("torque", 500.0, 1e-9, 1e9);
  scale.finish();
  p.acceleration_weight = ocp.number("acceleration_weight", 0.1, 0, 1e9);
  ocp.finish();
}

void PendulumSection::read_guess(MapReader& top, const TranscriptionOptions&) {
  MapReader g = top.map("initial_guess");
  read_guess_from(g);
  guess.number = g.integer("number", 1, 1, 1000000);
  guess.seed = static_cast<unsigned>(g.integer("seed", guess.number, 0, 2147483647));
  guess.amplitude_deg = g.number("amplitude_deg", 20.0, 0.0, 180.0);
  guess.file_was_default = !g.has("file");
  const std::string fallback =
      (fs::path(shared_data_dir()) / "pendulum" / "initial_guesses" /
       fmt::format("Pendulum_{}dofs_IG.csv", options.dofs))
          .string();
  if (guess.file_was_default) {
    g.path("file", "");  // mark the key as known
    guess.file = fs::is_regular_file(fallback) ? fallback : "";
  } else {
    guess.file = g.existing_file("file", fallback);
  }
  g.finish();
}

void PendulumSection::emit_problem(YAML::Emitter& e) const {
  e << YAML::Key << "model" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "dofs" << YAML::Value << options.dofs;
  e << YAML::Key << "links" << YAML::Value << YAML::BeginSeq;
  for (const auto& l : options.links) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "mass" << YAML::Value << l.mass
      << YAML::Key << "com" << YAML::Value << l.com << YAML::Key << "inertia" << YAML::Value
      << l.inertia << YAML::Key << "length" << YAML::Value << l.length << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "perturbation" << YAML::Value << perturbation_file << YAML::EndMap;
  const PendulumOptions& p = options;
  e << YAML::Key << "ocp" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "duration" << YAML::Value << p.duration;
  e << YAML::Key << "scaling" << YAML::Value
    << (p.scaling == PendulumScaling::kPaper ? "paper" : "intended");
  e << YAML::Key << "bounds" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "q"
    << YAML::Value << p.q_max << YAML::Key << "qdot" << YAML::Value << p.qdot_max << YAML::Key
    << "qddot" << YAML::Value << p.qddot_max << YAML::Key << "torque" << YAML::Value
    << p.torque_max << YAML::EndMap;
  e << YAML::Key << "scale" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "q"
    << YAML::Value << p.q_scale << YAML::Key << "qdot" << YAML::Value << p.qdot_scale
    << YAML::Key << "qddot" << YAML::Value << p.qddot_scale << YAML::Key << "torque"
    << YAML::Value << p.torque_scale << YAML::EndMap;
  e << YAML::Key << "acceleration_weight" << YAML::Value << p.acceleration_weight;
  e << YAML::EndMap;
}

void PendulumSection::emit_guess(YAML::Emitter& e) const {
  e << YAML::Key << "initial_guess" << YAML::Value << YAML::BeginMap;
  emit_guess_from(e);
  e << YAML::Key << "number" << YAML::Value << guess.number;
  e << YAML::Key << "file" << YAML::Value << (guess.file.empty() ? "none" : guess.file);
  e << YAML::Key << "seed" << YAML::Value << guess.seed;
  e << YAML::Key << "amplitude_deg" << YAML::Value << guess.amplitude_deg;
  e << YAML::EndMap;
}

}  // namespace gaitopt
