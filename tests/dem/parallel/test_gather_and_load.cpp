// The gather by id (dem/parallel/gather.h) and the load model (dem/parallel/load_model.h): every
// rank's records arrive once, in id order, on the root or on all ranks; a rank's work and its
// particles' weights are the hand sums of the event costs of docs/dem/parallel.md §6.

#include "parallel_test_support.h"

#include "dem/parallel/gather.h"
#include "dem/parallel/load_model.h"

#include <doctest/doctest.h>

#include <cstddef>
#include <span>
#include <vector>

using namespace chute::dem;
using namespace chute::dem::parallel;
using chute::dem::parallel::test::comm;

namespace {

struct Tagged {
  ParticleId id;
  int rank;
  double value;
};

/// Rank r holds ids r, r + N, r + 2N, ... (k of them, k = 3 + r), in descending order, so that
/// the gather must sort and interleave them.
std::vector<Tagged> dealt(int rank, int ranks) {
  std::vector<Tagged> mine;
  for (int k = 2 + rank; k >= 0; --k) {
    const auto id =
        static_cast<ParticleId>(rank) + static_cast<ParticleId>(k) * static_cast<ParticleId>(ranks);
    mine.push_back({id, rank, 0.5 * static_cast<double>(id)});
  }
  return mine;
}

/// Stand-ins for PairList and WallContacts with the members the load model reads.
struct FakePairs {
  std::vector<ParticleId> a, b;
  std::vector<bool> touching;
  std::size_t size() const { return a.size(); }
  std::size_t active_count() const {
    std::size_t n = 0;
    for (const bool t : touching)
      n += t ? 1U : 0U;
    return n;
  }
  bool is_active(std::size_t k) const { return touching[k]; }
  ParticleId first_id(std::size_t k) const { return a[k]; }
  ParticleId second_id(std::size_t k) const { return b[k]; }
};

struct FakeWalls {
  struct Load {
    ParticleId id;
    std::size_t candidates, triangles, planes;
  };
  std::vector<Load> loads;
  template <class F> void for_each_particle_load(F&& f) const {
    for (const Load& l : loads)
      f(l.id, l.candidates, l.triangles, l.planes);
  }
};

} // namespace

TEST_CASE("gather_by_id brings every rank's records in id order, to the root or to all") {
  const int ranks = comm().size();
  const std::vector<Tagged> mine = dealt(comm().rank(), ranks);
  // Rank r holds 3 + r records: sum over r < N of (3 + r) = 3 N + N (N - 1) / 2 = N (N + 5) / 2.
  const auto total = static_cast<std::size_t>(ranks * (ranks + 5) / 2);
  for (const GatherTo to : {GatherTo::all, GatherTo::root}) {
    CAPTURE(static_cast<int>(to));
    const std::vector<Tagged> got = gather_by_id(comm(), std::span<const Tagged>(mine), to);
    if (to == GatherTo::root && comm().rank() != 0) {
      CHECK(got.empty());
      continue;
    }
    REQUIRE(got.size() == total);
    for (std::size_t i = 0; i < got.size(); ++i) {
      if (i > 0)
        CHECK(got[i - 1].id < got[i].id);
      CHECK(got[i].rank == static_cast<int>(got[i].id % static_cast<ParticleId>(ranks)));
      CHECK(got[i].value == 0.5 * static_cast<double>(got[i].id));
    }
  }
}

TEST_CASE("merge_by_id sorts the concatenated parts by id, whatever their order") {
  const std::vector<std::vector<Tagged>> parts{
      {{7, 0, 0.0}, {2, 0, 0.0}}, {}, {{5, 2, 0.0}}, {{0, 3, 0.0}, {9, 3, 0.0}}};
  const std::vector<Tagged> all = merge_by_id(parts);
  REQUIRE(all.size() == 5U);
  const std::vector<ParticleId> ids{0, 2, 5, 7, 9};
  for (std::size_t i = 0; i < ids.size(); ++i)
    CHECK(all[i].id == ids[i]);
  CHECK(all[2].rank == 2);
}

TEST_CASE("the load model weighs a rank and its particles by the event costs") {
  // 3 particles (ids 10, 11, 12); pairs (10, 11) touching and (11, 12) listed only; particle 12
  // has 4 triangle candidates, 1 touching triangle and 1 touching plane. 20 builds in 80 steps:
  // b = 0.25.
  ParticleStore p;
  for (const ParticleId id : {10U, 11U, 12U})
    p.add_local(id, 0, 0.01, 1.0, {});
  const FakePairs pairs{{10, 11}, {11, 12}, {true, false}};
  const FakeWalls walls{{{12, 4, 1, 1}}};
  const LoadModel with_mesh(20, 80, true);
  CHECK(with_mesh.builds_per_step() == 0.25);
  // Own cost 1 + 10 b = 3.5 with mesh walls, 1 without.
  CHECK(with_mesh.particle_cost() == 3.5);
  CHECK(LoadModel(20, 80, false).particle_cost() == 1.0);
  // Before the first step b = 1; more builds than steps (a restart's first build) cap it at 1.
  CHECK(LoadModel(0, 0, true).builds_per_step() == 1.0);
  CHECK(LoadModel(5, 2, true).builds_per_step() == 1.0);

  // Rank: 3 x 3.5 + 2 (0.3 + 8 b) + 4.5 + 4 (1 + 2.5 b) + 12 + 6 = 10.5 + 4.6 + 4.5 + 6.5 + 18
  //     = 44.1.
  CHECK(with_mesh.rank_cost(p.n_local, pairs, walls) == doctest::Approx(44.1).epsilon(1e-14));

  // Per particle, a pair's (0.3 + 8 b + 4.5 [touching]) shared by its two ends:
  //   10: 3.5 + (0.3 + 2 + 4.5) / 2 = 6.9
  //   11: 3.5 + 6.8 / 2 + 2.3 / 2 = 8.05
  //   12: 3.5 + 2.3 / 2 + 4 (1 + 0.625) + 12 + 6 = 29.15; the three sum to the rank's 44.1.
  // Build parts: 10 b = 2.5 each, + 8 b / 2 = 1 per pair end, + 2.5 b x 4 = 2.5 for 12's
  // candidates: 3.5, 4.5, 6.0.
  const ParticleCosts c = with_mesh.particle_costs(p, pairs, walls);
  REQUIRE(c.total.size() == 3U);
  CHECK(c.total[0] == doctest::Approx(6.9).epsilon(1e-14));
  CHECK(c.total[1] == doctest::Approx(8.05).epsilon(1e-14));
  CHECK(c.total[2] == doctest::Approx(29.15).epsilon(1e-14));
  CHECK(c.build[0] == doctest::Approx(3.5).epsilon(1e-14));
  CHECK(c.build[1] == doctest::Approx(4.5).epsilon(1e-14));
  CHECK(c.build[2] == doctest::Approx(6.0).epsilon(1e-14));
}
