#include "geometry/mesh_io.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

// STL and OFF reading (docs/geometry.md, "File formats"): plain C++ and fmt only, so that the
// fuzz target (tests/fuzz) builds it alone.

namespace chute::geometry {
namespace {

namespace fs = std::filesystem;

// ---- reading ----

[[noreturn]] void fail(const std::string& part, const std::string& detail) {
  throw InvalidMesh(part, "read", detail);
}

// A fault inside the file, named with the file it is in.
[[noreturn]] void fail_in(const std::string& part, const std::string& name,
                          const std::string& detail) {
  fail(part, fmt::format("'{}': {}", name, detail));
}

bool parse_double(const std::string& token, double& x) {
  if (token.empty())
    return false;
  char* end = nullptr;
  x = std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size();
}

bool parse_size(const std::string& token, std::size_t& n) {
  if (token.empty() || token.size() > 18 ||
      !std::all_of(token.begin(), token.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return false;
  n = static_cast<std::size_t>(std::strtoull(token.c_str(), nullptr, 10));
  return true;
}

constexpr double max_coordinate = 1e6; // [m]

std::size_t add_point(PolygonSoup& soup, const Vec3& p, const std::string& part,
                      const std::string& name) {
  for (const double x : p)
    if (!std::isfinite(x) || std::abs(x) > max_coordinate)
      fail_in(part, name,
              fmt::format("a vertex coordinate ({}) is not finite or beyond {:g} m", x,
                          max_coordinate));
  soup.points.push_back(p);
  return soup.points.size() - 1;
}

void add_polygon(PolygonSoup& soup, const std::vector<std::size_t>& f) {
  for (std::size_t i = 1; i + 1 < f.size(); ++i)
    soup.triangles.push_back({f[0], f[i], f[i + 1]});
}

PolygonSoup read_stl_binary(const std::string& data, const std::string& part,
                            const std::string& name) {
  std::uint32_t n = 0;
  std::memcpy(&n, data.data() + 80, 4);
  PolygonSoup soup;
  soup.points.reserve(3 * std::size_t{n});
  soup.triangles.reserve(n);
  for (std::size_t t = 0; t < n; ++t) {
    const char* rec = data.data() + 84 + 50 * t;
    std::vector<std::size_t> f;
    for (std::size_t k = 0; k < 3; ++k) {
      std::array<float, 3> xyz{};
      std::memcpy(xyz.data(), rec + 12 + 12 * k, 12);
      f.push_back(add_point(soup, {xyz[0], xyz[1], xyz[2]}, part, name));
    }
    add_polygon(soup, f);
  }
  return soup;
}

PolygonSoup read_stl_ascii(const std::string& data, const std::string& part,
                           const std::string& name) {
  std::istringstream in(data);
  std::string tok;
  in >> tok; // "solid"
  PolygonSoup soup;
  bool ended = false;
  while (in >> tok) {
    if (tok == "endsolid") {
      ended = true;
      break;
    }
    if (tok != "facet")
      continue; // the solid's name
    std::string a, b;
    double x = 0.0;
    if (!(in >> a) || a != "normal")
      fail_in(part, name, fmt::format("facet {}: expected 'normal'", soup.triangles.size()));
    for (int k = 0; k < 3; ++k)
      if (!(in >> a) || !parse_double(a, x))
        fail_in(part, name,
                fmt::format("facet {}: a normal component is not a number", soup.triangles.size()));
    if (!(in >> a >> b) || a != "outer" || b != "loop")
      fail_in(part, name, fmt::format("facet {}: expected 'outer loop'", soup.triangles.size()));
    std::vector<std::size_t> f;
    while (in >> a && a == "vertex") {
      Vec3 p{};
      for (double& c : p)
        if (!(in >> b) || !parse_double(b, c))
          fail_in(
              part, name,
              fmt::format("facet {}: a vertex coordinate is not a number", soup.triangles.size()));
      f.push_back(add_point(soup, p, part, name));
    }
    if (a != "endloop")
      fail_in(part, name,
              fmt::format("facet {}: expected 'vertex' or 'endloop', got '{}'",
                          soup.triangles.size(), a.substr(0, 40)));
    if (f.size() < 3)
      fail_in(part, name, fmt::format("facet {}: fewer than 3 vertices", soup.triangles.size()));
    if (!(in >> a) || a != "endfacet")
      fail_in(part, name, fmt::format("facet {}: expected 'endfacet'", soup.triangles.size()));
    add_polygon(soup, f);
  }
  if (!ended)
    fail_in(part, name, "ASCII STL without 'endsolid' (truncated?)");
  return soup;
}

PolygonSoup read_off(const std::string& data, const std::string& part, const std::string& name) {
  std::istringstream in(data);
  std::vector<std::vector<std::string>> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (const auto hash = line.find('#'); hash != std::string::npos)
      line.erase(hash);
    std::istringstream ls(line);
    std::vector<std::string> tokens;
    for (std::string t; ls >> t;)
      tokens.push_back(t);
    if (!tokens.empty())
      lines.push_back(std::move(tokens));
  }
  if (lines.empty() || lines[0][0] != "OFF")
    fail_in(part, name, "an OFF file must start with 'OFF'");
  std::size_t li = 0;
  std::vector<std::string> counts(lines[0].begin() + 1, lines[0].end());
  if (counts.empty()) {
    if (lines.size() < 2)
      fail_in(part, name, "OFF without vertex and face counts");
    counts = lines[++li];
  }
  std::size_t nv = 0, nf = 0;
  if (counts.size() < 2 || !parse_size(counts[0], nv) || !parse_size(counts[1], nf))
    fail_in(part, name, "OFF counts are not non-negative integers");
  if (nv + nf > lines.size() - li - 1 || nv > lines.size() || nf > lines.size())
    fail_in(part, name,
            fmt::format("OFF declares {} vertices and {} faces but has {} lines (truncated?)", nv,
                        nf, lines.size() - li - 1));
  PolygonSoup soup;
  for (std::size_t i = 0; i < nv; ++i) {
    const auto& t = lines[++li];
    Vec3 p{};
    if (t.size() < 3 || !parse_double(t[0], p[0]) || !parse_double(t[1], p[1]) ||
        !parse_double(t[2], p[2]))
      fail_in(part, name, fmt::format("OFF vertex {} is not three numbers", i));
    add_point(soup, p, part, name);
  }
  for (std::size_t i = 0; i < nf; ++i) {
    const auto& t = lines[++li];
    std::size_t k = 0;
    if (!parse_size(t[0], k) || k < 3 || t.size() < k + 1)
      fail_in(part, name, fmt::format("OFF face {} is not a polygon of 3 or more vertices", i));
    std::vector<std::size_t> f(k);
    for (std::size_t j = 0; j < k; ++j)
      if (!parse_size(t[j + 1], f[j]) || f[j] >= nv)
        fail_in(part, name, fmt::format("OFF face {} uses a vertex index out of range", i));
    add_polygon(soup, f);
  }
  return soup;
}

std::string lower_extension(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](char c) {
    return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
  });
  return e;
}

} // namespace

PolygonSoup parse_polygon_soup(const std::string& data, const std::string& ext,
                               const std::string& part, const std::string& name) {
  if (data.empty())
    fail(part, fmt::format("'{}' is empty", name));
  PolygonSoup soup;
  if (ext == ".stl") {
    std::uint32_t n = 0;
    if (data.size() >= 84)
      std::memcpy(&n, data.data() + 80, 4);
    const bool binary = data.size() >= 84 && data.size() == 84 + 50 * std::size_t{n};
    if (binary)
      soup = read_stl_binary(data, part, name);
    else if (data.compare(0, 5, "solid") == 0)
      soup = read_stl_ascii(data, part, name);
    else
      fail(part, fmt::format("'{}' is neither ASCII STL ('solid ...') nor binary STL (84 + 50 n "
                             "bytes; it has {} bytes)",
                             name, data.size()));
  } else if (ext == ".off") {
    soup = read_off(data, part, name);
  } else {
    fail(part, fmt::format("'{}': unknown mesh format (expected .stl or .off)", name));
  }
  if (soup.triangles.empty())
    fail(part, fmt::format("'{}' holds no triangles", name));
  return soup;
}

PolygonSoup read_polygon_soup(const fs::path& path, const std::string& part) {
  std::error_code ec;
  if (!fs::exists(path, ec))
    fail(part, fmt::format("'{}' does not exist", path.string()));
  if (!fs::is_regular_file(path, ec))
    fail(part, fmt::format("'{}' is not a regular file", path.string()));
  std::ifstream in(path, std::ios::binary);
  if (!in)
    fail(part, fmt::format("cannot open '{}'", path.string()));
  const auto size = fs::file_size(path, ec);
  if (ec)
    fail(part, fmt::format("cannot read the size of '{}'", path.string()));
  std::string data(static_cast<std::size_t>(size), '\0');
  in.read(data.data(), static_cast<std::streamsize>(data.size()));
  if (!in)
    fail(part, fmt::format("cannot read '{}'", path.string()));
  if (data.empty())
    fail(part, fmt::format("'{}' is empty", path.string()));
  return parse_polygon_soup(data, lower_extension(path), part, path.string());
}

} // namespace chute::geometry
