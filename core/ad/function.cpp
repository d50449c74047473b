#include "core/ad/function.hpp"

#include <bit>

#include "core/common/error.hpp"

namespace gaitopt::ad {

Function::Function(std::string name, const Graph& g, const std::vector<int>& inputs,
                   const std::vector<int>& outputs)
    : name_(std::move(name)), n_in_(static_cast<int>(inputs.size())) {
  // What the outputs reach; node ids are a topological order already.
  const std::vector<char> reached = reachable(g, outputs);
  std::vector<int> input_position(static_cast<std::size_t>(g.size()), -1);
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    GAITOPT_ASSERT(g.node(inputs[k]).op == Op::kInput, "input {} of {} is not an input node", k,
                   name_);
    input_position[inputs[k]] = static_cast<int>(k);
  }
  std::vector<int> slot(static_cast<std::size_t>(g.size()), -1);
  for (int id = 0; id < g.size(); ++id) {
    if (!reached[id]) continue;
    const Node& n = g.node(id);
    Instruction ins{n.op};
    if (n.op == Op::kConst) {
      ins.value = n.value;
    } else if (n.op == Op::kInput) {
      GAITOPT_ASSERT(input_position[id] >= 0, "{} depends on an input that is not listed", name_);
      ins.a = input_position[id];
    } else {
      ins.a = n.a >= 0 ? slot[n.a] : -1;
      ins.b = n.b >= 0 ? slot[n.b] : -1;
      ins.c = n.c >= 0 ? slot[n.c] : -1;
    }
    slot[id] = static_cast<int>(code_.size());
    code_.push_back(ins);
  }
  for (int o : outputs) output_slots_.push_back(slot[o]);
}

void Function::eval(const double* in, double* out, double* w) const {
  const std::size_t n = code_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Instruction& ins = code_[i];
    switch (ins.op) {
      case Op::kConst:
        w[i] = ins.value;
        break;
      case Op::kInput:
        w[i] = in[ins.a];
        break;
      default:
        w[i] = eval_op(ins.op, w[ins.a], ins.b >= 0 ? w[ins.b] : 0.0, ins.c >= 0 ? w[ins.c] : 0.0);
    }
  }
  for (std::size_t k = 0; k < output_slots_.size(); ++k) out[k] = w[output_slots_[k]];
}

std::map<std::string, int> Function::op_counts() const {
  std::map<std::string, int> counts;
  for (const auto& ins : code_) ++counts[op_name(ins.op)];
  return counts;
}

int Function::n_operations() const {
  int n = 0;
  for (const auto& ins : code_) n += ins.op != Op::kConst && ins.op != Op::kInput;
  return n;
}

std::uint64_t Function::hash() const {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      h ^= (v >> (8 * i)) & 0xff;
      h *= 1099511628211ull;
    }
  };
  for (char ch : name_) mix(static_cast<unsigned char>(ch));
  mix(static_cast<std::uint64_t>(n_in_));
  for (const auto& ins : code_) {
    mix(static_cast<std::uint64_t>(ins.op));
    mix(static_cast<std::uint64_t>(static_cast<std::uint32_t>(ins.a)));
    mix(static_cast<std::uint64_t>(static_cast<std::uint32_t>(ins.b)));
    mix(static_cast<std::uint64_t>(static_cast<std::uint32_t>(ins.c)));
    mix(std::bit_cast<std::uint64_t>(ins.value));
  }
  for (int s : output_slots_) mix(static_cast<std::uint64_t>(s));
  return h;
}

}  // namespace gaitopt::ad
