#include "dem/wall/wall_contacts.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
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

} // namespace

void WallContacts::set_region(const std::optional<Box>& region) {
  if (region == region_)
    return;
  region_ = region;
  grid_built_ = false; // rebuilt with the new region at the next build
}

void WallContacts::build_grid(const WallSet& walls, double reach) {
  const std::size_t nt = walls.triangle_count();
  grid_built_ = true;
  grid_version_ = walls.version;
  grid_triangles_ = nt;
  cell_key_.clear();
  cell_tri_.clear();
  cell_start_.clear();
  tri_box_.resize(nt);
  stamp_.assign(nt, 0);
  stamp_now_ = 0;
  if (nt == 0)
    return;
  constexpr double inf = std::numeric_limits<double>::infinity();
  grid_lo_ = {inf, inf, inf};
  grid_hi_ = {-inf, -inf, -inf};
  // The triangles to search: all, or those whose bounding box meets the region.
  std::vector<std::uint32_t> kept;
  kept.reserve(nt);
  std::vector<double> extent;
  extent.reserve(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& P = walls.tri_corner[t];
    tri_box_[t] = bounding_box(P[0], P[1], P[2]);
    const auto& [lo, hi] = tri_box_[t];
    if (region_ && !overlaps(tri_box_[t], *region_))
      continue;
    kept.push_back(static_cast<std::uint32_t>(t));
    extent.push_back(std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}));
    grid_lo_ = {std::min(grid_lo_.x, lo.x), std::min(grid_lo_.y, lo.y), std::min(grid_lo_.z, lo.z)};
    grid_hi_ = {std::max(grid_hi_.x, hi.x), std::max(grid_hi_.y, hi.y), std::max(grid_hi_.z, hi.z)};
  }
  grid_kept_ = kept.size();
  if (kept.empty()) { // no triangle near this region: an empty grid of one cell
    grid_lo_ = grid_hi_ = {};
    dims_ = {1, 1, 1};
    cell_ = std::max(2.0 * reach, 1e-9);
    return;
  }
  // Cells about the size of a typical triangle, and no smaller than a search sphere, so a query
  // touches at most 2 x 2 x 2 cells and a triangle a few.
  const std::size_t mid = kept.size() / 2;
  std::nth_element(extent.begin(), extent.begin() + static_cast<std::ptrdiff_t>(mid), extent.end());
  const Vec3 span = grid_hi_ - grid_lo_;
  const double widest = std::max({span.x, span.y, span.z});
  cell_ = std::max({2.0 * reach, extent[mid], widest / max_cells_per_axis, 1e-9});
  dims_ = {static_cast<std::uint64_t>(span.x / cell_) + 1,
           static_cast<std::uint64_t>(span.y / cell_) + 1,
           static_cast<std::uint64_t>(span.z / cell_) + 1};
  const double half_diagonal = 0.5 * std::sqrt(3.0) * cell_;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> entries;
  entries.reserve(8 * kept.size());
  for (const std::uint32_t t : kept) {
    const auto& P = walls.tri_corner[t];
    const auto& [lo, hi] = tri_box_[t];
    const std::uint64_t x0 = axis_cell(lo.x, grid_lo_.x, cell_, dims_[0]);
    const std::uint64_t x1 = axis_cell(hi.x, grid_lo_.x, cell_, dims_[0]);
    const std::uint64_t y0 = axis_cell(lo.y, grid_lo_.y, cell_, dims_[1]);
    const std::uint64_t y1 = axis_cell(hi.y, grid_lo_.y, cell_, dims_[1]);
    const std::uint64_t z0 = axis_cell(lo.z, grid_lo_.z, cell_, dims_[2]);
    const std::uint64_t z1 = axis_cell(hi.z, grid_lo_.z, cell_, dims_[2]);
    const bool small = x1 - x0 + y1 - y0 + z1 - z0 <= 3;
    for (std::uint64_t iz = z0; iz <= z1; ++iz)
      for (std::uint64_t iy = y0; iy <= y1; ++iy)
        for (std::uint64_t ix = x0; ix <= x1; ++ix) {
          if (!small) { // a large triangle: skip the cells its plane does not cross
            const Vec3 centre = grid_lo_ + Vec3{(static_cast<double>(ix) + 0.5) * cell_,
                                                (static_cast<double>(iy) + 0.5) * cell_,
                                                (static_cast<double>(iz) + 0.5) * cell_};
            if (std::abs(dot(centre - P[0], walls.tri_normal[t])) > half_diagonal)
              continue;
          }
          entries.emplace_back((iz * dims_[1] + iy) * dims_[0] + ix, static_cast<std::uint32_t>(t));
        }
  }
  std::sort(entries.begin(), entries.end());
  cell_key_.resize(entries.size());
  cell_tri_.resize(entries.size());
  for (std::size_t k = 0; k < entries.size(); ++k) {
    cell_key_[k] = entries[k].first;
    cell_tri_[k] = entries[k].second;
  }
  // A dense start table replaces the binary search per queried cell where it costs at most a few
  // words per entry (a surface mesh in a coarse grid); a fine mesh in a large domain keeps the
  // search.
  const std::uint64_t cells = dims_[0] * dims_[1] * dims_[2];
  if (cells <= 4 * entries.size() + 4096) {
    cell_start_.assign(cells + 1, 0);
    for (const std::uint64_t key : cell_key_)
      ++cell_start_[key + 1];
    for (std::uint64_t c = 0; c < cells; ++c)
      cell_start_[c + 1] += cell_start_[c];
  }
}

void WallContacts::build(const ParticleStore& p, const WallSet& walls,
                         double contact_distance_factor, double skin) {
  CHUTE_REQUIRE(contact_distance_factor >= 1.0 && std::isfinite(contact_distance_factor),
                "wall contacts need a contact distance factor >= 1");
  CHUTE_REQUIRE(skin >= 0.0 && std::isfinite(skin), "wall contacts need a finite skin >= 0");
  const std::size_t n = p.n_local;
  const std::size_t nt = walls.triangle_count();
  const std::size_t hs = history_size_;

  // Active contacts of the old lists, keyed by (particle id, feature).
  carried_.clear();
  if (built_)
    for (std::size_t i = 0; i < n_built_; ++i)
      for (std::uint32_t c = begin_[i]; c < begin_[i + 1]; ++c)
        if (active_[c] != 0)
          carried_.push_back({id_built_[i], global_[c], c});
  old_history_.swap(history_);
  // Imported records (migration) act as further active candidates of the old lists.
  if (!import_id_.empty()) {
    const std::size_t old = built_ ? feature_.size() : 0;
    old_history_.resize(old * hs);
    old_history_.insert(old_history_.end(), import_history_.begin(), import_history_.end());
    for (std::size_t q = 0; q < import_id_.size(); ++q)
      carried_.push_back({import_id_[q], import_feature_[q], static_cast<std::uint32_t>(old + q)});
    import_id_.clear();
    import_feature_.clear();
    import_history_.clear();
  }
  std::sort(carried_.begin(), carried_.end(), [](const Carried& a, const Carried& b) {
    return std::tie(a.id, a.feature) < std::tie(b.id, b.feature);
  });

  double reach_max = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    reach_max = std::max(reach_max, contact_distance_factor * p.radius[i] + skin);
  if (!grid_built_ || grid_version_ != walls.version || grid_triangles_ != nt ||
      (nt > 0 && cell_ < reach_max))
    build_grid(walls, reach_max);

  begin_.assign(1, 0);
  feature_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 x = p.position[i];
    const double reach = contact_distance_factor * p.radius[i] + skin;
    const double reach2 = reach * reach;
    const Box query = grown(Box{x, x}, reach);
    const std::size_t first = feature_.size();
    if (nt > 0 && overlaps(query, Box{grid_lo_, grid_hi_})) {
      ++stamp_now_;
      const std::uint64_t x0 = axis_cell(x.x - reach, grid_lo_.x, cell_, dims_[0]);
      const std::uint64_t x1 = axis_cell(x.x + reach, grid_lo_.x, cell_, dims_[0]);
      const std::uint64_t y0 = axis_cell(x.y - reach, grid_lo_.y, cell_, dims_[1]);
      const std::uint64_t y1 = axis_cell(x.y + reach, grid_lo_.y, cell_, dims_[1]);
      const std::uint64_t z0 = axis_cell(x.z - reach, grid_lo_.z, cell_, dims_[2]);
      const std::uint64_t z1 = axis_cell(x.z + reach, grid_lo_.z, cell_, dims_[2]);
      for (std::uint64_t iz = z0; iz <= z1; ++iz)
        for (std::uint64_t iy = y0; iy <= y1; ++iy)
          for (std::uint64_t ix = x0; ix <= x1; ++ix) {
            const std::uint64_t key = (iz * dims_[1] + iy) * dims_[0] + ix;
            std::size_t k = 0, end = 0;
            if (!cell_start_.empty()) {
              k = cell_start_[key];
              end = cell_start_[key + 1];
            } else {
              k = static_cast<std::size_t>(
                  std::lower_bound(cell_key_.begin(), cell_key_.end(), key) - cell_key_.begin());
              end = k;
              while (end < cell_key_.size() && cell_key_[end] == key)
                ++end;
            }
            for (; k < end; ++k) {
              const std::uint32_t t = cell_tri_[k];
              if (stamp_[t] == stamp_now_)
                continue;
              stamp_[t] = stamp_now_;
              // Cheap rejections first, each a lower bound on the distance: the bounding box,
              // then the plane.
              if (!overlaps(tri_box_[t], query))
                continue;
              const auto& P = walls.tri_corner[t];
              const double s = dot(x - P[0], walls.tri_normal[t]);
              if (s > reach || s < -reach)
                continue;
              if (norm2(x - closest_point_on_triangle(x, P[0], P[1], P[2]).point) <= reach2)
                feature_.push_back(t);
            }
          }
      std::sort(feature_.begin() + static_cast<std::ptrdiff_t>(first), feature_.end());
    }
    for (std::size_t k = 0; k < walls.plane_count(); ++k)
      if (dot(x - walls.plane_point[k], walls.plane_normal[k]) <= reach)
        feature_.push_back(static_cast<std::uint32_t>(nt + k));
    begin_.push_back(static_cast<std::uint32_t>(feature_.size()));
  }

  const std::size_t nc = feature_.size();
  global_.resize(nc);
  for (std::size_t c = 0; c < nc; ++c)
    global_[c] = walls.global_feature(feature_[c]);
  history_.assign(nc * hs, 0.0);
  active_.assign(nc, 0);
  hit_.assign(nc, 0);
  point_.resize(nc);
  distance_.resize(nc);
  active_count_ = 0;
  if (!carried_.empty())
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t c = begin_[i]; c < begin_[i + 1]; ++c) {
        const Carried key{p.id[i], global_[c], 0};
        const auto it = std::lower_bound(
            carried_.begin(), carried_.end(), key, [](const Carried& a, const Carried& b) {
              return std::tie(a.id, a.feature) < std::tie(b.id, b.feature);
            });
        if (it == carried_.end() || it->id != key.id || it->feature != key.feature)
          continue;
        std::copy_n(old_history_.begin() + static_cast<std::ptrdiff_t>(it->slot * hs), hs,
                    history_.begin() + static_cast<std::ptrdiff_t>(c * hs));
        active_[c] = 1;
        ++active_count_;
      }

  x_built_.assign(p.position.begin(), p.position.begin() + static_cast<std::ptrdiff_t>(n));
  id_built_.assign(p.id.begin(), p.id.begin() + static_cast<std::ptrdiff_t>(n));
  n_built_ = n;
  skin_ = skin;
  travel_built_ = walls.travel;
  built_ = true;
  ++builds_;
}

bool WallContacts::needs_rebuild(const ParticleStore& p, const WallSet& walls) const {
  if (!built_ || p.n_local != n_built_)
    return true;
  double d2 = 0.0;
  for (std::size_t i = 0; i < n_built_; ++i)
    d2 = std::max(d2, norm2(p.position[i] - x_built_[i]));
  return std::sqrt(d2) + (walls.travel - travel_built_) > skin_;
}

void WallContacts::import_history(ParticleId id, std::uint32_t feature,
                                  std::span<const double> history) {
  CHUTE_REQUIRE(history.size() == history_size_, "imported wall history of the wrong length");
  import_id_.push_back(id);
  import_feature_.push_back(feature);
  import_history_.insert(import_history_.end(), history.begin(), history.end());
}

void WallContacts::hand_over(const WallSet& walls, std::uint32_t b, std::uint32_t e) {
  const std::size_t n_tri = walls.triangle_count();
  for (std::uint32_t c = b; c < e; ++c) {
    if (hit_[c] == 0 || active_[c] != 0 || feature_[c] >= n_tri)
      continue;
    for (std::uint32_t d = b; d < e; ++d) {
      if (hit_[d] != 0 || active_[d] == 0 || feature_[d] >= n_tri ||
          !walls.may_hand_over(feature_[d], feature_[c]))
        continue;
      std::copy_n(history_.begin() + static_cast<std::ptrdiff_t>(d * history_size_), history_size_,
                  history_.begin() + static_cast<std::ptrdiff_t>(c * history_size_));
      clear(d);
      active_[d] = 0;
      active_[c] = 1; // the count is unchanged: one contact moved
      break;
    }
  }
}

void WallContacts::merge_shallow_creases(const WallSet& walls, std::uint32_t b, std::uint32_t e,
                                         const Vec3& x) {
  // Two face contacts of one part whose normals differ by less than the crease angle lie on a
  // discretised smooth concave surface: keep the deeper (the smaller distance; the first on a tie).
  const auto normal = [&](std::uint32_t c) {
    const Vec3 d = x - point_[c];
    const double l = norm(d);
    const Vec3& nt = walls.tri_normal[feature_[c]];
    return l > 0.0 ? d / l : (dot(d, nt) < 0.0 ? -nt : nt);
  };
  const auto face = [&](std::uint32_t c) {
    return hit_[c] == static_cast<std::uint8_t>(WallFeature::face);
  };
  for (std::uint32_t c = b; c < e; ++c) {
    if (!face(c))
      continue;
    for (std::uint32_t d = c + 1; d < e && face(c); ++d) {
      if (!face(d) || walls.tri_part[feature_[c]] != walls.tri_part[feature_[d]] ||
          dot(normal(c), normal(d)) <= walls.crease_merge_cos)
        continue;
      hit_[distance_[d] < distance_[c] ? c : d] = static_cast<std::uint8_t>(WallFeature::none);
    }
  }
}

} // namespace chute::dem
