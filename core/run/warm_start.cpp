#include "core/run/warm_start.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/common/atomic_file.hpp"
#include "core/common/error.hpp"
#include "core/common/linear_interpolation.hpp"
#include "core/common/numeric_table.hpp"
#include "core/ocp/radau.hpp"
#include "core/ocp/radau_transcription.hpp"

namespace gaitopt {
namespace fs = std::filesystem;

namespace {

// solution.csv: a header "time [s],name [unit],…" and rows of numbers.
struct SolutionTable {
  std::vector<std::string> names;  ///< without their units
  std::vector<double> time;        ///< from 0 (the first row's time subtracted)
  std::vector<std::vector<double>> columns;  ///< per column (the time excluded), per row
};

SolutionTable read_solution_csv(const std::string& file) {
  std::ifstream in(file);
  std::string header;
  if (!in || !std::getline(in, header)) throw Error(fmt::format("{}: cannot read the file", file));
  SolutionTable t;
  for (std::string cell : split_table_line(header)) {
    const auto unit = cell.rfind(" [");
    t.names.push_back(unit == std::string::npos ? cell : cell.substr(0, unit));
  }
  if (t.names.empty() || t.names.front() != "time") {
    throw Error(fmt::format("{}: expected a header starting with 'time [s]' (a gaitopt report's "
                            "solution.csv)", file));
  }
  t.names.erase(t.names.begin());
  t.columns.resize(t.names.size());
  std::string line;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    const std::vector<std::string> cells = split_table_line(line);
    if (cells.size() != t.names.size() + 1) {
      throw Error(fmt::format("{}:{}: {} cells, the header has {}", file, line_no, cells.size(),
                              t.names.size() + 1));
    }
    t.time.push_back(parse_table_cell(cells[0], file, line_no, 1, "time"));
    for (std::size_t c = 0; c < t.names.size(); ++c) {
      t.columns[c].push_back(parse_table_cell(cells[c + 1], file, line_no, static_cast<int>(c) + 2, t.names[c]));
    }
  }
  if (t.time.size() < 2) throw Error(fmt::format("{}: fewer than two rows", file));
  for (std::size_t r = 1; r < t.time.size(); ++r) {
    if (!(t.time[r] > t.time[r - 1])) {
      throw Error(fmt::format("{}:{}: times must increase", file, r + 2));
    }
  }
  const double t0 = t.time.front();
  for (double& v : t.time) v -= t0;
  return t;
}

// ipopt_point.txt of a report, when its NLP has `n` variables and `m` constraints.
std::optional<PrimalDualStart> read_restart_point(const fs::path& file, std::size_t n, std::size_t m) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  std::string line, word;
  PrimalDualStart p;
  std::size_t variables = 0, constraints = 0;
  std::getline(in, line);  // the comment
  if (!(in >> word >> p.mu) || word != "mu" || !(in >> word >> variables) || word != "variables") {
    throw Error(fmt::format("{}: not a gaitopt restart point (expected 'mu', 'variables')", file.string()));
  }
  if (variables != n) return std::nullopt;
  p.x.resize(n);
  p.z_lower.resize(n);
  p.z_upper.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(in >> p.x[i] >> p.z_lower[i] >> p.z_upper[i])) {
      throw Error(fmt::format("{}: variable {} of {} cannot be read", file.string(), i + 1, n));
    }
  }
  if (!(in >> word >> constraints) || word != "constraints") {
    throw Error(fmt::format("{}: expected 'constraints' after the variables", file.string()));
  }
  if (constraints != m) return std::nullopt;
  p.lambda.resize(m);
  for (std::size_t i = 0; i < m; ++i) {
    if (!(in >> p.lambda[i])) throw Error(fmt::format("{}: constraint multiplier {} cannot be read", file.string(), i + 1));
  }
  return p;
}

}  // namespace

void write_restart_point(const std::string& path, const SolveResult& r) {
  if (r.x_is_start || r.z_lower.size() != r.x.size()) return;
  std::string text = fmt::format("# IPOPT's last iterate of this report: scaled variables with their "
                                 "bound multipliers, then the constraint multipliers (initial_guess.from)\n"
                                 "mu {:.17g}\nvariables {}\n", r.final_mu, r.x.size());
  for (std::size_t i = 0; i < r.x.size(); ++i) {
    text += fmt::format("{:.17g} {:.17g} {:.17g}\n", r.x[i], r.z_lower[i], r.z_upper[i]);
  }
  text += fmt::format("constraints {}\n", r.lambda.size());
  for (double l : r.lambda) text += fmt::format("{:.17g}\n", l);
  write_file_atomically(path, text);
}

std::string WarmStartSummary::note() const {
  if (restart) {
    return fmt::format("initial guess from {}: the same problem on the same mesh, so IPOPT "
                       "resumes at the report's point with its multipliers (barrier parameter "
                       "{:.3g})", fs::path(source).parent_path().string(), restart->mu);
  }
  std::string n = fmt::format("initial guess from {} ({} time points): {} states, {} controls{}{} "
                              "interpolated onto this mesh", source, rows, matched_states,
                              matched_controls,
                              matched_parameters ? fmt::format(", {} parameters", matched_parameters) : "",
                              final_time ? ", the final time" : "");
  if (!not_found.empty()) {
    const std::size_t shown = std::min<std::size_t>(not_found.size(), 8);
    n += fmt::format("; not in the report, so from the problem's guess: {}{}",
                     fmt::join(not_found.begin(), not_found.begin() + shown, ", "),
                     not_found.size() > shown ? fmt::format(" and {} more", not_found.size() - shown) : "");
  }
  if (clipped > 0) n += fmt::format("; {} values moved onto the new bounds", clipped);
  return n;
}

WarmStartSummary warm_start(const std::string& from, const OcpDescription& d, int intervals, Nlp& nlp) {
  const fs::path csv = fs::is_directory(from) ? fs::path(from) / "solution.csv" : fs::path(from);
  const SolutionTable table = read_solution_csv(csv.string());
  WarmStartSummary s;
  s.source = csv.string();
  s.rows = static_cast<int>(table.time.size());

  // The report's parameters and final time (metrics.json, results.solution), when present.
  std::map<std::string, double> parameters;
  double report_final_time = table.time.back();
  const fs::path metrics = csv.parent_path() / "metrics.json";
  int report_intervals = -1;
  if (fs::is_regular_file(metrics)) {
    try {
      std::ifstream in(metrics);
      const nlohmann::json j = nlohmann::json::parse(in);
      const nlohmann::json& sol = j.at("results").at("solution");
      report_intervals = sol.at("intervals").get<int>();
      if (sol.contains("final_time")) report_final_time = sol.at("final_time").get<double>();
      for (const auto& [name, value] : sol.at("parameters").items()) parameters[name] = value.get<double>();
    } catch (const std::exception&) {
      // A report without results.solution (written before it existed): no parameters.
    }
  }

  const RadauLayout layout(d, intervals);
  const double horizon = d.free_final_time ? std::clamp(report_final_time, d.final_time_lower, d.final_time_upper)
                                           : d.duration;
  std::vector<double>& x = nlp.x_start();
  auto set = [&](int index, double physical, double scale, double offset = 0) {
    const double v = (physical - offset) / scale;
    const double clamped = std::clamp(v, nlp.x_lower()[index], nlp.x_upper()[index]);
    s.clipped += clamped != v;
    x[index] = clamped;
  };
  auto column_of = [&](const std::string& name) {
    const auto it = std::find(table.names.begin(), table.names.end(), name);
    return it == table.names.end() ? -1 : static_cast<int>(it - table.names.begin());
  };
  // Normalized time: a point at fraction f of this horizon reads the report at f of its own.
  const double report_horizon = table.time.back();
  auto at = [&](int column, double t) {
    return interpolate_linear(table.time, table.columns[column], t / horizon * report_horizon);
  };
  const RadauScheme& rs = radau3();
  const double h = horizon / intervals;
  for (int i = 0; i < d.nx; ++i) {
    const int c = column_of(i < static_cast<int>(d.state_names.size()) ? d.state_names[i] : "");
    if (c < 0) {
      s.not_found.push_back(i < static_cast<int>(d.state_names.size()) ? d.state_names[i] : fmt::format("state {}", i));
      continue;
    }
    ++s.matched_states;
    set(layout.mesh_state(0) + i, at(c, 0.0), d.x_scale[i]);
    for (int k = 0; k < intervals; ++k) {
      for (int j = 1; j <= 3; ++j) set(layout.collocation_state(k, j) + i, at(c, (k + rs.tau[j]) * h), d.x_scale[i]);
      set(layout.mesh_state(k + 1) + i, at(c, (k + 1) * h), d.x_scale[i]);
    }
  }
  for (int i = 0; i < d.nu; ++i) {
    const int c = column_of(i < static_cast<int>(d.control_names.size()) ? d.control_names[i] : "");
    if (c < 0) {
      s.not_found.push_back(i < static_cast<int>(d.control_names.size()) ? d.control_names[i] : fmt::format("control {}", i));
      continue;
    }
    ++s.matched_controls;
    for (int k = 0; k < intervals; ++k) {
      if (i < d.nu_interval()) {
        set(layout.control(k) + i, at(c, (k + 0.5) * h), d.u_scale[i]);
      } else {  // a per-point control: at each collocation point's time
        for (int j = 1; j <= 3; ++j) {
          set(layout.point_control(k, j) + i - d.nu_interval(), at(c, (k + rs.tau[j]) * h), d.u_scale[i]);
        }
      }
    }
  }
  for (int i = 0; i < d.n_parameters; ++i) {
    const auto p = parameters.find(d.parameter_names[i]);
    if (p == parameters.end()) {
      s.not_found.push_back(d.parameter_names[i]);
      continue;
    }
    ++s.matched_parameters;
    set(layout.parameters() + i, p->second, d.p_scale[i], d.parameter_offset(i));
  }
  if (d.free_final_time) {
    set(layout.final_time(), horizon, d.final_time_scale);
    s.final_time = true;
  }
  if (report_intervals == intervals) {
    s.restart = read_restart_point(csv.parent_path() / kRestartPointFile, x.size(), nlp.g_lower().size());
    if (s.restart) x = s.restart->x;
  }
  if (s.matched_states + s.matched_controls == 0) {
    throw Error(fmt::format("{}: none of its columns is a state or control of this problem (a "
                            "report of another problem?)", s.source));
  }
  return s;
}

}  // namespace gaitopt
