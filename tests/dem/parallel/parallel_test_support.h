#pragma once
// Shared pieces of the MPI tests: the world communicator of the test main, a deterministic global
// particle set dealt out to the ranks, and a gather of every rank's particles for brute-force
// checks.

#include "dem/parallel/buffer.h"
#include "dem/parallel/communicator.h"
#include "dem/particles.h"
#include "dem/setup.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

namespace chute::dem::parallel::test {

const Communicator& comm();

/// One particle as every rank sees it after a gather.
struct Snapshot {
  ParticleId id = 0;
  std::uint32_t species = 0;
  double radius = 0.0;
  double mass = 0.0;
  Vec3 x;
  Vec3 v;
  Vec3 w;
  double liquid = 0.0;
  int rank = 0; ///< owner
};

/// Every rank's owned particles, on every rank.
inline std::vector<Snapshot> gather_owned(const ParticleStore& p) {
  Bytes mine;
  Packer out(mine);
  for (std::size_t i = 0; i < p.n_local; ++i)
    out.put(Snapshot{p.id[i], p.species[i], p.radius[i], p.mass[i], p.position[i], p.velocity[i],
                     p.angular_velocity[i], p.liquid[i], comm().rank()});
  std::vector<Snapshot> all;
  for (const Bytes& b : comm().allgather(mine)) {
    Unpacker in(b);
    while (!in.done())
      all.push_back(in.get<Snapshot>());
  }
  return all;
}

/// Deterministic per-id state, so a particle's values can be checked wherever it ends up.
inline double radius_of(ParticleId id) {
  return 0.01 + 0.01 * static_cast<double>(id % 11) / 10.0;
}
inline Vec3 velocity_of(ParticleId id, int step = 0) {
  const double k = static_cast<double>(id) + 100.0 * step;
  return {std::sin(k), std::cos(0.5 * k), 0.25 * std::sin(0.3 * k)};
}
inline Vec3 spin_of(ParticleId id, int step = 0) {
  const double k = static_cast<double>(id) + 100.0 * step;
  return {std::cos(k), -std::sin(0.7 * k), 3.0};
}
inline double liquid_of(ParticleId id, int step = 0) {
  return 0.001 * static_cast<double>((id + static_cast<ParticleId>(step)) % 17);
}

/// A global set of n particles in `box` (a uniform part and a dense jet near one corner, like a
/// chute stream), the same on every rank for the same seed; rank r keeps those with k % P == r.
/// Ids 5 + 3k, so they are not store indices.
inline void deal_particles(ParticleStore& p, const Box& box, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  const Vec3 span = box.hi - box.lo;
  const auto P = static_cast<std::size_t>(comm().size());
  const auto me = static_cast<std::size_t>(comm().rank());
  for (std::size_t k = 0; k < n; ++k) {
    Vec3 x;
    if (k % 3 == 0) {
      x = {box.lo.x + span.x * u(rng), box.lo.y + span.y * u(rng), box.lo.z + span.z * u(rng)};
    } else { // the jet: a Gaussian blob at 20 % of the box, 20 % wide (about a quarter solid)
      const Vec3 c = box.lo + 0.2 * span;
      x = {c.x + 0.2 * span.x * g(rng), c.y + 0.2 * span.y * g(rng), c.z + 0.2 * span.z * g(rng)};
      x = {std::clamp(x.x, box.lo.x, box.hi.x), std::clamp(x.y, box.lo.y, box.hi.y),
           std::clamp(x.z, box.lo.z, box.hi.z)};
    }
    if (k % P != me)
      continue;
    const ParticleId id = 5 + 3 * k;
    const double R = radius_of(id);
    p.add_local(id, static_cast<std::uint32_t>(id % 3), R, 2650.0 * 4.18879 * R * R * R, x,
                velocity_of(id), spin_of(id), liquid_of(id));
  }
}

} // namespace chute::dem::parallel::test
