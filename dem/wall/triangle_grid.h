#pragma once
// The triangles near a point, for the wall candidate search (docs/dem/mesh-walls.md §5).
//
// A uniform grid whose every cell lists each triangle that may lie within `reach` of some point of
// the cell. A query reads the one cell holding the point: no neighbouring cells, no duplicates to
// skip. The lists are a superset (the tests are necessary conditions for the triangle to come that
// close), so a caller still measures the exact distance.

#include "dem/setup.h"
#include "dem/vec3.h"
#include "dem/wall/wall_set.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace chute::dem {

/// The most (cell, triangle) entries one grid may bin (docs/dem/mesh-walls.md §5, cost limit):
/// 3·10⁷ entries are about 1.3 GB while binning (a 16 B pair and a 28 B entry each); a chute
/// verification's grid holds of order 10⁶ (about 50 per triangle).
inline constexpr double max_grid_entries = 3.0e7;

/// What binning a set of triangles would cost, estimated without binning them.
struct GridCost {
  double reach = 0.0;        ///< the query radius it was estimated for [m]
  std::size_t triangles = 0; ///< triangles binned
  double cell = 0.0;         ///< cell edge [m]
  double cells = 0.0;        ///< cells of the grid's box (most of them empty)
  double entries = 0.0;      ///< (cell, triangle) entries, an upper estimate
  double bytes = 0.0;        ///< memory while binning [B]
  double longest_edge = 0.0; ///< of the triangles binned [m]
};

/// Throws InputError("dem.walls") naming the entries, cells, memory and the limit when `cost`
/// exceeds max_grid_entries.
void refuse_costly_grid(const GridCost& cost);

class TriangleGrid {
public:
  /// Bins the triangles `ids` of `walls` for queries of radius up to `reach` (> 0, finite;
  /// chute::InternalError otherwise). Cells have the edge max(1.5 reach, half the
  /// median triangle extent). Throws InputError("dem.walls") with the estimate when the binning
  /// would exceed max_grid_entries, before it allocates.
  void build(const WallSet& walls, std::span<const std::uint32_t> ids, double reach);

  /// The cost build(walls, ids, reach) would have (docs/dem/mesh-walls.md, cost limit).
  static GridCost estimate_cost(const WallSet& walls, std::span<const std::uint32_t> ids,
                                double reach);
  /// The largest estimate over every reach in [reach_lo, reach_hi]: a run whose particles grow
  /// re-bins somewhere in that range.
  static GridCost worst_cost(const WallSet& walls, std::span<const std::uint32_t> ids,
                             double reach_lo, double reach_hi);

  /// A listed triangle with its bounding box, rounded outwards to float: the first rejection
  /// needs no access to the triangle's own data.
  struct Entry {
    std::array<float, 3> lo;
    std::array<float, 3> hi;
    std::uint32_t triangle;
    /// Whether the box comes within d of x (a lower bound on the triangle's distance).
    bool may_reach(const Vec3& x, double d) const {
      const auto f = [](float v) { return static_cast<double>(v); };
      return x.x + d >= f(lo[0]) && x.x - d <= f(hi[0]) && x.y + d >= f(lo[1]) &&
             x.y - d <= f(hi[1]) && x.z + d >= f(lo[2]) && x.z - d <= f(hi[2]);
    }
  };

  /// The triangles that may lie within reach() of x, ascending; empty far from every triangle.
  std::span<const Entry> near(const Vec3& x) const {
    if (entries_.empty())
      return {};
    const double sx = (x.x - lo_.x) / cell_, sy = (x.y - lo_.y) / cell_, sz = (x.z - lo_.z) / cell_;
    if (!(sx >= 0.0 && sx < static_cast<double>(dims_[0]) && sy >= 0.0 &&
          sy < static_cast<double>(dims_[1]) && sz >= 0.0 && sz < static_cast<double>(dims_[2])))
      return {};
    const auto ix = static_cast<std::uint64_t>(sx), iy = static_cast<std::uint64_t>(sy),
               iz = static_cast<std::uint64_t>(sz);
    const std::uint64_t key = (iz * dims_[1] + iy) * dims_[0] + ix;
    std::uint32_t b = 0, e = 0;
    if (!dense_start_.empty()) {
      b = dense_start_[key];
      e = dense_start_[key + 1];
    } else {
      const auto it = std::lower_bound(key_.begin(), key_.end(), key);
      if (it == key_.end() || *it != key)
        return {};
      const auto k = static_cast<std::size_t>(it - key_.begin());
      b = key_start_[k];
      e = key_start_[k + 1];
    }
    return {entries_.data() + b, entries_.data() + e};
  }

  /// The query radius the grid was built for [m] (0 before the first build).
  double reach() const { return reach_; }
  double cell_size() const { return cell_; }
  /// Triangles binned, and (cell, triangle) entries.
  std::size_t triangle_count() const { return triangles_; }
  std::size_t entry_count() const { return entries_.size(); }

private:
  /// The grid's box, cells and listing radius for a reach.
  struct Layout {
    Vec3 lo;
    std::array<std::uint64_t, 3> dims{0, 0, 0};
    double cell = 0.0;
    double listing_radius = 0.0;
    double typical_extent = 0.0; ///< the median triangle's largest box side [m]
  };
  static Layout layout(const WallSet& walls, std::span<const std::uint32_t> ids, double reach);

  double reach_ = 0.0;
  double cell_ = 0.0;
  Vec3 lo_;
  std::array<std::uint64_t, 3> dims_{0, 0, 0};
  std::size_t triangles_ = 0;
  std::vector<Entry> entries_; ///< triangles, grouped by cell
  /// Cell c's entries are [dense_start_[c], dense_start_[c+1]) where a table of every cell costs
  /// at most a few words per entry; otherwise the occupied cells' keys, ascending, and their
  /// starts.
  std::vector<std::uint32_t> dense_start_;
  std::vector<std::uint64_t> key_;
  std::vector<std::uint32_t> key_start_;
};

} // namespace chute::dem
