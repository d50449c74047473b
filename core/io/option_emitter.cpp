#include "core/io/option_emitter.hpp"

#include <string>

namespace gaitopt {

void OptionEmitter::number(const NumberOption& o) {
  e_ << YAML::Key << std::string(o.info.key) << YAML::Value << *o.value;
}

void OptionEmitter::integer(const IntegerOption& o) {
  e_ << YAML::Key << std::string(o.info.key) << YAML::Value << *o.value;
}

void OptionEmitter::boolean(const BooleanOption& o) {
  e_ << YAML::Key << std::string(o.info.key) << YAML::Value << *o.value;
}

void OptionEmitter::text(const TextOption& o) {
  const std::string& value =
      o.value->empty() && !o.empty_text.empty() ? std::string(o.empty_text) : *o.value;
  e_ << YAML::Key << std::string(o.info.key) << YAML::Value << value;
}

void OptionEmitter::choice(const ChoiceOption& o) {
  e_ << YAML::Key << std::string(o.info.key) << YAML::Value
     << std::string(o.choices[o.current()].first);
}

void OptionEmitter::pass_through(const PassThroughOption& o) {
  if (o.entries->empty()) return;
  e_ << YAML::Key << std::string(o.info.key) << YAML::Value << YAML::BeginMap;
  for (const NamedText& x : *o.entries) e_ << YAML::Key << x.name << YAML::Value << x.text;
  e_ << YAML::EndMap;
}

void OptionEmitter::section(const OptionInfo& info, const SectionStyle& style,
                            const std::function<void(OptionVisitor&)>& visit_inner) {
  if (!style.in_effective_spec) return;
  e_ << YAML::Key << std::string(info.key) << YAML::Value;
  if (style.flow) e_ << YAML::Flow;
  e_ << YAML::BeginMap;
  visit_inner(*this);
  e_ << YAML::EndMap;
}

}  // namespace gaitopt
