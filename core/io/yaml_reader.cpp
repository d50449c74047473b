#include "core/io/yaml_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

namespace gaitopt {
namespace {

std::string join_path(const std::string& base, const std::string& key) {
  return base.empty() ? key : base + "." + key;
}

std::string describe(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}

}  // namespace

namespace {

std::string where(const std::string& file, const YAML::Mark& mark, const std::string& key_path) {
  const std::string at = key_path.empty() ? "(top level)" : key_path;
  if (mark.is_null()) return fmt::format("{}: {}", file, at);
  return fmt::format("{}:{}:{}: {}", file, mark.line + 1, mark.column + 1, at);
}

}  // namespace

void check_yaml_document(const YAML::Node& root, const std::string& file, const YamlLimits& limits) {
  // Depth first with a stack of its own: a deeply nested document must not exhaust ours.
  std::vector<std::pair<YAML::Node, std::string>> pending{{root, ""}};
  std::size_t values = 0;
  while (!pending.empty()) {
    auto [node, key_path] = std::move(pending.back());
    pending.pop_back();
    if (!node) continue;
    if (++values > limits.max_values) {
      throw Error(fmt::format("{}: the file holds more than {} values (an alias counts at each use); "
                              "gaitopt's files are far smaller",
                              where(file, node.Mark(), key_path), limits.max_values));
    }
    if (node.IsSequence()) {
      if (node.size() > limits.max_list) {
        throw Error(fmt::format("{}: a list of {} items; gaitopt reads lists of at most {} (data "
                                "belong in the files a spec names)",
                                where(file, node.Mark(), key_path), node.size(), limits.max_list));
      }
      for (std::size_t i = 0; i < node.size(); ++i) {
        pending.emplace_back(node[i], fmt::format("{}[{}]", key_path, i));
      }
    } else if (node.IsMap()) {
      std::map<std::string, YAML::Mark> seen;
      for (const auto& entry : node) {
        const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "";
        const std::string path = join_path(key_path, key);
        if (entry.first.IsScalar()) {
          const auto [first, fresh] = seen.emplace(key, entry.first.Mark());
          if (!fresh) {
            throw Error(fmt::format("{}: the key '{}' is given twice in this map (first at line "
                                    "{}, column {}); keep one",
                                    where(file, entry.first.Mark(), path), key,
                                    first->second.line + 1, first->second.column + 1));
          }
        }
        pending.emplace_back(entry.second, path);
      }
    }
  }
}

YAML::Node load_yaml_file(const std::string& path, const std::string& what, const YamlLimits& limits) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(fmt::format("{}: {} not found", path, what));
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > limits.max_bytes) {
    throw Error(fmt::format("{}: the {} is {:.1f} MiB; gaitopt reads one of at most {:.0f} MiB "
                            "(data belong in the files it names)",
                            path, what, static_cast<double>(size) / (1 << 20),
                            static_cast<double>(limits.max_bytes) / (1 << 20)));
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    throw Error(fmt::format("{}:{}:{}: not valid YAML: {}", path, e.mark.line + 1, e.mark.column + 1, e.msg));
  }
  check_yaml_document(root, path, limits);
  return root;
}

MapReader::MapReader(YAML::Node node, std::string path, std::shared_ptr<const SpecSource> source)
    : MapReader(node, std::move(path), std::move(source), node) {}

MapReader::MapReader(YAML::Node node, std::string path, std::shared_ptr<const SpecSource> source,
                     YAML::Node root)
    : node_(std::move(node)), root_(std::move(root)), path_(std::move(path)), source_(std::move(source)) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    throw Error(fmt::format("{}: expected a map of keys, got {}", location(), describe(node_)));
  }
}

MapReader& MapReader::operator=(const MapReader& other) {
  if (this == &other) return *this;
  node_.reset(other.node_);
  root_.reset(other.root_);
  path_ = other.path_;
  source_ = other.source_;
  read_ = other.read_;
  return *this;
}

bool MapReader::has(const std::string& key) const {
  return node_ && node_.IsMap() && node_[key] && !node_[key].IsNull();
}

bool MapReader::is_map(const std::string& key) const { return has(key) && node_[key].IsMap(); }
bool MapReader::is_list(const std::string& key) const { return has(key) && node_[key].IsSequence(); }

std::string MapReader::path_of(const std::string& key) const { return join_path(path_, key); }

std::string MapReader::location(const std::string& key) const {
  const std::string p = key.empty() ? path_ : path_of(key);
  const YAML::Node n = !key.empty() && has(key) ? node_[key] : node_;
  if (const std::string set = command_line_origin(p, n); !set.empty()) {
    return fmt::format("{}: {}", set, p);
  }
  const YAML::Mark mark = n ? n.Mark() : YAML::Mark::null_mark();
  const std::string where = p.empty() ? "(top level)" : p;
  if (mark.is_null()) return fmt::format("{}: {}", source_->file, where);
  return fmt::format("{}:{}:{}: {}", source_->file, mark.line + 1, mark.column + 1, where);
}

std::string MapReader::command_line_origin(const std::string& p, const YAML::Node& n) const {
  // The key itself, or a map or list holding it, replaced on the command line: the innermost
  // replacement. Its value's marks are positions in the --set text, not in the spec file.
  const std::string* origin = nullptr;
  for (const std::string& o : source_->overridden) {
    const bool inside = p == o || p.rfind(o + ".", 0) == 0 || p.rfind(o + "[", 0) == 0;
    if (inside && (!origin || o.size() > origin->size())) origin = &o;
  }
  // Else a map that only --set created (it has no place in the file) on the way to its key.
  if (!origin && !p.empty() && (!n || n.Mark().is_null())) {
    for (const std::string& o : source_->overridden) {
      if (o.rfind(p + ".", 0) == 0) {
        origin = &o;
        break;
      }
    }
  }
  if (!origin) return "";
  // The argument as a shell takes it: the value as YAML (the document holds it as parsed).
  // reset, not =: assigning a YAML::Node writes into the node it refers to; a const lookup
  // adds no key.
  YAML::Node value = root_;
  bool found = true;
  std::stringstream keys(*origin);
  for (std::string k; found && std::getline(keys, k, '.');) {
    found = value.IsMap() && static_cast<const YAML::Node&>(value)[k];
    if (found) value.reset(static_cast<const YAML::Node&>(value)[k]);
  }
  std::string text;
  if (found && value.IsScalar()) {
    text = value.Scalar();
  } else if (found) {
    YAML::Emitter e;
    e << YAML::Flow << value;
    text = e.c_str();
  }
  std::string quoted = *origin + "=" + text;
  for (auto at = quoted.find('\''); at != std::string::npos; at = quoted.find('\'', at + 4)) {
    quoted.replace(at, 1, "'\\''");
  }
  return fmt::format("--set '{}'", quoted);
}

void MapReader::fail(const std::string& key, const std::string& message) const {
  throw Error(fmt::format("{}: {}", location(key), message));
}

std::optional<YAML::Node> MapReader::scalar_node(const std::string& key, const char* expected) {
  read_.insert(key);
  if (!has(key)) return std::nullopt;
  YAML::Node n = node_[key];
  if (!n.IsScalar()) fail(key, fmt::format("expected {}, got {}", expected, describe(n)));
  return n;
}

double MapReader::number(const std::string& key, double fallback, double min, double max) {
  const auto n = scalar_node(key, "a number");
  if (!n) return fallback;
  const std::string& text = n->Scalar();
  double v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v)) {
    fail(key, fmt::format("expected a number, got '{}'", text));
  }
  if (v < min || v > max) {
    fail(key, fmt::format("expected a number in [{}, {}], got {}", min, max, text));
  }
  return v;
}

int MapReader::integer(const std::string& key, int fallback, int min, int max) {
  const auto n = scalar_node(key, "an integer");
  if (!n) return fallback;
  const std::string& text = n->Scalar();
  int v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size()) {
    fail(key, fmt::format("expected an integer, got '{}'", text));
  }
  if (v < min || v > max) {
    fail(key, fmt::format("expected an integer in [{}, {}], got {}", min, max, v));
  }
  return v;
}

int MapReader::required_integer(const std::string& key, int min, int max) {
  if (!has(key)) {
    fail(key, fmt::format("required key missing: expected an integer in [{}, {}]", min, max));
  }
  return integer(key, 0, min, max);
}

bool MapReader::boolean(const std::string& key, bool fallback) {
  const auto n = scalar_node(key, "true or false");
  if (!n) return fallback;
  const std::string& t = n->Scalar();
  if (t == "true" || t == "yes" || t == "on") return true;
  if (t == "false" || t == "no" || t == "off") return false;
  fail(key, fmt::format("expected true or false, got '{}'", t));
}

std::string MapReader::string(const std::string& key, const std::string& fallback) {
  const auto n = scalar_node(key, "a string");
  return n ? n->Scalar() : fallback;
}

std::string MapReader::choice(const std::string& key, const std::string& fallback,
                              const std::vector<std::string>& choices) {
  const std::string v = string(key, fallback);
  if (std::find(choices.begin(), choices.end(), v) != choices.end()) return v;
  const std::string hint = closest_match(v, choices);
  fail(key, fmt::format("got '{}'; valid choices: {}{}", v, fmt::join(choices, ", "),
                        hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint)));
}

std::string MapReader::resolve(const std::string& key, const std::string& text) const {
  namespace fs = std::filesystem;
  if (text.empty()) return text;
  // Absolute, so that the effective spec a report writes is re-runnable from any folder.
  // A path on the command line or a default is relative to the working folder.
  const bool from_command_line = location(key).rfind("--set", 0) == 0;
  const fs::path given = from_command_line || !has(key) ? fs::path(text) : fs::path(source_->base_dir) / text;
  return fs::absolute(given).lexically_normal().string();
}

std::string MapReader::path(const std::string& key, const std::string& fallback) {
  return resolve(key, string(key, fallback));
}

std::string MapReader::existing_file(const std::string& key, const std::string& fallback) {
  const std::string p = path(key, fallback);
  if (!std::filesystem::is_regular_file(p)) {
    fail(key, fmt::format("file '{}' does not exist{}", p,
                          has(key) ? "" : " (this is the default; set the key to another file)"));
  }
  uses_file(p);
  return p;
}

void MapReader::uses_file(const std::string& file) const { source_->files_read->push_back(file); }

std::vector<std::string> MapReader::strings(const std::string& key) {
  read_.insert(key);
  if (!has(key)) fail(key, "required key missing: expected a list of names");
  YAML::Node n = node_[key];
  if (!n.IsSequence()) fail(key, fmt::format("expected a list of names, got {}", describe(n)));
  std::vector<std::string> out;
  for (const auto& item : n) {
    if (!item.IsScalar()) fail(key, "expected a list of names");
    out.push_back(item.Scalar());
  }
  return out;
}

std::vector<double> MapReader::numbers(const std::string& key, std::size_t count) {
  read_.insert(key);
  const std::string expected =
      count > 0 ? fmt::format("a list of {} numbers", count) : std::string("a list of numbers");
  if (!has(key)) fail(key, "required key missing: expected " + expected);
  YAML::Node n = node_[key];
  if (!n.IsSequence() || (count > 0 && n.size() != count)) {
    fail(key, fmt::format("expected {}, got {}", expected, n.IsSequence() ? fmt::format("{} values", n.size()) : describe(n)));
  }
  std::vector<double> out;
  for (const auto& item : n) {
    const std::string text = item.IsScalar() ? item.Scalar() : "";
    double v = 0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (!item.IsScalar() || r.ec != std::errc() || r.ptr != text.data() + text.size()) {
      fail(key, fmt::format("expected {}, got '{}'", expected, text));
    }
    out.push_back(v);
  }
  return out;
}

MapReader MapReader::map(const std::string& key) {
  read_.insert(key);
  return MapReader(has(key) ? node_[key] : YAML::Node(), path_of(key), source_, root_);
}

std::vector<MapReader> MapReader::list_of_maps(const std::string& key) {
  read_.insert(key);
  std::vector<MapReader> out;
  if (!has(key)) return out;
  YAML::Node n = node_[key];
  if (!n.IsSequence()) fail(key, fmt::format("expected a list, got {}", describe(n)));
  for (std::size_t i = 0; i < n.size(); ++i) {
    out.push_back(MapReader(n[i], fmt::format("{}[{}]", path_of(key), i), source_, root_));
  }
  return out;
}

std::vector<std::string> MapReader::keys() const {
  std::vector<std::string> out;
  if (!node_ || !node_.IsMap()) return out;
  for (const auto& kv : node_) out.push_back(kv.first.Scalar());
  return out;
}

std::vector<std::array<std::string, 3>> MapReader::scalar_entries() {
  std::vector<std::array<std::string, 3>> out;
  if (!node_ || !node_.IsMap()) return out;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    read_.insert(key);
    if (!kv.second.IsScalar()) {
      fail(key, fmt::format("expected a single value, got {}", describe(kv.second)));
    }
    out.push_back({key, kv.second.Scalar(), location(key)});
  }
  return out;
}

void MapReader::finish() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (read_.count(key)) continue;
    std::vector<std::string> valid(read_.begin(), read_.end());
    const std::string hint = closest_match(key, valid);
    const YAML::Mark m = kv.first.Mark();
    std::string where = location(key);
    if (where.rfind("--set", 0) != 0 && !m.is_null()) {
      where = fmt::format("{}:{}:{}: {}", source_->file, m.line + 1, m.column + 1, path_of(key));
    }
    throw Error(fmt::format("{}: unknown key '{}'; valid keys here: {}{}", where, key,
                            fmt::join(valid, ", "),
                            hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint)));
  }
}

}  // namespace gaitopt
