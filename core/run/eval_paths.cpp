#include "core/run/eval_paths.hpp"

#include <cmath>
#include <sstream>

#include "core/ad/derivatives.hpp"
#include "core/ad/function.hpp"
#include "core/ad/sym.hpp"
#include "core/common/atomic_file.hpp"
#include "core/common/error.hpp"

namespace gaitopt {

PathTable evaluate_paths(const ModelFile& imp, const MotionTable& input,
                         const std::vector<MuscleSurrogate>* surrogates) {
  const MultibodyModel& m = imp.model;
  const int nc = static_cast<int>(m.coordinates.size());
  if (input.in_degrees) {
    std::vector<std::string> rotational;
    for (const Coordinate& c : m.coordinates) {
      if (c.rotational) rotational.push_back(c.name);
    }
    warn_if_radians_read_as_degrees(input, rotational);
  }
  // Coordinate values per input row.
  std::vector<std::vector<double>> q(input.rows.size());
  for (std::size_t r = 0; r < input.rows.size(); ++r) {
    for (const auto& co : m.coordinates) q[r].push_back(co.default_value);
    for (int c = 0; c < nc; ++c) {
      const int col = input.column(m.coordinates[c].name);
      if (col < 0) continue;
      q[r][c] = input.rows[r][col] * (m.coordinates[c].rotational && input.in_degrees ? M_PI / 180 : 1.0);
    }
  }
  std::vector<bool> base(nc, false);
  for (const auto& j : m.joints) {
    if (j.parent >= 0) continue;
    for (const auto& ax : j.axes) {
      if (ax.function.coordinate >= 0) base[ax.function.coordinate] = true;
    }
  }

  PathTable t;
  t.rows.assign(input.rows.size(), {});
  for (const Muscle& mu : imp.muscles) {
    std::vector<int> arms;  // coordinates with moment-arm columns
    std::vector<std::vector<double>> values(input.rows.size());  // [lmt, ma...]
    if (surrogates) {
      const MuscleSurrogate* s = nullptr;
      for (const auto& x : *surrogates) {
        if (x.muscle == mu.name) s = &x;
      }
      if (s == nullptr) throw Error(fmt::format("the surrogate file has no muscle '{}'", mu.name));
      arms = s->coordinates;
      for (std::size_t r = 0; r < q.size(); ++r) {
        std::vector<double> qs;
        for (int c : arms) qs.push_back(q[r][c]);
        values[r].push_back(s->length(qs.data()));
        for (std::size_t i = 0; i < arms.size(); ++i) values[r].push_back(s->moment_arm(qs.data(), i));
      }
    } else {
      ad::Graph g;
      ad::GraphScope scope(g);
      std::vector<int> in;
      std::vector<ad::Sym> c;
      for (int i = 0; i < nc; ++i) {
        in.push_back(g.input(i));
        c.push_back(ad::Sym::from_id(in.back()));
      }
      const int l = muscle_tendon_length(m, mu, c).id();
      std::vector<int> outs{l};
      const auto grad = ad::gradient(g, l, in);
      outs.insert(outs.end(), grad.begin(), grad.end());
      const ad::Function f(mu.name, g, in, outs);
      std::vector<double> w(f.n_work()), out(outs.size());
      std::vector<std::vector<double>> all(q.size());
      std::vector<bool> nonzero(nc, false);
      for (std::size_t r = 0; r < q.size(); ++r) {
        f.eval(q[r].data(), out.data(), w.data());
        all[r] = out;
        for (int i = 0; i < nc; ++i) nonzero[i] = nonzero[i] || (!base[i] && std::abs(out[1 + i]) > 1e-9);
      }
      for (int i = 0; i < nc; ++i) {
        if (nonzero[i]) arms.push_back(i);
      }
      for (std::size_t r = 0; r < q.size(); ++r) {
        values[r].push_back(all[r][0]);
        for (int i : arms) values[r].push_back(-all[r][1 + i]);
      }
    }
    t.columns.push_back("lmt_" + mu.name);
    for (int c : arms) t.columns.push_back("ma_" + mu.name + "_" + m.coordinates[c].name);
    for (std::size_t r = 0; r < q.size(); ++r) {
      t.rows[r].insert(t.rows[r].end(), values[r].begin(), values[r].end());
    }
  }
  return t;
}

void write_path_table_csv(const std::string& path, const PathTable& t) {
  std::ostringstream out;
  out.precision(12);
  for (std::size_t i = 0; i < t.columns.size(); ++i) out << (i ? "," : "") << t.columns[i];
  out << '\n';
  for (const auto& row : t.rows) {
    for (std::size_t i = 0; i < row.size(); ++i) out << (i ? "," : "") << row[i];
    out << '\n';
  }
  write_file_atomically(path, out.str());
}

}  // namespace gaitopt
