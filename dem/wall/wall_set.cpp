#include "dem/wall/wall_set.h"

#include "core/errors.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>
#include <string>
#include <tuple>

namespace chute::dem {
namespace {

Vec3 to_dem(const geometry::Vec3& v) {
  return {v[0], v[1], v[2]};
}

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string text(const Vec3& v) {
  return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
}

std::uint32_t u32(std::size_t i) {
  return static_cast<std::uint32_t>(i);
}

/// The case-file key of a plane wall: its name when that already is a key path.
std::string plane_key(const PlaneWall& p, std::size_t k) {
  if (p.name.rfind("dem.", 0) == 0)
    return p.name;
  return "dem.walls.planes[" + (p.name.empty() ? std::to_string(k) : p.name) + "]";
}

/// One use of an undirected edge: its vertices (lo < hi) and 3 t + k.
struct EdgeUse {
  std::uint32_t lo;
  std::uint32_t hi;
  std::uint32_t use;
};

/// v rotated by the unit axis a through angle phi (Rodrigues).
Vec3 rotate(const Vec3& v, const Vec3& a, double c, double s) {
  return c * v + s * cross(a, v) + ((1.0 - c) * dot(a, v)) * a;
}

/// The name a mesh part's errors carry: its part name, or its place among the meshes.
std::string part_label(const geometry::TriMesh& m, std::size_t p) {
  return m.part.empty() ? "meshes[" + std::to_string(p) + "]" : m.part;
}

/// Refuses what the wall tests cannot use: a non-finite vertex, a corner index out of range, a
/// zero-area triangle. Every triangle is checked, also those a region's set leaves out.
void check_part_mesh(const geometry::TriMesh& m, const std::string& name) {
  for (std::size_t v = 0; v < m.vertices.size(); ++v)
    if (const Vec3 x = to_dem(m.vertices[v]); !finite(x))
      throw geometry::InvalidMesh(
          name, "finite", "vertex " + std::to_string(v) + " = " + text(x) + " is not finite");
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    for (const std::uint32_t i : m.triangles[t])
      if (i >= m.vertices.size())
        throw geometry::InvalidMesh(name, "read",
                                    "triangle " + std::to_string(t) + " uses vertex " +
                                        std::to_string(i) + " of " +
                                        std::to_string(m.vertices.size()));
    const Vec3 a = to_dem(m.vertices[m.triangles[t][0]]);
    const Vec3 b = to_dem(m.vertices[m.triangles[t][1]]);
    const Vec3 c = to_dem(m.vertices[m.triangles[t][2]]);
    const double l2 = std::max({norm2(b - a), norm2(c - b), norm2(a - c)});
    if (!(norm(cross(b - a, c - a)) > 1e-12 * l2))
      throw geometry::InvalidMesh(name, "degenerate faces",
                                  "triangle " + std::to_string(t) + " has zero area");
  }
}

/// The triangles of one part a set for `region` keeps: the core (bounding box meeting the region)
/// and every triangle sharing a vertex with the core, so that the core's edges and vertices see
/// all their users and derive the same data as in the whole set.
std::vector<std::uint8_t> triangles_near(const geometry::TriMesh& m, const Box& region) {
  std::vector<std::uint8_t> near(m.vertices.size(), 0);
  for (const auto& tri : m.triangles) {
    const Vec3 a = to_dem(m.vertices[tri[0]]);
    const Vec3 b = to_dem(m.vertices[tri[1]]);
    const Vec3 c = to_dem(m.vertices[tri[2]]);
    if (overlaps(bounding_box(a, b, c), region))
      for (const std::uint32_t i : tri)
        near[i] = 1;
  }
  std::vector<std::uint8_t> keep(m.triangles.size(), 0);
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (const std::uint32_t i : m.triangles[t])
      keep[t] = static_cast<std::uint8_t>(keep[t] | near[i]);
  return keep;
}

/// Appends the kept triangles of mesh part `part` (whose first triangle is number `source_begin`
/// in the whole mesh) and the vertices they use, both in input order. A whole part keeps every
/// vertex, used or not, so its vertices line up with the input's.
void append_triangles(WallSet& w, const geometry::TriMesh& m, std::uint32_t part,
                      const std::vector<std::uint8_t>& keep, bool whole, std::size_t source_begin) {
  std::vector<std::uint32_t> new_vertex(m.vertices.size(), whole ? 0U : WallSet::no_index);
  if (!whole)
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
      if (keep[t] != 0)
        for (const std::uint32_t i : m.triangles[t])
          new_vertex[i] = 0;
  const std::size_t vo = w.vertex.size();
  for (std::size_t v = 0; v < m.vertices.size(); ++v)
    if (new_vertex[v] != WallSet::no_index) {
      new_vertex[v] = u32(w.vertex.size() - vo);
      w.vertex.push_back(to_dem(m.vertices[v]));
    }
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    if (keep[t] == 0)
      continue;
    std::array<std::uint32_t, 3> g{};
    for (std::size_t k = 0; k < 3; ++k)
      g[k] = u32(vo + new_vertex[m.triangles[t][k]]);
    w.tri_vertex.push_back(g);
    w.tri_part.push_back(part);
    w.tri_global.push_back(u32(source_begin + t));
  }
}

/// Closes the part just appended: its vertex and triangle ranges, name, liner species and surface
/// velocity; no rigid motion until set_motion gives one.
void append_part(WallSet& w, const MeshWall& mesh, const std::string& name) {
  w.part_vertex_begin.push_back(u32(w.vertex.size()));
  w.part_triangle_begin.push_back(u32(w.tri_vertex.size()));
  w.part_name.push_back(name);
  w.part_species.push_back(mesh.species);
  const auto& sv = mesh.mesh.surface_velocity;
  w.part_surface_moving.push_back(sv ? 1 : 0);
  w.part_surface_linear.push_back(sv ? to_dem(sv->linear) : Vec3{});
  w.part_surface_angular.push_back(sv ? to_dem(sv->angular) : Vec3{});
  w.part_surface_axis.push_back(sv ? to_dem(sv->axis_point) : Vec3{});
  w.part_moving.push_back(0);
  w.part_motion.push_back({});
}

/// The active flags the meshes came with, looked up by a triangle of the set: a part has them when
/// every triangle has an entry; the others get flags by the flat-angle rule.
struct GivenFlags {
  const std::vector<MeshWall>& meshes;
  std::vector<std::uint8_t> part_has;         ///< per part: 1 if its mesh carries flags
  std::vector<std::size_t> part_source_begin; ///< whole-mesh number of each part's first triangle

  bool has(std::size_t part) const { return part_has[part] != 0; }
  /// The given flag of edge k (corner = false) or corner k (corner = true) of triangle t.
  bool of(const WallSet& w, std::size_t t, std::size_t k, bool corner) const {
    const std::size_t p = w.tri_part[t];
    const auto& f = meshes[p].mesh.flags[w.global_triangle(t) - part_source_begin[p]];
    return corner ? f.corner[k] : f.edge[k];
  }
};

/// Sizes the per-triangle arrays with the defaults the topology steps refine: every edge its own
/// side test with sign +1, o == 0 inside, nothing active, nothing owned.
void init_triangle_arrays(WallSet& w) {
  const std::size_t nt = w.tri_vertex.size();
  w.tri_corner.resize(nt);
  w.tri_edge.resize(nt);
  w.tri_inv_length2.resize(nt);
  w.tri_normal.resize(nt);
  w.tri_edge_normal.resize(nt);
  w.side_base.resize(nt);
  w.side_normal.resize(nt);
  w.side_sign.assign(nt, {1.0, 1.0, 1.0});
  w.side_ref.resize(3 * nt);
  w.tri_tie.assign(nt, 0x7);
  w.tri_mask.assign(nt, 0);
  w.tri_owner.assign(nt, 0);
  for (std::size_t s = 0; s < 3 * nt; ++s)
    w.side_ref[s] = u32(s);
}

/// Every use of every edge, sorted so that the uses of one undirected edge are adjacent, lowest
/// use (the edge's owner) first.
std::vector<EdgeUse> sorted_edge_uses(const WallSet& w) {
  const std::size_t nt = w.tri_vertex.size();
  std::vector<EdgeUse> uses;
  uses.reserve(3 * nt);
  for (std::size_t t = 0; t < nt; ++t)
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t a = w.tri_vertex[t][k];
      const std::uint32_t b = w.tri_vertex[t][(k + 1) % 3];
      uses.push_back({std::min(a, b), std::max(a, b), u32(3 * t + k)});
    }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return std::tie(x.lo, x.hi, x.use) < std::tie(y.lo, y.hi, y.use);
  });
  return uses;
}

/// Calls visit(begin, end) for the uses [begin, end) of each undirected edge in `uses` (sorted).
template <class Visit> void for_each_edge(const std::vector<EdgeUse>& uses, Visit&& visit) {
  for (std::size_t g = 0; g < uses.size();) {
    std::size_t end = g + 1;
    while (end < uses.size() && uses[end].lo == uses[g].lo && uses[end].hi == uses[g].hi)
      ++end;
    visit(g, end);
    g = end;
  }
}

/// What the edge step hands on to the vertex steps.
struct EdgeTopology {
  std::vector<std::uint8_t> vertex_active; ///< per vertex: an active edge meets it
  std::vector<std::uint32_t> other_count;  ///< per edge use 3 t + k: the edge's other uses
};

/// Edge flags (given, or by geometry::edge_is_active), edge owners (the first use) and the
/// canonical side test of each inactive edge shared by two triangles.
EdgeTopology classify_edges(WallSet& w, const std::vector<EdgeUse>& uses, const GivenFlags& given) {
  EdgeTopology topology{std::vector<std::uint8_t>(w.vertex.size(), 0),
                        std::vector<std::uint32_t>(3 * w.tri_vertex.size(), 0)};
  for_each_edge(uses, [&](std::size_t g, std::size_t end) {
    const std::size_t n = end - g;
    const std::size_t t0 = uses[g].use / 3;
    bool active = false;
    if (given.has(w.tri_part[t0])) {
      for (std::size_t u = g; u < end; ++u)
        active = active || given.of(w, uses[u].use / 3, uses[u].use % 3, false);
    } else {
      active = geometry::edge_is_active(
          n, n == 2 ? dot(w.tri_normal[t0], w.tri_normal[uses[g + 1].use / 3]) : 0.0);
    }
    if (active) {
      topology.vertex_active[uses[g].lo] = 1;
      topology.vertex_active[uses[g].hi] = 1;
    }
    for (std::size_t u = g; u < end; ++u) {
      const std::uint32_t s = uses[u].use;
      const std::size_t t = s / 3, k = s % 3;
      if (active)
        w.tri_mask[t] = static_cast<std::uint8_t>(w.tri_mask[t] | (1U << k));
      if (u == g)
        w.tri_owner[t] = static_cast<std::uint8_t>(w.tri_owner[t] | (1U << k));
      topology.other_count[s] = u32(n - 1);
      if (!active && n == 2) {
        // Canonical side test: both triangles use the owner's (first use's) edge data.
        w.side_ref[s] = uses[g].use;
        if (u != g) {
          w.side_sign[t][k] = -1.0;
          w.tri_tie[t] = static_cast<std::uint8_t>(w.tri_tie[t] & ~(1U << k));
        }
      }
    }
  });
  return topology;
}

/// For each edge use, the other uses of the same edge (edge_use_begin / edge_use, one list).
void link_edge_uses(WallSet& w, const std::vector<EdgeUse>& uses,
                    const std::vector<std::uint32_t>& other_count) {
  const std::size_t nt = w.tri_vertex.size();
  w.edge_use_begin.assign(3 * nt + 1, 0);
  for (std::size_t s = 0; s < 3 * nt; ++s)
    w.edge_use_begin[s + 1] = w.edge_use_begin[s] + other_count[s];
  w.edge_use.resize(w.edge_use_begin.back());
  for_each_edge(uses, [&](std::size_t g, std::size_t end) {
    for (std::size_t u = g; u < end; ++u) {
      std::uint32_t slot = w.edge_use_begin[uses[u].use];
      for (std::size_t o = g; o < end; ++o)
        if (o != u)
          w.edge_use[slot++] = uses[o].use;
    }
  });
}

/// The uses of each vertex (vertex_use_begin / vertex_use), its owner (the lowest triangle using
/// it) and the owner's corner bit.
void link_vertex_uses(WallSet& w) {
  const std::size_t nt = w.tri_vertex.size();
  const std::size_t nv = w.vertex.size();
  std::vector<std::uint32_t> count(nv, 0);
  for (std::size_t t = 0; t < nt; ++t)
    for (std::uint32_t v : w.tri_vertex[t])
      ++count[v];
  w.vertex_use_begin.assign(nv + 1, 0);
  for (std::size_t v = 0; v < nv; ++v)
    w.vertex_use_begin[v + 1] = w.vertex_use_begin[v] + count[v];
  w.vertex_use.resize(w.vertex_use_begin.back());
  std::fill(count.begin(), count.end(), 0U);
  w.vertex_owner.assign(nv, WallSet::no_index);
  for (std::size_t t = 0; t < nt; ++t)
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t v = w.tri_vertex[t][k];
      w.vertex_use[w.vertex_use_begin[v] + count[v]++] = u32(3 * t + k);
      if (w.vertex_owner[v] == WallSet::no_index) {
        w.vertex_owner[v] = u32(t);
        w.tri_owner[t] = static_cast<std::uint8_t>(w.tri_owner[t] | (8U << k));
      }
    }
}

/// Corner flags: with given flags a corner is active if any triangle at its vertex says so;
/// otherwise when an active edge meets the vertex (`vertex_active` from the edge step).
void mark_active_corners(WallSet& w, const GivenFlags& given,
                         std::vector<std::uint8_t>& vertex_active) {
  for (std::size_t p = 0; p < w.part_count(); ++p)
    if (given.has(p))
      for (std::size_t v = w.part_vertex_begin[p]; v < w.part_vertex_begin[p + 1]; ++v) {
        bool any = false;
        for (std::uint32_t u = w.vertex_use_begin[v]; u < w.vertex_use_begin[v + 1]; ++u)
          any = any || given.of(w, w.vertex_use[u] / 3, w.vertex_use[u] % 3, true);
        vertex_active[v] = any ? 1 : 0;
      }
  for (std::size_t t = 0; t < w.tri_vertex.size(); ++t)
    for (std::size_t k = 0; k < 3; ++k)
      if (vertex_active[w.tri_vertex[t][k]] != 0)
        w.tri_mask[t] = static_cast<std::uint8_t>(w.tri_mask[t] | (8U << k));
}

/// The flat group of each corner: the corners at its vertex joined through inactive edges shared
/// by two triangles (union-find on 3 t + k); zone_owner is the group's lowest triangle.
void build_flat_groups(WallSet& w, const std::vector<std::uint32_t>& other_count) {
  const std::size_t nt = w.tri_vertex.size();
  std::vector<std::uint32_t> parent(3 * nt);
  for (std::size_t s = 0; s < 3 * nt; ++s)
    parent[s] = u32(s);
  const auto find = [&parent](std::uint32_t a) {
    while (parent[a] != a)
      a = parent[a] = parent[parent[a]];
    return a;
  };
  for (std::size_t t = 0; t < nt; ++t)
    for (std::size_t k = 0; k < 3; ++k) {
      if ((w.tri_mask[t] & (1U << k)) != 0 || other_count[3 * t + k] != 1)
        continue;
      // Inactive edge k of t (corners k, k+1) shared with exactly one other triangle t2.
      const std::uint32_t o = w.edge_use[w.edge_use_begin[3 * t + k]];
      const std::size_t t2 = o / 3;
      for (const std::size_t kc : {k, (k + 1) % 3}) {
        const std::uint32_t v = w.tri_vertex[t][kc];
        for (std::size_t k2 = 0; k2 < 3; ++k2)
          if (w.tri_vertex[t2][k2] == v) {
            const std::uint32_t a = find(u32(3 * t + kc)), b = find(u32(3 * t2 + k2));
            if (a != b)
              parent[std::max(a, b)] = std::min(a, b); // the root is the lowest use
          }
      }
    }
  w.zone_owner.resize(3 * nt);
  for (std::size_t s = 0; s < 3 * nt; ++s)
    w.zone_owner[s] = find(u32(s)) / 3;
}

/// The plane walls, checked (finite point, finite non-zero normal) and with unit normals.
void add_planes(WallSet& w, const std::vector<PlaneWall>& planes) {
  for (std::size_t k = 0; k < planes.size(); ++k) {
    const PlaneWall& pl = planes[k];
    const std::string key = plane_key(pl, k);
    if (!finite(pl.point))
      throw InputError(key + ".point", "= " + text(pl.point) + " is not finite");
    const double l = norm(pl.normal);
    if (!finite(pl.normal) || !(l > 0.0))
      throw InputError(key + ".normal", "= " + text(pl.normal) +
                                            " is not a direction (expected a finite, "
                                            "non-zero vector)");
    w.plane_name.push_back(pl.name);
    w.plane_species.push_back(pl.species);
    w.plane_point.push_back(pl.point);
    w.plane_normal.push_back(pl.normal / l);
  }
}

} // namespace

std::vector<PlaneWall> box_planes(const Box& box, std::uint32_t species) {
  return {{"box_x_min", species, box.lo, {1.0, 0.0, 0.0}},
          {"box_x_max", species, box.hi, {-1.0, 0.0, 0.0}},
          {"box_y_min", species, box.lo, {0.0, 1.0, 0.0}},
          {"box_y_max", species, box.hi, {0.0, -1.0, 0.0}},
          {"box_z_min", species, box.lo, {0.0, 0.0, 1.0}},
          {"box_z_max", species, box.hi, {0.0, 0.0, -1.0}}};
}

WallSet WallSet::build(const std::vector<MeshWall>& meshes, const std::vector<PlaneWall>& planes,
                       const std::optional<Box>& region) {
  static std::atomic<std::uint64_t> builds{0};
  WallSet w;
  w.identity = ++builds;
  w.region = region;
  GivenFlags given{meshes, {}, {}};
  w.part_vertex_begin.push_back(0);
  w.part_triangle_begin.push_back(0);
  std::size_t source_triangles = 0;
  for (std::size_t p = 0; p < meshes.size(); ++p) {
    const geometry::TriMesh& m = meshes[p].mesh;
    const std::string name = part_label(m, p);
    check_part_mesh(m, name);
    // A part with a motion sweeps the domain: every set keeps it whole.
    const bool whole = !region || meshes[p].motion.has_value();
    const std::vector<std::uint8_t> keep =
        whole ? std::vector<std::uint8_t>(m.triangles.size(), 1) : triangles_near(m, *region);
    append_triangles(w, m, u32(p), keep, whole, source_triangles);
    given.part_source_begin.push_back(source_triangles);
    given.part_has.push_back(m.flags.size() == m.triangles.size() && !m.triangles.empty() ? 1 : 0);
    source_triangles += m.triangles.size();
    if (source_triangles > no_index / 4)
      throw geometry::InvalidMesh("walls", "size",
                                  "too many triangles: " + std::to_string(source_triangles));
    append_part(w, meshes[p], name);
  }
  w.global_triangle_count_ = source_triangles;
  if (!region)
    w.tri_global.clear(); // the whole mesh: local and global numbers agree
  init_triangle_arrays(w);

  // Normals first: the flag rule and the canonical side tests need them.
  for (std::size_t p = 0; p < w.part_count(); ++p)
    w.refresh_geometry(p);

  const std::vector<EdgeUse> uses = sorted_edge_uses(w);
  EdgeTopology edges = classify_edges(w, uses, given);
  link_edge_uses(w, uses, edges.other_count);
  link_vertex_uses(w);
  mark_active_corners(w, given, edges.vertex_active);
  build_flat_groups(w, edges.other_count);

  // Now that the topology exists, refresh_geometry also fills the vertex zones.
  w.zone_radius2.assign(w.vertex.size(), 0.0);
  w.tri_zone_normal.resize(w.tri_vertex.size());
  w.tri_zone_radius2.resize(w.tri_vertex.size());
  for (std::size_t p = 0; p < w.part_count(); ++p)
    w.refresh_geometry(p);

  add_planes(w, planes);
  return w;
}

void WallSet::refresh_geometry(std::size_t part) {
  const std::size_t t0 = part_triangle_begin[part], t1 = part_triangle_begin[part + 1];
  for (std::size_t t = t0; t < t1; ++t) {
    std::array<Vec3, 3>& P = tri_corner[t];
    for (std::size_t k = 0; k < 3; ++k)
      P[k] = vertex[tri_vertex[t][k]];
    for (std::size_t k = 0; k < 3; ++k) {
      tri_edge[t][k] = P[k == 2 ? 0 : k + 1] - P[k];
      tri_inv_length2[t][k] = 1.0 / norm2(tri_edge[t][k]);
    }
    const Vec3 c = cross(P[1] - P[0], P[2] - P[0]);
    tri_normal[t] = c / norm(c);
    for (std::size_t k = 0; k < 3; ++k) {
      const Vec3 m = cross(tri_edge[t][k], tri_normal[t]);
      tri_edge_normal[t][k] = m / norm(m);
    }
  }
  for (std::size_t t = t0; t < t1; ++t)
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t r = side_ref[3 * t + k];
      side_base[t][k] = tri_corner[r / 3][r % 3];
      side_normal[t][k] = tri_edge_normal[r / 3][r % 3];
    }
  if (vertex_use_begin.empty())
    return; // topology not built yet
  for (std::size_t v = part_vertex_begin[part]; v < part_vertex_begin[part + 1]; ++v) {
    // 1e-9 of the shortest edge at the vertex: far above rounding (~1e-16 of the coordinates),
    // far below any feature.
    double l2 = std::numeric_limits<double>::infinity();
    for (std::uint32_t u = vertex_use_begin[v]; u < vertex_use_begin[v + 1]; ++u) {
      const std::size_t t = vertex_use[u] / 3, k = vertex_use[u] % 3;
      l2 = std::min({l2, norm2(tri_edge[t][k]), norm2(tri_edge[t][k == 0 ? 2 : k - 1])});
    }
    zone_radius2[v] = std::isfinite(l2) ? 1e-18 * l2 : -1.0;
  }
  for (std::size_t t = t0; t < t1; ++t)
    for (std::size_t k = 0; k < 3; ++k) {
      tri_zone_normal[t][k] = tri_normal[zone_owner[3 * t + k]];
      tri_zone_radius2[t][k] = zone_radius2[tri_vertex[t][k]];
    }
}

void WallSet::take_motion_state(const WallSet& from) {
  CHUTE_REQUIRE(from.part_count() == part_count(), "motion state from another mesh");
  for (std::size_t p = 0; p < part_count(); ++p) {
    if (from.part_moving[p] == 0)
      continue;
    // A moving part is whole in every set, so its vertices line up one to one.
    const std::uint32_t v0 = part_vertex_begin[p], n = part_vertex_begin[p + 1] - v0;
    const std::uint32_t f0 = from.part_vertex_begin[p];
    CHUTE_REQUIRE(from.part_vertex_begin[p + 1] - f0 == n, "a moving part is not whole");
    std::copy_n(from.vertex.begin() + f0, n, vertex.begin() + v0);
    part_moving[p] = 1;
    part_motion[p] = from.part_motion[p];
    part_surface_axis[p] = from.part_surface_axis[p];
    part_surface_linear[p] = from.part_surface_linear[p];
    part_surface_angular[p] = from.part_surface_angular[p];
    refresh_geometry(p);
  }
  travel = from.travel;
  version = from.version + 1;
}

void WallSet::set_motion(std::size_t part, const RigidMotion& motion) {
  CHUTE_REQUIRE(part < part_count(), "no such mesh part");
  if (!finite(motion.velocity) || !finite(motion.angular_velocity) || !finite(motion.centre))
    throw InputError("dem.walls.meshes[" + part_name[part] + "].motion",
                     "has a non-finite velocity, angular velocity or centre");
  part_moving[part] = 1;
  part_motion[part] = motion;
}

void WallSet::move(double dt) {
  double step_travel = 0.0;
  bool moved = false;
  for (std::size_t p = 0; p < part_count(); ++p) {
    if (part_moving[p] == 0)
      continue;
    moved = true;
    RigidMotion& m = part_motion[p];
    const double w = norm(m.angular_velocity);
    const double phi = w * dt;
    const Vec3 axis = w > 0.0 ? m.angular_velocity / w : Vec3{0.0, 0.0, 1.0};
    const double c = std::cos(phi), s = std::sin(phi);
    const Vec3 shift = dt * m.velocity;
    double r_max = 0.0;
    for (std::size_t v = part_vertex_begin[p]; v < part_vertex_begin[p + 1]; ++v) {
      const Vec3 d = vertex[v] - m.centre;
      r_max = std::max(r_max, norm(d));
      vertex[v] = m.centre + rotate(d, axis, c, s) + shift;
    }
    if (part_surface_moving[p] != 0) {
      part_surface_axis[p] = m.centre + rotate(part_surface_axis[p] - m.centre, axis, c, s) + shift;
      part_surface_linear[p] = rotate(part_surface_linear[p], axis, c, s);
      part_surface_angular[p] = rotate(part_surface_angular[p], axis, c, s);
    }
    m.centre += shift;
    step_travel = std::max(step_travel, norm(shift) + std::abs(phi) * r_max);
    refresh_geometry(p);
  }
  if (moved) {
    travel += step_travel;
    ++version;
  }
}

} // namespace chute::dem
