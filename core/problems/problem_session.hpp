#pragma once
// A spec's problem, transcribed: the problem object (which the NLP's kernels refer to), its
// NLP, and what it writes beside the common report. One subclass per problem, made by the
// problem's registration (core/problems/registry.hpp).

#include <string>
#include <vector>

#include "core/ocp/nlp.hpp"
#include "core/report/run_report.hpp"

namespace gaitopt {

class ProblemSession {
 public:
  virtual ~ProblemSession() = default;
  virtual std::string name() const = 0;
  const Nlp& nlp() const { return nlp_; }
  /// Things the user should know about the set-up (initial guess, assumptions).
  const std::vector<std::string>& notes() const { return notes_; }
  /// Writes the problem's own result files for the (scaled) NLP solution `x` into `dir` and
  /// adds their descriptions, sections and metrics to `record`. Called for failed solves too.
  virtual void write_results(const std::string& dir, const std::vector<double>& x,
                             RunRecord& record) const = 0;

 protected:
  Nlp nlp_;
  std::vector<std::string> notes_;
};

}  // namespace gaitopt
