#pragma once
// Liner assignment by region: one imported surface (often a whole chute from one CAD export) split
// into named parts, each with its own liner, by boxes and normal cones (docs/geometry.md, "Liner
// regions"; case-file keys mesh.import[i].regions). Plain C++, no CGAL.

#include "geometry/tri_mesh.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace chute::geometry {

/// Accepts a triangle whose centroid lies in [min, max] (bounds included) [m].
struct RegionBox {
  Vec3 min{0.0, 0.0, 0.0};
  Vec3 max{0.0, 0.0, 0.0};
};

/// Accepts a triangle whose unit normal is within `within` of `direction` (any length > 0).
struct RegionNormal {
  Vec3 direction{0.0, 0.0, 1.0};
  double within = 0.0; ///< [rad], in (0, pi]
};

/// One region: a triangle goes to the first region whose every given selector accepts it.
struct LinerRegion {
  std::string name;  ///< the resulting part's name: letters, digits, '_' and '-'
  std::string liner; ///< the liner its contacts use
  std::optional<RegionBox> box;
  std::optional<RegionNormal> normal;
};

/// Checks the regions of one import; `key` is their case-file path ("mesh.import[0].regions").
/// Throws chute::InputError naming the field (`<key>[j].box.min`, ...), the value and the allowed
/// range for: an empty or invalid name (not [A-Za-z0-9_-]+), a duplicate name, an empty liner, a
/// region without a selector, non-finite numbers, min not below max on an axis, a zero direction,
/// an angle outside (0, 180] deg.
void validate(const std::vector<LinerRegion>& regions, const std::string& key);

/// True when region `r` accepts the triangle with centroid `c` and unit normal `n`.
bool accepts(const LinerRegion& r, const Vec3& c, const Vec3& n);

struct RegionSplit {
  /// The regions that got triangles, in region order, then the triangles no region claimed (the
  /// mesh's own part and liner) if there are any. Vertices are re-indexed per part.
  std::vector<TriMesh> parts;
  std::vector<std::size_t> region_triangles; ///< per region, in the order given (0: none matched)
  std::vector<double> region_area;           ///< per region [m^2]
  std::size_t unclaimed_triangles = 0;       ///< left in the mesh's own part
};

/// Splits `mesh` by `regions` (checked with validate(regions, "regions")). Each part keeps the
/// normals and the active flags of the unsplit mesh (computed first if the mesh has none), so an
/// edge between two regions is active only where the surface folds: a sphere crossing from one
/// liner to the next on a flat liner feels no edge. A part is `closed` only if it is the whole
/// mesh (no region claimed a triangle).
RegionSplit split_by_regions(const TriMesh& mesh, const std::vector<LinerRegion>& regions,
                             double flat_angle = default_flat_angle);

} // namespace chute::geometry
