#include "core/solve/nlp_evaluator.hpp"

#include <algorithm>
#include <numeric>

#include "core/common/cpu_timer.hpp"
#include "core/common/error.hpp"

namespace gaitopt {

NlpEvaluator::NlpEvaluator(const Nlp& nlp, DerivativeBackend& backend)
    : nlp_(nlp), backend_name_(backend.name()) {
  // Wall time: compiling generated code runs in a child process, invisible to CPU timers.
  const double start = wall_seconds();
  structures_.reserve(nlp.kernels().size());
  std::size_t max_in = 0, max_out = 0, max_nnz = 0;
  for (const auto& kernel : nlp.kernels()) {
    structures_.push_back(analyze_structure(*kernel));
    derivs_.push_back(backend.prepare(*kernel, structures_.back()));
    max_in = std::max<std::size_t>(max_in, kernel->n_in());
    max_out = std::max<std::size_t>(max_out, kernel->n_out());
    max_nnz = std::max<std::size_t>(
        {max_nnz, static_cast<std::size_t>(structures_.back().jacobian.nnz()),
         structures_.back().gradient_deps.size()});
  }
  in_.resize(max_in);
  out_.resize(max_out);
  block_.resize(max_nnz);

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
  has_hessian_ = !derivs_.empty();
  for (const auto& d : derivs_) has_hessian_ = has_hessian_ && d->hessian_structure() != nullptr;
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
    const Sparsity& local = *derivs_[inst.kernel]->hessian_structure();
    for (int k = 0; k < local.nnz(); ++k) keys.push_back(key_of(inst, local, k));
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  hessian_.n_rows = hessian_.n_cols = nlp_.n_variables();
  for (long long key : keys) {
    hessian_.row.push_back(static_cast<int>(key / n));
    hessian_.col.push_back(static_cast<int>(key % n));
  }
  std::size_t max_nnz = block_.size();
  for (const auto& inst : nlp_.instances()) {
    const Sparsity& local = *derivs_[inst.kernel]->hessian_structure();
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
  block_.resize(max_nnz);
}

const double* NlpEvaluator::gather(const KernelInstance& inst, const double* x) {
  for (std::size_t i = 0; i < inst.inputs.size(); ++i) in_[i] = x[inst.inputs[i]];
  return in_.data();
}

double NlpEvaluator::f(const double* x) {
  ScopedCpuTimer timer(times_.nlp_f);
  ++times_.n_f;
  double total = 0;
  for (const auto& inst : nlp_.instances()) {
    if (!nlp_.kernels()[inst.kernel]->has_objective()) continue;
    double objective = 0;
    derivs_[inst.kernel]->values(gather(inst, x), inst.param.data(), out_.data(), &objective);
    total += objective;
  }
  return total;
}

void NlpEvaluator::g(const double* x, double* g) {
  ScopedCpuTimer timer(times_.nlp_g);
  ++times_.n_g;
  for (const auto& inst : nlp_.instances()) {
    double objective = 0;
    derivs_[inst.kernel]->values(gather(inst, x), inst.param.data(), g + inst.first_row,
                                 &objective);
  }
}

void NlpEvaluator::grad_f(const double* x, double* grad) {
  ScopedCpuTimer timer(times_.grad_f);
  ++times_.n_grad_f;
  std::fill(grad, grad + nlp_.n_variables(), 0.0);
  for (const auto& inst : nlp_.instances()) {
    if (!nlp_.kernels()[inst.kernel]->has_objective()) continue;
    const auto& deps = structures_[inst.kernel].gradient_deps;
    derivs_[inst.kernel]->gradient(gather(inst, x), inst.param.data(), block_.data());
    for (std::size_t k = 0; k < deps.size(); ++k) grad[inst.inputs[deps[k]]] += block_[k];
  }
}

void NlpEvaluator::jac_g(const double* x, double* values) {
  ScopedCpuTimer timer(times_.jac_g);
  ++times_.n_jac_g;
  std::fill(values, values + jacobian_.nnz(), 0.0);
  const auto& instances = nlp_.instances();
  for (std::size_t i = 0; i < instances.size(); ++i) {
    const auto& inst = instances[i];
    derivs_[inst.kernel]->jacobian(gather(inst, x), inst.param.data(), block_.data());
    const auto& scatter = jac_scatter_[i];
    for (std::size_t k = 0; k < scatter.size(); ++k) values[scatter[k]] += block_[k];
  }
}

void NlpEvaluator::hess_l(const double* x, double sigma, const double* lambda, double* values) {
  ScopedCpuTimer timer(times_.hess_l);
  ++times_.n_hess_l;
  GAITOPT_ASSERT(has_hessian_, "hess_l without second derivatives ({})", backend_name_);
  std::fill(values, values + hessian_.nnz(), 0.0);
  const auto& instances = nlp_.instances();
  for (std::size_t i = 0; i < instances.size(); ++i) {
    const auto& inst = instances[i];
    derivs_[inst.kernel]->hessian(gather(inst, x), inst.param.data(), sigma,
                                  lambda + inst.first_row, block_.data());
    const auto& scatter = hess_scatter_[i];
    for (int k : hess_doubled_[i]) block_[k] *= 2.0;
    for (std::size_t k = 0; k < scatter.size(); ++k) values[scatter[k]] += block_[k];
  }
}

}  // namespace gaitopt
