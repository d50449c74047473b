#include "core/solve/nlp_evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <thread>

#include "core/common/cpu_timer.hpp"
#include "core/common/error.hpp"

#include <fmt/ranges.h>

namespace gaitopt {

NlpEvaluator::NlpEvaluator(const Nlp& nlp, DerivativeBackend& backend, int threads)
    : nlp_(nlp), backend_name_(backend.name()) {
  // Wall time: compiling generated code runs in a child process, invisible to CPU timers.
  const double start = wall_seconds();
  structures_.reserve(nlp.kernels().size());
  workers_.resize(1);
  std::size_t max_in = 0, max_out = 0, max_nnz = 0;
  for (const auto& kernel : nlp.kernels()) {
    structures_.push_back(analyze_structure(*kernel));
    workers_[0].derivs.push_back(backend.prepare(*kernel, structures_.back()));
    max_in = std::max<std::size_t>(max_in, kernel->n_in());
    max_out = std::max<std::size_t>(max_out, kernel->n_out());
    max_nnz = std::max<std::size_t>(
        {max_nnz, static_cast<std::size_t>(structures_.back().jacobian.nnz()),
         structures_.back().gradient_deps.size()});
  }
  const std::size_t n_instances = nlp.instances().size();
  const int wanted = static_cast<int>(std::min<std::size_t>(std::max(1, threads), std::max<std::size_t>(1, n_instances)));
  for (int t = 1; t < wanted; ++t) {
    Worker w;
    for (const auto& d : workers_[0].derivs) {
      auto copy = d->clone();
      if (!copy) break;
      w.derivs.push_back(std::move(copy));
    }
    if (w.derivs.size() != workers_[0].derivs.size()) break;  // not copyable: one thread
    workers_.push_back(std::move(w));
  }
  for (std::size_t t = 0; t < workers_.size(); ++t) {
    Worker& w = workers_[t];
    w.in.resize(max_in);
    w.out.resize(max_out);
    w.block.resize(max_nnz);
    w.first = n_instances * t / workers_.size();
    w.last = n_instances * (t + 1) / workers_.size();
  }

  // Global Jacobian pattern: every instance's local pattern mapped through its input map,
  // sorted row-major; entries that coincide (a variable read twice) are summed.
  const long long n = nlp.n_variables();
  auto key_of = [n](const KernelInstance& inst, const Sparsity& local, int k) {
    return (inst.first_row + local.row[k]) * n + inst.inputs[local.col[k]];  // row·n + col
  };
  std::vector<long long> keys;
  for (const auto& inst : nlp.instances()) {
    const Sparsity& local = structures_[inst.kernel].jacobian;
    for (int k = 0; k < local.nnz(); ++k) keys.push_back(key_of(inst, local, k));
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  jacobian_.n_rows = nlp.n_constraints();
  jacobian_.n_cols = nlp.n_variables();
  for (long long key : keys) {
    jacobian_.row.push_back(static_cast<int>(key / n));
    jacobian_.col.push_back(static_cast<int>(key % n));
  }
  for (const auto& inst : nlp.instances()) {
    const Sparsity& local = structures_[inst.kernel].jacobian;
    std::vector<int> scatter(local.nnz());
    for (int k = 0; k < local.nnz(); ++k) {
      const auto it = std::lower_bound(keys.begin(), keys.end(), key_of(inst, local, k));
      scatter[k] = static_cast<int>(it - keys.begin());
    }
    jac_scatter_.push_back(std::move(scatter));
  }
  build_hessian_structure();
  setup_seconds_ = wall_seconds() - start;
}

void NlpEvaluator::build_hessian_structure() {
  const auto& derivs = workers_[0].derivs;
  has_hessian_ = !derivs.empty();
  for (const auto& d : derivs) has_hessian_ = has_hessian_ && d->hessian_structure() != nullptr;
  if (!has_hessian_) return;
  // Local lower-triangular patterns mapped to NLP variables; an entry that lands above the
  // diagonal (inputs in another order than the variables) is mirrored below it.
  const long long n = nlp_.n_variables();
  auto key_of = [n](const KernelInstance& inst, const Sparsity& local, int k) {
    const long long r = inst.inputs[local.row[k]], c = inst.inputs[local.col[k]];
    return r >= c ? r * n + c : c * n + r;
  };
  std::vector<long long> keys;
  for (const auto& inst : nlp_.instances()) {
    const Sparsity& local = *derivs[inst.kernel]->hessian_structure();
    for (int k = 0; k < local.nnz(); ++k) keys.push_back(key_of(inst, local, k));
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  hessian_.n_rows = hessian_.n_cols = nlp_.n_variables();
  for (long long key : keys) {
    hessian_.row.push_back(static_cast<int>(key / n));
    hessian_.col.push_back(static_cast<int>(key % n));
  }
  std::size_t max_nnz = workers_[0].block.size();
  for (const auto& inst : nlp_.instances()) {
    const Sparsity& local = *derivs[inst.kernel]->hessian_structure();
    std::vector<int> scatter(local.nnz()), doubled;
    for (int k = 0; k < local.nnz(); ++k) {
      const auto it = std::lower_bound(keys.begin(), keys.end(), key_of(inst, local, k));
      scatter[k] = static_cast<int>(it - keys.begin());
      if (local.row[k] != local.col[k] && inst.inputs[local.row[k]] == inst.inputs[local.col[k]]) {
        doubled.push_back(k);
      }
    }
    max_nnz = std::max<std::size_t>(max_nnz, scatter.size());
    hess_scatter_.push_back(std::move(scatter));
    hess_doubled_.push_back(std::move(doubled));
  }
  for (Worker& w : workers_) w.block.resize(max_nnz);
}

const double* NlpEvaluator::Worker::gather(const KernelInstance& inst, const double* x) {
  for (std::size_t i = 0; i < inst.inputs.size(); ++i) in[i] = x[inst.inputs[i]];
  return in.data();
}

template <class Fn>
void NlpEvaluator::for_each_instance(Fn&& fn) {
  auto run = [&](Worker& w) {
    for (std::size_t i = w.first; i < w.last; ++i) fn(w, i);
  };
  if (workers_.size() == 1) {
    run(workers_[0]);
    return;
  }
  std::vector<std::thread> others;
  for (std::size_t t = 1; t < workers_.size(); ++t) others.emplace_back(run, std::ref(workers_[t]));
  run(workers_[0]);
  for (auto& t : others) t.join();
}

double NlpEvaluator::f(const double* x) {
  ScopedCpuTimer timer(times_.nlp_f);
  ++times_.n_f;
  for (Worker& w : workers_) w.accumulator.assign(1, 0.0);
  const auto& instances = nlp_.instances();
  for_each_instance([&](Worker& w, std::size_t i) {
    const auto& inst = instances[i];
    if (!nlp_.kernels()[inst.kernel]->has_objective()) return;
    double objective = 0;
    w.derivs[inst.kernel]->values(w.gather(inst, x), inst.param.data(), w.out.data(), &objective);
    w.accumulator[0] += objective;
  });
  double total = 0;
  for (const Worker& w : workers_) total += w.accumulator[0];
  return total;
}

void NlpEvaluator::g(const double* x, double* g) {
  ScopedCpuTimer timer(times_.nlp_g);
  ++times_.n_g;
  const auto& instances = nlp_.instances();
  for_each_instance([&](Worker& w, std::size_t i) {  // instances own disjoint rows
    const auto& inst = instances[i];
    double objective = 0;
    w.derivs[inst.kernel]->values(w.gather(inst, x), inst.param.data(), g + inst.first_row, &objective);
  });
}

void NlpEvaluator::grad_f(const double* x, double* grad) {
  ScopedCpuTimer timer(times_.grad_f);
  ++times_.n_grad_f;
  const int n = nlp_.n_variables();
  for (Worker& w : workers_) w.accumulator.assign(n, 0.0);
  const auto& instances = nlp_.instances();
  for_each_instance([&](Worker& w, std::size_t i) {
    const auto& inst = instances[i];
    if (!nlp_.kernels()[inst.kernel]->has_objective()) return;
    const auto& deps = structures_[inst.kernel].gradient_deps;
    w.derivs[inst.kernel]->gradient(w.gather(inst, x), inst.param.data(), w.block.data());
    for (std::size_t k = 0; k < deps.size(); ++k) w.accumulator[inst.inputs[deps[k]]] += w.block[k];
  });
  std::copy_n(workers_[0].accumulator.data(), n, grad);
  for (std::size_t t = 1; t < workers_.size(); ++t) {
    for (int i = 0; i < n; ++i) grad[i] += workers_[t].accumulator[i];
  }
}

void NlpEvaluator::jac_g(const double* x, double* values) {
  ScopedCpuTimer timer(times_.jac_g);
  ++times_.n_jac_g;
  std::fill(values, values + jacobian_.nnz(), 0.0);
  const auto& instances = nlp_.instances();
  // Instances own disjoint rows, so their entries never coincide: no accumulator needed.
  for_each_instance([&](Worker& w, std::size_t i) {
    const auto& inst = instances[i];
    w.derivs[inst.kernel]->jacobian(w.gather(inst, x), inst.param.data(), w.block.data());
    const auto& scatter = jac_scatter_[i];
    for (std::size_t k = 0; k < scatter.size(); ++k) values[scatter[k]] += w.block[k];
  });
}

void NlpEvaluator::hess_l(const double* x, double sigma, const double* lambda, double* values) {
  ScopedCpuTimer timer(times_.hess_l);
  ++times_.n_hess_l;
  GAITOPT_ASSERT(has_hessian_, "hess_l without second derivatives ({})", backend_name_);
  const int nnz = hessian_.nnz();
  for (Worker& w : workers_) w.accumulator.assign(nnz, 0.0);
  const auto& instances = nlp_.instances();
  for_each_instance([&](Worker& w, std::size_t i) {
    const auto& inst = instances[i];
    w.derivs[inst.kernel]->hessian(w.gather(inst, x), inst.param.data(), sigma,
                                   lambda + inst.first_row, w.block.data());
    const auto& scatter = hess_scatter_[i];
    for (int k : hess_doubled_[i]) w.block[k] *= 2.0;
    for (std::size_t k = 0; k < scatter.size(); ++k) w.accumulator[scatter[k]] += w.block[k];
  });
  std::copy_n(workers_[0].accumulator.data(), nnz, values);
  for (std::size_t t = 1; t < workers_.size(); ++t) {
    for (int k = 0; k < nnz; ++k) values[k] += workers_[t].accumulator[k];
  }
}

std::optional<NonFiniteValue> NlpEvaluator::find_non_finite(const double* x) {
  Worker& w = workers_[0];
  const auto& instances = nlp_.instances();
  for (std::size_t i = 0; i < instances.size(); ++i) {
    const KernelInstance& inst = instances[i];
    const Kernel& kernel = *nlp_.kernels()[inst.kernel];
    KernelDerivatives& d = *w.derivs[inst.kernel];
    const double* in = w.gather(inst, x);
    double objective = 0;
    d.values(in, inst.param.data(), w.out.data(), &objective);
    for (int k = 0; k < kernel.n_out(); ++k) {
      if (!std::isfinite(w.out[k])) return NonFiniteValue{i, k, -1, w.out[k]};
    }
    if (!std::isfinite(objective)) return NonFiniteValue{i, -1, -1, objective};
    const Sparsity& jac = structures_[inst.kernel].jacobian;
    d.jacobian(in, inst.param.data(), w.block.data());
    for (int k = 0; k < jac.nnz(); ++k) {
      if (!std::isfinite(w.block[k])) return NonFiniteValue{i, jac.row[k], jac.col[k], w.block[k]};
    }
    if (kernel.has_objective()) {
      const auto& deps = structures_[inst.kernel].gradient_deps;
      d.gradient(in, inst.param.data(), w.block.data());
      for (std::size_t k = 0; k < deps.size(); ++k) {
        if (!std::isfinite(w.block[k])) return NonFiniteValue{i, -1, deps[k], w.block[k]};
      }
    }
  }
  return std::nullopt;
}

std::string NlpEvaluator::describe(const NonFiniteValue& v, const double* x) const {
  const KernelInstance& inst = nlp_.instances()[v.instance];
  const Kernel& kernel = *nlp_.kernels()[inst.kernel];
  const std::string output = v.output < 0 ? "the objective" : "'" + kernel.output_name(v.output) + "'";
  std::string text =
      v.input < 0
          ? fmt::format("{} = {} in kernel {} at {}", output, v.value, kernel.name(), inst.label)
          : fmt::format("the derivative of {} with respect to '{}' = {} in kernel {} at {}", output,
                        kernel.input_name(v.input), v.value, kernel.name(), inst.label);
  // Inputs at or beyond their bounds are the usual cause; IPOPT keeps iterates inside them
  // up to bound_relax_factor, so "at" means within 1e-6 of the range.
  std::vector<std::string> at_bounds;
  for (int j = 0; j < kernel.n_in(); ++j) {
    const int var = inst.inputs[j];
    const double value = x[var], lo = nlp_.x_lower()[var], hi = nlp_.x_upper()[var];
    const double tolerance = 1e-6 * std::max(1.0, hi - lo);
    if (lo == hi) continue;  // a fixed variable
    if (!std::isfinite(value) || value <= lo + tolerance || value >= hi - tolerance) {
      const double scale = kernel.input_scale(j);
      at_bounds.push_back(fmt::format("{} = {:.6g} (bounds [{:.6g}, {:.6g}])", kernel.input_name(j),
                                      value * scale, lo * scale, hi * scale));
    }
  }
  // Constant data (measured perturbations, tracked samples) can overflow too.
  std::vector<std::string> extreme_data;
  for (std::size_t j = 0; j < inst.param.size(); ++j) {
    if (!std::isfinite(inst.param[j]) || std::abs(inst.param[j]) > 1e100) {
      extreme_data.push_back(fmt::format("entry {} = {:.6g}", j, inst.param[j]));
    }
  }
  if (!extreme_data.empty()) text += fmt::format("; its constant data has {}", fmt::join(extreme_data, ", "));
  if (at_bounds.empty()) {
    text += "; every input of that instance was inside its bounds";
  } else {
    const std::size_t shown = std::min<std::size_t>(at_bounds.size(), 8);
    text += fmt::format("; inputs at or beyond their bounds: {}{}",
                        fmt::join(at_bounds.begin(), at_bounds.begin() + static_cast<long>(shown), "; "),
                        at_bounds.size() > shown ? fmt::format(" and {} more", at_bounds.size() - shown) : "");
  }
  return text;
}

}  // namespace gaitopt
