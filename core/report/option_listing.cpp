#include "core/report/option_listing.hpp"

#include <cmath>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace gaitopt {
namespace {

class JsonWriter : public OptionVisitor {
 public:
  explicit JsonWriter(nlohmann::ordered_json& j) : j_(j) {}

 protected:
  void number(const NumberOption& o) override { j_[std::string(o.info.key)] = *o.value; }
  void integer(const IntegerOption& o) override { j_[std::string(o.info.key)] = *o.value; }
  void boolean(const BooleanOption& o) override { j_[std::string(o.info.key)] = *o.value; }
  void text(const TextOption& o) override { j_[std::string(o.info.key)] = *o.value; }
  void choice(const ChoiceOption& o) override {
    j_[std::string(o.info.key)] = std::string(o.choices[o.current()].first);
  }
  void pass_through(const PassThroughOption& o) override {
    nlohmann::ordered_json entries = nlohmann::ordered_json::object();
    for (const NamedText& x : *o.entries) entries[x.name] = x.text;
    j_[std::string(o.info.key)] = entries;
  }
  void section(const OptionInfo& info, const SectionStyle&,
               const std::function<void(OptionVisitor&)>& visit_inner) override {
    nlohmann::ordered_json inner = nlohmann::ordered_json::object();
    JsonWriter writer(inner);
    visit_inner(writer);
    j_[std::string(info.key)] = inner;
  }

 private:
  nlohmann::ordered_json& j_;
};

// Markdown cells must not break the table.
std::string cell(std::string text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string range_text(double min, double max) {
  const bool lo = std::isfinite(min), hi = std::isfinite(max);
  if (lo && hi) return fmt::format("[{:g}, {:g}]", min, max);
  if (lo) return fmt::format("≥ {:g}", min);
  if (hi) return fmt::format("≤ {:g}", max);
  return "any";
}

struct Row {
  std::string key, type, default_value, valid, doc;
};

struct EnumList {
  std::string key;
  std::vector<std::pair<std::string_view, std::string_view>> choices;
};

class TableWriter : public OptionVisitor {
 public:
  TableWriter(std::string prefix, std::vector<Row>& rows, std::vector<EnumList>& enums)
      : prefix_(std::move(prefix)), rows_(rows), enums_(enums) {}

 protected:
  void number(const NumberOption& o) override {
    add(o.info, "number", fmt::format("{}", *o.value), range_text(o.min, o.max));
  }
  void integer(const IntegerOption& o) override {
    add(o.info, "integer", fmt::format("{}", *o.value), range_text(o.min, o.max));
  }
  void boolean(const BooleanOption& o) override {
    add(o.info, "boolean", *o.value ? "true" : "false", "true, false");
  }
  void text(const TextOption& o) override {
    add(o.info, o.path ? "path" : "text", fmt::format("`{}`", *o.value), "");
  }
  void choice(const ChoiceOption& o) override {
    std::vector<std::string> names;
    for (const auto& [name, doc] : o.choices) names.push_back(fmt::format("`{}`", name));
    add(o.info, "choice", fmt::format("`{}`", o.choices[o.current()].first),
        fmt::format("{}", fmt::join(names, ", ")));
    enums_.push_back({key(o.info), o.choices});
  }
  void pass_through(const PassThroughOption& o) override {
    add(o.info, "map", "{}", "names and values the library accepts");
  }
  void section(const OptionInfo& info, const SectionStyle&,
               const std::function<void(OptionVisitor&)>& visit_inner) override {
    TableWriter inner(key(info) + ".", rows_, enums_);
    visit_inner(inner);
  }

 private:
  std::string key(const OptionInfo& info) const { return prefix_ + std::string(info.key); }
  void add(const OptionInfo& info, std::string type, std::string value, std::string valid) {
    rows_.push_back({key(info), std::move(type),
                     info.default_text.empty() ? std::move(value) : std::string(info.default_text),
                     std::move(valid), std::string(info.doc)});
  }

  std::string prefix_;
  std::vector<Row>& rows_;
  std::vector<EnumList>& enums_;
};

}  // namespace

nlohmann::ordered_json options_json(const std::function<void(OptionVisitor&)>& visit) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  JsonWriter writer(j);
  visit(writer);
  return j;
}

std::string options_markdown(const std::function<void(OptionVisitor&)>& visit) {
  std::vector<Row> rows;
  std::vector<EnumList> enums;
  TableWriter writer("", rows, enums);
  visit(writer);
  std::string out = "| key | type | default | valid values | meaning |\n|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    out += fmt::format("| `{}` | {} | {} | {} | {} |\n", r.key, r.type, cell(r.default_value),
                       cell(r.valid), cell(r.doc));
  }
  for (const EnumList& e : enums) {
    out += fmt::format("\n`{}`:\n", e.key);
    for (const auto& [name, doc] : e.choices) out += fmt::format("- `{}`: {}\n", name, doc);
  }
  return out;
}

}  // namespace gaitopt
