// Distance queries through a CGAL AABB tree over the triangles of an assembly. One of the two
// translation units that include CGAL (the other is cgal_mesh.cpp).

#include "geometry/internal/cgal_types.h"
#include "geometry/mesh.h"
#include "geometry/mesh_query.h"

#include <cmath>
#include <limits>

namespace chute::geometry {

using internal::Point3;
using internal::Triangle3;

struct MeshDistance::Impl {
  std::vector<Triangle3> triangles;
  std::vector<std::pair<std::size_t, std::size_t>> owner; ///< (part, triangle) per triangle
  std::vector<Vec3> normals;
  internal::AabbTree tree;

  explicit Impl(const MeshAssembly& a) {
    for (std::size_t p = 0; p < a.parts.size(); ++p) {
      const TriMesh& m = a.parts[p];
      for (std::size_t t = 0; t < m.triangles.size(); ++t) {
        const auto& tri = m.triangles[t];
        const auto point = [&](std::size_t k) {
          const Vec3& v = m.vertices[tri[k]];
          return Point3(v[0], v[1], v[2]);
        };
        const Triangle3 triangle(point(0), point(1), point(2));
        if (triangle.is_degenerate())
          continue; // no area, no contact; its neighbours cover its points
        triangles.push_back(triangle);
        owner.emplace_back(p, t);
        const auto n = CGAL::normal(point(0), point(1), point(2));
        const double l = std::sqrt(n.squared_length());
        normals.push_back({n.x() / l, n.y() / l, n.z() / l});
      }
    }
    if (triangles.empty())
      throw InvalidMesh("assembly", "empty", "no triangle of non-zero area to measure against");
    tree.insert(triangles.cbegin(), triangles.cend());
    tree.build();
    tree.accelerate_distance_queries();
  }
};

MeshDistance::MeshDistance(const MeshAssembly& assembly)
    : impl_(std::make_unique<Impl>(assembly)) {}
MeshDistance::MeshDistance(const TriMesh& mesh)
    : impl_(std::make_unique<Impl>(MeshAssembly{{mesh}})) {}
MeshDistance::~MeshDistance() = default;
MeshDistance::MeshDistance(MeshDistance&&) noexcept = default;
MeshDistance& MeshDistance::operator=(MeshDistance&&) noexcept = default;

ClosestPoint MeshDistance::closest(const Vec3& p) const {
  const Point3 q(p[0], p[1], p[2]);
  const auto [point, it] = impl_->tree.closest_point_and_primitive(q);
  const auto i = static_cast<std::size_t>(it - impl_->triangles.cbegin());
  ClosestPoint c;
  c.point = {point.x(), point.y(), point.z()};
  c.distance = std::sqrt(CGAL::squared_distance(q, point));
  c.part = impl_->owner[i].first;
  c.triangle = impl_->owner[i].second;
  return c;
}

std::optional<ClosestPoint> MeshDistance::closest_within(const Vec3& p, double r) const {
  // No triangle meets the cube of half-edge r about p: none lies within r.
  if (!impl_->tree.do_intersect(
          CGAL::Bbox_3(p[0] - r, p[1] - r, p[2] - r, p[0] + r, p[1] + r, p[2] + r)))
    return std::nullopt;
  const ClosestPoint c = closest(p);
  if (c.distance > r)
    return std::nullopt;
  return c;
}

double MeshDistance::signed_distance(const Vec3& p) const {
  const Point3 q(p[0], p[1], p[2]);
  const auto [point, it] = impl_->tree.closest_point_and_primitive(q);
  const Vec3& n = impl_->normals[static_cast<std::size_t>(it - impl_->triangles.cbegin())];
  const double d = std::sqrt(CGAL::squared_distance(q, point));
  const double side =
      (p[0] - point.x()) * n[0] + (p[1] - point.y()) * n[1] + (p[2] - point.z()) * n[2];
  return side < 0.0 ? -d : d;
}

Clearance MeshDistance::min_clearance(const std::vector<Vec3>& points) const {
  CHUTE_REQUIRE(!points.empty(), "min_clearance needs at least one point");
  Clearance best;
  best.distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const ClosestPoint c = closest(points[i]);
    if (c.distance < best.distance) {
      best.distance = c.distance;
      best.point_index = i;
      best.point = points[i];
      best.closest = c;
    }
  }
  return best;
}

} // namespace chute::geometry
