#pragma once
// Helpers shared by the dem/io tests: a scratch folder, whole-file reads, a minimal reader for the
// VTK XML files written by dem/io (header attributes and raw appended blocks) and for ASCII STL.

#include <doctest/doctest.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace chute::testing {

/// The scratch folders of this test program, removed when it exits.
struct ScratchFolders {
  std::vector<std::filesystem::path> made;
  ScratchFolders() = default;
  ScratchFolders(const ScratchFolders&) = delete;
  ScratchFolders& operator=(const ScratchFolders&) = delete;
  ~ScratchFolders() {
    for (const auto& dir : made) {
      std::error_code ignored;
      std::filesystem::remove_all(dir, ignored);
    }
  }
};

/// A fresh scratch folder per call (removed at exit).
inline std::filesystem::path scratch_dir(const std::string& name) {
  static ScratchFolders folders;
  static int counter = 0;
  const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("chute_dem_io_" + name + "_" + std::to_string(stamp) + "_" + std::to_string(++counter));
  std::filesystem::create_directories(dir);
  folders.made.push_back(dir);
  return dir;
}

inline std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  REQUIRE(in.good());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The value of attribute `name` in the XML element text `tag` ("" if absent).
inline std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const std::size_t at = tag.find(key);
  if (at == std::string::npos)
    return {};
  const std::size_t begin = at + key.size();
  return tag.substr(begin, tag.find('"', begin) - begin);
}

/// Every start tag `<element ...>` (or `<element .../>`) in `xml`, in order.
inline std::vector<std::string> elements(const std::string& xml, const std::string& element) {
  std::vector<std::string> out;
  const std::string open = "<" + element + " ";
  for (std::size_t at = xml.find(open); at != std::string::npos; at = xml.find(open, at + 1))
    out.push_back(xml.substr(at, xml.find('>', at) - at + 1));
  return out;
}

/// True if the start and end tags of `xml` nest properly (comments, the declaration and
/// self-closing tags allowed). Enough to catch a missing or crossed closing tag.
inline bool tags_balanced(const std::string& xml) {
  std::vector<std::string> stack;
  for (std::size_t at = xml.find('<'); at != std::string::npos; at = xml.find('<', at + 1)) {
    if (xml.compare(at, 4, "<!--") == 0) {
      at = xml.find("-->", at);
      if (at == std::string::npos)
        return false;
      continue;
    }
    const std::size_t end = xml.find('>', at);
    if (end == std::string::npos)
      return false;
    const std::string tag = xml.substr(at + 1, end - at - 1);
    if (tag.empty() || tag[0] == '?' || tag.back() == '/')
      continue;
    if (tag[0] == '/') {
      if (stack.empty() || stack.back() != tag.substr(1))
        return false;
      stack.pop_back();
    } else {
      stack.push_back(tag.substr(0, tag.find_first_of(" \n\t")));
    }
  }
  return stack.empty();
}

/// A VTK XML file with raw appended data, split into its header and its appended bytes.
struct VtkFile {
  std::string header;                        ///< everything before <AppendedData
  std::string appended;                      ///< the bytes after the '_' marker
  std::map<std::string, std::string> arrays; ///< DataArray Name -> its start tag

  explicit VtkFile(const std::string& text) {
    const std::size_t a = text.find("<AppendedData encoding=\"raw\">");
    REQUIRE(a != std::string::npos);
    header = text.substr(0, a);
    const std::size_t mark = text.find('_', a);
    REQUIRE(mark != std::string::npos);
    appended = text.substr(mark + 1);
    for (const std::string& tag : elements(header, "DataArray"))
      arrays[attribute(tag, "Name")] = tag;
  }

  /// The decoded block of array `name` (little endian host assumed, as on every CI machine).
  template <class T> std::vector<T> block(const std::string& name) const {
    const auto it = arrays.find(name);
    REQUIRE(it != arrays.end());
    REQUIRE(attribute(it->second, "format") == "appended");
    const std::size_t offset = std::stoull(attribute(it->second, "offset"));
    REQUIRE(offset + 8 <= appended.size());
    std::uint64_t bytes = 0;
    std::memcpy(&bytes, appended.data() + offset, 8);
    REQUIRE(bytes % sizeof(T) == 0);
    REQUIRE(offset + 8 + bytes <= appended.size());
    std::vector<T> out(bytes / sizeof(T));
    if (bytes > 0)
      std::memcpy(out.data(), appended.data() + offset + 8, bytes);
    return out;
  }
};

/// One facet of an ASCII STL.
struct Facet {
  std::array<double, 3> normal;
  std::array<std::array<double, 3>, 3> corner;
};

/// Parses an ASCII STL (solid ... endsolid); throws on a malformed file.
inline std::vector<Facet> read_ascii_stl(const std::filesystem::path& file) {
  std::istringstream in(read_file(file));
  std::string word;
  in >> word;
  if (word != "solid")
    throw std::runtime_error("not an ASCII STL");
  std::getline(in, word); // the solid's name
  std::vector<Facet> out;
  while (in >> word) {
    if (word == "endsolid")
      return out;
    if (word != "facet")
      throw std::runtime_error("expected facet, got " + word);
    Facet f{};
    in >> word; // normal
    if (word != "normal")
      throw std::runtime_error("expected normal");
    in >> f.normal[0] >> f.normal[1] >> f.normal[2];
    in >> word >> word; // outer loop
    for (auto& c : f.corner) {
      in >> word;
      if (word != "vertex")
        throw std::runtime_error("expected vertex");
      in >> c[0] >> c[1] >> c[2];
    }
    in >> word >> word; // endloop endfacet
    if (word != "endfacet")
      throw std::runtime_error("expected endfacet");
    out.push_back(f);
  }
  throw std::runtime_error("no endsolid");
}

} // namespace chute::testing
