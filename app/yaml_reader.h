#pragma once
// A checked view of a YAML case file: every read names its key path, records the source file and
// line for error messages, replaces `{include: FILE}` by that file's content, converts units
// through core/units, and lets a mapping declare its allowed keys so unknown ones are errors. The
// only yaml-cpp user besides case_file.cpp.

#include "core/units.h"

#include <yaml-cpp/yaml.h>

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace chute::app {

/// Where a key was read: a file of the case (0 is the case file itself, others were included)
/// and a line in it (from 1; 0 if unknown).
struct SourceLocation {
  int file = 0;
  int line = 0;
};

/// Key path -> (file, line), filled as the case is read; app/main.cpp uses it to prefix errors
/// thrown later (by validate()) with `file:line:`. A key read from an included file
/// (docs/case-file.md, "Including other files") maps to that file, so the error names it.
class SourceMap {
public:
  /// The case file (file 0). Forgets every file and key recorded before.
  void set_file(std::string file);
  const std::string& file() const { return files_.front().name; }
  /// Registers a file included at `from` (the line of its `include:` key); returns its index.
  int add_included_file(std::string name, SourceLocation from);
  const std::string& file_name(int file) const { return entry(file).name; }
  /// The file `file` was included from (file -1 for the case file itself).
  SourceLocation included_from(int file) const { return entry(file).from; }
  /// How many includes lead from the case file to `file` (0 for the case file).
  int include_depth(int file) const;
  /// Every file of the case, the case file first, in the order they were read.
  std::vector<std::string> files() const;

  /// Records where `key` was read; the first record of a key wins.
  void record(const std::string& key, int line, int file = 0);
  /// Records `key` even if it was recorded before: the value of a key that is an include comes
  /// from the included file, not from the line of the key.
  void record_replacing(const std::string& key, SourceLocation at) { lines_[key] = at; }
  /// Records every key under `path` (itself, `path.x`, `path[i]...`) again under `alias`, so that
  /// an error keyed by a name (`dem.species[ore].poisson_ratio`) finds the line of the item it
  /// came from (`dem.species[0].poisson_ratio`).
  void alias(const std::string& path, const std::string& alias);
  /// File and line of the longest recorded prefix of `key` (line 0 if none).
  SourceLocation location_of(const std::string& key) const;
  /// Line of the longest recorded prefix of `key` (0 if none), in whichever file it is.
  int line_of(const std::string& key) const { return location_of(key).line; }
  /// "file:line: message" (or "file: message"); a key from an included file names that file and
  /// ends with "(included from case.yaml:12)".
  std::string locate(const std::string& key, const std::string& message) const;

  /// An included file parsed once per case: its root node, or nothing yet.
  std::optional<YAML::Node> cached(const std::string& canonical) const;
  void cache(const std::string& canonical, const YAML::Node& root) { parsed_[canonical] = root; }

private:
  struct File {
    std::string name;
    SourceLocation from{-1, 0};
  };
  const File& entry(int file) const { return files_.at(static_cast<std::size_t>(file)); }
  std::vector<File> files_{File{}};
  std::map<std::string, SourceLocation> lines_;
  std::map<std::string, YAML::Node> parsed_;
};

class YamlNode {
public:
  /// `file` is the SourceMap index of the file `node` was read from. A mapping that is a single
  /// `include: PATH` is replaced by the root of that file (relative to `file`'s folder) here.
  YamlNode(const YAML::Node& node, std::string path, SourceMap* source, int file = 0);

  const std::string& path() const { return path_; }
  /// The file this value was read from (the case file or an included one): relative paths
  /// written in it are relative to its folder.
  std::string source_file() const;
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }

  /// Throws on keys outside `allowed`, suggesting the closest allowed key. Also rejects a
  /// duplicated key. The node must be a mapping.
  void allow_only(std::initializer_list<const char*> allowed) const;
  bool has(const char* key) const;
  /// SourceMap::alias for this node's keys read so far (call it after allow_only()).
  void alias(const std::string& name) const;
  YamlNode required(const char* key) const;
  std::optional<YamlNode> optional(const char* key) const;

  /// Items of a sequence (throws if this is not a sequence); `min_items` enforced.
  std::vector<YamlNode> items(std::size_t min_items = 0) const;
  /// Entries of a mapping as (key, value) in file order.
  std::vector<std::pair<std::string, YamlNode>> entries() const;

  std::string text() const;                          ///< a scalar as text
  double number() const;                             ///< a plain finite number (no unit)
  double quantity(units::Dimension dimension) const; ///< "4.5 m/s" -> SI
  std::optional<double> optional_quantity(const char* key, units::Dimension dimension) const;
  /// `[x, y, z]` with a unit on each value (as everywhere in the case file) -> SI.
  std::array<double, 3> quantity3(units::Dimension dimension) const;
  /// `[x, y, z]` of plain numbers (a direction).
  std::array<double, 3> numbers3() const;
  std::string choice(std::initializer_list<const char*> options) const;

private:
  [[noreturn]] void fail(const std::string& message) const;
  void resolve_includes();
  YAML::Node node_;
  std::string path_;
  SourceMap* source_;
  int file_ = 0;
};

/// Loads and parses a case file. Missing file, a directory, an empty file, YAML syntax errors and
/// a top level that is not a mapping are InputErrors. Includes are resolved as the file is read.
YamlNode load_case_file(const std::string& file, SourceMap& source);

} // namespace chute::app
