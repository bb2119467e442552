#pragma once
// The closest point of a triangle to a point, by Voronoi region (face, edge k, corner k), after
// Ericson, Real-Time Collision Detection (2005) §5.1.5: barycentric tests on dot products of the
// edge vectors. Pure geometry; every feature counts (no active flags). Used for the candidate
// search and as the reference the flag-aware wall test (WallSet::classify) is checked against
// (docs/dem/mesh-walls.md §1).

#include "dem/vec3.h"

#include <cstdint>

namespace chute::dem {

/// Where on triangle (P0, P1, P2) the closest point lies. Edge k joins corners k and k+1 (mod 3),
/// as in geometry::TriangleFlags.
enum class TriangleRegion : std::uint8_t { face, edge0, edge1, edge2, corner0, corner1, corner2 };

struct ClosestPoint {
  Vec3 point;
  TriangleRegion region = TriangleRegion::face;
};

/// The point of triangle (a, b, c) nearest to p, and the region it lies in. A point exactly on a
/// region boundary goes to the corner first, then the edge (the closed region of the lower
/// dimension). Degenerate triangles are not handled (WallSet rejects them).
inline ClosestPoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                              const Vec3& c) {
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  const Vec3 ap = p - a;
  const double d1 = dot(ab, ap);
  const double d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0)
    return {a, TriangleRegion::corner0};
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp);
  const double d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3)
    return {b, TriangleRegion::corner1};
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp);
  const double d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6)
    return {c, TriangleRegion::corner2};
  // Signed areas (times 2 |n|²) of the sub-triangles opposite each corner.
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
    return {a + (d1 / (d1 - d3)) * ab, TriangleRegion::edge0};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
    return {a + (d2 / (d2 - d6)) * ac, TriangleRegion::edge2};
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
    return {b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b), TriangleRegion::edge1};
  const double inv = 1.0 / (va + vb + vc);
  return {a + (vb * inv) * ab + (vc * inv) * ac, TriangleRegion::face};
}

} // namespace chute::dem
