#include "geometry/mesh.h"

#include "geometry/vec3.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

namespace chute::geometry {
namespace {

using design::Point2;

std::uint32_t index(std::size_t i) {
  return static_cast<std::uint32_t>(i);
}

TriMesh named(std::string part, std::string liner) {
  TriMesh m;
  m.part = std::move(part);
  m.liner = std::move(liner);
  return m;
}

/// Adds triangle (a, b, c), or (a, c, b) when `flip`.
void add_triangle(TriMesh& m, std::size_t a, std::size_t b, std::size_t c, bool flip) {
  if (flip)
    std::swap(b, c);
  m.triangles.push_back({index(a), index(b), index(c)});
}

double cross2(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

/// Undirected edges -> the triangles using them, as (triangle, local edge).
std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::pair<std::size_t, int>>>
edge_map(const TriMesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::pair<std::size_t, int>>> e;
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = m.triangles[t][static_cast<std::size_t>(k)];
      const std::uint32_t b = m.triangles[t][static_cast<std::size_t>((k + 1) % 3)];
      e[{std::min(a, b), std::max(a, b)}].emplace_back(t, k);
    }
  return e;
}

} // namespace

TriMesh extrude_polyline(const std::vector<Point2>& polyline, double z_min, double z_max,
                         bool normal_left, std::string part, std::string liner, int z_divisions) {
  TriMesh m = named(std::move(part), std::move(liner));
  std::vector<Point2> pts;
  for (const Point2& p : polyline)
    if (pts.empty() || std::hypot(p.x - pts.back().x, p.y - pts.back().y) > 1e-12)
      pts.push_back(p);
  const std::size_t nz = static_cast<std::size_t>(std::max(1, z_divisions));
  const std::size_t row = nz + 1;
  for (const Point2& p : pts)
    for (std::size_t k = 0; k <= nz; ++k) {
      const double z =
          k == nz ? z_max
                  : z_min + (z_max - z_min) * static_cast<double>(k) / static_cast<double>(nz);
      m.vertices.push_back({p.x, p.y, z});
    }
  // Quad (p_i, z_k), (p_i+1, z_k), (p_i+1, z_k+1), (p_i, z_k+1) has normal t x e_z: the right.
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    for (std::size_t k = 0; k < nz; ++k) {
      const std::size_t a = row * i + k, b = row * (i + 1) + k, c = b + 1, d = a + 1;
      add_triangle(m, a, b, c, normal_left);
      add_triangle(m, a, c, d, normal_left);
    }
  compute_normals(m);
  return m;
}

std::vector<Point2> resample(const std::vector<Point2>& polyline, double step) {
  std::vector<Point2> out;
  for (std::size_t i = 0; i < polyline.size(); ++i) {
    if (i > 0 && step > 0.0) {
      const Point2 a = polyline[i - 1], b = polyline[i];
      const double l = std::hypot(b.x - a.x, b.y - a.y);
      const auto n = static_cast<int>(std::ceil(l / step));
      for (int k = 1; k < n; ++k) {
        const double f = static_cast<double>(k) / static_cast<double>(n);
        out.push_back({a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)});
      }
    }
    out.push_back(polyline[i]);
  }
  return out;
}

std::vector<Point2> convex_hull(std::vector<Point2> p) {
  std::sort(p.begin(), p.end(), [](const Point2& a, const Point2& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  });
  if (p.size() < 3)
    return p;
  std::vector<Point2> h(2 * p.size());
  std::size_t k = 0;
  for (const Point2& q : p) {
    while (k >= 2 && cross2(h[k - 2], h[k - 1], q) <= 0.0)
      --k;
    h[k++] = q;
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross2(h[k - 2], h[k - 1], p[i - 1]) <= 0.0)
      --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

double polygon_area(const std::vector<Point2>& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point2& q = p[i];
    const Point2& r = p[(i + 1) % p.size()];
    a += q.x * r.y - r.x * q.y;
  }
  return 0.5 * a;
}

bool inside_polygon(const std::vector<Point2>& poly, const Point2& p) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Point2& a = poly[i];
    const Point2& b = poly[j];
    // Edge (b, a) straddles the horizontal through p, and crosses it to the right of p.
    if ((a.y > p.y) != (b.y > p.y) && p.x < b.x + (a.x - b.x) * (p.y - b.y) / (a.y - b.y))
      inside = !inside;
  }
  return inside;
}

TriMesh convex_polygon(const std::vector<Point2>& polygon, double z, bool normal_plus_z,
                       std::string part, std::string liner) {
  TriMesh m = named(std::move(part), std::move(liner));
  const std::vector<Point2> hull = convex_hull(polygon);
  for (const Point2& p : hull)
    m.vertices.push_back({p.x, p.y, z});
  // Counter-clockwise in x-y: normal +z.
  for (std::size_t i = 1; i + 1 < hull.size(); ++i)
    add_triangle(m, 0, i, i + 1, !normal_plus_z);
  compute_normals(m);
  return m;
}

TriMesh closed_cylinder(double cx, double cy, double radius, double z_min, double z_max,
                        int segments, std::string part, std::string liner, int z_divisions) {
  TriMesh m = named(std::move(part), std::move(liner));
  const std::size_t n = static_cast<std::size_t>(std::max(3, segments));
  const std::size_t nz = static_cast<std::size_t>(std::max(1, z_divisions));
  const std::size_t row = nz + 1;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n);
    for (std::size_t k = 0; k <= nz; ++k) {
      const double z =
          k == nz ? z_max
                  : z_min + (z_max - z_min) * static_cast<double>(k) / static_cast<double>(nz);
      m.vertices.push_back({cx + radius * std::cos(a), cy + radius * std::sin(a), z});
    }
  }
  const std::size_t c0 = m.vertices.size(), c1 = c0 + 1;
  m.vertices.push_back({cx, cy, z_min});
  m.vertices.push_back({cx, cy, z_max});
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    // Counter-clockwise round the axis: t x e_z points outward.
    for (std::size_t k = 0; k < nz; ++k) {
      add_triangle(m, row * i + k, row * j + k, row * j + k + 1, false);
      add_triangle(m, row * i + k, row * j + k + 1, row * i + k + 1, false);
    }
    add_triangle(m, c0, row * j, row * i, false);           // bottom cap, normal -z
    add_triangle(m, c1, row * i + nz, row * j + nz, false); // top cap, normal +z
  }
  compute_normals(m);
  m.closed = true;
  return m;
}

TriMesh closed_box(const Vec3& lo, const Vec3& hi, std::string part, std::string liner) {
  TriMesh m = named(std::move(part), std::move(liner));
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(
        {(i & 1) ? hi[0] : lo[0], (i & 2) ? hi[1] : lo[1], (i & 4) ? hi[2] : lo[2]});
  // Each face counter-clockwise seen from outside.
  using Quad = std::array<std::size_t, 4>;
  const std::array<Quad, 6> quads = {Quad{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                     {2, 6, 7, 3},     {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& q : quads) {
    add_triangle(m, q[0], q[1], q[2], false);
    add_triangle(m, q[0], q[2], q[3], false);
  }
  compute_normals(m);
  m.closed = true;
  return m;
}

void compute_normals(TriMesh& m) {
  m.normals.assign(m.triangles.size(), Vec3{0.0, 0.0, 0.0});
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    const Vec3 n = cross(sub(m.vertices[tri[1]], m.vertices[tri[0]]),
                         sub(m.vertices[tri[2]], m.vertices[tri[0]]));
    const double l = norm(n);
    if (l > 0.0)
      m.normals[t] = {n[0] / l, n[1] / l, n[2] / l};
  }
}

void compute_flags(TriMesh& m, double flat_angle) {
  compute_normals(m);
  m.flags.assign(m.triangles.size(), TriangleFlags{{false, false, false}, {false, false, false}});
  std::vector<bool> vertex_active(m.vertices.size(), false);
  for (const auto& [edge, uses] : edge_map(m)) {
    const bool active = edge_is_active(
        uses.size(),
        uses.size() == 2 ? dot(m.normals[uses[0].first], m.normals[uses[1].first]) : 0.0,
        flat_angle);
    for (const auto& [t, k] : uses)
      m.flags[t].edge[static_cast<std::size_t>(k)] = active;
    if (active) {
      vertex_active[edge.first] = true;
      vertex_active[edge.second] = true;
    }
  }
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (std::size_t k = 0; k < 3; ++k)
      m.flags[t].corner[k] = vertex_active[m.triangles[t][k]];
}

double area(const TriMesh& m) {
  double a = 0.0;
  for (const auto& tri : m.triangles)
    a += 0.5 * norm(cross(sub(m.vertices[tri[1]], m.vertices[tri[0]]),
                          sub(m.vertices[tri[2]], m.vertices[tri[0]])));
  return a;
}

std::size_t border_edge_count(const TriMesh& m) {
  std::size_t n = 0;
  for (const auto& [edge, uses] : edge_map(m))
    if (uses.size() == 1)
      ++n;
  return n;
}

PartReport report(const TriMesh& m) {
  PartReport r;
  r.part = m.part;
  r.liner = m.liner;
  r.vertices = m.vertices.size();
  r.triangles = m.triangles.size();
  r.area = area(m);
  const auto edges = edge_map(m);
  double sum = 0.0;
  r.edge_min = edges.empty() ? 0.0 : std::numeric_limits<double>::infinity();
  for (const auto& [edge, uses] : edges) {
    const double l = norm(sub(m.vertices[edge.first], m.vertices[edge.second]));
    r.edge_min = std::min(r.edge_min, l);
    r.edge_max = std::max(r.edge_max, l);
    sum += l;
    if (uses.size() == 1)
      ++r.border_edges;
    const auto [t, k] = uses.front();
    if (t < m.flags.size() && m.flags[t].edge[static_cast<std::size_t>(k)])
      ++r.active_edges;
  }
  r.edge_mean = edges.empty() ? 0.0 : sum / static_cast<double>(edges.size());
  return r;
}

MeshReport report(const MeshAssembly& a) {
  MeshReport r;
  for (const TriMesh& m : a.parts) {
    r.parts.push_back(report(m));
    r.triangles += r.parts.back().triangles;
    r.area += r.parts.back().area;
  }
  return r;
}

} // namespace chute::geometry
