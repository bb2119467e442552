#pragma once
// Linked cells for the DEM neighbour search (docs/dem/neighbour-search.md).
//
// The grid spans the bounding box of the binned particles; every cell edge is at least the cell
// size asked for (the largest pair cut-off), so all partners of a particle lie in its own cell or
// one of the 26 around it. Cells are numbered key = (iz * ny + iy) * nx + ix and only occupied
// cells are stored (sorted keys plus offsets), so memory is O(particles) however sparse the
// domain. Particles are sorted by key with a stable LSD radix sort (counting-sort passes of up to
// 16 bits); the buffers are kept, so a rebuild allocates nothing once they are warm.

#include "dem/particles.h"
#include "dem/vec3.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace chute::dem {

class LinkedCells {
public:
  /// Cells per axis are capped so that a key fits in 60 bits even when a particle strays far.
  static constexpr std::uint32_t max_cells_per_axis = 1U << 20;

  /// Bins the particles [0, count) of `p` into cells of edge >= cell_size (>= 0). Throws
  /// chute::InternalError naming the particle id if a position is not finite.
  void build(const ParticleStore& p, std::size_t count, double cell_size);

  std::size_t particle_count() const { return order_.size(); }
  std::size_t occupied_count() const { return occupied_key_.size(); }

  /// Particle indices grouped by cell, keys ascending; within a cell, ascending index (stable).
  std::span<const std::uint32_t> order() const { return order_; }
  /// Keys of the occupied cells, ascending.
  std::span<const std::uint64_t> occupied_keys() const { return occupied_key_; }
  /// Offsets into order(): occupied cell c holds order()[begin[c], begin[c + 1]).
  std::span<const std::uint32_t> occupied_begin() const { return occupied_begin_; }

  std::array<std::uint32_t, 3> dims() const { return dims_; }
  Vec3 origin() const { return origin_; }
  /// Edge per axis [m]: extent / cells (>= cell size) or the cell size on a flat axis.
  Vec3 edge() const { return edge_; }

  /// Cell coordinates of a position (clamped to the grid).
  std::array<std::uint32_t, 3> coords_of(const Vec3& x) const {
    return {axis_index(x.x - origin_.x, inv_edge_.x, dims_[0]),
            axis_index(x.y - origin_.y, inv_edge_.y, dims_[1]),
            axis_index(x.z - origin_.z, inv_edge_.z, dims_[2])};
  }
  std::uint64_t key_of(const Vec3& x) const { return key(coords_of(x)); }
  std::uint64_t key(const std::array<std::uint32_t, 3>& c) const {
    return (std::uint64_t{c[2]} * dims_[1] + c[1]) * dims_[0] + c[0];
  }
  std::array<std::uint32_t, 3> coords(std::uint64_t k) const {
    const std::uint64_t nx = dims_[0];
    const std::uint64_t ny = dims_[1];
    return {static_cast<std::uint32_t>(k % nx), static_cast<std::uint32_t>((k / nx) % ny),
            static_cast<std::uint32_t>(k / (nx * ny))};
  }

private:
  static std::uint32_t axis_index(double offset, double inv, std::uint32_t n) {
    const double s = offset * inv; // >= 0: offset is measured from the box minimum
    return s < static_cast<double>(n - 1) ? static_cast<std::uint32_t>(s) : n - 1;
  }

  std::array<std::uint32_t, 3> dims_{1, 1, 1};
  Vec3 origin_;
  Vec3 edge_;
  Vec3 inv_edge_;
  std::vector<std::uint64_t> key_;     // key per binned particle, then scratch
  std::vector<std::uint64_t> key_tmp_; // radix scratch
  std::vector<std::uint32_t> order_;
  std::vector<std::uint32_t> order_tmp_;
  std::vector<std::uint32_t> bucket_;
  std::vector<std::uint64_t> occupied_key_;
  std::vector<std::uint32_t> occupied_begin_;
};

/// The largest pair cut-off of the store, f_c · 2 R_max + skin: the cell size the pair list uses.
double largest_cutoff(const ParticleStore& p, double contact_distance_factor, double skin);

/// Permutation of the OWNED particles sorted by cell (cells of edge >= cell_size over the owned
/// particles' bounding box; stable within a cell), for ParticleStore::permute_local, so that
/// neighbours sit close in memory. Pass largest_cutoff(...) to match the pair list's cells.
std::vector<std::size_t> cell_order(const ParticleStore& p, double cell_size);

} // namespace chute::dem
