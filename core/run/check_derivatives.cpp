#include "core/run/check_derivatives.hpp"

#include <cmath>
#include <map>
#include <random>

#include <fmt/format.h>

#include "core/ocp/kernel_structure.hpp"
#include "core/run/solve.hpp"
#include "core/solve/derivative_backend.hpp"

namespace gaitopt {

bool DerivativeCheck::ok() const {
  for (const auto& r : rows) {
    if (!r.ok()) return false;
  }
  return fell_back.empty();
}

std::string DerivativeCheck::table() const {
  std::string s = fmt::format(
      "Reference: {}; {} point(s) (the initial guess, then random points within the bounds).\n\n"
      "| kernel | block | backend | max abs diff | max rel diff (normwise) | tolerance | |\n"
      "|---|---|---|---:|---:|---:|---|\n",
      reference, points);
  for (const auto& r : rows) {
    s += fmt::format("| {} | {} | {} | {:.2e} | {:.2e} | {:.0e} | {} |\n", r.kernel, r.block,
                     r.backend, r.max_abs, r.max_rel, r.tolerance, r.ok() ? "ok" : "**FAIL**");
  }
  for (const auto& f : fell_back) s += fmt::format("\n**not checked**: {}\n", f);
  return s;
}

namespace {

std::vector<std::vector<double>> sample_points(const Nlp& nlp, int random_points, unsigned seed) {
  std::vector<std::vector<double>> points{nlp.x_start()};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int p = 0; p < random_points; ++p) {
    std::vector<double> x(nlp.n_variables());
    for (int i = 0; i < nlp.n_variables(); ++i) {
      double lo = nlp.x_lower()[i], hi = nlp.x_upper()[i];
      if (!std::isfinite(lo) || lo < -1e19) lo = nlp.x_start()[i] - 1.0;
      if (!std::isfinite(hi) || hi > 1e19) hi = nlp.x_start()[i] + 1.0;
      x[i] = lo + (hi - lo) * u(rng);
    }
    points.push_back(std::move(x));
  }
  return points;
}

// Normwise: the largest difference relative to the largest reference entry of the block
// (at least 1), so an entry that is small next to its neighbours is not judged alone.
void accumulate(DerivativeCheckRow& row, const std::vector<double>& a, const std::vector<double>& b) {
  double diff = 0, scale = 1;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!std::isfinite(a[i]) || !std::isfinite(b[i])) {
      row.max_abs = row.max_rel = INFINITY;
      return;
    }
    diff = std::max(diff, std::abs(a[i] - b[i]));
    scale = std::max(scale, std::abs(b[i]));
  }
  row.max_abs = std::max(row.max_abs, diff);
  row.max_rel = std::max(row.max_rel, diff / scale);
}

// Every block of one kernel instance from one backend.
struct Blocks {
  std::vector<double> f, g, grad, jac, hess;
};

Blocks evaluate(KernelDerivatives& d, const Kernel& k, const KernelStructure& s,
                const std::vector<double>& in, const std::vector<double>& param, double sigma,
                const std::vector<double>& lambda) {
  Blocks b;
  b.g.resize(k.n_out());
  b.f.resize(1);
  d.values(in.data(), param.data(), b.g.data(), b.f.data());
  b.jac.resize(s.jacobian.nnz());
  d.jacobian(in.data(), param.data(), b.jac.data());
  b.grad.resize(s.gradient_deps.size());
  d.gradient(in.data(), param.data(), b.grad.data());
  if (d.hessian_structure() != nullptr) {
    b.hess.resize(d.hessian_structure()->nnz());
    d.hessian(in.data(), param.data(), sigma, lambda.data(), b.hess.data());
  }
  return b;
}

}  // namespace

DerivativeCheck check_derivatives(const Spec& spec, int random_points, unsigned seed) {
  const std::unique_ptr<ProblemSession> session = make_session(spec);
  const Nlp& nlp = session->nlp();
  BackendOptions options = backend_options(spec);
  options.exact_hessian = true;

  DerivativeCheck check;
  check.points = 1 + random_points;
  std::map<std::string, std::unique_ptr<DerivativeBackend>> backends;
  for (const DerivativeMethod method : available_derivative_methods()) {
    const std::string name(enum_name(method));
    backends[name] = make_derivative_backend(method, options);
    if (name != check.reference) check.backends.push_back(name);
    if (backends[name]->name() != name) {
      check.fell_back.push_back(fmt::format("{} ran as {}", name, backends[name]->name()));
    }
  }
  const auto points = sample_points(nlp, random_points, seed);
  std::mt19937 rng(seed + 1);
  std::uniform_real_distribution<double> weight(-1.0, 1.0);

  for (std::size_t ki = 0; ki < nlp.kernels().size(); ++ki) {
    const Kernel& kernel = *nlp.kernels()[ki];
    const KernelStructure s = analyze_structure(kernel);
    auto reference = backends[check.reference]->prepare(kernel, s);
    for (const auto& name : check.backends) {
      auto d = backends[name]->prepare(kernel, s);
      const double tol = backends[name]->provides_exact_hessian() ? 1e-9 : 1e-5;
      std::map<std::string, DerivativeCheckRow> rows;
      for (const char* block : {"f", "g", "grad_f", "jac_g", "hess_l"}) {
        rows[block] = {kernel.name(), block, backends[name]->name(), 0, 0, tol};
      }
      const bool hessians = d->hessian_structure() != nullptr;
      for (const auto& x : points) {
        for (const auto& inst : nlp.instances()) {
          if (inst.kernel != static_cast<int>(ki)) continue;
          std::vector<double> in;
          for (int v : inst.inputs) in.push_back(x[v]);
          std::vector<double> lambda(kernel.n_out());
          for (double& l : lambda) l = weight(rng);
          const double sigma = 1.0 + 0.5 * weight(rng);
          const Blocks a = evaluate(*d, kernel, s, in, inst.param, sigma, lambda);
          const Blocks b = evaluate(*reference, kernel, s, in, inst.param, sigma, lambda);
          if (kernel.has_objective()) accumulate(rows["f"], a.f, b.f);
          accumulate(rows["g"], a.g, b.g);
          accumulate(rows["grad_f"], a.grad, b.grad);
          accumulate(rows["jac_g"], a.jac, b.jac);
          if (hessians) {
            if (*d->hessian_structure() == *reference->hessian_structure()) {
              accumulate(rows["hess_l"], a.hess, b.hess);
            } else {
              rows["hess_l"].max_rel = INFINITY;  // patterns differ
            }
          }
        }
      }
      for (const char* block : {"f", "g", "grad_f", "jac_g", "hess_l"}) {
        if (std::string(block) == "f" && !kernel.has_objective()) continue;
        if (std::string(block) == "hess_l" && !hessians) continue;
        check.rows.push_back(rows[block]);
      }
    }
  }
  return check;
}

}  // namespace gaitopt
