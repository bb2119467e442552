#include "geometry/mesh_io.h"

#include "core/output_folder.h"
#include "geometry/mesh.h"

#include <fmt/format.h>

// OFF export by CGAL (docs/geometry.md, "File formats"); STL and VTP stay ours.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wnull-dereference"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#pragma GCC diagnostic ignored "-Wuseless-cast"
#include <CGAL/IO/OFF.h>

#include <boost/property_map/property_map.hpp>
#pragma GCC diagnostic pop

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <system_error>

namespace chute::geometry {
namespace {

namespace fs = std::filesystem;

/// The triangles of every part as one mesh, with each triangle's part index.
TriMesh merged(const MeshAssembly& a, std::vector<int>* part_ids) {
  TriMesh m;
  m.part = "assembly";
  for (std::size_t p = 0; p < a.parts.size(); ++p) {
    const TriMesh& part = a.parts[p];
    const auto offset = static_cast<std::uint32_t>(m.vertices.size());
    m.vertices.insert(m.vertices.end(), part.vertices.begin(), part.vertices.end());
    for (const auto& t : part.triangles) {
      m.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
      if (part_ids != nullptr)
        part_ids->push_back(static_cast<int>(p));
    }
  }
  compute_normals(m);
  return m;
}

void write_file(const fs::path& path, const std::string& data) {
  std::ofstream out(path, std::ios::binary);
  if (!out)
    throw chute::Error(fmt::format("cannot write the mesh file '{}'", path.string()));
  out.write(data.data(), static_cast<std::streamsize>(data.size()));
  out.close(); // flushes the buffered tail, whose failure would otherwise go unseen
  if (!out)
    throw chute::Error(fmt::format("writing the mesh file '{}' failed", path.string()));
}

Vec3 normal_of(const TriMesh& m, std::size_t t) {
  if (t < m.normals.size())
    return m.normals[t];
  return {0.0, 0.0, 0.0};
}

std::string stl_ascii(const TriMesh& m) {
  std::string s;
  auto out = std::back_inserter(s);
  const std::string name = m.part.empty() ? "chute" : m.part;
  fmt::format_to(out, "solid {}\n", name);
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const Vec3 n = normal_of(m, t);
    fmt::format_to(out, "  facet normal {:.9g} {:.9g} {:.9g}\n    outer loop\n",
                   static_cast<float>(n[0]), static_cast<float>(n[1]), static_cast<float>(n[2]));
    for (const std::uint32_t i : m.triangles[t]) {
      const Vec3& v = m.vertices[i];
      fmt::format_to(out, "      vertex {:.9g} {:.9g} {:.9g}\n", static_cast<float>(v[0]),
                     static_cast<float>(v[1]), static_cast<float>(v[2]));
    }
    fmt::format_to(out, "    endloop\n  endfacet\n");
  }
  fmt::format_to(out, "endsolid {}\n", name);
  return s;
}

void put_float(std::string& s, double x) {
  const auto f = static_cast<float>(x);
  std::array<char, 4> b{};
  std::memcpy(b.data(), &f, 4);
  s.append(b.data(), 4);
}

std::string stl_binary(const TriMesh& m) {
  std::string s(80, ' ');
  const std::string head = "chute binary STL: " + m.part;
  std::copy_n(head.begin(), std::min<std::size_t>(head.size(), 80), s.begin());
  const auto n = static_cast<std::uint32_t>(m.triangles.size());
  std::array<char, 4> b{};
  std::memcpy(b.data(), &n, 4);
  s.append(b.data(), 4);
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    for (const double x : normal_of(m, t))
      put_float(s, x);
    for (const std::uint32_t i : m.triangles[t])
      for (const double x : m.vertices[i])
        put_float(s, x);
    s.append(2, '\0');
  }
  return s;
}

/// A vertex as CGAL's OFF writer reads it (x(), y(), z()), without copying the vertex list.
struct OffPoint {
  double px, py, pz;
  double x() const { return px; }
  double y() const { return py; }
  double z() const { return pz; }
};

/// A readable property map Vec3 -> OffPoint for CGAL's polygon-soup writer.
struct OffPointMap {
  using key_type = Vec3;
  using value_type = OffPoint;
  using reference = OffPoint;
  using category = boost::readable_property_map_tag;
  friend OffPoint get(const OffPointMap&, const Vec3& v) { return {v[0], v[1], v[2]}; }
};

/// OFF by CGAL::IO::write_OFF from the polygon soup (vertices, triangles), 17 significant digits.
void write_off(const fs::path& path, const TriMesh& m) {
  std::ofstream out(path, std::ios::binary);
  if (!out)
    throw chute::Error(fmt::format("cannot write the mesh file '{}'", path.string()));
  const bool ok =
      CGAL::IO::write_OFF(out, m.vertices, m.triangles,
                          CGAL::parameters::point_map(OffPointMap{}).stream_precision(17));
  out.close();
  if (!ok || !out)
    throw chute::Error(fmt::format("writing the mesh file '{}' failed", path.string()));
}

std::string vtp(const TriMesh& m, const std::vector<int>& part_ids,
                const std::vector<std::string>& part_names) {
  std::string s;
  auto out = std::back_inserter(s);
  fmt::format_to(out, "<?xml version=\"1.0\"?>\n");
  for (std::size_t p = 0; p < part_names.size(); ++p)
    fmt::format_to(out, "<!-- part_id {}: {} -->\n", p, part_names[p]);
  fmt::format_to(out, "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                      "<PolyData>\n");
  fmt::format_to(out,
                 "<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"0\" "
                 "NumberOfStrips=\"0\" NumberOfPolys=\"{}\">\n",
                 m.vertices.size(), m.triangles.size());
  fmt::format_to(out, "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" "
                      "format=\"ascii\">\n");
  for (const Vec3& v : m.vertices)
    fmt::format_to(out, "{:.17g} {:.17g} {:.17g}\n", v[0], v[1], v[2]);
  fmt::format_to(out, "</DataArray>\n</Points>\n<Polys>\n"
                      "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
  for (const auto& t : m.triangles)
    fmt::format_to(out, "{} {} {}\n", t[0], t[1], t[2]);
  fmt::format_to(out, "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" "
                      "format=\"ascii\">\n");
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    fmt::format_to(out, "{}\n", 3 * (t + 1));
  fmt::format_to(out, "</DataArray>\n</Polys>\n<CellData Scalars=\"part_id\" Normals=\"normal\">\n"
                      "<DataArray type=\"Int32\" Name=\"part_id\" format=\"ascii\">\n");
  for (const int id : part_ids)
    fmt::format_to(out, "{}\n", id);
  fmt::format_to(out, "</DataArray>\n<DataArray type=\"Float64\" Name=\"normal\" "
                      "NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const Vec3 n = normal_of(m, t);
    fmt::format_to(out, "{:.9g} {:.9g} {:.9g}\n", n[0], n[1], n[2]);
  }
  fmt::format_to(out, "</DataArray>\n</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n");
  return s;
}

std::string encode(const TriMesh& m, MeshFormat f, const std::vector<int>& part_ids,
                   const std::vector<std::string>& part_names) {
  switch (f) {
  case MeshFormat::stl_ascii:
    return stl_ascii(m);
  case MeshFormat::stl_binary:
    return stl_binary(m);
  case MeshFormat::off:
    throw chute::InternalError("OFF is streamed by write_off, not encoded");
  case MeshFormat::vtp:
    return vtp(m, part_ids, part_names);
  }
  throw chute::InternalError("unknown mesh format");
}

} // namespace

const char* extension(MeshFormat f) {
  switch (f) {
  case MeshFormat::stl_ascii:
  case MeshFormat::stl_binary:
    return ".stl";
  case MeshFormat::off:
    return ".off";
  case MeshFormat::vtp:
    return ".vtp";
  }
  return "";
}

void write_mesh(const fs::path& path, const TriMesh& mesh, MeshFormat format) {
  if (format == MeshFormat::off) // positions and faces only: no normals needed
    return write_off(path, mesh);
  TriMesh m = mesh;
  if (m.normals.size() != m.triangles.size())
    compute_normals(m);
  write_file(path, encode(m, format, std::vector<int>(m.triangles.size(), 0), {m.part}));
}

void write_assembly(const fs::path& path, const MeshAssembly& assembly, MeshFormat format) {
  std::vector<int> ids;
  std::vector<std::string> names;
  for (const TriMesh& p : assembly.parts)
    names.push_back(p.part);
  const TriMesh all = merged(assembly, &ids);
  if (format == MeshFormat::off)
    return write_off(path, all);
  write_file(path, encode(all, format, ids, names));
}

std::vector<fs::path> write_parts(const fs::path& dir, const MeshAssembly& assembly,
                                  MeshFormat format) {
  create_output_folder(dir, "-o", "the mesh folder");
  std::vector<fs::path> written;
  for (const TriMesh& p : assembly.parts) {
    std::string name = p.part.empty() ? "part" : p.part;
    for (char& c : name)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
        c = '_';
    written.push_back(dir / (name + extension(format)));
    write_mesh(written.back(), p, format);
  }
  written.push_back(dir / (std::string("assembly") + extension(format)));
  write_assembly(written.back(), assembly, format);
  return written;
}

} // namespace chute::geometry
