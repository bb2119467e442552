#pragma once
// Distance queries against meshes through a CGAL AABB tree, built once (docs/geometry.md).

#include "geometry/tri_mesh.h"

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

namespace chute::geometry {

/// The nearest point of the meshes to a query point.
struct ClosestPoint {
  double distance = 0.0;    ///< unsigned [m]
  Vec3 point{};             ///< on the surface [m]
  std::size_t part = 0;     ///< index in the assembly
  std::size_t triangle = 0; ///< index in the part
};

/// The smallest distance from a set of points to the meshes.
struct Clearance {
  double distance = 0.0;       ///< [m]
  std::size_t point_index = 0; ///< which query point
  Vec3 point{};                ///< that query point [m]
  ClosestPoint closest;        ///< where on the meshes
};

/// An AABB tree over the triangles of an assembly (or one mesh). Move-only.
class MeshDistance {
public:
  /// Throws InvalidMesh("assembly", "empty", ...) when there are no triangles.
  explicit MeshDistance(const MeshAssembly& assembly);
  explicit MeshDistance(const TriMesh& mesh);
  ~MeshDistance();
  MeshDistance(MeshDistance&&) noexcept;
  MeshDistance& operator=(MeshDistance&&) noexcept;
  MeshDistance(const MeshDistance&) = delete;
  MeshDistance& operator=(const MeshDistance&) = delete;

  ClosestPoint closest(const Vec3& p) const;
  /// The nearest point if it lies within r of p, else nothing: a box query first, so a point
  /// far from every surface costs a fraction of closest().
  std::optional<ClosestPoint> closest_within(const Vec3& p, double r) const;
  double unsigned_distance(const Vec3& p) const { return closest(p).distance; }
  /// Positive on the normal (stream) side of the nearest triangle, negative behind it; e.g. the
  /// build-up thickness at a point of a build-up surface. Near an edge between faces meeting at
  /// an angle the sign follows the one face the tree returns.
  double signed_distance(const Vec3& p) const;
  /// The minimum over `points`; throws chute::InternalError when `points` is empty.
  Clearance min_clearance(const std::vector<Vec3>& points) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace chute::geometry
