#pragma once
// The expression graph: a flat list of nodes, each created after its operands (so node ids
// are a topological order). Nodes are hash-consed (an identical operation on identical
// operands returns the existing node, so common subexpressions are shared as they are made),
// constants are folded, and trivial identities (x+0, x·1, x·0, −(−x), x−x, …) are applied at
// creation.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/ad/op.hpp"

namespace gaitopt::ad {

struct Node {
  Op op = Op::kConst;
  int a = -1, b = -1, c = -1;  ///< operand node ids (-1 unused)
  double value = 0;            ///< constant value, or input number for kInput
};

class Graph {
 public:
  Graph();

  int constant(double v);
  /// A new input node numbered `index` (its position among the inputs of a Function).
  int input(int index);
  /// The node for op on the given operands, after folding and simplification.
  int make(Op op, int a, int b = -1, int c = -1);

  const Node& node(int id) const { return nodes_[static_cast<std::size_t>(id)]; }
  int size() const { return static_cast<int>(nodes_.size()); }
  bool is_constant(int id) const { return node(id).op == Op::kConst; }
  bool is_constant(int id, double v) const { return is_constant(id) && node(id).value == v; }

  int zero() const { return zero_; }
  int one() const { return one_; }

 private:
  struct Key {
    Op op;
    int a, b, c;
    std::uint64_t bits;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const;
  };
  int intern(const Node& n);

  std::vector<Node> nodes_;
  std::unordered_map<Key, int, KeyHash> index_;
  int zero_ = -1, one_ = -1;
};

/// 1 for every node that one of `outputs` depends on (outputs included), else 0.
std::vector<char> reachable(const Graph& g, const std::vector<int>& outputs);

/// The graph that Sym operations record into, set by a GraphScope on this thread.
Graph& current_graph();

class GraphScope {
 public:
  explicit GraphScope(Graph& g);
  ~GraphScope();
  GraphScope(const GraphScope&) = delete;
  GraphScope& operator=(const GraphScope&) = delete;

 private:
  Graph* previous_;
};

}  // namespace gaitopt::ad
