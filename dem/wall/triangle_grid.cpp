#include "dem/wall/triangle_grid.h"

#include "core/errors.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

namespace chute::dem {
namespace {

/// Cells per axis are capped so that keys stay far from overflow.
constexpr double max_cells_per_axis = 1 << 20;

std::uint64_t axis_cell(double x, double lo, double cell, std::uint64_t n) {
  const double s = std::floor((x - lo) / cell);
  if (!(s > 0.0))
    return 0;
  return s < static_cast<double>(n - 1) ? static_cast<std::uint64_t>(s) : n - 1;
}

/// The largest float not above x, and the smallest not below it.
float float_below(double x) {
  const auto f = static_cast<float>(x);
  return static_cast<double>(f) <= x ? f
                                     : std::nextafter(f, -std::numeric_limits<float>::infinity());
}
float float_above(double x) {
  const auto f = static_cast<float>(x);
  return static_cast<double>(f) >= x ? f
                                     : std::nextafter(f, std::numeric_limits<float>::infinity());
}

} // namespace

TriangleGrid::Layout TriangleGrid::layout(const WallSet& walls, std::span<const std::uint32_t> ids,
                                          double reach) {
  Layout l;
  // No point outside the triangles' box grown by the reach comes within reach of one.
  Box all = bounding_box(walls.tri_corner[ids[0]][0], walls.tri_corner[ids[0]][1],
                         walls.tri_corner[ids[0]][2]);
  std::vector<double> extent;
  extent.reserve(ids.size());
  for (const std::uint32_t t : ids) {
    const auto& P = walls.tri_corner[t];
    const Box b = bounding_box(P[0], P[1], P[2]);
    all.lo = {std::min(all.lo.x, b.lo.x), std::min(all.lo.y, b.lo.y), std::min(all.lo.z, b.lo.z)};
    all.hi = {std::max(all.hi.x, b.hi.x), std::max(all.hi.y, b.hi.y), std::max(all.hi.z, b.hi.z)};
    extent.push_back(std::max({b.hi.x - b.lo.x, b.hi.y - b.lo.y, b.hi.z - b.lo.z}));
  }
  const auto mid = extent.begin() + static_cast<std::ptrdiff_t>(extent.size() / 2);
  std::nth_element(extent.begin(), mid, extent.end());
  l.typical_extent = *mid;
  all = grown(all, reach);
  const Vec3 span = all.hi - all.lo;
  const double widest = std::max({span.x, span.y, span.z});
  // Cells of edge 1.5 reach: a cell's list covers a (3.5 reach)-wide neighbourhood of the query.
  // Edge reach listed 45 % fewer triangles per query on the chute verification of example 05 but
  // binned 2.5 times as many entries (about 50 per 150 mm triangle), and a rank re-bins at every
  // change of its wall subset; 2 reach listed 40 % more again for little further saving. Cells
  // of at least half the median triangle: triangles much larger than the reach (small ore on a
  // coarse mesh) would otherwise be binned in (L / 1.5 reach)² cells each.
  l.cell = std::max({1.5 * reach, 0.5 * l.typical_extent, widest / max_cells_per_axis});
  l.lo = all.lo;
  l.dims = {static_cast<std::uint64_t>(span.x / l.cell) + 1,
            static_cast<std::uint64_t>(span.y / l.cell) + 1,
            static_cast<std::uint64_t>(span.z / l.cell) + 1};
  // Listing radius: the reach, padded for the rounding of a query's cell index.
  l.listing_radius = reach + 1e-9 * (widest + reach);
  return l;
}

GridCost TriangleGrid::estimate_cost(const WallSet& walls, std::span<const std::uint32_t> ids,
                                     double reach) {
  CHUTE_REQUIRE(reach > 0.0 && std::isfinite(reach), "a triangle grid needs a finite reach > 0");
  GridCost cost;
  cost.reach = reach;
  cost.triangles = ids.size();
  if (ids.empty())
    return cost;
  const Layout l = layout(walls, ids, reach);
  cost.cell = l.cell;
  cost.cells = static_cast<double>(l.dims[0]) * static_cast<double>(l.dims[1]) *
               static_cast<double>(l.dims[2]);
  // A triangle is listed in the cells of its area grown by g = r + cell (A + P g + π g²) over
  // the 2 g / cell + 1 layers of its slab. One 2 km triangle among 0.1 m ones (cells of a few
  // cm) would be ~10¹⁰ entries.
  const double c = l.cell;
  const double g = l.listing_radius + c;
  for (const std::uint32_t t : ids) {
    const auto& P = walls.tri_corner[t];
    const double area = 0.5 * norm(cross(P[1] - P[0], P[2] - P[0]));
    const double perimeter = norm(P[1] - P[0]) + norm(P[2] - P[1]) + norm(P[0] - P[2]);
    cost.entries +=
        (area + perimeter * g + std::numbers::pi * g * g) / (c * c) * (2.0 * g / c + 1.0);
    cost.longest_edge =
        std::max({cost.longest_edge, norm(P[1] - P[0]), norm(P[2] - P[1]), norm(P[0] - P[2])});
  }
  // While binning: a (cell key, triangle) pair and an entry for each, a box for every triangle
  // of the set, and the table of cells (with its fill cursors) where it is dense.
  cost.bytes =
      static_cast<double>(sizeof(std::pair<std::uint64_t, std::uint32_t>) + sizeof(Entry)) *
          cost.entries +
      static_cast<double>(sizeof(Entry)) * static_cast<double>(walls.triangle_count()) +
      2.0 * sizeof(std::uint32_t) * std::min(cost.cells, 4.0 * cost.entries + 4096.0);
  return cost;
}

GridCost TriangleGrid::worst_cost(const WallSet& walls, std::span<const std::uint32_t> ids,
                                  double reach_lo, double reach_hi) {
  CHUTE_REQUIRE(reach_lo > 0.0 && reach_hi >= reach_lo && std::isfinite(reach_hi),
                "a triangle grid's reach range must be finite, > 0 and ordered");
  if (ids.empty())
    return estimate_cost(walls, ids, reach_lo);
  // While the cell is half the median triangle (reach below a third of it) the estimate grows
  // with the reach; once the cell is 1.5 reach it falls (about A / reach² per triangle). Its
  // largest value over the range is at the turn, clamped to the range; both ends are checked
  // too, since the cell-per-axis cap and the rounding shift the turn a little.
  const double turn =
      std::clamp(layout(walls, ids, reach_lo).typical_extent / 3.0, reach_lo, reach_hi);
  GridCost worst = estimate_cost(walls, ids, reach_lo);
  for (const double r : {turn, reach_hi}) {
    const GridCost c = estimate_cost(walls, ids, r);
    if (c.entries > worst.entries)
      worst = c;
  }
  return worst;
}

void refuse_costly_grid(const GridCost& cost) {
  if (cost.entries <= max_grid_entries)
    return;
  throw InputError(
      "dem.walls",
      fmt::format("the wall search grid would bin about {:.3g} (cell, triangle) entries in {:.3g} "
                  "cells of {:.4g} m, about {:.3g} GB (the longest triangle edge is {:.4g} m "
                  "among {} triangles, searched {:.4g} m around each particle); allowed: at most "
                  "{:.0e} entries, about {:.2g} GB (docs/dem/mesh-walls.md, cost limit): split "
                  "large triangles to the size of the others or use a plane wall",
                  cost.entries, cost.cells, cost.cell, cost.bytes / 1e9, cost.longest_edge,
                  cost.triangles, cost.reach, max_grid_entries,
                  max_grid_entries *
                      static_cast<double>(sizeof(std::pair<std::uint64_t, std::uint32_t>) +
                                          sizeof(TriangleGrid::Entry)) /
                      1e9));
}

void TriangleGrid::build(const WallSet& walls, std::span<const std::uint32_t> ids, double reach) {
  CHUTE_REQUIRE(reach > 0.0 && std::isfinite(reach), "a triangle grid needs a finite reach > 0");
  CHUTE_REQUIRE(std::is_sorted(ids.begin(), ids.end()), "triangle grid ids must be ascending");
  reach_ = reach;
  triangles_ = ids.size();
  entries_.clear();
  dense_start_.clear();
  key_.clear();
  key_start_.clear();
  dims_ = {0, 0, 0};
  if (ids.empty())
    return;
  // The cost, estimated and refused before anything is binned (Simulation checks it before the
  // run for the reaches its particles can have; this is the same check for any other caller).
  refuse_costly_grid(estimate_cost(walls, ids, reach));
  const Layout l = layout(walls, ids, reach);
  cell_ = l.cell;
  lo_ = l.lo;
  dims_ = l.dims;
  const double r = l.listing_radius;
  const double h = 0.5 * cell_;
  const auto support = [h](const Vec3& m) {
    return h * (std::abs(m.x) + std::abs(m.y) + std::abs(m.z));
  };

  // (cell, triangle) for every cell the triangle may come within r of: the cell meets the
  // triangle's box grown by r (the loop range), the triangle's plane passes within r of the cell,
  // and so does each of the three planes through an edge perpendicular to the triangle (the
  // triangle lies behind them). For a cell of centre c and a unit normal m, the cell reaches
  // m·(c − P) + h |m|_1 at most (the cube's support).
  std::vector<std::pair<std::uint64_t, std::uint32_t>> pairs;
  std::vector<Entry> entry_of(walls.triangle_count());
  pairs.reserve(16 * ids.size());
  for (const std::uint32_t t : ids) {
    const auto& P = walls.tri_corner[t];
    const Vec3& n = walls.tri_normal[t];
    const double slab = r + support(n);
    std::array<Vec3, 3> side;     // outward in-plane normals of the edges
    std::array<double, 3> beyond; // how far past an edge's plane a listed cell's centre may lie
    for (std::size_t k = 0; k < 3; ++k) {
      const Vec3& a = P[k];
      const Vec3& b = P[k == 2 ? 0 : k + 1];
      const Vec3& opposite = P[k == 0 ? 2 : k - 1];
      Vec3 m = cross(b - a, n);
      m = m / norm(m);
      side[k] = dot(opposite - a, m) > 0.0 ? -m : m;
      beyond[k] = r + support(side[k]);
    }
    const Box tight = bounding_box(P[0], P[1], P[2]);
    entry_of[t] = {{float_below(tight.lo.x), float_below(tight.lo.y), float_below(tight.lo.z)},
                   {float_above(tight.hi.x), float_above(tight.hi.y), float_above(tight.hi.z)},
                   t};
    const Box b = grown(tight, r);
    const std::uint64_t x0 = axis_cell(b.lo.x, lo_.x, cell_, dims_[0]);
    const std::uint64_t x1 = axis_cell(b.hi.x, lo_.x, cell_, dims_[0]);
    const std::uint64_t y0 = axis_cell(b.lo.y, lo_.y, cell_, dims_[1]);
    const std::uint64_t y1 = axis_cell(b.hi.y, lo_.y, cell_, dims_[1]);
    const std::uint64_t z0 = axis_cell(b.lo.z, lo_.z, cell_, dims_[2]);
    const std::uint64_t z1 = axis_cell(b.hi.z, lo_.z, cell_, dims_[2]);
    for (std::uint64_t iz = z0; iz <= z1; ++iz)
      for (std::uint64_t iy = y0; iy <= y1; ++iy)
        for (std::uint64_t ix = x0; ix <= x1; ++ix) {
          const Vec3 centre = lo_ + Vec3{(static_cast<double>(ix) + 0.5) * cell_,
                                         (static_cast<double>(iy) + 0.5) * cell_,
                                         (static_cast<double>(iz) + 0.5) * cell_};
          if (std::abs(dot(centre - P[0], n)) > slab)
            continue;
          if (dot(centre - P[0], side[0]) > beyond[0] || dot(centre - P[1], side[1]) > beyond[1] ||
              dot(centre - P[2], side[2]) > beyond[2])
            continue;
          pairs.emplace_back((iz * dims_[1] + iy) * dims_[0] + ix, t);
        }
  }

  const std::uint64_t cells = dims_[0] * dims_[1] * dims_[2];
  entries_.resize(pairs.size());
  if (cells <= 4 * pairs.size() + 4096) {
    // A table of every cell, filled by a counting sort (stable: each cell's triangles ascend).
    dense_start_.assign(cells + 1, 0);
    for (const auto& [key, t] : pairs)
      ++dense_start_[key + 1];
    for (std::uint64_t c = 0; c < cells; ++c)
      dense_start_[c + 1] += dense_start_[c];
    std::vector<std::uint32_t> fill(dense_start_.begin(), dense_start_.end() - 1);
    for (const auto& [key, t] : pairs)
      entries_[fill[key]++] = entry_of[t];
    return;
  }
  std::sort(pairs.begin(), pairs.end());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (k == 0 || pairs[k].first != pairs[k - 1].first) {
      key_.push_back(pairs[k].first);
      key_start_.push_back(static_cast<std::uint32_t>(k));
    }
    entries_[k] = entry_of[pairs[k].second];
  }
  key_start_.push_back(static_cast<std::uint32_t>(pairs.size()));
}

} // namespace chute::dem
