#include "app/yaml_reader.h"

#include "core/errors.h"

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

namespace chute::app {
namespace {

// Where a text is not valid UTF-8: the index of the first bad byte (the JSON reports and the HTML
// need UTF-8), or npos.
std::size_t invalid_utf8_at(const std::string& s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    const std::size_t n = c < 0x80           ? 1
                          : (c >> 5) == 0x6  ? 2
                          : (c >> 4) == 0xE  ? 3
                          : (c >> 3) == 0x1E ? 4
                                             : 0;
    if (n == 0 || i + n > s.size())
      return i;
    for (std::size_t k = 1; k < n; ++k)
      if ((static_cast<unsigned char>(s[i + k]) >> 6) != 0x2)
        return i;
    i += n;
  }
  return std::string::npos;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] =
          std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string child_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

int line_of(const YAML::Node& node) {
  return node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
}

// A mapping's key as text: a plain scalar. A YAML complex key (a list or mapping used as a key)
// or a key that is not UTF-8 is no key of a case file.
std::string key_text(const YAML::Node& key, const std::string& parent) {
  if (!key.IsScalar())
    throw InputError(parent.empty() ? "the top level" : parent,
                     fmt::format("has a key at line {} that is a {}; keys are plain names",
                                 line_of(key),
                                 key.IsSequence() ? "list"
                                 : key.IsMap()    ? "mapping"
                                                  : "null"));
  const std::string& k = key.Scalar();
  if (const std::size_t at = invalid_utf8_at(k); at != std::string::npos)
    throw InputError(
        parent.empty() ? "the top level" : parent,
        fmt::format("has a key at line {} that is not valid UTF-8 text (byte {} of it); "
                    "save the case file as UTF-8",
                    line_of(key), at));
  return k;
}

// The line (from 1) where the second YAML document of `content` starts: its `---` marker, or its
// first content after a `...` end marker; else where yaml-cpp put its root node (0 if unknown).
/// Counts the documents of a YAML text without building them, and stops where yaml-cpp 0.7's
/// LoadAll never returns: a token no rule consumes (a ',' outside a flow collection) makes every
/// further document begin at the same mark, empty, forever, each one allocating (yaml-cpp issue
/// 1040, fixed upstream in 0.8 by pull request 1319; Debian 12 ships 0.7). Such a text is refused
/// as invalid YAML at that mark.
class DocumentCounter : public YAML::EventHandler {
public:
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
  std::vector<YAML::Mark> starts;
};

/// The marks where the text's documents begin (the first 64); throws YAML::ParserException at
/// a token that would hang yaml-cpp (two documents beginning at one mark), or at a syntax error.
std::vector<YAML::Mark> document_starts(const std::string& content) {
  std::istringstream in(content);
  YAML::Parser parser(in);
  DocumentCounter counter;
  while (counter.starts.size() < 64 && parser.HandleNextDocument(counter)) {
    const std::size_t n = counter.starts.size();
    if (n >= 2 && counter.starts[n - 1].pos == counter.starts[n - 2].pos)
      throw YAML::ParserException(counter.starts[n - 1],
                                  "unexpected character (a ',' or another flow indicator outside "
                                  "a [...] or {...} collection?)");
  }
  return counter.starts;
}

int second_document_line(const std::string& content, const YAML::Mark& second) {
  const auto marker = [](const std::string& line, const char* m) {
    return line.starts_with(m) &&
           (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r');
  };
  std::istringstream in(content);
  std::string line;
  bool content_seen = false; // the first document has begun (content or an explicit ---)
  bool ended = false;        // the first document was closed by `...`
  for (int number = 1; std::getline(in, line); ++number) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#' || (!content_seen && line[0] == '%'))
      continue;
    if (marker(line, "---")) {
      if (content_seen)
        return number;
      content_seen = true;
      continue;
    }
    if (marker(line, "...")) {
      ended = true;
      continue;
    }
    if (ended)
      return number;
    content_seen = true;
  }
  return second.line >= 0 ? second.line + 1 : 0;
}

} // namespace

/// Reads `file` as one YAML document (a null node if it holds none). A file that cannot be
/// opened, is binary, is not YAML or holds two documents is an InputError keyed by `key`, located
/// in `file` (SourceMap index `file_index`). `included_as`: the path an include wrote, or empty
/// for the case file.
YAML::Node read_yaml_file(const std::string& file, const std::string& key, int file_index,
                          SourceMap& source, const std::string& included_as);

void SourceMap::set_file(std::string file) {
  files_.assign(1, File{std::move(file), {-1, 0}});
  lines_.clear();
  parsed_.clear();
}

int SourceMap::add_included_file(std::string name, SourceLocation from) {
  files_.push_back(File{std::move(name), from});
  return static_cast<int>(files_.size()) - 1;
}

int SourceMap::include_depth(int file) const {
  int depth = 0;
  for (int f = file; entry(f).from.file >= 0; f = entry(f).from.file)
    ++depth;
  return depth;
}

std::vector<std::string> SourceMap::files() const {
  std::vector<std::string> names;
  for (const auto& f : files_)
    if (std::find(names.begin(), names.end(), f.name) == names.end())
      names.push_back(f.name);
  return names;
}

void SourceMap::record(const std::string& key, int line, int file) {
  lines_.emplace(key, SourceLocation{file, line});
}

std::optional<YAML::Node> SourceMap::cached(const std::string& canonical) const {
  if (const auto it = parsed_.find(canonical); it != parsed_.end())
    return it->second;
  return std::nullopt;
}

SourceLocation SourceMap::location_of(const std::string& key) const {
  std::string k = key;
  while (true) {
    if (const auto it = lines_.find(k); it != lines_.end())
      return it->second;
    const auto cut = k.find_last_of(".[");
    if (k.empty() || cut == std::string::npos)
      break;
    k.resize(cut);
  }
  return {};
}

void SourceMap::alias(const std::string& path, const std::string& alias) {
  std::vector<std::pair<std::string, SourceLocation>> found;
  for (auto it = lines_.lower_bound(path); it != lines_.end() && it->first.starts_with(path);
       ++it) {
    const std::string rest = it->first.substr(path.size());
    if (rest.empty() || rest[0] == '.' || rest[0] == '[')
      found.emplace_back(alias + rest, it->second);
  }
  for (const auto& [key, at] : found)
    lines_.emplace(key, at);
}

std::string SourceMap::locate(const std::string& key, const std::string& message) const {
  // Command-line options ("-o") are not in the case file.
  if (file().empty() || (!key.empty() && key.front() == '-'))
    return message;
  const SourceLocation at = location_of(key);
  const auto place = [this](SourceLocation l) {
    return l.line > 0 ? fmt::format("{}:{}", file_name(l.file), l.line) : file_name(l.file);
  };
  std::string chain; // "(included from lib.yaml:3, from case.yaml:12)"
  for (SourceLocation from = included_from(at.file); from.file >= 0;
       from = included_from(from.file))
    chain += (chain.empty() ? " (included from " : ", from ") + place(from);
  if (!chain.empty())
    chain += ")";
  return fmt::format("{}: {}{}", place(at), message, chain);
}

YamlNode::YamlNode(const YAML::Node& node, std::string path, SourceMap* source, int file)
    : node_(node), path_(std::move(path)), source_(source), file_(file) {
  if (source_ && node_.IsDefined()) {
    source_->record(path_, app::line_of(node_), file_);
    resolve_includes();
  }
}

std::string YamlNode::source_file() const {
  return source_ ? source_->file_name(file_) : std::string();
}

void YamlNode::resolve_includes() {
  namespace fs = std::filesystem;
  while (node_.IsMap() && node_["include"].IsDefined()) {
    const std::string key = child_path(path_, "include");
    for (const auto& kv : node_) {
      const std::string other = key_text(kv.first, path_);
      source_->record(child_path(path_, other), app::line_of(kv.first), file_);
      if (other != "include")
        throw InputError(child_path(path_, other),
                         "is given beside include; an include stands alone (the included file "
                         "holds the whole value)");
    }
    const YAML::Node value = node_["include"];
    source_->record_replacing(key, {file_, app::line_of(value)});
    if (!value.IsScalar() || value.Scalar().empty())
      throw InputError(key, "must be the path of a YAML file, e.g. include: "
                            "../library/ores/lcid.yaml (relative to this file's folder)");
    const fs::path written(value.Scalar());
    const fs::path resolved =
        (written.is_absolute() ? written
                               : fs::path(source_->file_name(file_)).parent_path() / written)
            .lexically_normal();
    std::error_code ec;
    if (!fs::exists(resolved, ec))
      throw InputError(key, fmt::format("= '{}': the included file does not exist (looked for {})",
                                        written.string(), resolved.string()));
    if (fs::is_directory(resolved, ec))
      throw InputError(
          key, fmt::format("= '{}' is a directory; expected a YAML file", written.string()));
    const std::string canonical = fs::weakly_canonical(resolved, ec).string();
    // A file that includes itself, directly or through others, would never end.
    std::string chain = resolved.string();
    for (int f = file_; f >= 0; f = source_->included_from(f).file) {
      chain.insert(0, " -> ");
      chain.insert(0, source_->file_name(f));
      if (fs::weakly_canonical(source_->file_name(f), ec).string() == canonical)
        throw InputError(key, fmt::format("= '{}' includes a file that is already being read "
                                          "(a cycle: {})",
                                          written.string(), chain));
    }
    constexpr int max_include_depth = 8; // a library of a library of ...; far beyond any case
    if (source_->include_depth(file_) + 1 > max_include_depth)
      throw InputError(key, fmt::format("= '{}': includes nest more than {} deep ({})",
                                        written.string(), max_include_depth, chain));
    const int included =
        source_->add_included_file(resolved.string(), {file_, app::line_of(value)});
    YAML::Node root;
    if (const auto cached = source_->cached(canonical)) {
      root = *cached;
    } else {
      root = read_yaml_file(resolved.string(), key, included, *source_, written.string());
      if (!root.IsDefined() || root.IsNull()) {
        source_->record_replacing(key, {included, 0});
        throw InputError(key, fmt::format("= '{}' is empty; expected the value of {} in it",
                                          written.string(), path_));
      }
      source_->cache(canonical, root);
    }
    // Rebind, not assign: a YAML::Node assigned to writes through into the parent's tree, which
    // would inline the included file there, and a second read of the key would take its keys
    // for the including file's.
    node_.reset(root);
    file_ = included;
    source_->record_replacing(path_, {file_, app::line_of(node_)});
  }
}

void YamlNode::fail(const std::string& message) const {
  throw InputError(path_, message);
}

void YamlNode::allow_only(std::initializer_list<const char*> allowed) const {
  if (!node_.IsMap())
    fail("must be a mapping of keys to values");
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    const std::string key = key_text(kv.first, path_);
    const std::string path = child_path(path_, key);
    if (source_)
      source_->record(path, app::line_of(kv.first), file_);
    if (!seen.insert(key).second)
      throw InputError(path, "appears twice in the same mapping");
    if (std::find_if(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; }) !=
        allowed.end())
      continue;
    std::string best;
    std::size_t best_d = 1000;
    std::string list;
    for (const char* a : allowed) {
      list += (list.empty() ? "" : ", ") + std::string(a);
      const std::size_t d = edit_distance(key, a);
      if (d < best_d) {
        best_d = d;
        best = a;
      }
    }
    if (best_d <= std::max<std::size_t>(2, key.size() / 3))
      throw InputError(path, fmt::format("is not a known key; did you mean '{}'?", best));
    throw InputError(path, fmt::format("is not a known key (known here: {})", list));
  }
}

void YamlNode::alias(const std::string& name) const {
  if (source_ != nullptr)
    source_->alias(path_, name);
}

bool YamlNode::has(const char* key) const {
  return node_.IsMap() && node_[key].IsDefined();
}

YamlNode YamlNode::required(const char* key) const {
  if (!node_.IsMap())
    fail("must be a mapping of keys to values");
  const YAML::Node child = node_[key];
  if (!child.IsDefined() || child.IsNull())
    throw InputError(child_path(path_, key), "is missing (required)");
  return {child, child_path(path_, key), source_, file_};
}

std::optional<YamlNode> YamlNode::optional(const char* key) const {
  if (!node_.IsMap())
    fail("must be a mapping of keys to values");
  const YAML::Node child = node_[key];
  if (!child.IsDefined() || child.IsNull())
    return std::nullopt;
  return YamlNode(child, child_path(path_, key), source_, file_);
}

std::vector<YamlNode> YamlNode::items(std::size_t min_items) const {
  if (!node_.IsSequence())
    fail("must be a list");
  if (node_.size() < min_items)
    fail(fmt::format("has {} item(s); at least {} needed", node_.size(), min_items));
  std::vector<YamlNode> out;
  for (std::size_t i = 0; i < node_.size(); ++i)
    out.emplace_back(node_[i], fmt::format("{}[{}]", path_, i), source_, file_);
  return out;
}

std::vector<std::pair<std::string, YamlNode>> YamlNode::entries() const {
  if (!node_.IsMap())
    fail("must be a mapping of keys to values");
  std::vector<std::pair<std::string, YamlNode>> out;
  for (const auto& kv : node_) {
    const std::string key = key_text(kv.first, path_);
    out.emplace_back(key, YamlNode(kv.second, child_path(path_, key), source_, file_));
  }
  return out;
}

std::string YamlNode::text() const {
  if (!node_.IsScalar())
    fail(node_.IsSequence() ? "is a list; expected a single value"
         : node_.IsMap()    ? "is a mapping; expected a single value"
                            : "is empty; expected a value");
  const std::string& text = node_.Scalar();
  if (const std::size_t at = invalid_utf8_at(text); at != std::string::npos)
    fail(fmt::format("is not valid UTF-8 text (byte {} of it is 0x{:02X}); save the case file as "
                     "UTF-8",
                     at, static_cast<unsigned char>(text[at])));
  return text;
}

double YamlNode::number() const {
  const std::string s = text();
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    fail(fmt::format("= '{}' is not a number", s));
  }
  if (s.find_first_not_of(" \t", used) != std::string::npos)
    fail(fmt::format("= '{}' is not a plain number (this value has no unit)", s));
  if (!std::isfinite(v))
    fail(fmt::format("= '{}' is not finite", s));
  return v;
}

double YamlNode::quantity(units::Dimension dimension) const {
  return units::parse(text(), dimension, path_);
}

std::optional<double> YamlNode::optional_quantity(const char* key,
                                                  units::Dimension dimension) const {
  if (const auto child = optional(key))
    return child->quantity(dimension);
  return std::nullopt;
}

std::string YamlNode::choice(std::initializer_list<const char*> options) const {
  std::string s = text();
  std::string list;
  for (const char* o : options) {
    if (s == o)
      return s;
    list += (list.empty() ? "" : ", ") + std::string(o);
  }
  fail(fmt::format("= '{}' is not one of: {}", s, list));
}

YAML::Node read_yaml_file(const std::string& file, const std::string& key, int file_index,
                          SourceMap& source, const std::string& included_as) {
  const bool is_case = included_as.empty();
  // "case file ..." or "= 'lib/ore.yaml' ..." after the key of the include.
  const std::string subject = is_case ? "case file" : fmt::format("= '{}'", included_as);
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    source.record_replacing(key, {file_index, 0});
    throw InputError(key, subject + " cannot be opened for reading");
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string content = buffer.str();
  if (content.find('\0') != std::string::npos) {
    source.record_replacing(key, {file_index, 0});
    throw InputError(key, is_case ? "is a binary file, not a YAML case file"
                                  : subject + " is a binary file, not YAML");
  }
  try {
    // The documents are counted (not built: yaml-cpp 0.7's LoadAll can loop forever), so that a
    // second one is refused rather than silently ignored; then the first is loaded.
    const std::vector<YAML::Mark> starts = document_starts(content);
    if (starts.size() > 1) {
      const int line = second_document_line(content, starts[1]);
      source.record_replacing(key, {file_index, line});
      const std::string what = is_case ? "a case file holds" : subject + " holds";
      throw InputError(
          key, line > 0 ? fmt::format("{} one YAML document; found a second at line {}", what, line)
                        : what + " one YAML document; found a second");
    }
    return starts.empty() ? YAML::Node() : YAML::Load(content);
  } catch (const YAML::Exception& e) {
    const int line = e.mark.line >= 0 ? e.mark.line + 1 : 0;
    source.record_replacing(key, {file_index, line});
    throw InputError(key, fmt::format("{} is not valid YAML: {}", subject, e.msg));
  }
}

YamlNode load_case_file(const std::string& file, SourceMap& source) {
  source.set_file(file);
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(file, ec))
    throw InputError("", "case file does not exist");
  if (fs::is_directory(file, ec))
    throw InputError("", "is a directory; expected a YAML case file");
  const YAML::Node root = read_yaml_file(file, "", 0, source, "");
  if (!root.IsDefined() || root.IsNull())
    throw InputError("", "case file is empty; expected a YAML mapping with ore and liners");
  if (!root.IsMap())
    throw InputError(
        "", "case file must be a YAML mapping at the top level (keys such as ore, liners); "
            "found a " +
                std::string(root.IsSequence() ? "list" : "plain value"));
  return {root, "", &source};
}

std::array<double, 3> YamlNode::quantity3(units::Dimension dimension) const {
  const auto v = items();
  if (v.size() != 3)
    throw InputError(path_, fmt::format("has {} value(s); expected [x, y, z] with units, e.g. "
                                        "[0 m, 0.5 m, 0 m]",
                                        v.size()));
  return {v[0].quantity(dimension), v[1].quantity(dimension), v[2].quantity(dimension)};
}

std::array<double, 3> YamlNode::numbers3() const {
  const auto v = items();
  if (v.size() != 3)
    throw InputError(path_, fmt::format("has {} value(s); expected a direction [x, y, z] of "
                                        "plain numbers, e.g. [0, 1, 0]",
                                        v.size()));
  return {v[0].number(), v[1].number(), v[2].number()};
}

} // namespace chute::app
