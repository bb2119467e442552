// Ghost halo: after migration to RCB bricks, every rank's ghost set equals the brute-force set
// (all particles gathered; a ghost wherever a centre lies within the cut-off of a foreign brick,
// faces, edges and corners alike), every pair the neighbour list can need is present on the rank
// of each owned partner, and forward updates deliver the current values.

#include "parallel_test_support.h"

#include "dem/parallel/decomposition.h"
#include "dem/parallel/halo.h"
#include "dem/parallel/migration.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <vector>

using namespace chute::dem;
using namespace chute::dem::parallel;
using chute::dem::parallel::test::comm;

namespace {

const Box domain{{0, 0, 0}, {1, 0.6, 0.4}};
constexpr double f_c = 1.0;
constexpr double skin = 0.008;
constexpr double r_max = 0.02; // radius_of() spans [0.01, 0.02]
constexpr double cutoff = f_c * 2 * r_max + skin;

/// Particles dealt out, bricks cut by RCB, particles moved to their owners, halo built.
struct Scene {
  ParticleStore p;
  Decomposition d;
  Halo halo;

  explicit Scene(std::size_t n, std::uint64_t seed) {
    test::deal_particles(p, domain, n, seed);
    d = Decomposition::rcb(comm(), domain, std::vector<Vec3>(p.position.begin(), p.position.end()));
    migrate(comm(), plan_migration(comm(), d, p), p);
    halo.build(comm(), d, cutoff, p);
  }
};

std::map<ParticleId, std::size_t> ghost_index(const ParticleStore& p) {
  std::map<ParticleId, std::size_t> g;
  for (std::size_t i = p.n_local; i < p.size(); ++i)
    g[p.id[i]] = i;
  return g;
}

} // namespace

TEST_CASE("the ghost set equals the brute-force set and carries the owners' values") {
  const int r = comm().rank();
  CAPTURE(r);
  Scene s(1500, 21);
  const std::vector<test::Snapshot> all = test::gather_owned(s.p);
  CHECK(all.size() == 1500);
  const std::map<ParticleId, std::size_t> ghosts = ghost_index(s.p);
  CHECK(ghosts.size() == s.p.ghost_count()); // no particle twice
  std::size_t expected = 0;
  for (const test::Snapshot& q : all) {
    const bool should = q.rank != r && distance2(s.d.brick(r), q.x) <= cutoff * cutoff;
    const auto it = ghosts.find(q.id);
    CHECK(should == (it != ghosts.end()));
    expected += should ? 1U : 0U;
    if (it == ghosts.end())
      continue;
    const std::size_t g = it->second;
    CHECK(s.p.position[g] == q.x);
    CHECK(s.p.velocity[g] == q.v);
    CHECK(s.p.angular_velocity[g] == q.w);
    CHECK(s.p.radius[g] == q.radius);
    CHECK(s.p.mass[g] == q.mass);
    CHECK(s.p.liquid[g] == q.liquid);
    CHECK(s.p.species[g] == q.species);
  }
  CHECK(s.p.ghost_count() == expected);
  const HaloStats st = s.halo.stats();
  CHECK(st.ghosts_received == expected);
  CHECK(comm().sum(std::uint64_t{st.ghosts_sent}) == comm().sum(std::uint64_t{expected}));
  CHECK(st.bytes_per_forward == st.ghosts_sent * Halo::forward_doubles * sizeof(double));
  if (comm().size() > 1)
    CHECK(comm().sum(std::uint64_t{expected}) > 0);
}

TEST_CASE("every neighbour-list partner of an owned particle is on its rank") {
  // The pair list takes r <= f_c (R_i + R_j) + skin; with a ghost cut-off f_c 2 R_max + skin all
  // such partners of an owned particle must be owned or ghosts here.
  const int r = comm().rank();
  CAPTURE(r);
  Scene s(1500, 22);
  const std::vector<test::Snapshot> all = test::gather_owned(s.p);
  std::map<ParticleId, bool> here;
  for (std::size_t i = 0; i < s.p.size(); ++i)
    here[s.p.id[i]] = true;
  std::size_t missing = 0, cross = 0;
  for (std::size_t i = 0; i < s.p.n_local; ++i)
    for (const test::Snapshot& q : all) {
      if (q.id == s.p.id[i])
        continue;
      const double reach = f_c * (s.p.radius[i] + q.radius) + skin;
      if (norm2(q.x - s.p.position[i]) > reach * reach)
        continue;
      missing += !here.contains(q.id) ? 1U : 0U;
      cross += q.rank != r ? 1U : 0U;
    }
  CHECK(missing == 0);
  if (comm().size() > 1)
    CHECK(comm().sum(std::uint64_t{cross}) > 0); // the test does cross rank boundaries
}

TEST_CASE("a particle at a brick corner is a ghost on every rank whose brick is within reach") {
  // Without particles RCB halves geometrically: 4 ranks get the 2 x 2 quarters of the unit square
  // in x-y, so (0.49, 0.49) is within 0.05 of all three other bricks, one only across a corner.
  const int r = comm().rank();
  const int P = comm().size();
  CAPTURE(r);
  const Box box{{0, 0, 0}, {1, 1, 0.5}};
  const Decomposition d = Decomposition::rcb(comm(), box, {});
  ParticleStore p;
  const Vec3 corner{0.49, 0.49, 0.25};
  if (r == d.owner(corner))
    p.add_local(77, 0, 0.01, 1.0, corner, {1, 2, 3}, {4, 5, 6}, 0.5);
  Halo halo;
  halo.build(comm(), d, 0.05, p);
  const bool owner = r == d.owner(corner);
  CHECK(p.n_local == (owner ? 1U : 0U));
  CHECK(p.ghost_count() == (owner ? 0U : 1U));
  if (!owner) {
    CHECK(p.id[0] == 77);
    CHECK(p.position[0] == corner);
  }
  CHECK(comm().sum(std::uint64_t{p.ghost_count()}) == static_cast<std::uint64_t>(P - 1));
  if (P == 4) { // the diagonal brick is not face-adjacent to the owner's
    const Box& mine = d.brick(d.owner(corner));
    const Box& diagonal = d.brick(d.owner({0.9, 0.9, 0.25}));
    CHECK(mine.hi.x == 0.5);
    CHECK(mine.hi.y == 0.5);
    CHECK(diagonal.lo.x == 0.5);
    CHECK(diagonal.lo.y == 0.5);
  }
}

TEST_CASE("forward updates deliver the owners' current values to every ghost") {
  const int r = comm().rank();
  CAPTURE(r);
  Scene s(1200, 23);
  const std::vector<test::Snapshot> start = test::gather_owned(s.p);
  std::map<ParticleId, Vec3> x0;
  for (const test::Snapshot& q : start)
    x0[q.id] = q.x;
  for (int step = 1; step <= 3; ++step) {
    // Owners move their particles (a small id-dependent drift) and change v, ω and s.
    for (std::size_t i = 0; i < s.p.n_local; ++i) {
      const ParticleId id = s.p.id[i];
      s.p.position[i] = x0[id] + 1e-4 * step * test::velocity_of(id, step);
      s.p.velocity[i] = test::velocity_of(id, step);
      s.p.angular_velocity[i] = test::spin_of(id, step);
      s.p.liquid[i] = test::liquid_of(id, step);
    }
    s.halo.forward(comm(), s.p);
    std::size_t wrong = 0;
    for (std::size_t g = s.p.n_local; g < s.p.size(); ++g) {
      const ParticleId id = s.p.id[g];
      wrong += s.p.position[g] == x0[id] + 1e-4 * step * test::velocity_of(id, step) ? 0U : 1U;
      wrong += s.p.velocity[g] == test::velocity_of(id, step) ? 0U : 1U;
      wrong += s.p.angular_velocity[g] == test::spin_of(id, step) ? 0U : 1U;
      wrong += s.p.liquid[g] == test::liquid_of(id, step) ? 0U : 1U;
    }
    CAPTURE(step);
    CHECK(wrong == 0);
  }
  CHECK(s.p.size() - s.p.n_local == s.halo.stats().ghosts_received);
}
