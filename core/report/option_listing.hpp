#pragma once
// Declared options (core/common/options.hpp) as a run records them and as docs list them.

#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/common/options.hpp"

namespace gaitopt {

/// Every option `visit` declares as JSON, sections as nested objects, enums by name (the run
/// record's `options`, docs/reports.md).
nlohmann::ordered_json options_json(const std::function<void(OptionVisitor&)>& visit);

/// A Markdown table of every option `visit` declares: key path (under `prefix`), type,
/// default, valid values, meaning; then each enum's values with their meanings.
std::string options_markdown(const std::function<void(OptionVisitor&)>& visit);

}  // namespace gaitopt
