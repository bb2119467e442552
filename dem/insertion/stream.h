#pragma once
// A mass-rate stream through a rectangle (dem/setup.h StreamInsertion).

#include "dem/insertion/placement_grid.h"
#include "dem/insertion/size_distribution.h"
#include "dem/particles.h"
#include "dem/setup.h"

#include <cstddef>
#include <random>
#include <string>

namespace chute::dem {

/// The largest volume fraction a stream may need in its insertion slab, ṁ / (ρ |v·n| A_c) with
/// A_c the area open to the centres of the largest spheres. Random sequential addition jams near
/// 0.38 (monosized); 0.3 leaves room for the placement to succeed in a few tries.
inline constexpr double stream_max_volume_fraction = 0.3;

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
class StreamInserter {
public:
  /// Validates the stream (InputError under `key`, e.g. "dem.streams[0]"): sizes, a rectangle of
  /// non-zero area with perpendicular sides longer than the largest radius, a velocity that
  /// crosses it, ṁ > 0, 0 <= t_start < t_end, and that the rate fits (volume fraction above).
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
  /// ṁ / (ρ |v·n| A_c): the volume fraction the stream occupies downstream of the rectangle.
  double volume_fraction() const { return volume_fraction_; }
  /// Unit normal of the rectangle pointing downstream (along the flow).
  const Vec3& flow_normal() const { return normal_; }
  const SizeSampler& sizes() const { return sizes_; }

  /// What insert() carries from one call to the next, for checkpoints (the placement grid is
  /// rebuilt at every call).
  struct State {
    double inserted_mass = 0.0;
    double pending_radius = 0.0;
  };
  State state() const { return {inserted_mass_, pending_radius_}; }
  void restore(const State& s) {
    inserted_mass_ = s.inserted_mass;
    pending_radius_ = s.pending_radius;
  }

private:
  StreamInsertion stream_;
  SizeSampler sizes_;
  std::string key_;
  double density_ = 0.0;
  Vec3 e_u_, e_v_, normal_; ///< unit sides and the downstream normal
  double half_u_ = 0.0, half_v_ = 0.0, normal_speed_ = 0.0, volume_fraction_ = 0.0;
  double inserted_mass_ = 0.0;
  double pending_radius_ = 0.0; ///< next sphere in the queue, 0 = not drawn yet
  insertion_detail::PlacementGrid grid_;
};

} // namespace chute::dem
