#include "core/solve/adolc_backend.hpp"

#include "core/common/error.hpp"

#ifdef GAITOPT_HAVE_ADOLC

#include <adolc/adolc.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>

#include "core/common/coloring.hpp"
#include "core/common/cpu_timer.hpp"
#include "core/solve/traced_kernel.hpp"

namespace gaitopt {
namespace {

short next_tag() {
  static std::atomic<int> tag{1};
  return static_cast<short>(tag++);
}

// A dense n × p matrix in the double** form ADOL-C's drivers take.
struct Matrix {
  std::vector<double> data;
  std::vector<double*> rows;
  Matrix(int n, int p) : data(static_cast<std::size_t>(n) * std::max(p, 1), 0.0), rows(n) {
    for (int i = 0; i < n; ++i) rows[i] = data.data() + static_cast<std::size_t>(i) * std::max(p, 1);
  }
};

class AdolcKernel : public KernelDerivatives {
 public:
  AdolcKernel(const Kernel& kernel, const KernelStructure& structure, bool with_hessian,
              std::string& note)
      : kernel_(kernel), structure_(structure), n_(kernel.n_in() + kernel.n_param()),
        m_(kernel.n_out() + 1), x_(n_), y_(m_), u_(m_), z_(n_), v_(n_), w_(n_),
        jac_color_(color_columns(structure.jacobian)),
        seeds_(n_, jac_color_.n_colors), tangents_(m_, jac_color_.n_colors) {
    double seconds = 0;
    {
      ScopedCpuTimer timer(seconds);
      // Inputs and parameters are all independents, so one tape serves every instance.
      std::vector<double> at(n_, 0.1);
      tag_ = next_tag();
      tape(tag_, at);
      for (int c = 0; c < kernel.n_in(); ++c) {
        if (jac_color_.color[c] >= 0) seeds_.rows[c][jac_color_.color[c]] = 1.0;
      }
      if (with_hessian) prepare_hessian();
    }
    note = fmt::format("{}: taped with ADOL-C in {:.3f} s; {} Jacobian colors{}", kernel.name(),
                       seconds, jac_color_.n_colors,
                       with_hessian ? fmt::format(", {} Hessian colors", hess_colors_) : "");
  }

  void values(const double* in, const double* param, double* out, double* objective) override {
    pack(in, param);
    zos_forward(tag_, m_, n_, 0, x_.data(), y_.data());
    std::copy_n(y_.data(), kernel_.n_out(), out);
    *objective = y_[kernel_.n_out()];
  }

  void jacobian(const double* in, const double* param, double* jac_nz) override {
    pack(in, param);
    const int p = jac_color_.n_colors;
    if (p == 0) return;
    fov_forward(tag_, m_, n_, p, x_.data(), seeds_.rows.data(), y_.data(), tangents_.rows.data());
    const Sparsity& s = structure_.jacobian;
    for (int k = 0; k < s.nnz(); ++k) jac_nz[k] = tangents_.rows[s.row[k]][jac_color_.color[s.col[k]]];
  }

  void gradient(const double* in, const double* param, double* grad) override {
    pack(in, param);
    zos_forward(tag_, m_, n_, 1, x_.data(), y_.data());
    std::fill(u_.begin(), u_.end(), 0.0);
    u_[m_ - 1] = 1.0;
    fos_reverse(tag_, m_, n_, u_.data(), z_.data());
    for (std::size_t k = 0; k < structure_.gradient_deps.size(); ++k) {
      grad[k] = z_[structure_.gradient_deps[k]];
    }
  }

  const Sparsity* hessian_structure() const override {
    return hess_colors_ >= 0 ? &hessian_ : nullptr;
  }

  void hessian(const double* in, const double* param, double sigma, const double* lambda,
               double* hess_nz) override {
    pack(in, param);
    std::copy_n(lambda, kernel_.n_out(), u_.data());
    u_[m_ - 1] = sigma;
    for (int c = 0; c < hess_colors_; ++c) {
      for (int i = 0; i < n_; ++i) v_[i] = i < kernel_.n_in() && hess_color_.color[i] == c ? 1.0 : 0.0;
      lagra_hess_vec(tag_, m_, n_, x_.data(), v_.data(), u_.data(), w_.data());
      for (int k : nz_of_color_[c]) hess_nz[k] = w_[hessian_.row[k]];
    }
  }

 private:
  // Tapes the kernel in memory. ADOL-C's default buffers (usrparms.h) hold 524 288 entries
  // each; a larger tape (the 3D tracking kernel) would spill into ADOLC-*.tap files in the
  // working directory and be read back from them in every sweep. So a tape that does not fit
  // is recorded once more with buffers of its own size, and the spilled files are removed.
  void tape(short tag, const std::vector<double>& at) {
    record(tag, at, 0, 0, 0, 0);
    std::size_t stats[STAT_SIZE];
    tapestats(tag, stats);
    if (stats[OP_FILE_ACCESS] == 0 && stats[LOC_FILE_ACCESS] == 0 && stats[VAL_FILE_ACCESS] == 0) return;
    removeTape(tag, ADOLC_REMOVE_COMPLETELY);
    auto fit = [](std::size_t count, std::size_t buffer) {
      return static_cast<unsigned>(std::max(count + 64, buffer));
    };
    record(tag, at, fit(stats[NUM_OPERATIONS], stats[OP_BUFFER_SIZE]),
           fit(stats[NUM_LOCATIONS], stats[LOC_BUFFER_SIZE]),
           fit(stats[NUM_VALUES], stats[VAL_BUFFER_SIZE]),
           fit(2 * stats[TAY_STACK_SIZE], stats[TAY_BUFFER_SIZE]));
  }

  // One recording; buffer sizes of 0 take ADOL-C's defaults.
  void record(short tag, const std::vector<double>& at, unsigned obs, unsigned lbs, unsigned vbs,
              unsigned tbs) {
    const int n_in = kernel_.n_in(), n_param = kernel_.n_param(), n_out = kernel_.n_out();
    if (obs == 0)
      trace_on(tag);
    else
      trace_on(tag, 0, obs, lbs, vbs, tbs);
    {
      std::vector<adouble> in(n_in), param(n_param), out(n_out);
      adouble objective;
      for (int i = 0; i < n_in; ++i) in[i] <<= at[i];
      for (int i = 0; i < n_param; ++i) param[i] <<= at[n_in + i];
      kernel_.eval(in.data(), param.data(), out.data(), &objective);
      double sink = 0;
      for (int i = 0; i < n_out; ++i) out[i] >>= sink;
      objective >>= sink;
    }
    trace_off();
  }

  // The Lagrangian's structure from the kernel's expression graph (the same pattern the
  // graph backends use). ADOL-C's hess_pat gives it too, but takes minutes on a
  // musculoskeletal kernel (measured: > 160 s for the 2D model's 84 inputs).
  void prepare_hessian() {
    hessian_ = trace_kernel(kernel_, structure_, true).hessian_pattern;
    Sparsity full;
    full.n_rows = full.n_cols = kernel_.n_in();
    std::vector<std::pair<int, int>> entries;
    for (int k = 0; k < hessian_.nnz(); ++k) {
      entries.push_back({hessian_.row[k], hessian_.col[k]});
      if (hessian_.row[k] != hessian_.col[k]) entries.push_back({hessian_.col[k], hessian_.row[k]});
    }
    std::sort(entries.begin(), entries.end());
    for (auto [r, c] : entries) {
      full.row.push_back(r);
      full.col.push_back(c);
    }
    hess_color_ = color_columns(full);
    hess_colors_ = hess_color_.n_colors;
    nz_of_color_.assign(hess_colors_, {});
    for (int k = 0; k < hessian_.nnz(); ++k) nz_of_color_[hess_color_.color[hessian_.col[k]]].push_back(k);
  }

  void pack(const double* in, const double* param) {
    std::copy_n(in, kernel_.n_in(), x_.data());
    std::copy_n(param, kernel_.n_param(), x_.data() + kernel_.n_in());
  }

  const Kernel& kernel_;
  const KernelStructure structure_;
  int n_, m_;
  short tag_ = 0;
  std::vector<double> x_, y_, u_, z_, v_, w_;
  ColumnColoring jac_color_;
  Matrix seeds_, tangents_;
  Sparsity hessian_;
  ColumnColoring hess_color_;
  int hess_colors_ = -1;
  std::vector<std::vector<int>> nz_of_color_;
};

class AdolcBackend : public DerivativeBackend {
 public:
  explicit AdolcBackend(const BackendOptions& options) : options_(options) {}
  std::string name() const override { return "adolc"; }
  bool provides_exact_hessian() const override { return true; }
  std::unique_ptr<KernelDerivatives> prepare(const Kernel& kernel,
                                             const KernelStructure& structure) override {
    std::string note;
    auto k = std::make_unique<AdolcKernel>(kernel, structure, options_.exact_hessian, note);
    notes_.push_back(note);
    return k;
  }

 private:
  BackendOptions options_;
};

}  // namespace

bool adolc_available() { return true; }

std::unique_ptr<DerivativeBackend> make_adolc_backend(const BackendOptions& options) {
  return std::make_unique<AdolcBackend>(options);
}

}  // namespace gaitopt

#else  // without ADOL-C

namespace gaitopt {
bool adolc_available() { return false; }
std::unique_ptr<DerivativeBackend> make_adolc_backend(const BackendOptions&) {
  throw Error("derivatives: adolc is unavailable: gaitopt was built without ADOL-C (install "
              "libadolc-dev and rebuild); available: codegen, vm, fd");
}
}  // namespace gaitopt

#endif
