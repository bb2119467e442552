#include "dem/neighbour/linked_cells.h"

#include "core/errors.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <utility>

namespace chute::dem {

namespace {

/// Relative margin on the cell edge so that rounding in the cell index never puts two particles
/// closer than the cut-off two cells apart.
constexpr double edge_margin = 1.0e-6;

} // namespace

void LinkedCells::build(const ParticleStore& p, std::size_t count, double cell_size) {
  CHUTE_REQUIRE(count <= p.size(), "cannot bin more particles than the store holds");
  CHUTE_REQUIRE(count < std::numeric_limits<std::uint32_t>::max(),
                "the neighbour search indexes particles with 32 bits");
  CHUTE_REQUIRE(cell_size >= 0.0 && std::isfinite(cell_size), "cell size must be finite, >= 0");

  // Bounding box (and the one check that positions are finite: NaN would defeat the box).
  const Vec3* x = p.position.data();
  Vec3 lo{0.0, 0.0, 0.0};
  Vec3 hi{0.0, 0.0, 0.0};
  if (count > 0) {
    lo = hi = x[0];
  }
  for (std::size_t i = 0; i < count; ++i) {
    const Vec3& xi = x[i];
    if (!(std::isfinite(xi.x) && std::isfinite(xi.y) && std::isfinite(xi.z)))
      throw InternalError("neighbour search: particle id " + std::to_string(p.id[i]) +
                          " has a non-finite position");
    lo.x = std::min(lo.x, xi.x);
    lo.y = std::min(lo.y, xi.y);
    lo.z = std::min(lo.z, xi.z);
    hi.x = std::max(hi.x, xi.x);
    hi.y = std::max(hi.y, xi.y);
    hi.z = std::max(hi.z, xi.z);
  }
  origin_ = lo;

  // Cells per axis: as many as fit with edge >= cell size (times a tiny margin), at least one.
  const double h = cell_size * (1.0 + edge_margin);
  const auto axis = [&](double L, double& edge, double& inv) -> std::uint32_t {
    if (!(L > 0.0)) {
      edge = cell_size;
      inv = 0.0;
      return 1;
    }
    const double q = L / h; // +inf for h == 0
    const auto cap = static_cast<double>(max_cells_per_axis);
    const std::uint32_t n =
        q >= cap ? max_cells_per_axis : std::max<std::uint32_t>(1, static_cast<std::uint32_t>(q));
    edge = L / static_cast<double>(n);
    inv = static_cast<double>(n) / L;
    return n;
  };
  dims_[0] = axis(hi.x - lo.x, edge_.x, inv_edge_.x);
  dims_[1] = axis(hi.y - lo.y, edge_.y, inv_edge_.y);
  dims_[2] = axis(hi.z - lo.z, edge_.z, inv_edge_.z);

  key_.resize(count);
  key_tmp_.resize(count);
  order_.resize(count);
  order_tmp_.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    key_[i] = key_of(x[i]);
    order_[i] = static_cast<std::uint32_t>(i);
  }

  // Stable LSD radix sort of (key, index) by key: counting-sort passes of at most 16 bits.
  const std::uint64_t total = std::uint64_t{dims_[0]} * dims_[1] * dims_[2];
  const int bits = total > 1 ? static_cast<int>(std::bit_width(total - 1)) : 0;
  if (bits > 0 && count > 1) {
    const int passes = (bits + 15) / 16;
    const int digit = (bits + passes - 1) / passes;
    const std::size_t radix = std::size_t{1} << digit;
    const std::uint64_t mask = radix - 1;
    for (int pass = 0; pass < passes; ++pass) {
      const int shift = pass * digit;
      bucket_.assign(radix + 1, 0);
      for (std::size_t i = 0; i < count; ++i)
        ++bucket_[((key_[i] >> shift) & mask) + 1];
      if (std::find(bucket_.begin(), bucket_.end(), static_cast<std::uint32_t>(count)) !=
          bucket_.end())
        continue; // every key has the same digit: this pass would not move anything
      for (std::size_t d = 0; d < radix; ++d)
        bucket_[d + 1] += bucket_[d];
      for (std::size_t i = 0; i < count; ++i) {
        const std::uint32_t pos = bucket_[(key_[i] >> shift) & mask]++;
        key_tmp_[pos] = key_[i];
        order_tmp_[pos] = order_[i];
      }
      key_.swap(key_tmp_);
      order_.swap(order_tmp_);
    }
  }

  // Occupied cells: runs of equal keys.
  occupied_key_.clear();
  occupied_begin_.clear();
  for (std::size_t i = 0; i < count; ++i)
    if (i == 0 || key_[i] != key_[i - 1]) {
      occupied_key_.push_back(key_[i]);
      occupied_begin_.push_back(static_cast<std::uint32_t>(i));
    }
  occupied_begin_.push_back(static_cast<std::uint32_t>(count));
}

double largest_cutoff(const ParticleStore& p, double contact_distance_factor, double skin) {
  double r_max = 0.0;
  for (const double r : p.radius)
    r_max = std::max(r_max, r);
  return contact_distance_factor * 2.0 * r_max + skin;
}

std::vector<std::size_t> cell_order(const ParticleStore& p, double cell_size) {
  LinkedCells cells;
  cells.build(p, p.n_local, cell_size);
  const auto order = cells.order();
  return {order.begin(), order.end()};
}

} // namespace chute::dem
