#include "dem/io/stl.h"

#include "core/errors.h"
#include "dem/io/output_file.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace chute::dem {

namespace {

void check_indices(const geometry::TriMesh& mesh) {
  for (const auto& t : mesh.triangles)
    CHUTE_REQUIRE(t[0] < mesh.vertices.size() && t[1] < mesh.vertices.size() &&
                      t[2] < mesh.vertices.size(),
                  "triangle corners index the mesh's vertices");
}

/// STL solid names are one word.
std::string one_word(const std::string& s) {
  std::string out;
  for (const char c : s)
    out += (c == ' ' || c == '\t' || c == '\n' || c == '\r') ? '_' : c;
  return out.empty() ? std::string("mesh") : out;
}

} // namespace

geometry::Vec3 facet_normal(const geometry::TriMesh& mesh, std::size_t t) {
  if (mesh.normals.size() == mesh.triangles.size())
    return mesh.normals[t];
  const auto& tri = mesh.triangles[t];
  const auto& a = mesh.vertices[tri[0]];
  const auto& b = mesh.vertices[tri[1]];
  const auto& c = mesh.vertices[tri[2]];
  const std::array<double, 3> u = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const std::array<double, 3> v = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const std::array<double, 3> n = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                                   u[0] * v[1] - u[1] * v[0]};
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(len > 0.0))
    return {0.0, 0.0, 0.0};
  return {n[0] / len, n[1] / len, n[2] / len};
}

void write_stl_ascii(const std::filesystem::path& file, const geometry::TriMesh& mesh,
                     const std::string& solid) {
  check_indices(mesh);
  const std::string name = one_word(solid.empty() ? mesh.part : solid);
  std::string text = fmt::format("solid {}\n", name);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const geometry::Vec3 n = facet_normal(mesh, t);
    fmt::format_to(std::back_inserter(text), "  facet normal {} {} {}\n    outer loop\n", n[0],
                   n[1], n[2]);
    for (const std::uint32_t k : mesh.triangles[t]) {
      const auto& p = mesh.vertices[k];
      fmt::format_to(std::back_inserter(text), "      vertex {} {} {}\n", p[0], p[1], p[2]);
    }
    text += "    endloop\n  endfacet\n";
  }
  text += fmt::format("endsolid {}\n", name);
  io_detail::OutputFile f(file);
  f.write(text);
  f.commit();
}

void write_stl_binary(const std::filesystem::path& file, const geometry::TriMesh& mesh) {
  check_indices(mesh);
  CHUTE_REQUIRE(mesh.triangles.size() <= std::numeric_limits<std::uint32_t>::max(),
                "a binary STL holds at most 2^32 - 1 triangles");
  io_detail::OutputFile f(file);
  std::array<char, 80> header{};
  const std::string title = fmt::format("chute mesh {}", one_word(mesh.part)).substr(0, 79);
  // A binary STL header must not start with "solid" (readers would take it for ASCII).
  std::memcpy(header.data(), title.data(), title.size());
  f.write(header.data(), header.size());
  f.write_le(static_cast<std::uint32_t>(mesh.triangles.size()));
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    std::array<float, 12> record{};
    const geometry::Vec3 n = facet_normal(mesh, t);
    for (std::size_t i = 0; i < 3; ++i)
      record[i] = static_cast<float>(n[i]);
    for (std::size_t c = 0; c < 3; ++c)
      for (std::size_t i = 0; i < 3; ++i)
        record[3 + 3 * c + i] = static_cast<float>(mesh.vertices[mesh.triangles[t][c]][i]);
    f.write_le(record.data(), record.size());
    f.write_le(std::uint16_t{0});
  }
  f.commit();
}

} // namespace chute::dem
