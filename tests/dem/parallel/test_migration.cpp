// Migration: particle count, mass and every per-particle field survive, each particle ends on the
// rank whose brick holds it, a rebalance brings a concentrated load back to one particle of the
// mean, and contact-history records (pairs from a real PairList, wall contacts through the hook
// interface) travel with their particles and arrive complete.

#include "parallel_test_support.h"

#include "core/errors.h"
#include "dem/neighbour/pair_list.h"
#include "dem/parallel/decomposition.h"
#include "dem/parallel/halo.h"
#include "dem/parallel/migration.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <set>
#include <span>
#include <utility>
#include <vector>

using namespace chute::dem;
using namespace chute::dem::parallel;
using chute::dem::parallel::test::comm;

namespace {

const Box domain{{0, 0, 0}, {1, 0.6, 0.4}};
constexpr double f_c = 1.0;
constexpr double skin = 0.008;
constexpr double cutoff = f_c * 2 * 0.02 + skin;

/// Value j of the history of pair (a, b), a < b.
double pair_code(ParticleId a, ParticleId b, std::size_t j) {
  return static_cast<double>(a) * 1e-3 + static_cast<double>(b) + 0.125 * static_cast<double>(j);
}

/// Stand-in for WallContacts with the two hooks the lead adds (docs/dem/parallel.md §4.3).
struct FakeWalls {
  std::map<std::pair<ParticleId, std::uint32_t>, std::vector<double>> active;
  static std::size_t history_size() { return 2; }
  template <class F> void for_each_active_history(F&& f) const {
    for (const auto& [key, h] : active)
      f(key.first, key.second, std::span<const double>(h));
  }
  void import_history(ParticleId id, std::uint32_t feature, std::span<const double> h) {
    active[{id, feature}] = std::vector<double>(h.begin(), h.end());
  }
};

std::vector<std::uint32_t> features_of(ParticleId id) {
  return {static_cast<std::uint32_t>(id % 7), static_cast<std::uint32_t>(1000 + id % 3)};
}
std::vector<double> wall_code(ParticleId id, std::uint32_t feature) {
  return {0.5 * static_cast<double>(id), feature + 0.25};
}

/// Stand-in for the PairList import hook.
struct PairSink {
  std::vector<std::pair<ParticleId, ParticleId>> keys;
  std::vector<std::vector<double>> values;
  void import_history(ParticleId a, ParticleId b, std::span<const double> h) {
    keys.emplace_back(a, b);
    values.emplace_back(h.begin(), h.end());
  }
};

/// Ids of the owned particles.
std::set<ParticleId> owned_ids(const ParticleStore& p) {
  return {p.id.begin(), p.id.begin() + static_cast<std::ptrdiff_t>(p.n_local)};
}

void check_on_owner(const ParticleStore& p, const Decomposition& d) {
  std::size_t misplaced = 0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    misplaced += d.owner(p.position[i]) == comm().rank() ? 0U : 1U;
    const Vec3& x = p.position[i]; // owner() counts a point outside the domain as on its surface
    const Box& box = d.domain();
    const Vec3 c{std::clamp(x.x, box.lo.x, box.hi.x), std::clamp(x.y, box.lo.y, box.hi.y),
                 std::clamp(x.z, box.lo.z, box.hi.z)};
    misplaced += distance2(d.brick(comm().rank()), c) == 0.0 ? 0U : 1U;
  }
  CHECK(misplaced == 0);
}

} // namespace

TEST_CASE("migration conserves count, mass and every field and puts particles on their owner") {
  const int r = comm().rank();
  CAPTURE(r);
  ParticleStore p;
  test::deal_particles(p, domain, 2000, 31); // dealt round robin: most are on the wrong rank
  for (std::size_t i = 0; i < p.n_local; ++i) {
    p.force[i] = {1.0 * static_cast<double>(p.id[i]), 2.0, 3.0};
    p.torque[i] = {-1.0, -2.0 * static_cast<double>(p.id[i]), -3.0};
    p.liquid_flux[i] = 1e-6 * static_cast<double>(p.id[i]);
  }
  double mass = 0.0;
  std::uint64_t id_sum = 0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    mass += p.mass[i];
    id_sum += p.id[i];
  }
  const double mass0 = comm().sum(mass);
  const std::uint64_t ids0 = comm().sum(id_sum);
  const Decomposition d =
      Decomposition::rcb(comm(), domain, std::vector<Vec3>(p.position.begin(), p.position.end()));
  const MigrationPlan plan = plan_migration(comm(), d, p);
  const MigrationStats st = migrate(comm(), plan, p);
  CHECK(st.sent == plan.size());
  CHECK(comm().sum(std::uint64_t{st.sent}) == comm().sum(std::uint64_t{st.received}));
  if (comm().size() > 1)
    CHECK(comm().sum(std::uint64_t{st.sent}) > 0);

  CHECK(comm().sum(std::uint64_t{p.n_local}) == 2000);
  mass = 0.0;
  id_sum = 0;
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const ParticleId id = p.id[i];
    mass += p.mass[i];
    id_sum += id;
    const double R = test::radius_of(id);
    wrong += p.radius[i] == R ? 0U : 1U;
    wrong += p.mass[i] == 2650.0 * 4.18879 * R * R * R ? 0U : 1U;
    wrong += p.species[i] == id % 3 ? 0U : 1U;
    wrong += p.velocity[i] == test::velocity_of(id) ? 0U : 1U;
    wrong += p.angular_velocity[i] == test::spin_of(id) ? 0U : 1U;
    wrong += p.liquid[i] == test::liquid_of(id) ? 0U : 1U;
    wrong += p.force[i] == Vec3{1.0 * static_cast<double>(id), 2.0, 3.0} ? 0U : 1U;
    wrong += p.torque[i] == Vec3{-1.0, -2.0 * static_cast<double>(id), -3.0} ? 0U : 1U;
    wrong += p.liquid_flux[i] == 1e-6 * static_cast<double>(id) ? 0U : 1U;
  }
  CHECK(wrong == 0);
  CHECK(comm().sum(mass) == doctest::Approx(mass0).epsilon(1e-13));
  CHECK(comm().sum(id_sum) == ids0);
  check_on_owner(p, d);
  // No id twice across ranks.
  const std::vector<test::Snapshot> all = test::gather_owned(p);
  std::set<ParticleId> unique;
  for (const auto& q : all)
    unique.insert(q.id);
  CHECK(unique.size() == 2000);
  // A second migration has nothing to move.
  CHECK(plan_migration(comm(), d, p).size() == 0);
}

TEST_CASE("rebalancing a load concentrated by the flow brings every rank within one particle") {
  const int P = comm().size();
  const int r = comm().rank();
  CAPTURE(r);
  ParticleStore p;
  test::deal_particles(p, domain, 1600, 32);
  Decomposition d =
      Decomposition::rcb(comm(), domain, std::vector<Vec3>(p.position.begin(), p.position.end()));
  migrate(comm(), plan_migration(comm(), d, p), p);
  CHECK(imbalance(comm(), static_cast<double>(p.n_local)) <= 1.0 + P / 1600.0 + 1e-12);
  // The stream collapses into the far corner: x -> 0.9 + 0.1 x etc.
  for (std::size_t i = 0; i < p.n_local; ++i)
    p.position[i] = domain.hi - 0.1 * (domain.hi - p.position[i]);
  migrate(comm(), plan_migration(comm(), d, p), p);
  CHECK(comm().sum(std::uint64_t{p.n_local}) == 1600);
  const double before = imbalance(comm(), static_cast<double>(p.n_local));
  CHECK(needs_rebalance(comm(), static_cast<double>(p.n_local), 1.5) == (P > 1));
  if (P > 1)
    CHECK(before > 1.5);
  d = Decomposition::rcb(comm(), domain, std::vector<Vec3>(p.position.begin(), p.position.end()));
  migrate(comm(), plan_migration(comm(), d, p), p);
  check_on_owner(p, d);
  const double mean = 1600.0 / P;
  CHECK(imbalance(comm(), static_cast<double>(p.n_local)) <= (mean + 1.0) / mean + 1e-12);
  CHECK(comm().sum(std::uint64_t{p.n_local}) == 1600);
}

TEST_CASE("pair and wall history records travel with migrated particles, complete") {
  const int r = comm().rank();
  CAPTURE(r);
  ParticleStore p;
  test::deal_particles(p, domain, 1500, 33);
  const Decomposition d =
      Decomposition::rcb(comm(), domain, std::vector<Vec3>(p.position.begin(), p.position.end()));
  migrate(comm(), plan_migration(comm(), d, p), p);
  Halo halo;
  halo.build(comm(), d, cutoff, p);

  // A real pair list over owned + ghosts; every pair active with a code of its ids.
  PairList pairs(3);
  pairs.build(p, f_c, skin);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    pairs.set_active(k, true);
    for (std::size_t j = 0; j < 3; ++j)
      pairs.history(k)[j] = pair_code(pairs.first_id(k), pairs.second_id(k), j);
  }
  FakeWalls walls;
  for (std::size_t i = 0; i < p.n_local; ++i)
    for (const std::uint32_t f : features_of(p.id[i]))
      walls.active[{p.id[i], f}] = wall_code(p.id[i], f);

  const std::vector<test::Snapshot> before = test::gather_owned(p);
  const std::set<ParticleId> mine_before = owned_ids(p);

  // The flow carries everything 0.15 m along x and 0.05 m along y: many cross a cut.
  for (std::size_t i = 0; i < p.n_local; ++i)
    p.position[i] += Vec3{0.15, 0.05, 0.0};
  const MigrationPlan plan = plan_migration(comm(), d, p);
  HistoryRecords pair_records, wall_records;
  export_pair_history(pairs, plan, pair_records);
  export_wall_history(walls, plan, wall_records);
  CHECK(pair_records.history_size == 3);
  CHECK(wall_records.size() == 2 * plan.size());
  const MigrationStats st = migrate(comm(), plan, p, {&pair_records, &wall_records});
  CHECK(comm().sum(std::uint64_t{p.n_local}) == 1500);
  check_on_owner(p, d);

  std::set<ParticleId> arrived;
  for (const ParticleId id : owned_ids(p))
    if (!mine_before.contains(id))
      arrived.insert(id);
  CHECK(arrived.size() == st.received);
  if (comm().size() > 1)
    CHECK(comm().sum(std::uint64_t{st.received}) > 0);

  // Pair records: right carrier, right values, and for each arrived particle exactly the partners
  // a brute-force search over the pre-move positions gives.
  std::map<ParticleId, std::set<ParticleId>> partners;
  std::size_t bad = 0;
  for (std::size_t k = 0; k < pair_records.size(); ++k) {
    const ParticleId c = pair_records.carrier[k], o = pair_records.partner[k];
    bad += arrived.count(c) == 1 ? 0U : 1U;
    for (std::size_t j = 0; j < 3; ++j)
      bad += pair_records.history(k)[j] == pair_code(std::min(c, o), std::max(c, o), j) ? 0U : 1U;
    bad += partners[c].insert(o).second ? 0U : 1U; // no record twice
  }
  CHECK(bad == 0);
  std::map<ParticleId, const test::Snapshot*> by_id;
  for (const auto& q : before)
    by_id[q.id] = &q;
  std::size_t mismatched = 0, expected_records = 0;
  for (const ParticleId id : arrived) {
    const test::Snapshot& a = *by_id.at(id);
    std::set<ParticleId> brute;
    for (const auto& q : before) {
      const double reach = f_c * (a.radius + q.radius) + skin;
      if (q.id != id && norm2(q.x - a.x) <= reach * reach)
        brute.insert(q.id);
    }
    expected_records += brute.size();
    mismatched += brute == partners[id] ? 0U : 1U;
  }
  CHECK(mismatched == 0);
  CHECK(pair_records.size() == expected_records);
  if (comm().size() > 1)
    CHECK(comm().sum(std::uint64_t{expected_records}) > 0);

  PairSink sink;
  import_pair_history(sink, pair_records);
  REQUIRE(sink.keys.size() == pair_records.size());
  for (std::size_t k = 0; k < sink.keys.size(); ++k) {
    const auto [a, b] = sink.keys[k];
    CHECK(a < b);
    CHECK(sink.values[k][2] == pair_code(a, b, 2));
  }

  // Wall records: each arrived particle brings exactly its two contacts.
  FakeWalls received;
  import_wall_history(received, wall_records);
  CHECK(received.active.size() == 2 * arrived.size());
  std::size_t wall_bad = 0;
  for (const ParticleId id : arrived)
    for (const std::uint32_t f : features_of(id)) {
      const auto it = received.active.find({id, f});
      wall_bad += it != received.active.end() && it->second == wall_code(id, f) ? 0U : 1U;
    }
  CHECK(wall_bad == 0);
}

TEST_CASE("a history record whose particle stays is refused before anything is sent") {
  ParticleStore p;
  test::deal_particles(p, domain, 400, 34);
  const Decomposition d =
      Decomposition::rcb(comm(), domain, std::vector<Vec3>(p.position.begin(), p.position.end()));
  migrate(comm(), plan_migration(comm(), d, p), p);
  REQUIRE(p.n_local > 0);
  const MigrationPlan plan = plan_migration(comm(), d, p); // empty: all are home
  HistoryRecords rec(1);
  rec.add(p.id[0], 12, std::vector<double>{1.0});
  CHECK_THROWS_AS(migrate(comm(), plan, p, {&rec}), chute::InternalError);
  CHECK(comm().sum(std::uint64_t{p.n_local}) == 400); // nothing moved or lost
}
