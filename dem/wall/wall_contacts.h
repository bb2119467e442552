#pragma once
// Particle-wall candidate lists and contact history (docs/dem/mesh-walls.md).
//
// build() lists, per owned particle, every triangle within f_c R_i + skin (found through a
// TriangleGrid) and every plane wall within that distance of where the particle was searched; a
// particle whose relative motion since its search leaves room for the next horizon keeps its list
// without a new search, so between rebuilds no contact is missed. Each candidate (particle,
// triangle or plane) holds history_size doubles of contact history and an active flag; at a
// rebuild the history of active contacts is carried by (particle global id, whole-mesh feature
// number), so it survives a change of the WallSet's subset (docs/dem/parallel.md §5).
// for_each_contact() resolves, per step and without allocating, which candidates touch: one
// contact per geometric face, edge or corner (WallSet::classify / accepts), one per plane, and one
// where two faces of a part meet in a shallow concave crease (WallSet::crease_merge_cos). When a
// particle slides from one triangle to an adjacent, nearly coplanar one of the same part, its
// history moves along.

#include "core/errors.h"
#include "dem/contact/geometry.h"
#include "dem/particles.h"
#include "dem/vec3.h"
#include "dem/wall/triangle_grid.h"
#include "dem/wall/wall_set.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace chute::dem {

/// Where a reported wall contact lies (diagnostics, per-part loads, tests).
struct WallHit {
  WallFeature feature = WallFeature::none; ///< face, edge, corner (mesh) or plane
  std::uint32_t index = 0;                 ///< triangle index, or plane index
  std::uint32_t part = 0;                  ///< mesh part of the triangle, or the plane index
  Vec3 point;                              ///< contact point on the wall [m]
};

class WallContacts {
public:
  /// `history_size` doubles of contact history per contact (may be 0).
  explicit WallContacts(std::size_t history_size) : history_size_(history_size) {}

  /// Rebuilds the candidate lists for the owned particles [0, n_local): triangles at distance
  /// <= f_c R_i + skin, planes at signed distance <= f_c R_i + skin, from where the particle was
  /// last searched. The caller rebuilds before any particle moves, relative to the walls, more
  /// than `horizon` (default: the skin; needs_rebuild tells) from where it is now, so a particle
  /// whose last search lies within skin - horizon (its own displacement plus the walls' travel)
  /// keeps its list without a new search. Requires f_c >= 1, a finite skin >= 0 and 0 <= horizon
  /// <= skin (chute::InternalError otherwise). History of contacts that were active is carried by
  /// (particle id, whole-mesh number of the triangle or plane), also onto another subset of the
  /// same mesh.
  void build(const ParticleStore& p, const WallSet& walls, double contact_distance_factor,
             double skin, std::optional<double> horizon = std::nullopt);

  /// Refuses, before a run, the triangle search grids that would exceed max_grid_entries for
  /// any particle reach f_c R + skin in [reach_lo, reach_hi] (InputError("dem.walls") with the
  /// estimate; docs/dem/mesh-walls.md, cost limit). The still and the moving parts are binned
  /// apart and held together, so their estimates add.
  static void check_grid_cost(const WallSet& walls, double reach_lo, double reach_hi);

  /// True before the first build, when the owned count changed, or when the largest particle
  /// displacement since the build plus the walls' travel since then exceeds the horizon (the
  /// relative motion the lists cover). The pair list's skin/2 trigger covers a horizon of skin/2
  /// for particles, so a caller that rebuilds both together only needs this for moving walls.
  bool needs_rebuild(const ParticleStore& p, const WallSet& walls) const;

  /// The next build searches every particle (no list kept): a checkpoint calls it, so that the
  /// run that wrote it and the run restarted from it hold the same lists from there on.
  void search_all_next_build() { search_all_ = true; }
  /// Particles of the last build that kept their list, and those searched.
  std::size_t kept_count() const { return kept_; }
  std::size_t searched_count() const { return n_built_ - kept_; }

  /// For every owned particle and every wall contact within d <= f_c R_i (after de-duplication)
  /// fills a ContactGeometry and calls `bool f(particle, geometry, wall_species, history)`, which
  /// returns whether the contact holds state. Contacts no longer reported lose their history.
  template <class F>
  void for_each_contact(const ParticleStore& p, const WallSet& walls, double dt,
                        double contact_distance_factor, F&& f) {
    for_each_hit(p, walls, dt, contact_distance_factor,
                 [&f](std::size_t i, const ContactGeometry& g, std::uint32_t species,
                      double* history, const WallHit&) { return f(i, g, species, history); });
  }

  /// As for_each_contact, and tells f where the contact is:
  /// `bool f(particle, geometry, wall_species, history, const WallHit&)`.
  template <class F>
  void for_each_hit(const ParticleStore& p, const WallSet& walls, double dt,
                    double contact_distance_factor, F&& f);

  /// Calls f(ParticleId id, std::uint32_t feature, std::span<const double> history) for every
  /// active candidate of the last build, the feature by its whole-mesh number
  /// (WallSet::global_feature; docs/dem/parallel.md §4.3: history export for migration).
  template <class F> void for_each_active_history(F&& f) const {
    for (std::size_t i = 0; i < n_built_; ++i)
      for (std::uint32_t c = begin_[i]; c < begin_[i + 1]; ++c)
        if (active_[c] != 0)
          f(id_built_[i], global_[c],
            std::span<const double>(history_.data() + std::size_t{c} * history_size_,
                                    history_size_));
  }
  /// Calls f(ParticleId id, std::size_t triangle_candidates, std::size_t touching_triangles,
  /// std::size_t touching_planes) for every particle of the last build that has a candidate: the
  /// work it brings to the wall pass and search (the load-balancing weights, parallel.md §6).
  template <class F> void for_each_particle_load(F&& f) const {
    for (std::size_t i = 0; i < n_built_; ++i) {
      std::size_t candidates = 0, triangles = 0, planes = 0;
      for (std::uint32_t c = begin_[i]; c < begin_[i + 1]; ++c) {
        const bool triangle = feature_[c] < triangles_built_;
        candidates += triangle ? 1U : 0U;
        if (active_[c] != 0)
          (triangle ? triangles : planes) += 1;
      }
      if (begin_[i] != begin_[i + 1])
        f(id_built_[i], candidates, triangles, planes);
    }
  }
  /// Queues a history record for the next build(): the candidate (id, feature) of the new lists,
  /// the feature by its whole-mesh number, takes these values and starts active, if it exists.
  /// build() empties the queue.
  void import_history(ParticleId id, std::uint32_t feature, std::span<const double> history);
  /// Calls f(ParticleId id, std::uint32_t feature, std::span<const double> history) for every
  /// record queued since the last build, in queue order (a checkpoint written before the next
  /// build keeps them, docs/dem/checkpoint.md).
  template <class F> void for_each_imported_history(F&& f) const {
    for (std::size_t k = 0; k < import_id_.size(); ++k)
      f(import_id_[k], import_feature_[k],
        std::span<const double>(import_history_.data() + k * history_size_, history_size_));
  }

  /// Contacts that held state after the last pass.
  std::size_t active_count() const { return active_count_; }
  /// Candidates in the lists (all particles).
  std::size_t candidate_count() const { return feature_.size(); }
  /// Candidates of owned particle i.
  std::size_t candidate_count(std::size_t i) const { return begin_[i + 1] - begin_[i]; }
  std::size_t history_size() const { return history_size_; }
  /// Builds so far, and the cell edge of the triangle search grid [m].
  std::size_t build_count() const { return builds_; }
  double cell_size() const { return fixed_grid_.cell_size(); }
  /// The candidates of owned particle i: triangle t, or triangle_count() + plane index; ascending.
  std::span<const std::uint32_t> candidates(std::size_t i) const {
    return {feature_.data() + begin_[i], feature_.data() + begin_[i + 1]};
  }

  /// Triangles in the search grids of the last build (all of the set's).
  std::size_t grid_triangle_count() const {
    return fixed_grid_.triangle_count() + moving_grid_.triangle_count();
  }
  /// (cell, triangle) entries of the search grids.
  std::size_t grid_entry_count() const {
    return fixed_grid_.entry_count() + moving_grid_.entry_count();
  }

private:
  struct Carried {
    ParticleId id;
    std::uint32_t feature;
    std::uint32_t slot;
  };

  void refresh_grids(const WallSet& walls, double reach_max);
  void add_near(std::span<const TriangleGrid::Entry> near, const WallSet& walls, const Vec3& x,
                double reach);
  void hand_over(const WallSet& walls, std::uint32_t b, std::uint32_t e);
  void merge_shallow_creases(const WallSet& walls, std::uint32_t b, std::uint32_t e, const Vec3& x);
  double* history(std::size_t c) { return history_.data() + c * history_size_; }
  void clear(std::size_t c) {
    double* h = history(c);
    for (std::size_t k = 0; k < history_size_; ++k)
      h[k] = 0.0;
  }

  std::size_t history_size_;
  bool built_ = false;
  std::size_t builds_ = 0;
  std::size_t n_built_ = 0;
  std::size_t triangles_built_ = 0; ///< the wall set's triangle count at the last build
  double skin_ = 0.0;
  double horizon_ = 0.0;
  double factor_ = 0.0; ///< f_c of the last build
  double travel_built_ = 0.0;
  std::vector<Vec3> x_built_;
  std::vector<ParticleId> id_built_;
  // Where each particle of the last build was searched, and the walls' travel then.
  std::vector<Vec3> x_searched_;
  std::vector<double> travel_searched_;
  std::uint64_t lists_identity_ = 0; ///< walls.identity of the last build
  std::size_t lists_triangles_ = 0;
  std::size_t lists_planes_ = 0;
  bool search_all_ = false;
  std::size_t kept_ = 0;

  // Candidates, grouped by particle: particle i owns [begin_[i], begin_[i+1]).
  std::vector<std::uint32_t> begin_{0};
  std::vector<std::uint32_t> feature_; ///< triangle t, or triangle_count + plane index
  std::vector<std::uint32_t> global_;  ///< the same feature's whole-mesh number
  /// A lower bound on the triangle's distance from where the particle was searched (0 for a
  /// plane): the pass skips a triangle still farther than the particle's reach plus its motion
  /// since, reading this array in order instead of the triangle's data.
  std::vector<float> clearance_;
  std::vector<double> history_;
  std::vector<std::uint8_t> active_;
  std::size_t active_count_ = 0;
  // Per-step scratch, one entry per candidate (sized at build, so the pass does not allocate).
  std::vector<std::uint8_t> hit_; ///< WallFeature of this step's contact, none = no contact
  std::vector<Vec3> point_;
  std::vector<double> distance_;

  // Triangle search: the parts without a motion in one grid, rebuilt only for another set or a
  // larger reach; the moving parts in another, rebuilt whenever they have moved. A query reads
  // only the cell it falls in, so triangles far from this rank's particles cost memory, not time.
  TriangleGrid fixed_grid_;
  TriangleGrid moving_grid_;
  bool grids_built_ = false;
  std::uint64_t grid_identity_ = 0;
  std::uint64_t grid_version_ = 0;
  std::size_t grid_triangles_ = 0;
  std::vector<Box> tri_box_; ///< bounding box of each triangle at the last build [m]
  std::vector<std::uint32_t> grid_ids_;

  // Rebuild scratch: the old lists while the new ones are built, the old particles by id, which
  // new particles were searched, the imported particles' ids.
  std::vector<Carried> carried_;
  std::vector<double> old_history_;
  std::vector<std::uint32_t> old_begin_;
  std::vector<std::uint32_t> old_feature_;
  std::vector<std::uint32_t> old_global_;
  std::vector<float> old_clearance_;
  std::vector<std::pair<std::uint32_t, float>> by_feature_; ///< sorting both grids' candidates
  std::vector<std::uint8_t> old_active_;
  std::vector<Vec3> old_x_searched_;
  std::vector<double> old_travel_searched_;
  std::vector<std::pair<ParticleId, std::uint32_t>> old_by_id_;
  std::vector<std::uint8_t> searched_;
  std::vector<ParticleId> imported_ids_;
  // Records queued by import_history() for the next build.
  std::vector<ParticleId> import_id_;
  std::vector<std::uint32_t> import_feature_;
  std::vector<double> import_history_;
};

template <class F>
void WallContacts::for_each_hit(const ParticleStore& p, const WallSet& walls, double dt,
                                double contact_distance_factor, F&& f) {
  CHUTE_REQUIRE(built_ && p.n_local == n_built_,
                "wall contacts used before build() or after the owned particles changed");
  const std::size_t n_tri = walls.triangle_count();
  // The triangles' boxes of the last build, grown by the walls' travel since, still hold them.
  const bool boxes_current = grids_built_ && grid_identity_ == walls.identity;
  const double travel = walls.travel - travel_built_;
  for (std::size_t i = 0; i < n_built_; ++i) {
    const std::uint32_t b = begin_[i], e = begin_[i + 1];
    if (b == e)
      continue;
    const Vec3 x = p.position[i];
    const double R = p.radius[i];
    const double range = contact_distance_factor * R;
    const double range2 = range * range;
    // A triangle whose distance at the search exceeds this by a margin for round-off is out of
    // reach now: the particle and the walls moved at most this much since.
    const double out_of_reach =
        (range + norm(x - x_searched_[i]) + (walls.travel - travel_searched_[i])) * (1.0 + 1e-6);
    std::uint32_t faces = 0;
    for (std::uint32_t c = b; c < e; ++c) {
      const std::uint32_t feature = feature_[c];
      WallFeature kind = WallFeature::none;
      if (feature < n_tri) {
        if (static_cast<double>(clearance_[c]) > out_of_reach) {
          hit_[c] = 0;
          continue;
        }
        // Farther from the triangle's plane than the reach: no contact (the cheap, common case).
        const double s = dot(x - walls.tri_corner[feature][0], walls.tri_normal[feature]);
        if (s > range || s < -range) {
          hit_[c] = 0;
          continue;
        }
        // Farther from its bounding box than the reach (a coplanar neighbour of the touched
        // triangle, typically): no contact either, without the feature search.
        if (boxes_current && !overlaps(tri_box_[feature], grown(Box{x, x}, range + travel))) {
          hit_[c] = 0;
          continue;
        }
        const TriangleHit h = walls.classify(feature, x);
        if (h.feature != WallFeature::none && h.distance2 <= range2 &&
            walls.accepts(feature, h, x)) {
          kind = h.feature;
          point_[c] = h.point;
          distance_[c] = std::sqrt(h.distance2);
        }
      } else {
        const std::size_t k = feature - n_tri;
        const double s = dot(x - walls.plane_point[k], walls.plane_normal[k]);
        if (s <= range) {
          kind = WallFeature::plane;
          point_[c] = x - s * walls.plane_normal[k];
          distance_[c] = s;
        }
      }
      hit_[c] = static_cast<std::uint8_t>(kind);
      faces += kind == WallFeature::face ? 1U : 0U;
    }
    if (faces >= 2)
      merge_shallow_creases(walls, b, e, x);
    bool gained = false, lost = false;
    for (std::uint32_t c = b; c < e; ++c) {
      gained = gained || (hit_[c] != 0 && active_[c] == 0);
      lost = lost || (hit_[c] == 0 && active_[c] != 0);
    }
    if (gained && lost)
      hand_over(walls, b, e);

    const Vec3 v = p.velocity[i];
    const Vec3 w = p.angular_velocity[i];
    for (std::uint32_t c = b; c < e; ++c) {
      const auto kind = static_cast<WallFeature>(hit_[c]);
      if (kind == WallFeature::none) {
        if (active_[c] != 0) { // separated: the contact and its history end here
          clear(c);
          active_[c] = 0;
          --active_count_;
        }
        continue;
      }
      const std::uint32_t feature = feature_[c];
      WallHit hit;
      hit.feature = kind;
      hit.point = point_[c];
      ContactGeometry g;
      Vec3 v_wall;
      std::uint32_t species = 0;
      const double d = distance_[c];
      if (kind == WallFeature::plane) {
        const std::size_t k = feature - n_tri;
        hit.index = static_cast<std::uint32_t>(k);
        hit.part = hit.index;
        g.n = walls.plane_normal[k];
        species = walls.plane_species[k];
      } else {
        hit.index = feature;
        hit.part = walls.tri_part[feature];
        const Vec3 to_x = x - point_[c];
        if (d > 1e-12 * R) {
          g.n = to_x / d;
        } else { // centre on the surface: the face normal, on x's side
          const Vec3& nt = walls.tri_normal[feature];
          g.n = dot(to_x, nt) < 0.0 ? -nt : nt;
        }
        v_wall = walls.wall_velocity(hit.part, point_[c], g.n);
        species = walls.part_species[hit.part];
      }
      g.r = d;
      g.R_i = R;
      g.R_star = R;
      g.delta_n = R - d;
      g.m_i = p.mass[i];
      g.m_star = g.m_i;
      // Lever arm R − δ_n/2 as for pairs (LIGGGHTS); never negative for a plane crossed by the
      // centre.
      g.c_i = d > -R ? 0.5 * (R + d) : 0.0;
      const Vec3 v_rel = v - v_wall;
      g.v_n = dot(v_rel, g.n);
      g.v_t = v_rel - g.v_n * g.n - cross(g.c_i * w, g.n);
      g.omega_rel = w;
      g.liquid_i = p.liquid[i];
      g.dt = dt;
      g.is_wall = true;
      const bool keep = f(i, static_cast<const ContactGeometry&>(g), species, history(c),
                          static_cast<const WallHit&>(hit));
      if (keep != (active_[c] != 0)) {
        active_[c] = keep ? 1 : 0;
        active_count_ = keep ? active_count_ + 1 : active_count_ - 1;
      }
    }
  }
}

} // namespace chute::dem
