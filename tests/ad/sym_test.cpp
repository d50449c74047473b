// The recording scalar, graph and transformations: every operation's derivative against
// central differences and closed forms, forward vs reverse mode, sparsity against dense
// evaluation, hash-consing and if_else on both sides of the branch.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "core/ad/derivatives.hpp"
#include "core/ad/function.hpp"
#include "core/ad/sym.hpp"

namespace gaitopt::ad {
namespace {

// f(x, y, z) recorded once; value and gradient by the vm.
struct Recorded {
  Graph g;
  std::vector<int> inputs;
  std::unique_ptr<Function> value, grad_reverse, grad_forward;

  explicit Recorded(const std::function<Sym(Sym, Sym, Sym)>& f) {
    GraphScope scope(g);
    for (int i = 0; i < 3; ++i) inputs.push_back(g.input(i));
    const Sym r = f(Sym::from_id(inputs[0]), Sym::from_id(inputs[1]), Sym::from_id(inputs[2]));
    value = std::make_unique<Function>("f", g, inputs, std::vector<int>{r.id()});
    grad_reverse = std::make_unique<Function>("df_rev", g, inputs, gradient(g, r.id(), inputs));
    std::vector<int> fwd;
    for (int k = 0; k < 3; ++k) {
      std::vector<int> seeds(3, g.zero());
      seeds[k] = g.one();
      fwd.push_back(forward(g, {r.id()}, inputs, seeds)[0]);
    }
    grad_forward = std::make_unique<Function>("df_fwd", g, inputs, fwd);
  }
  double operator()(const std::array<double, 3>& x) const {
    std::vector<double> w(value->n_work());
    double out = 0;
    value->eval(x.data(), &out, w.data());
    return out;
  }
  std::array<double, 3> grad(const Function& f, const std::array<double, 3>& x) const {
    std::vector<double> w(f.n_work());
    std::array<double, 3> out{};
    f.eval(x.data(), out.data(), w.data());
    return out;
  }
};

struct OpCase {
  const char* name;
  std::function<Sym(Sym, Sym, Sym)> f;
  std::array<double, 3> at;
};

TEST(SymOps, EveryDerivativeMatchesCentralDifferences) {
  const std::vector<OpCase> cases = {
      {"add", [](Sym x, Sym y, Sym) { return x + y; }, {0.3, -1.2, 0}},
      {"sub", [](Sym x, Sym y, Sym) { return x - y; }, {0.3, -1.2, 0}},
      {"mul", [](Sym x, Sym y, Sym) { return x * y; }, {0.3, -1.2, 0}},
      {"div", [](Sym x, Sym y, Sym) { return x / y; }, {0.3, -1.2, 0}},
      {"neg", [](Sym x, Sym, Sym) { return -x; }, {0.3, 0, 0}},
      {"sin", [](Sym x, Sym, Sym) { return sin(x); }, {0.7, 0, 0}},
      {"cos", [](Sym x, Sym, Sym) { return cos(x); }, {0.7, 0, 0}},
      {"tan", [](Sym x, Sym, Sym) { return tan(x); }, {0.7, 0, 0}},
      {"asin", [](Sym x, Sym, Sym) { return asin(x); }, {0.4, 0, 0}},
      {"acos", [](Sym x, Sym, Sym) { return acos(x); }, {0.4, 0, 0}},
      {"atan", [](Sym x, Sym, Sym) { return atan(x); }, {0.4, 0, 0}},
      {"atan2", [](Sym x, Sym y, Sym) { return atan2(x, y); }, {0.4, -0.9, 0}},
      {"exp", [](Sym x, Sym, Sym) { return exp(x); }, {0.4, 0, 0}},
      {"log", [](Sym x, Sym, Sym) { return log(x); }, {0.4, 0, 0}},
      {"sqrt", [](Sym x, Sym, Sym) { return sqrt(x); }, {0.4, 0, 0}},
      {"pow_const", [](Sym x, Sym, Sym) { return pow(x, Sym(3.5)); }, {0.8, 0, 0}},
      {"pow_var", [](Sym x, Sym y, Sym) { return pow(x, y); }, {0.8, 1.7, 0}},
      {"tanh", [](Sym x, Sym, Sym) { return tanh(x); }, {0.4, 0, 0}},
      {"sinh", [](Sym x, Sym, Sym) { return sinh(x); }, {0.4, 0, 0}},
      {"cosh", [](Sym x, Sym, Sym) { return cosh(x); }, {0.4, 0, 0}},
      {"abs_neg", [](Sym x, Sym, Sym) { return abs(x); }, {-0.4, 0, 0}},
      {"abs_pos", [](Sym x, Sym, Sym) { return abs(x); }, {0.4, 0, 0}},
      {"square", [](Sym x, Sym, Sym) { return square(x); }, {-0.4, 0, 0}},
      {"fmin", [](Sym x, Sym y, Sym) { return fmin(x, y); }, {0.4, 0.9, 0}},
      {"fmax", [](Sym x, Sym y, Sym) { return fmax(x, y); }, {0.4, 0.9, 0}},
      {"if_else", [](Sym x, Sym y, Sym z) { return if_else(x > Sym(0), y * y, z * z * z); }, {0.4, 0.9, -0.5}},
      {"chain", [](Sym x, Sym y, Sym z) { return sin(x * y) / (1.0 + exp(z)) + sqrt(x * x + y * y); }, {0.4, 0.9, -0.5}},
  };
  for (const OpCase& c : cases) {
    const Recorded r(c.f);
    const auto rev = r.grad(*r.grad_reverse, c.at);
    const auto fwd = r.grad(*r.grad_forward, c.at);
    for (int k = 0; k < 3; ++k) {
      auto plus = c.at, minus = c.at;
      const double h = 1e-6;
      plus[k] += h;
      minus[k] -= h;
      const double fd = (r(plus) - r(minus)) / (2 * h);
      EXPECT_NEAR(rev[k], fd, 1e-7 * std::max(1.0, std::abs(fd))) << c.name << " d/dx" << k;
      EXPECT_NEAR(fwd[k], rev[k], 1e-14 * std::max(1.0, std::abs(rev[k]))) << c.name << " fwd vs rev";
    }
  }
}

TEST(SymOps, ClosedForms) {
  const Recorded p([](Sym x, Sym, Sym) { return pow(x, Sym(3.0)); });
  EXPECT_NEAR(p.grad(*p.grad_reverse, {2.0, 0, 0})[0], 12.0, 1e-13);
  const Recorded s([](Sym x, Sym, Sym) { return sin(x) * cos(x); });  // d = cos 2x
  EXPECT_NEAR(s.grad(*s.grad_reverse, {0.3, 0, 0})[0], std::cos(0.6), 1e-15);
  const Recorded e([](Sym x, Sym y, Sym) { return exp(x * y); });
  const auto g = e.grad(*e.grad_reverse, {0.5, 2.0, 0});
  EXPECT_NEAR(g[0], 2.0 * std::exp(1.0), 1e-14);
  EXPECT_NEAR(g[1], 0.5 * std::exp(1.0), 1e-14);
}

TEST(SymOps, IfElseStaysValidOnBothSidesOfTheBranch) {
  // Recorded once at no particular point; evaluated on both sides.
  const Recorded r([](Sym x, Sym, Sym) { return if_else(x > Sym(0), x * x, -3.0 * x); });
  EXPECT_DOUBLE_EQ(r({2.0, 0, 0}), 4.0);
  EXPECT_DOUBLE_EQ(r({-1.0, 0, 0}), 3.0);
  EXPECT_DOUBLE_EQ(r.grad(*r.grad_reverse, {2.0, 0, 0})[0], 4.0);
  EXPECT_DOUBLE_EQ(r.grad(*r.grad_reverse, {-1.0, 0, 0})[0], -3.0);
}

TEST(Graph, HashConsingSharesIdenticalSubexpressions) {
  Graph g;
  GraphScope scope(g);
  const Sym x = Sym::from_id(g.input(0)), y = Sym::from_id(g.input(1));
  const int before = g.size();
  const Sym a = sin(x * y);
  const int after_one = g.size();
  const Sym b = sin(y * x);  // commutative operands are ordered: the same node
  EXPECT_EQ(a.id(), b.id());
  EXPECT_EQ(g.size(), after_one);
  EXPECT_EQ(after_one - before, 2);  // one MUL, one SIN
  const Sym c = a + b;
  const Function f("f", g, {x.id(), y.id()}, {c.id()});
  EXPECT_EQ(f.op_counts().at("sin"), 1);
}

TEST(Graph, ConstantFoldingAndIdentities) {
  Graph g;
  GraphScope scope(g);
  const Sym x = Sym::from_id(g.input(0));
  EXPECT_TRUE(g.is_constant((Sym(2.0) * Sym(3.0) + Sym(1.0)).id(), 7.0));
  EXPECT_EQ((x + 0.0).id(), x.id());
  EXPECT_EQ((x * 1.0).id(), x.id());
  EXPECT_EQ((x * 0.0).id(), g.zero());
  EXPECT_EQ((x - x).id(), g.zero());
  EXPECT_EQ((-(-x)).id(), x.id());
  EXPECT_EQ(if_else(Sym(1.0), x, Sym(5.0)).id(), x.id());
}

TEST(Sparsity, JacobianPatternMatchesDenseEvaluation) {
  Graph g;
  GraphScope scope(g);
  std::vector<int> in;
  std::vector<Sym> x;
  for (int i = 0; i < 6; ++i) {
    in.push_back(g.input(i));
    x.push_back(Sym::from_id(in.back()));
  }
  // A banded function with a dense last row.
  std::vector<int> out;
  for (int i = 0; i + 1 < 6; ++i) out.push_back((sin(x[i]) * x[i + 1]).id());
  Sym sum = 0.0;
  for (const Sym& v : x) sum += v * v;
  out.push_back(sum.id());
  const Sparsity p = jacobian_sparsity(g, out, in);
  EXPECT_EQ(p.nnz(), 5 * 2 + 6);
  const std::vector<int> jac = sparse_jacobian(g, out, in, p);
  const Function fj("jac", g, in, jac), fv("f", g, in, out);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> d(-1, 1);
  std::vector<double> at(6), w(std::max(fj.n_work(), fv.n_work())), J(p.nnz()), f0(6), f1(6);
  for (double& v : at) v = d(rng);
  fj.eval(at.data(), J.data(), w.data());
  for (int c = 0; c < 6; ++c) {
    auto plus = at, minus = at;
    plus[c] += 1e-6;
    minus[c] -= 1e-6;
    fv.eval(plus.data(), f1.data(), w.data());
    fv.eval(minus.data(), f0.data(), w.data());
    for (int r = 0; r < 6; ++r) {
      const double dense = (f1[r] - f0[r]) / 2e-6;
      double sparse = 0;
      bool in_pattern = false;
      for (int k = 0; k < p.nnz(); ++k) {
        if (p.row[k] == r && p.col[k] == c) {
          sparse = J[k];
          in_pattern = true;
        }
      }
      if (!in_pattern) {
        EXPECT_EQ(dense, 0.0) << r << "," << c;
      }
      EXPECT_NEAR(sparse, dense, 1e-8) << r << "," << c;
    }
  }
}

TEST(Hessian, LowerTriangleMatchesClosedForm) {
  Graph g;
  GraphScope scope(g);
  const Sym x = Sym::from_id(g.input(0)), y = Sym::from_id(g.input(1)), z = Sym::from_id(g.input(2));
  const Sym f = x * x * y + sin(z);  // H = [[2y, 2x, 0], [2x, 0, 0], [0, 0, −sin z]]
  const SparseHessian h = sparse_hessian(g, f.id(), {x.id(), y.id(), z.id()});
  const Function fh("h", g, {x.id(), y.id(), z.id()}, h.entries);
  const double at[3] = {0.5, 2.0, 0.3};
  std::vector<double> w(fh.n_work()), v(h.entries.size());
  fh.eval(at, v.data(), w.data());
  ASSERT_EQ(h.pattern.nnz(), 3);  // (0,0), (1,0), (2,2)
  EXPECT_EQ(h.pattern.row, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(h.pattern.col, (std::vector<int>{0, 0, 2}));
  EXPECT_NEAR(v[0], 4.0, 1e-15);
  EXPECT_NEAR(v[1], 1.0, 1e-15);
  EXPECT_NEAR(v[2], -std::sin(0.3), 1e-15);
}

}  // namespace
}  // namespace gaitopt::ad
