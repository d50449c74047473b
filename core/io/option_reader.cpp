#include "core/io/option_reader.hpp"

#include <fmt/ranges.h>

namespace gaitopt {

void OptionReader::number(const NumberOption& o) {
  *o.value = map_.number(std::string(o.info.key), *o.value, o.min, o.max);
}

void OptionReader::integer(const IntegerOption& o) {
  *o.value = map_.integer(std::string(o.info.key), *o.value, o.min, o.max);
}

void OptionReader::boolean(const BooleanOption& o) {
  *o.value = map_.boolean(std::string(o.info.key), *o.value);
}

void OptionReader::text(const TextOption& o) {
  const std::string key(o.info.key);
  // The word an effective spec writes for an empty value reads back as empty.
  if (!o.empty_text.empty() && map_.string(key, *o.value) == o.empty_text) {
    o.value->clear();
    return;
  }
  *o.value = o.path ? map_.path(key, *o.value) : map_.string(key, *o.value);
}

void OptionReader::choice(const ChoiceOption& o) {
  const std::string key(o.info.key);
  std::vector<std::string> available;
  for (std::size_t i = 0; i < o.choices.size(); ++i) {
    if (o.unavailable(static_cast<int>(i)).empty()) available.emplace_back(o.choices[i].first);
  }
  const std::string given = map_.string(key, std::string(o.choices[o.current()].first));
  for (std::size_t i = 0; i < o.choices.size(); ++i) {
    if (o.choices[i].first != given) continue;
    if (const std::string why = o.unavailable(static_cast<int>(i)); !why.empty()) {
      map_.fail(key, fmt::format("{}; available: {}", why, fmt::join(available, ", ")));
    }
    o.set(static_cast<int>(i));
    return;
  }
  map_.choice(key, given, available);  // not a choice: fails with the valid ones
}

void OptionReader::pass_through(const PassThroughOption& o) {
  const std::string key(o.info.key);
  MapReader entries = map_.map(key);
  for (const auto& [name, text, where] : entries.scalar_entries()) {
    for (const auto& [option, instead] : *o.reserved) {
      if (name == option) {
        throw Error(fmt::format("{}: '{}' is set through {}, not {}", where, name, instead,
                                map_.path_of(key)));
      }
    }
    o.entries->push_back({name, text, where});
  }
}

void OptionReader::section(const OptionInfo& info, const SectionStyle&,
                           const std::function<void(OptionVisitor&)>& visit_inner) {
  MapReader inner = map_.map(std::string(info.key));
  OptionReader reader(inner);
  visit_inner(reader);
  inner.finish();
}

void OptionReader::failed_check(std::string_view path, const std::string& message) {
  // The key of a dotted path is located in its own map.
  MapReader at = map_;
  std::string_view rest = path;
  for (auto dot = rest.find('.'); dot != std::string_view::npos; dot = rest.find('.')) {
    at = at.map(std::string(rest.substr(0, dot)));
    rest.remove_prefix(dot + 1);
  }
  at.fail(std::string(rest), message);
}

}  // namespace gaitopt
