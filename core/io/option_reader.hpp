#pragma once
// Reading declared options (core/common/options.hpp) from one map of a spec, with the located
// errors of MapReader: file, line and column, key path, what was expected, the valid choices.

#include "core/common/options.hpp"
#include "core/io/yaml_reader.hpp"

namespace gaitopt {

/// Reads every option a struct declares from `map`; a nested section is read from its own
/// map, whose unknown keys are refused. The caller finishes `map` (its other keys may belong
/// to someone else).
class OptionReader : public OptionVisitor {
 public:
  explicit OptionReader(MapReader& map) : map_(map) {}
  void default_from(double& target, double value) override { target = value; }

 protected:
  void number(const NumberOption& o) override;
  void integer(const IntegerOption& o) override;
  void boolean(const BooleanOption& o) override;
  void text(const TextOption& o) override;
  void choice(const ChoiceOption& o) override;
  void pass_through(const PassThroughOption& o) override;
  void section(const OptionInfo& info, const SectionStyle& style,
               const std::function<void(OptionVisitor&)>& visit_inner) override;
  void failed_check(std::string_view path, const std::string& message) override;

 private:
  MapReader& map_;
};

/// Reads `options` (any type with `visit(OptionVisitor&)`) from `map`.
template <class Options>
void read_options(MapReader& map, Options& options) {
  OptionReader reader(map);
  options.visit(reader);
}

}  // namespace gaitopt
