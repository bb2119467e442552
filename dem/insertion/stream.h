#pragma once
// A mass-rate stream through a rectangle (dem/setup.h StreamInsertion).

#include "core/errors.h"
#include "dem/insertion/placement_grid.h"
#include "dem/insertion/size_distribution.h"
#include "dem/particles.h"
#include "dem/setup.h"

#include <array>
#include <cstddef>
#include <random>
#include <string>
#include <vector>

namespace chute::dem {

/// The largest volume fraction a stream may need in its insertion slab, ṁ / (ρ |v·n| A_c) with
/// A_c the area open to the centres of the largest spheres. Random sequential addition jams near
/// 0.38 (monosized); 0.3 leaves room for the placement to succeed in a few tries.
inline constexpr double stream_max_volume_fraction = 0.3;

/// The densest volume fraction a packed (lattice) stream is given: random close packing. A
/// conveyed block denser than any random pack of the solid would be no bulk solid.
inline constexpr double stream_max_lattice_volume_fraction = 0.64;

/// A packed stream's layers across its rectangle (StreamPacking::lattice, StreamInserter).
struct LatticeSite {
  double a = 0.0, b = 0.0; ///< along the rectangle's sides e_u, e_v from its centre [m]
};
struct LatticeLayers {
  std::vector<LatticeSite> even, odd; ///< layer A and layer B (in A's hollows)
  double closest = 0.0;               ///< the least layer spacing without overlaps [m]
};
/// The layers of spheres up to R_max across a rectangle of half-sides half_u, half_v: hexagonal
/// rows along v stacked along u, centres over the rectangle shrunk by R_max, spacing 2.04 R_max.
LatticeLayers lattice_layers(double half_u, double half_v, double R_max);
/// The densest volume fraction of the rectangle a packed stream of these sizes fills: its
/// layers at their closest, at most stream_max_lattice_volume_fraction.
double densest_lattice_fraction(double half_u, double half_v, const SizeSampler& sizes);

/// Inserts a stream step by step. Each call adds, as whole spheres, the mass due by the end of the
/// step, M(t + Δt) = ṁ · clamp(t + Δt − t_start, 0, t_end − t_start), rounded to the nearest
/// sphere: a sphere is added while inserted + m_next/2 <= M, so |M − inserted| <= m_max/2 in the
/// long run and the rate is exact. Spheres sit in a slab just upstream of the rectangle: the
/// whole sphere behind the plane, its centre over the rectangle shrunk by R, its surface at most
/// H = max(|v·n| Δt, 4 R_max) behind the plane, moving at the stream velocity, without spin. They
/// overlap neither each other nor the particles already in the store (those near the slab go
/// into a local cell grid). A sphere that finds no room keeps its place in the queue for the next
/// step; if the backlog grows past one slab's mass plus ten spheres the rate does not fit and
/// insert() throws InputError.
///
/// A lattice stream (StreamPacking::lattice) is instead a packed block conveyed through the
/// rectangle: hexagonal layers across it, alternate layers in each other's hollows (ABAB, as in
/// hexagonal close packing), the layer spacing a set so the block carries ṁ. Layer k is placed
/// whole when it is due, at t_k = t_start + k a / |v·n|, where the block moving at v puts it
/// (the layers whose middle t_k + a / (2|v·n|) comes before t_end);
/// each site's size class comes from a golden-ratio sequence over the number fractions, so the
/// mass carried stays within a layer and a few spheres of ṁ (t − t_start). A site blocked by a
/// particle already there is left empty; insert() throws InputError when the mass so lost passes
/// 1 % of the inserted mass plus ten spheres (docs/dem/insertion-and-time-step.md §3a).
class StreamInserter {
public:
  /// Validates the stream (InputError under `key`, e.g. "dem.streams[0]"): sizes, a rectangle of
  /// non-zero area with perpendicular sides longer than the largest radius, a velocity that
  /// crosses it, ṁ > 0, 0 <= t_start < t_end, and that the rate fits (volume fraction above;
  /// a lattice stream: its layers no closer than close packing allows and a volume fraction
  /// <= stream_max_lattice_volume_fraction).
  StreamInserter(const StreamInsertion& stream, double density, const std::string& key);

  /// Adds the spheres due by time + dt; returns how many. Nothing for time >= t_end or
  /// time + dt <= t_start. Requires a store without ghosts.
  std::size_t insert(ParticleStore& store, double time, double dt, ParticleId& next_id,
                     std::mt19937_64& rng);

  /// Whether insert() would add a sphere in the step [time, time + dt]: the queue's next sphere
  /// is due. Draws the next sphere's radius if none is queued, as insert() would, so calling it
  /// first leaves the random stream as it was. Parallel runs ask it before gathering the
  /// particles near the slab, which most steps of a stream do not need.
  bool due(double time, double dt, std::mt19937_64& rng);

  /// How many steps of dt one insertion should cover: k = max(1, ⌊2 R_max / (|v·n| dt)⌋), the
  /// steps the stream takes to move 2 R_max. Called every k-th step with k dt, insert() places
  /// the spheres due over those steps in its slab of depth 4 R_max at half the stream's volume
  /// fraction, and each lies upstream by a random depth as before; the spheres cross the
  /// rectangle as a steady stream while the run rebuilds its lists for new spheres k times less
  /// often (LIGGGHTS' fix insert/stream likewise inserts every so many steps).
  std::uint64_t steps_per_batch(double dt) const;

  /// Total mass inserted so far [kg].
  double inserted_mass() const { return inserted_mass_; }
  /// M(t) [kg].
  double mass_due(double t) const;
  /// ṁ / (ρ |v·n| A_c): the volume fraction the stream occupies downstream of the rectangle
  /// (a lattice stream: A_c is the whole rectangle, the block's cross-section).
  double volume_fraction() const { return volume_fraction_; }
  /// A lattice stream's layer spacing a along the flow [m]; 0 for a random stream.
  double layer_spacing() const { return layer_spacing_; }
  /// A lattice stream's sites in an even (A) or odd (B) layer; 0 for a random stream.
  std::size_t sites_per_layer(bool odd) const { return sites_[odd ? 1 : 0].size(); }
  /// A lattice stream's mass left out at sites already taken [kg].
  double skipped_mass() const { return skipped_mass_; }
  /// Unit normal of the rectangle pointing downstream (along the flow).
  const Vec3& flow_normal() const { return normal_; }
  const SizeSampler& sizes() const { return sizes_; }

  /// What insert() carries from one call to the next, for checkpoints (the placement grid is
  /// rebuilt at every call).
  struct State {
    double inserted_mass = 0.0;
    double pending_radius = 0.0;
    std::uint64_t next_layer = 0; ///< lattice: the next layer to place
    double skipped_mass = 0.0;    ///< lattice
  };
  State state() const { return {inserted_mass_, pending_radius_, next_layer_, skipped_mass_}; }
  void restore(const State& s) {
    inserted_mass_ = s.inserted_mass;
    pending_radius_ = s.pending_radius;
    next_layer_ = s.next_layer;
    skipped_mass_ = s.skipped_mass;
  }

private:
  void set_up_lattice();
  double layer_time(std::uint64_t k) const;
  bool carried(std::uint64_t k) const;
  /// The rate does not fit because the particles already near the rectangle block it: `what`.
  InputError blocked(const std::string& what) const;
  std::uint64_t sites_before(std::uint64_t k) const;
  std::size_t insert_lattice(ParticleStore& store, double time, double dt, ParticleId& next_id,
                             std::mt19937_64& rng);
  /// The placement grid over `extent` of `frame`, holding the store's particles `near` selects,
  /// sized for them and `expected_new` more.
  template <class Near>
  void load_grid(const ParticleStore& store, const Near& near, const insertion_detail::Frame& frame,
                 const Vec3& extent, std::size_t expected_new) {
    std::size_t nearby = 0;
    for (std::size_t j = 0; j < store.size(); ++j)
      nearby += near(store.position[j], store.radius[j]) ? 1U : 0U;
    grid_.reset(frame, extent, sizes_.largest_radius(), nearby + expected_new);
    for (std::size_t j = 0; j < store.size(); ++j)
      if (near(store.position[j], store.radius[j]))
        grid_.add(store.position[j], store.radius[j]);
  }

  StreamInsertion stream_;
  SizeSampler sizes_;
  std::string key_;
  double density_ = 0.0;
  Vec3 e_u_, e_v_, normal_; ///< unit sides and the downstream normal
  double half_u_ = 0.0, half_v_ = 0.0, normal_speed_ = 0.0, volume_fraction_ = 0.0;
  double inserted_mass_ = 0.0;
  double pending_radius_ = 0.0; ///< next sphere in the queue, 0 = not drawn yet
  insertion_detail::PlacementGrid grid_;
  std::array<std::vector<LatticeSite>, 2> sites_; ///< lattice: the A and B layers' sites
  double layer_spacing_ = 0.0;
  std::uint64_t next_layer_ = 0;
  double skipped_mass_ = 0.0;
  std::vector<std::size_t> order_; ///< lattice: scratch for a layer's filling order
};

} // namespace chute::dem
