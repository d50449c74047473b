#pragma once
// One declaration per spec option: its key, type, default, valid values and a line of
// documentation, written once beside the struct member that holds it.
//
// A struct of options declares itself in a member `void visit(OptionVisitor& v)`:
//
//   void SolverOptions::visit(OptionVisitor& v) {
//     v.option("tol", tol, "IPOPT's convergence tolerance on the scaled NLP error",
//              {.min = 1e-16, .max = 1e3});
//     v.option("hessian", hessian, "what IPOPT's Newton steps use for the Lagrangian's Hessian");
//     v.section("finish", finish, "the exact-Hessian finish of an L-BFGS solve", {.flow = true});
//     v.check(ordering == KktOrdering::kAutomatic || linear_solver == LinearSolver::kMumps,
//             "ordering", [&] { return "an ordering for MUMPS; ..."; });
//   }
//
// Each consumer is one OptionVisitor: the spec reader with located errors (core/io/
// option_reader), the effective-spec writer (core/io/option_emitter), the run record's JSON
// and the docs table (core/report/option_listing). The member's value before the visit is
// the default; a default that depends on something else (the problem, another option) is set
// by whoever knows it before reading, and said in `OptionExtras::default_text` for the docs.
// Every mode is an enum with an `EnumTable` (its spellings in a spec and their meanings).

#include <algorithm>
#include <array>
#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/common/error.hpp"

namespace gaitopt {

/// One value of an enum as a spec spells it.
template <class E>
struct EnumValue {
  E value;
  std::string_view name;  ///< the spelling in a spec, e.g. "limited-memory"
  std::string_view doc;   ///< what it means, one line
};

/// Specialize for every enum a spec can name:
///   template <> struct EnumTable<HessianMode> {
///     static constexpr std::array<EnumValue<HessianMode>, 3> values{{...}};
///   };
/// in the order shown to users.
template <class E>
struct EnumTable;

template <class E>
concept SpecEnum = std::is_enum_v<E> && requires {
  { EnumTable<E>::values[0].name } -> std::convertible_to<std::string_view>;
};

/// The spelling of `value`; InternalError for a value missing from the table.
template <SpecEnum E>
std::string_view enum_name(E value) {
  for (const auto& v : EnumTable<E>::values) {
    if (v.value == value) return v.name;
  }
  throw InternalError(fmt::format("internal error: enum value {} has no name",
                                  static_cast<long long>(value)));
}

template <SpecEnum E>
std::optional<E> enum_from_name(std::string_view name) {
  for (const auto& v : EnumTable<E>::values) {
    if (v.name == name) return v.value;
  }
  return std::nullopt;
}

/// Every spelling, in the table's order.
template <SpecEnum E>
std::vector<std::string> enum_names() {
  std::vector<std::string> names;
  for (const auto& v : EnumTable<E>::values) names.emplace_back(v.name);
  return names;
}

/// How a visitor sees one option, whatever its type.
struct OptionInfo {
  std::string_view key;
  std::string_view doc;
  /// The default, when it is not the member's initial value (e.g. "the problem's").
  std::string_view default_text;
};

/// What an option may say besides its key and doc. Numbers: the closed range of valid values
/// (`min`, `max`). Text: `path` resolves a relative value against the spec's folder, and
/// `empty_text` is how an empty value is written back (e.g. "default").
struct OptionExtras {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  std::string_view default_text = {};
  bool path = false;
  std::string_view empty_text = {};
};

struct NumberOption {
  OptionInfo info;
  double* value;
  double min, max;
};

struct IntegerOption {
  OptionInfo info;
  int* value;
  int min, max;
};

struct BooleanOption {
  OptionInfo info;
  bool* value;
};

struct TextOption {
  OptionInfo info;
  std::string* value;
  bool path;                   ///< resolved against the spec's folder
  std::string_view empty_text; ///< written for an empty value ("" = written as is)
};

/// An enum, type-erased: its spellings and meanings, the index of the current value, a setter.
struct ChoiceOption {
  OptionInfo info;
  std::vector<std::pair<std::string_view, std::string_view>> choices;  ///< (name, doc)
  std::function<int()> current;
  std::function<void(int)> set;
  /// Why choice i cannot be used in this build ("" when it can).
  std::function<std::string(int)> unavailable;
};

/// Options passed through by name, e.g. `solver.ipopt: {name: value}`; `reserved` are names
/// that have keys of their own (name, the key to use instead).
struct NamedText {
  std::string name;
  std::string text;      ///< the value as written
  std::string location;  ///< where it was written, for error messages
};
struct PassThroughOption {
  OptionInfo info;
  std::vector<NamedText>* entries;
  const std::vector<std::pair<std::string, std::string>>* reserved;
};

/// How a nested map of options is written into the effective spec.
struct SectionStyle {
  bool flow = false;              ///< on one line: `finish: {hessian: exact, mu: 1e-07}`
  bool in_effective_spec = true;  ///< false: left out (an option that is off)
};

class OptionVisitor {
 public:
  virtual ~OptionVisitor() = default;

  void option(std::string_view key, double& value, std::string_view doc, OptionExtras x = {}) {
    number({{key, doc, x.default_text}, &value, x.min, x.max});
  }
  void option(std::string_view key, int& value, std::string_view doc, OptionExtras x = {}) {
    constexpr double lo = std::numeric_limits<int>::min(), hi = std::numeric_limits<int>::max();
    integer({{key, doc, x.default_text}, &value, static_cast<int>(std::max(x.min, lo)),
             static_cast<int>(std::min(x.max, hi))});
  }
  void option(std::string_view key, bool& value, std::string_view doc, OptionExtras x = {}) {
    boolean({{key, doc, x.default_text}, &value});
  }
  void option(std::string_view key, std::string& value, std::string_view doc,
              OptionExtras x = {}) {
    text({{key, doc, x.default_text}, &value, x.path, x.empty_text});
  }
  /// An enum; `unavailable(value)` says why a value cannot be used in this build ("" if it can).
  template <SpecEnum E>
  void option(std::string_view key, E& value, std::string_view doc, OptionExtras x = {},
              std::type_identity_t<std::function<std::string(E)>> unavailable = {}) {
    const auto& table = EnumTable<E>::values;
    ChoiceOption c{{key, doc, x.default_text}, {}, {}, {}, {}};
    for (const auto& v : table) c.choices.emplace_back(v.name, v.doc);
    c.current = [&value, &table] {
      for (std::size_t i = 0; i < table.size(); ++i) {
        if (table[i].value == value) return static_cast<int>(i);
      }
      throw InternalError("internal error: an enum option holds a value without a name");
    };
    c.set = [&value, &table](int i) { value = table[i].value; };
    c.unavailable = [unavailable, &table](int i) {
      return unavailable ? unavailable(table[i].value) : std::string();
    };
    choice(c);
  }
  void pass_through(std::string_view key, std::vector<NamedText>& entries, std::string_view doc,
                    const std::vector<std::pair<std::string, std::string>>& reserved) {
    pass_through({{key, doc, {}}, &entries, &reserved});
  }
  /// A nested map whose type declares its options in `visit(OptionVisitor&)`.
  template <class Options>
  void section(std::string_view key, Options& options, std::string_view doc,
               SectionStyle style = {}) {
    section({key, doc, {}}, style, [&options](OptionVisitor& inner) { options.visit(inner); });
  }
  /// A rule between options: when `ok` is false the reader fails at `path` (dotted, relative
  /// to this map) with `message()`; other visitors ignore it.
  void check(bool ok, std::string_view path, const std::function<std::string()>& message) {
    if (!ok) failed_check(path, message());
  }
  /// A default that follows another option (e.g. finish.tol = solver.tol / 100): readers set
  /// `target` to `value` before reading on; other visitors ignore it.
  virtual void default_from(double& target, double value) { (void)target, (void)value; }

 protected:
  virtual void number(const NumberOption& o) = 0;
  virtual void integer(const IntegerOption& o) = 0;
  virtual void boolean(const BooleanOption& o) = 0;
  virtual void text(const TextOption& o) = 0;
  virtual void choice(const ChoiceOption& o) = 0;
  virtual void pass_through(const PassThroughOption& o) = 0;
  virtual void section(const OptionInfo& info, const SectionStyle& style,
                       const std::function<void(OptionVisitor&)>& visit_inner) = 0;
  virtual void failed_check(std::string_view path, const std::string& message) {
    (void)path, (void)message;
  }
};

}  // namespace gaitopt
