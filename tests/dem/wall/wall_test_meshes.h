#pragma once
// Hand-built triangle meshes for the wall tests, with active flags set by the rule of
// geometry::compute_flags (docs/geometry.md "Active edge and corner flags"): an edge is active when
// it is a border or non-manifold edge or its faces' normals differ by more than the flat angle,
// and then on BOTH triangles; a corner is active on every triangle when any edge at its vertex is.
// Written here so that the DEM tests do not link the CGAL geometry library.

#include "dem/contact/geometry.h"
#include "dem/particles.h"
#include "dem/wall/wall_contacts.h"
#include "dem/wall/wall_set.h"
#include "geometry/tri_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

namespace chute::dem::testing {

using GVec = geometry::Vec3;

inline GVec gsub(const GVec& a, const GVec& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline GVec gcross(const GVec& a, const GVec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double gdot(const GVec& a, const GVec& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline Vec3 dem_vec(const GVec& a) {
  return {a[0], a[1], a[2]};
}

/// Unit normals and the compute_flags rule.
inline void set_flags(geometry::TriMesh& m, double flat_angle = 1e-3) {
  m.normals.clear();
  for (const auto& t : m.triangles) {
    const GVec n =
        gcross(gsub(m.vertices[t[1]], m.vertices[t[0]]), gsub(m.vertices[t[2]], m.vertices[t[0]]));
    const double l = std::sqrt(gdot(n, n));
    m.normals.push_back({n[0] / l, n[1] / l, n[2] / l});
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>,
           std::vector<std::pair<std::size_t, std::size_t>>>
      edges;
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t a = m.triangles[t][k], b = m.triangles[t][(k + 1) % 3];
      edges[{std::min(a, b), std::max(a, b)}].emplace_back(t, k);
    }
  m.flags.assign(m.triangles.size(),
                 geometry::TriangleFlags{{false, false, false}, {false, false, false}});
  std::vector<bool> vertex_active(m.vertices.size(), false);
  for (const auto& [e, uses] : edges) {
    bool active = uses.size() != 2;
    if (!active) {
      const double c =
          std::clamp(gdot(m.normals[uses[0].first], m.normals[uses[1].first]), -1.0, 1.0);
      active = std::acos(c) > flat_angle;
    }
    for (const auto& [t, k] : uses)
      m.flags[t].edge[k] = active;
    if (active)
      vertex_active[e.first] = vertex_active[e.second] = true;
  }
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (std::size_t k = 0; k < 3; ++k)
      m.flags[t].corner[k] = vertex_active[m.triangles[t][k]];
}

/// A flat plate on the plane spanned by u and w through `origin`: nu x nw quads of size
/// (lu/nu, lw/nw), each split into two triangles along alternating diagonals, normal u x w.
/// `jitter` (a fraction of the cell) moves the inner vertices within the plane.
inline geometry::TriMesh plate(const GVec& origin, const GVec& u, const GVec& w, double lu,
                               double lw, std::size_t nu, std::size_t nw, double jitter = 0.0,
                               unsigned seed = 1) {
  geometry::TriMesh m;
  m.part = "plate";
  m.liner = "steel";
  std::uint64_t s = seed * 6364136223846793005ULL + 1442695040888963407ULL;
  const auto uniform = [&s] {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) / 9007199254740992.0 - 0.5;
  };
  for (std::size_t j = 0; j <= nw; ++j)
    for (std::size_t i = 0; i <= nu; ++i) {
      double a = lu * static_cast<double>(i) / static_cast<double>(nu);
      double b = lw * static_cast<double>(j) / static_cast<double>(nw);
      if (jitter > 0.0 && i > 0 && i < nu && j > 0 && j < nw) {
        a += jitter * lu / static_cast<double>(nu) * uniform();
        b += jitter * lw / static_cast<double>(nw) * uniform();
      }
      m.vertices.push_back({origin[0] + a * u[0] + b * w[0], origin[1] + a * u[1] + b * w[1],
                            origin[2] + a * u[2] + b * w[2]});
    }
  const auto id = [nu](std::size_t i, std::size_t j) {
    return static_cast<std::uint32_t>(j * (nu + 1) + i);
  };
  for (std::size_t j = 0; j < nw; ++j)
    for (std::size_t i = 0; i < nu; ++i) {
      const std::uint32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if ((i + j) % 2 == 0) {
        m.triangles.push_back({a, b, c});
        m.triangles.push_back({a, c, d});
      } else {
        m.triangles.push_back({a, b, d});
        m.triangles.push_back({b, c, d});
      }
    }
  set_flags(m);
  return m;
}

/// A closed box [lo, hi], two triangles per face, normals outward.
inline geometry::TriMesh closed_box(const GVec& lo, const GVec& hi) {
  geometry::TriMesh m;
  m.part = "box";
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(
        {(i & 1) ? hi[0] : lo[0], (i & 2) ? hi[1] : lo[1], (i & 4) ? hi[2] : lo[2]});
  using Quad = std::array<std::uint32_t, 4>;
  const std::array<Quad, 6> quads = {Quad{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                     {2, 6, 7, 3},     {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  m.closed = true;
  set_flags(m);
  return m;
}

/// A closed cylinder about the z axis through (0, 0): n segments, radius R, z in [0, L], with caps.
inline geometry::TriMesh cylinder(double R, double L, std::size_t n) {
  geometry::TriMesh m;
  m.part = "pulley";
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n);
    m.vertices.push_back({R * std::cos(a), R * std::sin(a), 0.0});
    m.vertices.push_back({R * std::cos(a), R * std::sin(a), L});
  }
  const auto c0 = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.push_back({0.0, 0.0, 0.0});
  m.vertices.push_back({0.0, 0.0, L});
  for (std::size_t i = 0; i < n; ++i) {
    const auto a = static_cast<std::uint32_t>(2 * i),
               b = static_cast<std::uint32_t>(2 * ((i + 1) % n));
    m.triangles.push_back({a, b, b + 1}); // outward: counter-clockwise round +z
    m.triangles.push_back({a, b + 1, a + 1});
    m.triangles.push_back({c0, b, a});
    m.triangles.push_back({c0 + 1, a + 1, b + 1});
  }
  m.closed = true;
  set_flags(m);
  return m;
}

/// One reported contact.
struct Seen {
  std::size_t particle = 0;
  ContactGeometry g;
  std::uint32_t species = 0;
  WallHit hit;
};

/// All contacts of one particle of radius R at x (mass 1, velocity v, spin w) with `walls`.
inline std::vector<Seen> contacts_of(const WallSet& walls, const Vec3& x, double R,
                                     const Vec3& v = {}, const Vec3& w = {}, double fc = 1.0) {
  ParticleStore p;
  p.add_local(7, 0, R, 1.0, x, v, w);
  WallContacts c(2);
  c.build(p, walls, fc, 0.1 * R);
  std::vector<Seen> seen;
  c.for_each_hit(
      p, walls, 1e-5, fc,
      [&](std::size_t i, const ContactGeometry& g, std::uint32_t s, double*, const WallHit& h) {
        seen.push_back({i, g, s, h});
        return true;
      });
  return seen;
}

inline MeshWall wall_of(geometry::TriMesh m, std::uint32_t species = 1) {
  return MeshWall{std::move(m), species};
}

/// A trough: a half cylinder of radius 0.4 about the z axis through (0.5, 0.4), y below the axis,
/// n_arc facets round and n_z along z in [0, 1]; the facets meet at active edges (about 6°), the
/// two triangles of a facet at an inactive one.
inline geometry::TriMesh trough(std::size_t n_arc, std::size_t n_z) {
  geometry::TriMesh m;
  m.part = "trough";
  for (std::size_t j = 0; j <= n_z; ++j)
    for (std::size_t i = 0; i <= n_arc; ++i) {
      const double a = std::numbers::pi * static_cast<double>(i) / static_cast<double>(n_arc);
      m.vertices.push_back({0.5 - 0.4 * std::cos(a), 0.4 - 0.4 * std::sin(a),
                            static_cast<double>(j) / static_cast<double>(n_z)});
    }
  const auto id = [n_arc](std::size_t i, std::size_t j) {
    return static_cast<std::uint32_t>(j * (n_arc + 1) + i);
  };
  for (std::size_t j = 0; j < n_z; ++j)
    for (std::size_t i = 0; i < n_arc; ++i) {
      m.triangles.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
    }
  set_flags(m);
  return m;
}

/// Three parts: an irregular tilted plate (many inactive edges and vertex zones), the faceted
/// trough, and a rotating pulley (a part with a motion) beside them.
inline std::vector<MeshWall> three_parts() {
  const double c = std::cos(0.35), s = std::sin(0.35);
  std::vector<MeshWall> m;
  m.push_back(wall_of(plate({1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, {c, s, 0.0}, 1.0, 0.8, 8, 7, 0.3)));
  m.push_back(wall_of(trough(30, 8)));
  geometry::TriMesh pulley = cylinder(0.1, 1.0, 24);
  for (auto& v : pulley.vertices)
    v[0] += 2.2;
  m.emplace_back(pulley, 1U, MeshMotion{{}, {0.0, 0.0, 3.0}, {2.2, 0.0, 0.0}});
  return m;
}

} // namespace chute::dem::testing
