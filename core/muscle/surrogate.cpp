#include "core/muscle/surrogate.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <random>

#include <Eigen/Dense>

#include "core/ad/derivatives.hpp"
#include "core/ad/function.hpp"
#include "core/ad/sym.hpp"

namespace gaitopt {

std::vector<std::vector<int>> polynomial_exponents(int n, int p) {
  std::vector<std::vector<int>> out;
  std::vector<int> e(n, 0);
  std::function<void(int, int)> loop = [&](int i, int left) {
    if (i == n) {
      out.push_back(e);
      return;
    }
    for (int v = 0; v <= left; ++v) {
      e[i] = v;
      loop(i + 1, left - v);
    }
    e[i] = 0;
  };
  loop(0, p);
  return out;
}

namespace {

// l_MT and its gradient over all coordinates, traced once and run by the vm.
struct LengthAndGradient {
  std::unique_ptr<ad::Graph> graph;
  std::unique_ptr<ad::Function> f;
  std::vector<double> work;
  LengthAndGradient(const MultibodyModel& m, const Muscle& mu) : graph(std::make_unique<ad::Graph>()) {
    ad::GraphScope scope(*graph);
    std::vector<ad::Sym> c;
    std::vector<int> in;
    for (std::size_t i = 0; i < m.coordinates.size(); ++i) {
      in.push_back(graph->input(static_cast<int>(i)));
      c.push_back(ad::Sym::from_id(in.back()));
    }
    const int l = muscle_tendon_length(m, mu, c).id();
    std::vector<int> out{l};
    const std::vector<int> g = ad::gradient(*graph, l, in);
    out.insert(out.end(), g.begin(), g.end());
    f = std::make_unique<ad::Function>(mu.name + "_path", *graph, in, out);
    work.resize(f->n_work());
  }
  // out[0] = l_MT, out[1 + i] = ∂l/∂q_i
  void operator()(const std::vector<double>& q, std::vector<double>& out) {
    out.resize(f->n_out());
    f->eval(q.data(), out.data(), work.data());
  }
};

// Coordinates of the spanned coordinates, l_MT and moment arms at each sample.
struct Samples {
  std::vector<std::vector<double>> q, arm;  // per sample, per spanned coordinate
  std::vector<double> length;
};

struct FitErrors {
  double rms_length = 0, max_length = 0;
  std::vector<double> rms_arm, max_arm;  // per spanned coordinate
};

FitErrors errors(const MuscleSurrogate& s, const Samples& set) {
  const std::size_t n = s.coordinates.size(), count = set.q.size();
  FitErrors e;
  e.rms_arm.assign(n, 0.0);
  e.max_arm.assign(n, 0.0);
  if (count == 0) return e;
  for (std::size_t k = 0; k < count; ++k) {
    const double el = s.length(set.q[k].data()) - set.length[k];
    e.rms_length += el * el;
    e.max_length = std::max(e.max_length, std::abs(el));
    for (std::size_t i = 0; i < n; ++i) {
      const double ea = s.moment_arm(set.q[k].data(), i) - set.arm[k][i];
      e.rms_arm[i] += ea * ea;
      e.max_arm[i] = std::max(e.max_arm[i], std::abs(ea));
    }
  }
  e.rms_length = std::sqrt(e.rms_length / count);
  for (double& r : e.rms_arm) r = std::sqrt(r / count);
  return e;
}

}  // namespace

MuscleSurrogate fit_surrogate(const MultibodyModel& m, const Muscle& mu,
                              const std::vector<int>& candidates, const SurrogateFitOptions& o) {
  LengthAndGradient path(m, mu);
  std::vector<double> defaults;
  for (const auto& c : m.coordinates) defaults.push_back(c.default_value);
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto sample = [&](const std::vector<int>& coords) {
    std::vector<double> q = defaults;
    for (int c : coords) {
      const Coordinate& co = m.coordinates[c];
      const auto it = o.ranges.find(c);
      const double lo = it == o.ranges.end() ? co.range_min : it->second.first;
      const double hi = it == o.ranges.end() ? co.range_max : it->second.second;
      q[c] = lo + (hi - lo) * u(rng);
    }
    return q;
  };

  // Spanned coordinates: a moment arm above the threshold somewhere in the candidates' ranges.
  MuscleSurrogate s;
  s.muscle = mu.name;
  std::vector<double> out;
  std::vector<double> largest(m.coordinates.size(), 0.0);
  for (int k = 0; k < 200; ++k) {
    path(sample(candidates), out);
    for (int c : candidates) largest[c] = std::max(largest[c], std::abs(out[1 + c]));
  }
  for (int c : candidates) {
    if (largest[c] > o.spanning_threshold) s.coordinates.push_back(c);
  }
  const int n = static_cast<int>(s.coordinates.size());

  // Samples over the spanned coordinates: those the fit is made on, then fresh ones to check it.
  auto draw = [&](int count) {
    Samples set;
    for (int k = 0; k < count; ++k) {
      const std::vector<double> q = sample(s.coordinates);
      path(q, out);
      std::vector<double> qi, ai;
      for (int c : s.coordinates) {
        qi.push_back(q[c]);
        ai.push_back(-out[1 + c]);
      }
      set.q.push_back(qi);
      set.length.push_back(out[0]);
      set.arm.push_back(ai);
    }
    return set;
  };
  const Samples fit = draw(o.samples), fresh = draw(o.check_samples);

  for (int p = o.min_order; p <= o.max_order; ++p) {
    MuscleSurrogate t = s;
    t.order = p;
    t.exponents = polynomial_exponents(n, p);
    const int nb = static_cast<int>(t.exponents.size());
    const int rows = o.samples * (1 + n);
    Eigen::MatrixXd A(rows, nb);
    Eigen::VectorXd b(rows);
    for (int k = 0; k < o.samples; ++k) {
      const std::vector<double>& q = fit.q[k];
      for (int j = 0; j < nb; ++j) {
        // Basis value and its negated partial derivatives (the moment-arm rows).
        double value = 1.0;
        for (int i = 0; i < n; ++i) value *= std::pow(q[i], t.exponents[j][i]);
        A(k * (1 + n), j) = value;
        for (int i = 0; i < n; ++i) {
          const int e = t.exponents[j][i];
          double d = 0;
          if (e > 0) {
            d = e;
            for (int r = 0; r < n; ++r) d *= std::pow(q[r], t.exponents[j][r] - (r == i ? 1 : 0));
          }
          A(k * (1 + n) + 1 + i, j) = -d;
        }
      }
      b(k * (1 + n)) = fit.length[k];
      for (int i = 0; i < n; ++i) b(k * (1 + n) + 1 + i) = fit.arm[k][i];
    }
    const Eigen::VectorXd c = A.colPivHouseholderQr().solve(b);
    t.coefficients.assign(c.data(), c.data() + nb);
    const FitErrors on_fit = errors(t, fit), on_fresh = errors(t, fresh);
    t.rms_length = on_fit.rms_length;
    t.max_length = on_fit.max_length;
    t.rms_moment_arm = on_fit.rms_arm;
    t.max_moment_arm = on_fit.max_arm;
    t.fresh_rms_length = on_fresh.rms_length;
    t.fresh_rms_moment_arm = on_fresh.rms_arm;
    if (within_tolerance(t, o.tolerance) || p == o.max_order) return t;
  }
  return s;
}

MuscleSurrogate hold_coordinates(const MuscleSurrogate& s, const std::map<int, double>& held) {
  MuscleSurrogate out = s;
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < s.coordinates.size(); ++i) {
    if (!held.count(s.coordinates[i])) kept.push_back(i);
  }
  if (kept.size() == s.coordinates.size()) return out;
  out.coordinates.clear();
  out.rms_moment_arm.clear();
  out.max_moment_arm.clear();
  out.fresh_rms_moment_arm.clear();
  for (std::size_t i : kept) {
    out.coordinates.push_back(s.coordinates[i]);
    if (i < s.rms_moment_arm.size()) out.rms_moment_arm.push_back(s.rms_moment_arm[i]);
    if (i < s.max_moment_arm.size()) out.max_moment_arm.push_back(s.max_moment_arm[i]);
    if (i < s.fresh_rms_moment_arm.size()) out.fresh_rms_moment_arm.push_back(s.fresh_rms_moment_arm[i]);
  }
  std::map<std::vector<int>, double> terms;  // exponents of the kept coordinates → coefficient
  for (std::size_t k = 0; k < s.exponents.size(); ++k) {
    double c = s.coefficients[k];
    std::vector<int> e;
    for (std::size_t i = 0; i < s.coordinates.size(); ++i) {
      const auto h = held.find(s.coordinates[i]);
      if (h == held.end()) {
        e.push_back(s.exponents[k][i]);
      } else {
        c *= std::pow(h->second, s.exponents[k][i]);
      }
    }
    terms[e] += c;
  }
  // In the order a surrogate file lists them, so that the result can be written as fitted.
  out.exponents = polynomial_exponents(static_cast<int>(kept.size()), s.order);
  out.coefficients.assign(out.exponents.size(), 0.0);
  for (std::size_t k = 0; k < out.exponents.size(); ++k) {
    const auto t = terms.find(out.exponents[k]);
    if (t != terms.end()) out.coefficients[k] = t->second;
  }
  return out;
}

bool within_tolerance(const MuscleSurrogate& s, double tolerance) {
  bool ok = s.rms_length <= tolerance && s.fresh_rms_length <= tolerance;
  for (double r : s.rms_moment_arm) ok = ok && r <= tolerance;
  for (double r : s.fresh_rms_moment_arm) ok = ok && r <= tolerance;
  return ok;
}

}  // namespace gaitopt
