#pragma once
// Checked access to a YAML spec: every read names the file, line and column, the key path,
// what was expected and the valid choices; keys nobody read are reported as unknown.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/common/closest_names.hpp"
#include "core/common/error.hpp"

namespace gaitopt {

/// Where a spec came from: its file and the key paths replaced by `--set key=value`.
struct SpecSource {
  std::string file;
  std::string base_dir;  ///< folder that relative paths in the file are relative to
  std::set<std::string> overridden;  ///< dotted key paths set on the command line
  /// The data files the spec names (every existing_file, and what uses_file adds), in the
  /// order they were read: a result depends on their contents (core/run/spec.hpp, spec_hash).
  /// Behind a pointer so that readers, which see the source as const, can add to it.
  std::shared_ptr<std::vector<std::string>> files_read = std::make_shared<std::vector<std::string>>();
};

/// Reads one YAML map. Create the top level with `MapReader(root, "", source)`.
class MapReader {
 public:
  MapReader(YAML::Node node, std::string path, std::shared_ptr<const SpecSource> source);
  MapReader(const MapReader&) = default;
  /// Rebinds to `other`'s map (YAML::Node's own assignment would write into the node this
  /// reader refers to, i.e. into the document).
  MapReader& operator=(const MapReader& other);

  bool has(const std::string& key) const;
  /// Whether the value at key is a map (false when absent).
  bool is_map(const std::string& key) const;
  /// Whether the value at key is a list (false when absent).
  bool is_list(const std::string& key) const;
  std::string path_of(const std::string& key) const;

  double number(const std::string& key, double fallback, double min, double max);
  int integer(const std::string& key, int fallback, int min, int max);
  int required_integer(const std::string& key, int min, int max);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);
  /// One of `choices`; the error lists them and suggests the closest.
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& choices);
  /// A file path, resolved against the spec's folder (or the working folder for --set and
  /// defaults) and made absolute, so that the effective spec can be run from anywhere.
  /// The file must exist.
  std::string existing_file(const std::string& key, const std::string& fallback);
  /// A path resolved like existing_file, not required to exist.
  std::string path(const std::string& key, const std::string& fallback);
  /// Records that the problem reads `file` although no key names it (a default found on disk).
  void uses_file(const std::string& file) const;

  /// A list of strings at key (required).
  std::vector<std::string> strings(const std::string& key);
  /// A list of numbers at key (required); `count` 0 accepts any length.
  std::vector<double> numbers(const std::string& key, std::size_t count);

  /// The nested map at key (an empty map when absent).
  MapReader map(const std::string& key);
  /// The sequence of maps at key (empty when absent).
  std::vector<MapReader> list_of_maps(const std::string& key);
  /// The keys of this map in the file's order (not marked read).
  std::vector<std::string> keys() const;
  /// Every key of this map as (key, scalar text, location), marking them read.
  std::vector<std::array<std::string, 3>> scalar_entries();

  /// Throws for keys that were never read, listing the valid ones.
  void finish() const;

  /// "file:line:col: key.path" of a key or of this map, or "--set 'key=value': key.path" when
  /// the key (or a map or list holding it, or a map only --set created) came from the command
  /// line.
  std::string location(const std::string& key = "") const;
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  /// The scalar at key, or nullopt when the key is absent (or null).
  std::optional<YAML::Node> scalar_node(const std::string& key, const char* expected);
  std::string resolve(const std::string& key, const std::string& text) const;
  /// The `--set key=value` that key path `p` (whose node is `n`) comes from, or "".
  std::string command_line_origin(const std::string& p, const YAML::Node& n) const;
  /// A reader of a map at `path` of the document `root`.
  MapReader(YAML::Node node, std::string path, std::shared_ptr<const SpecSource> source, YAML::Node root);

  YAML::Node node_;
  YAML::Node root_;  ///< the whole document, where --set values are looked up
  std::string path_;
  std::shared_ptr<const SpecSource> source_;
  std::set<std::string> read_;
};

/// The bounds of a YAML file gaitopt reads: far above any real spec or model, far below what
/// takes the machine's memory (a 48 MB spec of one list used to take 61 s and 3.9 GB).
struct YamlLimits {
  std::uintmax_t max_bytes = 16u << 20;  ///< the file's size
  std::size_t max_values = 1000000;      ///< scalars, lists and maps, an alias at each use
  std::size_t max_list = 100000;         ///< items of one list
};

/// A spec's or a sweep's: a text of keys; its data are in the files it names.
inline constexpr YamlLimits kSpecLimits{1u << 20, 100000, 10000};

/// Parses a YAML file; a missing file, a syntax error, a file or list beyond `limits` or a key
/// given twice in one map (yaml-cpp keeps the first, silently) is a gaitopt::Error naming
/// `what` (e.g. "model file"), the file, line and column.
YAML::Node load_yaml_file(const std::string& path, const std::string& what, const YamlLimits& limits = {});

/// The checks of load_yaml_file on a parsed document (`file` names it in errors, e.g. "--set
/// solver.ipopt"): keys given twice, values and lists beyond `limits`.
void check_yaml_document(const YAML::Node& root, const std::string& file, const YamlLimits& limits = {});

}  // namespace gaitopt
