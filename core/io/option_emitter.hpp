#pragma once
// Writing declared options (core/common/options.hpp) back as YAML: the shared keys of the
// effective spec, every default filled in.

#include <yaml-cpp/yaml.h>

#include "core/common/options.hpp"

namespace gaitopt {

/// Writes every option a struct declares as keys of the map `emitter` is in.
class OptionEmitter : public OptionVisitor {
 public:
  explicit OptionEmitter(YAML::Emitter& emitter) : e_(emitter) {}

 protected:
  void number(const NumberOption& o) override;
  void integer(const IntegerOption& o) override;
  void boolean(const BooleanOption& o) override;
  void text(const TextOption& o) override;
  void choice(const ChoiceOption& o) override;
  void pass_through(const PassThroughOption& o) override;
  void section(const OptionInfo& info, const SectionStyle& style,
               const std::function<void(OptionVisitor&)>& visit_inner) override;

 private:
  YAML::Emitter& e_;
};

/// Writes a copy of `options` (the visit needs a mutable object; nothing is changed).
template <class Options>
void emit_options(YAML::Emitter& emitter, Options options) {
  OptionEmitter writer(emitter);
  options.visit(writer);
}

}  // namespace gaitopt
