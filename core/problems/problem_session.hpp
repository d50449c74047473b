#pragma once
// A spec's problem, transcribed: the problem object (which the NLP's kernels refer to), its
// NLP, and what it writes beside the common report. One subclass per problem, made by the
// problem's registration (core/problems/registry.hpp).

#include <string>
#include <vector>

#include "core/ocp/nlp.hpp"
#include "core/ocp/ocp.hpp"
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
  /// The transcribed problem's description and mesh (for what works on any problem: a warm
  /// start, the solution's summary in metrics.json).
  const OcpDescription& description() const { return *description_; }
  int intervals() const { return intervals_of_mesh_; }
  /// The NLP, for a warm start that replaces its starting point.
  Nlp& nlp_to_start() { return nlp_; }

 protected:
  /// Called by a session once it has transcribed `d` on `intervals` mesh intervals.
  void transcribed(const OcpDescription& d, int intervals) {
    description_ = &d;
    intervals_of_mesh_ = intervals;
  }
  Nlp nlp_;
  std::vector<std::string> notes_;

 private:
  const OcpDescription* description_ = nullptr;
  int intervals_of_mesh_ = 0;
};

}  // namespace gaitopt
