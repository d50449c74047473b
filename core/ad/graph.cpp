#include "core/ad/graph.hpp"

#include <bit>
#include <utility>

#include "core/common/error.hpp"

namespace gaitopt::ad {
namespace {
thread_local Graph* g_current = nullptr;
}

std::vector<char> reachable(const Graph& g, const std::vector<int>& outputs) {
  std::vector<char> reached(static_cast<std::size_t>(g.size()), 0);
  for (int o : outputs) reached[o] = 1;
  for (int id = g.size() - 1; id >= 0; --id) {  // operands have smaller ids
    if (!reached[id]) continue;
    const Node& n = g.node(id);
    for (int operand : {n.a, n.b, n.c}) {
      if (operand >= 0) reached[operand] = 1;
    }
  }
  return reached;
}

Graph& current_graph() {
  GAITOPT_ASSERT(g_current != nullptr, "a Sym operation outside a GraphScope");
  return *g_current;
}

GraphScope::GraphScope(Graph& g) : previous_(g_current) { g_current = &g; }
GraphScope::~GraphScope() { g_current = previous_; }

std::size_t Graph::KeyHash::operator()(const Key& k) const {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the fields
  auto mix = [&h](std::uint64_t v) {
    h ^= v;
    h *= 1099511628211ull;
  };
  mix(static_cast<std::uint64_t>(k.op));
  mix(static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.a)));
  mix(static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.b)));
  mix(static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.c)));
  mix(k.bits);
  return static_cast<std::size_t>(h);
}

Graph::Graph() {
  zero_ = constant(0.0);
  one_ = constant(1.0);
}

int Graph::intern(const Node& n) {
  const Key key{n.op, n.a, n.b, n.c, std::bit_cast<std::uint64_t>(n.value)};
  const auto [it, inserted] = index_.try_emplace(key, size());
  if (inserted) nodes_.push_back(n);
  return it->second;
}

int Graph::constant(double v) {
  if (v == 0.0) v = 0.0;  // one zero: −0 and +0 fold together
  return intern({Op::kConst, -1, -1, -1, v});
}

int Graph::input(int index) {
  return intern({Op::kInput, -1, -1, -1, static_cast<double>(index)});
}

int Graph::make(Op op, int a, int b, int c) {
  const int n = arity(op);
  GAITOPT_ASSERT(n >= 1 && a >= 0 && a < size() && (n < 2 || (b >= 0 && b < size())) &&
                     (n < 3 || (c >= 0 && c < size())),
                 "operands of {}", op_name(op));
  if (n < 2) b = -1;
  if (n < 3) c = -1;
  // Constant folding.
  if (is_constant(a) && (n < 2 || is_constant(b)) && (n < 3 || is_constant(c))) {
    return constant(eval_op(op, node(a).value, n >= 2 ? node(b).value : 0.0,
                            n >= 3 ? node(c).value : 0.0));
  }
  // Identities. (x·0 → 0 assumes finite x, as CasADi's SX does.)
  switch (op) {
    case Op::kAdd:
      if (is_constant(a, 0)) return b;
      if (is_constant(b, 0)) return a;
      if (a > b) std::swap(a, b);  // commutative: one canonical order
      break;
    case Op::kSub:
      if (is_constant(b, 0)) return a;
      if (is_constant(a, 0)) return make(Op::kNeg, b);
      if (a == b) return zero_;
      break;
    case Op::kMul:
      if (is_constant(a, 0) || is_constant(b, 0)) return zero_;
      if (is_constant(a, 1)) return b;
      if (is_constant(b, 1)) return a;
      if (is_constant(a, -1)) return make(Op::kNeg, b);
      if (is_constant(b, -1)) return make(Op::kNeg, a);
      if (a > b) std::swap(a, b);
      break;
    case Op::kDiv:
      if (is_constant(b, 1)) return a;
      if (is_constant(a, 0)) return zero_;
      break;
    case Op::kNeg:
      if (node(a).op == Op::kNeg) return node(a).a;
      break;
    case Op::kIfElse:
      if (is_constant(a)) return node(a).value != 0 ? b : c;
      if (b == c) return b;
      break;
    default:
      break;
  }
  return intern({op, a, b, c, 0.0});
}

}  // namespace gaitopt::ad
