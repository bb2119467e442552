#include "dem/wall/wall_contacts.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

namespace chute::dem {
void WallContacts::refresh_grids(const WallSet& walls, double reach_max) {
  const std::size_t nt = walls.triangle_count();
  const bool same_set = grids_built_ && grid_identity_ == walls.identity && grid_triangles_ == nt;
  const bool fixed_stale = !same_set || fixed_grid_.reach() < reach_max;
  const bool moving_stale = fixed_stale || grid_version_ != walls.version;
  if (!fixed_stale && !moving_stale)
    return;
  const auto moving = [&](std::size_t t) { return walls.part_moving[walls.tri_part[t]] != 0; };
  const auto select = [&](bool want_moving) {
    grid_ids_.clear();
    for (std::size_t t = 0; t < nt; ++t) {
      if (moving(t) != want_moving)
        continue;
      const auto& P = walls.tri_corner[t];
      tri_box_[t] = bounding_box(P[0], P[1], P[2]);
      grid_ids_.push_back(static_cast<std::uint32_t>(t));
    }
  };
  tri_box_.resize(nt);
  // A larger reach re-grids with some margin, so a size distribution's growing largest particle
  // does not re-grid at every build.
  const double reach = fixed_grid_.reach() < reach_max && same_set
                           ? std::max(reach_max, 1.1 * fixed_grid_.reach())
                           : reach_max;
  if (fixed_stale) {
    select(false);
    fixed_grid_.build(walls, grid_ids_, reach);
  }
  select(true);
  moving_grid_.build(walls, grid_ids_, fixed_grid_.reach());
  grids_built_ = true;
  grid_identity_ = walls.identity;
  grid_version_ = walls.version;
  grid_triangles_ = nt;
}

void WallContacts::check_grid_cost(const WallSet& walls, double reach_lo, double reach_hi) {
  std::vector<std::uint32_t> fixed, moving;
  for (std::size_t t = 0; t < walls.triangle_count(); ++t)
    (walls.part_moving[walls.tri_part[t]] != 0 ? moving : fixed)
        .push_back(static_cast<std::uint32_t>(t));
  GridCost both = TriangleGrid::worst_cost(walls, fixed, reach_lo, reach_hi);
  if (!moving.empty()) {
    const GridCost m = TriangleGrid::worst_cost(walls, moving, reach_lo, reach_hi);
    if (fixed.empty()) {
      both = m;
    } else {
      // One message for the pair: the totals, the finer grid's cell.
      both.entries += m.entries;
      both.bytes += m.bytes;
      both.cells += m.cells;
      both.triangles += m.triangles;
      both.cell = std::min(both.cell, m.cell);
      both.reach = std::max(both.reach, m.reach);
      both.longest_edge = std::max(both.longest_edge, m.longest_edge);
    }
  }
  refuse_costly_grid(both);
}

namespace {

/// The largest float <= v (v >= 0 finite): a float lower bound on a distance.
float rounded_down(double v) {
  const auto f = static_cast<float>(v);
  return static_cast<double>(f) > v ? std::nextafter(f, 0.0F) : f;
}

} // namespace

void WallContacts::add_near(std::span<const TriangleGrid::Entry> near, const WallSet& walls,
                            const Vec3& x, double reach) {
  for (const TriangleGrid::Entry& entry : near) {
    // Cheap rejections first, each a lower bound on the distance: the bounding box (stored with
    // the entry), then the plane.
    if (!entry.may_reach(x, reach))
      continue;
    const std::uint32_t t = entry.triangle;
    const auto& P = walls.tri_corner[t];
    const double s = dot(x - P[0], walls.tri_normal[t]);
    if (s > reach || s < -reach)
      continue;
    const double d2 = norm2(x - closest_point_on_triangle(x, P[0], P[1], P[2]).point);
    if (d2 <= reach * reach) {
      feature_.push_back(t);
      clearance_.push_back(rounded_down(std::sqrt(d2)));
    }
  }
}

void WallContacts::build(const ParticleStore& p, const WallSet& walls,
                         double contact_distance_factor, double skin,
                         std::optional<double> horizon) {
  CHUTE_REQUIRE(contact_distance_factor >= 1.0 && std::isfinite(contact_distance_factor),
                "wall contacts need a contact distance factor >= 1");
  CHUTE_REQUIRE(skin >= 0.0 && std::isfinite(skin), "wall contacts need a finite skin >= 0");
  const double cover = horizon.value_or(skin);
  CHUTE_REQUIRE(cover >= 0.0 && cover <= skin, "wall contacts need 0 <= horizon <= skin");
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
  // Imported records (migration) act as further active candidates of the old lists; their
  // particles are searched.
  imported_ids_.assign(import_id_.begin(), import_id_.end());
  std::sort(imported_ids_.begin(), imported_ids_.end());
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
  if (nt > 0 && reach_max > 0.0)
    refresh_grids(walls, reach_max);
  const bool search = nt > 0 && reach_max > 0.0;

  // A particle keeps its list when it was built on these walls with the same reach and the
  // relative motion since its search plus the horizon stays within the skin: the list then holds
  // every feature within f_c R + horizon of where it is now (docs/dem/mesh-walls.md §5).
  const bool may_keep = built_ && !search_all_ && lists_identity_ == walls.identity &&
                        lists_triangles_ == nt && lists_planes_ == walls.plane_count() &&
                        skin == skin_ && contact_distance_factor == factor_;
  const double allowance = skin - cover;
  old_begin_.swap(begin_);
  old_feature_.swap(feature_);
  old_global_.swap(global_);
  old_clearance_.swap(clearance_);
  old_active_.swap(active_);
  old_x_searched_.swap(x_searched_);
  old_travel_searched_.swap(travel_searched_);
  old_by_id_.clear();
  const auto old_slot = [&](std::size_t i) -> std::optional<std::size_t> {
    if (i < n_built_ && id_built_[i] == p.id[i]) // the usual case: the particle has not moved
      return i;
    if (old_by_id_.empty()) {
      old_by_id_.reserve(n_built_);
      for (std::size_t k = 0; k < n_built_; ++k)
        old_by_id_.emplace_back(id_built_[k], static_cast<std::uint32_t>(k));
      std::sort(old_by_id_.begin(), old_by_id_.end());
    }
    const auto it = std::lower_bound(old_by_id_.begin(), old_by_id_.end(),
                                     std::pair<ParticleId, std::uint32_t>{p.id[i], 0});
    if (it == old_by_id_.end() || it->first != p.id[i])
      return std::nullopt;
    return it->second;
  };

  begin_.assign(1, 0);
  feature_.clear();
  global_.clear();
  clearance_.clear();
  history_.clear();
  active_.clear();
  x_searched_.resize(n);
  travel_searched_.resize(n);
  searched_.assign(n, 1);
  kept_ = 0;
  // Kept lists are appended in runs: consecutive particles that keep theirs usually sit
  // consecutively in the old lists too (the store's order changes only at sorts and migrations).
  std::uint32_t run_b = 0, run_e = 0; // old candidates [run_b, run_e) still to append
  const auto flush = [&] {
    if (run_e == run_b)
      return;
    feature_.insert(feature_.end(), old_feature_.begin() + run_b, old_feature_.begin() + run_e);
    global_.insert(global_.end(), old_global_.begin() + run_b, old_global_.begin() + run_e);
    clearance_.insert(clearance_.end(), old_clearance_.begin() + run_b,
                      old_clearance_.begin() + run_e);
    active_.insert(active_.end(), old_active_.begin() + run_b, old_active_.begin() + run_e);
    history_.insert(history_.end(),
                    old_history_.begin() + static_cast<std::ptrdiff_t>(std::size_t{run_b} * hs),
                    old_history_.begin() + static_cast<std::ptrdiff_t>(std::size_t{run_e} * hs));
    run_b = run_e;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 x = p.position[i];
    if (may_keep && !std::binary_search(imported_ids_.begin(), imported_ids_.end(), p.id[i])) {
      if (const auto k = old_slot(i);
          k &&
          norm(x - old_x_searched_[*k]) + (walls.travel - old_travel_searched_[*k]) <= allowance) {
        const std::uint32_t b = old_begin_[*k], e = old_begin_[*k + 1];
        if (b != run_e) {
          flush();
          run_b = b;
        }
        run_e = e;
        x_searched_[i] = old_x_searched_[*k];
        travel_searched_[i] = old_travel_searched_[*k];
        searched_[i] = 0;
        ++kept_;
        begin_.push_back(static_cast<std::uint32_t>(feature_.size() + (run_e - run_b)));
        continue;
      }
    }
    flush();
    const std::size_t first = feature_.size();
    const double reach = contact_distance_factor * p.radius[i] + skin;
    if (search) {
      add_near(fixed_grid_.near(x), walls, x, reach);
      const std::size_t mid = feature_.size();
      if (moving_grid_.triangle_count() > 0)
        add_near(moving_grid_.near(x), walls, x, reach);
      if (mid != first && feature_.size() != mid) { // both grids listed some: ascending again
        by_feature_.clear();
        for (std::size_t c = first; c < feature_.size(); ++c)
          by_feature_.emplace_back(feature_[c], clearance_[c]);
        std::sort(by_feature_.begin(), by_feature_.end());
        for (std::size_t c = first; c < feature_.size(); ++c)
          std::tie(feature_[c], clearance_[c]) = by_feature_[c - first];
      }
    }
    for (std::size_t k = 0; k < walls.plane_count(); ++k)
      if (dot(x - walls.plane_point[k], walls.plane_normal[k]) <= reach) {
        feature_.push_back(static_cast<std::uint32_t>(nt + k));
        clearance_.push_back(0.0F);
      }
    for (std::size_t c = first; c < feature_.size(); ++c)
      global_.push_back(walls.global_feature(feature_[c]));
    active_.resize(feature_.size(), 0);
    history_.resize(feature_.size() * hs, 0.0);
    x_searched_[i] = x;
    travel_searched_[i] = walls.travel;
    begin_.push_back(static_cast<std::uint32_t>(feature_.size()));
  }
  flush();

  // The searched particles take the history of their contacts that were active.
  if (!carried_.empty())
    for (std::size_t i = 0; i < n; ++i) {
      if (searched_[i] == 0 || begin_[i] == begin_[i + 1])
        continue;
      // This particle's carried records (a few at most), then each candidate among them.
      const auto first =
          std::lower_bound(carried_.begin(), carried_.end(), p.id[i],
                           [](const Carried& a, ParticleId id) { return a.id < id; });
      auto last = first;
      while (last != carried_.end() && last->id == p.id[i])
        ++last;
      if (first == last)
        continue;
      for (std::uint32_t c = begin_[i]; c < begin_[i + 1]; ++c) {
        const auto it =
            std::find_if(first, last, [&](const Carried& r) { return r.feature == global_[c]; });
        if (it == last)
          continue;
        std::copy_n(old_history_.begin() + static_cast<std::ptrdiff_t>(it->slot * hs), hs,
                    history_.begin() + static_cast<std::ptrdiff_t>(c * hs));
        active_[c] = 1;
      }
    }
  const std::size_t nc = feature_.size();
  active_count_ = static_cast<std::size_t>(std::count(active_.begin(), active_.end(), 1));
  hit_.assign(nc, 0);
  point_.resize(nc);
  distance_.resize(nc);

  x_built_.assign(p.position.begin(), p.position.begin() + static_cast<std::ptrdiff_t>(n));
  id_built_.assign(p.id.begin(), p.id.begin() + static_cast<std::ptrdiff_t>(n));
  n_built_ = n;
  triangles_built_ = nt;
  skin_ = skin;
  horizon_ = cover;
  factor_ = contact_distance_factor;
  travel_built_ = walls.travel;
  lists_identity_ = walls.identity;
  lists_triangles_ = nt;
  lists_planes_ = walls.plane_count();
  search_all_ = false;
  built_ = true;
  ++builds_;
}

bool WallContacts::needs_rebuild(const ParticleStore& p, const WallSet& walls) const {
  if (!built_ || p.n_local != n_built_)
    return true;
  double d2 = 0.0;
  for (std::size_t i = 0; i < n_built_; ++i)
    d2 = std::max(d2, norm2(p.position[i] - x_built_[i]));
  return std::sqrt(d2) + (walls.travel - travel_built_) > horizon_;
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
