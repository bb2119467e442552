// Remeshing, checks and soup repair with CGAL PMP. One of the two translation units that include
// CGAL (the other is cgal_query.cpp).

#define CHUTE_CGAL_PMP // the Polygon Mesh Processing headers too
#include "geometry/internal/cgal_types.h"
#include "geometry/mesh.h"
#include "geometry/mesh_io.h"
#include "geometry/vec3.h"

#include <fmt/format.h>

#include <cmath>
#include <iterator>
#include <map>
#include <utility>

namespace chute::geometry {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using internal::Mesh;
using internal::Point3;
using Polygon = std::vector<std::size_t>;

using Edge = Mesh::Edge_index;

void soup_of(const TriMesh& m, std::vector<Point3>& points, std::vector<Polygon>& polygons) {
  points.clear();
  polygons.clear();
  for (const Vec3& v : m.vertices)
    points.emplace_back(v[0], v[1], v[2]);
  for (const auto& t : m.triangles)
    polygons.push_back({t[0], t[1], t[2]});
}

/// The soup as a Surface_mesh; throws InvalidMesh "orientation" when it is not an oriented
/// 2-manifold (an edge used twice in one direction, or by three faces, or a pinched vertex).
Mesh mesh_of(const std::string& part, const std::vector<Point3>& points,
             const std::vector<Polygon>& polygons) {
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons))
    throw InvalidMesh(part, "orientation",
                      "the triangles are not a consistently oriented 2-manifold (an edge used "
                      "twice in one direction, by three or more faces, or a pinched vertex)");
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  return mesh;
}

/// Back to a TriMesh with the properties of `like`; collects the garbage first.
TriMesh tri_mesh_of(Mesh& mesh, const TriMesh& like, double flat_angle) {
  mesh.collect_garbage();
  TriMesh m;
  m.part = like.part;
  m.liner = like.liner;
  m.surface_velocity = like.surface_velocity;
  m.closed = like.closed;
  m.vertices.reserve(mesh.number_of_vertices());
  for (const Mesh::Vertex_index v : mesh.vertices()) {
    const Point3& p = mesh.point(v);
    m.vertices.push_back({p.x(), p.y(), p.z()});
  }
  for (const Mesh::Face_index f : mesh.faces()) {
    std::array<std::uint32_t, 3> t{};
    std::size_t k = 0;
    for (const Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (k < 3)
        t[k] = static_cast<std::uint32_t>(static_cast<std::size_t>(v));
      ++k;
    }
    CHUTE_REQUIRE(k == 3, "a face of the remeshed surface is not a triangle");
    m.triangles.push_back(t);
  }
  compute_flags(m, flat_angle);
  return m;
}

std::size_t border_edges(const Mesh& mesh) {
  std::size_t n = 0;
  for (const Edge e : mesh.edges())
    if (mesh.is_border(e))
      ++n;
  return n;
}

/// A triangle whose area is below 1e-12 of its longest edge squared (zero-length edge or three
/// collinear corners).
bool degenerate(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double l = std::max({norm(sub(b, a)), norm(sub(c, b)), norm(sub(a, c))});
  return l == 0.0 || norm(cross(sub(b, a), sub(c, a))) <= 1e-12 * l * l;
}

void check_self_intersection(const std::string& part, const Mesh& mesh) {
  if (!PMP::does_self_intersect(mesh))
    return;
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  PMP::self_intersections(mesh, std::back_inserter(pairs));
  if (!pairs.empty() && pairs[0].first == pairs[0].second)
    throw InvalidMesh(part, "degenerate faces",
                      fmt::format("face {} has zero area (collinear corners)",
                                  static_cast<std::size_t>(pairs[0].first)));
  throw InvalidMesh(part, "self-intersection",
                    fmt::format("{} pairs of faces intersect (first: faces {} and {})",
                                pairs.size(),
                                pairs.empty() ? 0 : static_cast<std::size_t>(pairs[0].first),
                                pairs.empty() ? 0 : static_cast<std::size_t>(pairs[0].second)));
}

void check_closed_outward(const std::string& part, const Mesh& mesh) {
  if (const std::size_t b = border_edges(mesh); b > 0)
    throw InvalidMesh(part, "closed",
                      fmt::format("{} border edges (holes) in a surface that must be closed", b));
  if (!PMP::is_outward_oriented(mesh))
    throw InvalidMesh(part, "outward orientation", "the closed surface's normals point inward");
}

} // namespace

void check(const TriMesh& m, const MeshChecks& c) {
  const std::string& part = m.part;
  if (m.triangles.empty())
    throw InvalidMesh(part, "empty", "no triangles");
  for (const Vec3& v : m.vertices)
    for (const double x : v)
      if (!std::isfinite(x))
        throw InvalidMesh(part, "finite coordinates", "a vertex coordinate is not finite");
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    for (const std::uint32_t i : tri)
      if (i >= m.vertices.size())
        throw InvalidMesh(part, "vertex index",
                          fmt::format("triangle {} uses vertex {} of {}", t, i, m.vertices.size()));
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] ||
        degenerate(m.vertices[tri[0]], m.vertices[tri[1]], m.vertices[tri[2]]))
      throw InvalidMesh(
          part, "degenerate faces",
          fmt::format("triangle {} has zero area (repeated or collinear corners)", t));
  }
  std::vector<Point3> points;
  std::vector<Polygon> polygons;
  soup_of(m, points, polygons);
  try {
    const Mesh mesh = mesh_of(part, points, polygons);
    if (c.closed)
      check_closed_outward(part, mesh);
    check_self_intersection(part, mesh);
  } catch (const CGAL::Failure_exception& e) {
    throw InvalidMesh(part, "validity", e.what());
  }
  if (std::isfinite(c.max_edge_length))
    for (const auto& tri : m.triangles)
      for (std::size_t k = 0; k < 3; ++k) {
        const double l = norm(sub(m.vertices[tri[(k + 1) % 3]], m.vertices[tri[k]]));
        if (l > c.max_edge_length)
          throw InvalidMesh(part, "edge length",
                            fmt::format("an edge of {:.4g} m exceeds the {:.4g} m allowed", l,
                                        c.max_edge_length));
      }
}

TriMesh remesh(const TriMesh& m, const RemeshOptions& o) {
  if (!(o.target_edge_length > 0.0) || !std::isfinite(o.target_edge_length))
    throw InvalidMesh(m.part, "target edge length",
                      fmt::format("{} m is not a positive length", o.target_edge_length));
  if (m.triangles.empty())
    throw InvalidMesh(m.part, "empty", "no triangles");
  // The cost, estimated before CGAL allocates it: an isotropic mesh of edge h covers the area A
  // with about A / (√3/4 h²) equilateral triangles.
  double area = 0.0;
  for (const auto& tri : m.triangles)
    area += 0.5 * norm(cross(sub(m.vertices[tri[1]], m.vertices[tri[0]]),
                             sub(m.vertices[tri[2]], m.vertices[tri[0]])));
  const double h = o.target_edge_length;
  const double estimate = area / (std::sqrt(3.0) / 4.0 * h * h);
  if (!(estimate <= max_remesh_triangles))
    throw InvalidMesh(
        m.part, "triangle count",
        fmt::format("the target edge length {:.4g} m (mesh.target_edge_length or "
                    "verify.mesh_edge_length) over {:.4g} m² gives about {:.3g} triangles, more "
                    "than the {:.0e} allowed per part; use an edge of at least {:.4g} m",
                    h, area, estimate, max_remesh_triangles,
                    std::sqrt(area / (std::sqrt(3.0) / 4.0 * max_remesh_triangles))));
  std::vector<Point3> points;
  std::vector<Polygon> polygons;
  soup_of(m, points, polygons);
  Mesh mesh = mesh_of(m.part, points, polygons);
  try {
    auto ecm = mesh.add_property_map<Edge, bool>("e:is_constrained", false).first;
    PMP::detect_sharp_edges(mesh, o.sharp_angle_deg, ecm);
    std::vector<Edge> features;
    for (const Edge e : mesh.edges()) {
      if (mesh.is_border(e))
        put(ecm, e, true);
      if (get(ecm, e))
        features.push_back(e);
    }
    // Features are protected below, so give them the target length first (the CGAL example).
    PMP::split_long_edges(features, o.target_edge_length, mesh,
                          CGAL::parameters::edge_is_constrained_map(ecm));
    PMP::isotropic_remeshing(
        faces(mesh), o.target_edge_length, mesh,
        CGAL::parameters::number_of_iterations(static_cast<unsigned int>(std::max(1, o.iterations)))
            .edge_is_constrained_map(ecm)
            .protect_constraints(true));
  } catch (const CGAL::Failure_exception& e) {
    throw InvalidMesh(m.part, "remeshing", e.what());
  }
  return tri_mesh_of(mesh, m, o.flat_angle);
}

ImportedMesh import_mesh(const std::filesystem::path& path, const ImportOptions& o) {
  const std::string part = o.part.empty() ? path.stem().string() : o.part;
  const PolygonSoup soup = read_polygon_soup(path, part);
  ImportedMesh out;
  std::vector<Point3> points;
  std::vector<Polygon> polygons;
  for (const Vec3& p : soup.points)
    points.emplace_back(p[0], p[1], p[2]);
  for (const auto& t : soup.triangles)
    polygons.push_back({t[0], t[1], t[2]});
  // Zero-area faces (three collinear corners) carry no surface: dropped and reported. CGAL's soup
  // repair removes only faces with repeated corners; left in, a sliver is its own
  // "self-intersection".
  {
    const std::size_t before = polygons.size();
    std::erase_if(polygons, [&](const Polygon& f) {
      const auto at = [&](std::size_t k) {
        const Point3& p = points[f[k]];
        return Vec3{p.x(), p.y(), p.z()};
      };
      return degenerate(at(0), at(1), at(2));
    });
    if (polygons.size() < before)
      out.repairs.push_back(
          fmt::format("removed {} zero-area faces (collinear corners)", before - polygons.size()));
  }
  const std::size_t n_points = points.size(), n_polygons = polygons.size();
  try {
    PMP::repair_polygon_soup(points, polygons);
    if (points.size() < n_points)
      out.repairs.push_back(fmt::format("merged or dropped {} duplicate or unused vertices",
                                        n_points - points.size()));
    if (polygons.size() < n_polygons)
      out.repairs.push_back(
          fmt::format("removed {} degenerate or duplicate faces", n_polygons - polygons.size()));
    if (polygons.empty())
      throw InvalidMesh(part, "degenerate faces", "no face of non-zero area is left");
    // An edge shared by three or more faces is no surface a particle can roll on: refused by name
    // (orienting the soup would split it into sheets that touch, reported as a self-intersection).
    {
      std::map<std::pair<std::size_t, std::size_t>, int> uses;
      for (const Polygon& f : polygons)
        for (std::size_t k = 0; k < 3; ++k) {
          const std::size_t a = f[k], b = f[(k + 1) % 3];
          ++uses[{std::min(a, b), std::max(a, b)}];
        }
      std::size_t shared = 0;
      std::pair<std::size_t, std::size_t> first{0, 0};
      for (const auto& [edge, n] : uses)
        if (n > 2 && shared++ == 0)
          first = edge;
      if (shared > 0)
        throw InvalidMesh(part, "manifold",
                          fmt::format("{} edges are shared by three or more faces (non-manifold; "
                                      "first: between vertices {} and {})",
                                      shared, first.first, first.second));
    }

    const std::vector<Polygon> before = polygons;
    const std::vector<Point3> points_before = points;
    if (!PMP::orient_polygon_soup(points, polygons))
      out.repairs.emplace_back("duplicated vertices at non-manifold points to orient the faces");
    std::size_t flipped = 0;
    for (std::size_t i = 0; i < polygons.size() && i < before.size(); ++i) {
      const auto normal = [](const std::vector<Point3>& p, const Polygon& f) {
        return CGAL::normal(p[f[0]], p[f[1]], p[f[2]]);
      };
      if (normal(points, polygons[i]) * normal(points_before, before[i]) < 0.0)
        ++flipped;
    }
    if (flipped > 0)
      out.repairs.push_back(fmt::format("flipped {} faces to a consistent orientation", flipped));
    for (const Polygon& f : polygons)
      if (f.size() != 3)
        throw InvalidMesh(part, "degenerate faces", "a face is not a triangle after repair");
    Mesh mesh = mesh_of(part, points, polygons);
    const std::size_t borders = border_edges(mesh);
    if (o.require_closed && borders > 0)
      throw InvalidMesh(
          part, "closed",
          fmt::format("{} border edges (holes) in a surface that must be closed", borders));
    check_self_intersection(part, mesh);
    if (borders == 0 && !PMP::is_outward_oriented(mesh)) {
      PMP::reverse_face_orientations(mesh);
      out.repairs.emplace_back("reversed every face so that the closed surface faces outward");
    }
    TriMesh like;
    like.part = part;
    like.liner = o.liner;
    like.closed = borders == 0;
    out.mesh = tri_mesh_of(mesh, like, o.flat_angle);
  } catch (const CGAL::Failure_exception& e) {
    throw InvalidMesh(part, "repair", e.what());
  }
  check(out.mesh, {o.require_closed, std::numeric_limits<double>::infinity()});
  return out;
}

} // namespace chute::geometry
