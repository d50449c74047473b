// Must not compile: a problem class without `dynamics` handed to the transcription. The
// compiler's message names the requirement it fails (the test Ocp.AProblemWithoutDynamics…).
#include "core/ocp/radau_transcription.hpp"

namespace {

struct WithoutDynamics {
  std::string name() const { return "x"; }
  const gaitopt::OcpDescription& description() const { return d; }
  template <class S> S lagrange(const S*, const S*, const S*, const S*) const { return S(0.0); }
  template <class S> void boundary(const S*, const S*, const S*, const S&, S*) const {}
  template <class S> void path(const S*, const S*, const S*, const S*, S*) const {}
  std::vector<double> interval_data(int, double) const { return {}; }
  gaitopt::OcpDescription d;
};

}  // namespace

gaitopt::Nlp probe() { return gaitopt::transcribe_radau(WithoutDynamics{}, 3, {}); }
