#pragma once
// Internal to dem/insertion: a throw-away cell grid for "does a sphere of radius R at x overlap
// any sphere placed so far?" during random sequential addition. The grid lives in an orthonormal
// frame (a world box for packs, the slab behind a stream's rectangle) but stores and compares
// world positions, so the overlap test has no transform round-off. Cells are at least
// 2 R_query_max wide, so a query looks at the 27 cells around it; points too large for that rule
// (an existing boulder next to fine spheres) go to a short list that every query scans.

#include "dem/vec3.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace chute::dem::insertion_detail {

struct Frame {
  Vec3 origin;                                                  ///< local (0, 0, 0)
  Vec3 e1{1.0, 0.0, 0.0}, e2{0.0, 1.0, 0.0}, e3{0.0, 0.0, 1.0}; ///< orthonormal
  Vec3 local(const Vec3& x) const {
    const Vec3 d = x - origin;
    return {dot(d, e1), dot(d, e2), dot(d, e3)};
  }
};

class PlacementGrid {
public:
  /// Covers the local box [0, extent] of `frame` (points outside are clamped to the border cells,
  /// which keeps every query correct). Queries will have radius <= query_radius_max. The cell
  /// count is held near 2 expected_points + 64 so sparse, wide regions stay cheap.
  void reset(const Frame& frame, const Vec3& extent, double query_radius_max,
             std::size_t expected_points) {
    frame_ = frame;
    const double volume =
        std::max(extent.x, 0.0) * std::max(extent.y, 0.0) * std::max(extent.z, 0.0);
    const double cap = 2.0 * static_cast<double>(expected_points) + 64.0;
    double h = std::max(2.0 * query_radius_max, std::cbrt(volume / cap));
    for (;;) {
      nx_ = cells_along(extent.x, h);
      ny_ = cells_along(extent.y, h);
      nz_ = cells_along(extent.z, h);
      if (static_cast<double>(nx_) * static_cast<double>(ny_) * static_cast<double>(nz_) <=
          4.0 * cap)
        break;
      h *= 1.25;
    }
    inverse_h_ = 1.0 / h;
    grid_radius_limit_ = h - query_radius_max;
    head_.assign(nx_ * ny_ * nz_, none);
    next_.clear();
    x_.clear();
    r_.clear();
    large_.clear();
    next_.reserve(expected_points);
    x_.reserve(expected_points);
    r_.reserve(expected_points);
  }

  void add(const Vec3& x, double R) {
    const std::size_t k = x_.size();
    x_.push_back(x);
    r_.push_back(R);
    if (R > grid_radius_limit_) {
      next_.push_back(none);
      large_.push_back(k);
      return;
    }
    const std::size_t c = cell_of(frame_.local(x));
    next_.push_back(head_[c]);
    head_[c] = k;
  }

  /// True if a sphere (x, R) overlaps none of the added spheres (touching is allowed).
  bool is_free(const Vec3& x, double R) const {
    const Vec3 q = frame_.local(x);
    const std::size_t i = index(q.x, nx_), j = index(q.y, ny_), k = index(q.z, nz_);
    const std::size_t i0 = i > 0 ? i - 1 : 0, i1 = std::min(i + 1, nx_ - 1);
    const std::size_t j0 = j > 0 ? j - 1 : 0, j1 = std::min(j + 1, ny_ - 1);
    const std::size_t k0 = k > 0 ? k - 1 : 0, k1 = std::min(k + 1, nz_ - 1);
    for (std::size_t c = k0; c <= k1; ++c)
      for (std::size_t b = j0; b <= j1; ++b)
        for (std::size_t a = i0; a <= i1; ++a)
          for (std::size_t p = head_[(c * ny_ + b) * nx_ + a]; p != none; p = next_[p])
            if (overlaps(p, x, R))
              return false;
    return std::ranges::none_of(large_, [&](std::size_t p) { return overlaps(p, x, R); });
  }

private:
  static constexpr std::size_t none = static_cast<std::size_t>(-1);

  static std::size_t cells_along(double length, double h) {
    const double n = std::ceil(std::max(length, 0.0) / h);
    return n < 1.0 ? 1 : static_cast<std::size_t>(n);
  }

  std::size_t index(double q, std::size_t n) const {
    const double f = std::floor(q * inverse_h_);
    if (!(f > 0.0)) // also NaN
      return 0;
    if (f >= static_cast<double>(n - 1))
      return n - 1;
    return static_cast<std::size_t>(f);
  }

  std::size_t cell_of(const Vec3& q) const {
    return (index(q.z, nz_) * ny_ + index(q.y, ny_)) * nx_ + index(q.x, nx_);
  }

  bool overlaps(std::size_t p, const Vec3& x, double R) const {
    const double reach = R + r_[p];
    return norm2(x - x_[p]) < reach * reach;
  }

  Frame frame_;
  double inverse_h_ = 1.0;
  double grid_radius_limit_ = 0.0;
  std::size_t nx_ = 1, ny_ = 1, nz_ = 1;
  std::vector<std::size_t> head_;
  std::vector<std::size_t> next_;
  std::vector<Vec3> x_;
  std::vector<double> r_;
  std::vector<std::size_t> large_;
};

} // namespace chute::dem::insertion_detail
