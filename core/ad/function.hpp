#pragma once
// Function: named inputs and outputs of an expression graph, flattened into a topologically
// ordered instruction list (one work slot per instruction) and evaluated by the interpreter
// (`eval`, the vm) or emitted as C (codegen.hpp).

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/ad/graph.hpp"

namespace gaitopt::ad {

struct Instruction {
  Op op;
  int a = -1, b = -1, c = -1;  ///< operand slots; for kInput, a = input position
  double value = 0;            ///< for kConst
};

class Function {
 public:
  /// `inputs` are kInput nodes of `graph` (their order defines the function's inputs);
  /// `outputs` any nodes. Every input node the outputs reach must be listed.
  Function(std::string name, const Graph& graph, const std::vector<int>& inputs,
           const std::vector<int>& outputs);

  const std::string& name() const { return name_; }
  int n_in() const { return n_in_; }
  int n_out() const { return static_cast<int>(output_slots_.size()); }
  int n_work() const { return static_cast<int>(code_.size()); }
  const std::vector<Instruction>& instructions() const { return code_; }
  const std::vector<int>& output_slots() const { return output_slots_; }

  /// Evaluates with the interpreter: in (dim n_in) → out (dim n_out); work (dim n_work).
  void eval(const double* in, double* out, double* work) const;

  /// Number of instructions per operation (constants and inputs included).
  std::map<std::string, int> op_counts() const;
  /// Operations other than constants and inputs.
  int n_operations() const;
  /// A hash of the name and the instruction list (stable across runs and machines).
  std::uint64_t hash() const;

 private:
  std::string name_;
  int n_in_;
  std::vector<Instruction> code_;
  std::vector<int> output_slots_;
};

}  // namespace gaitopt::ad
