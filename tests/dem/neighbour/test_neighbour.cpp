// Neighbour search without physics (docs/dem/neighbour-search.md): linked cells and the Verlet pair
// list against a brute-force all-pairs list, ghosts, history carried across rebuilds, the skin/2
// rebuild criterion, cell ordering and edge cases.

#include "core/errors.h"
#include "dem/neighbour/linked_cells.h"
#include "dem/neighbour/pair_list.h"
#include "dem/particles.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numbers>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

using namespace chute::dem;

namespace {

using IdPair = std::pair<ParticleId, ParticleId>;

struct Cloud {
  Vec3 lo;
  Vec3 hi;
  double r_min = 0.01;
  double r_max = 0.01;
};

/// Appends n particles (owned or ghosts) uniformly in a box with radii uniform in [r_min, r_max]
/// and ids taken from `ids` (so ids and store indices are unrelated).
void scatter(ParticleStore& p, std::size_t n, const Cloud& c, std::mt19937_64& rng,
             std::vector<ParticleId>& ids, bool ghosts) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 x{c.lo.x + (c.hi.x - c.lo.x) * u(rng), c.lo.y + (c.hi.y - c.lo.y) * u(rng),
                 c.lo.z + (c.hi.z - c.lo.z) * u(rng)};
    const double R = c.r_min + (c.r_max - c.r_min) * u(rng);
    const ParticleId id = ids.back();
    ids.pop_back();
    if (ghosts)
      p.add_ghost(id, 0, R, 1.0, x, {}, {}, 0.0);
    else
      p.add_local(id, 0, R, 1.0, x);
  }
}

/// Shuffled unique ids 3, 10, 17, ... (7 k + 3).
std::vector<ParticleId> shuffled_ids(std::size_t n, std::mt19937_64& rng) {
  std::vector<ParticleId> ids(n);
  for (std::size_t k = 0; k < n; ++k)
    ids[k] = 7 * k + 3;
  std::shuffle(ids.begin(), ids.end(), rng);
  return ids;
}

ParticleStore random_store(std::size_t n_owned, const Cloud& owned, std::size_t n_ghost,
                           const Cloud& ghost, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto ids = shuffled_ids(n_owned + n_ghost, rng);
  ParticleStore p;
  scatter(p, n_owned, owned, rng, ids, false);
  scatter(p, n_ghost, ghost, rng, ids, true);
  return p;
}

double dist2(const ParticleStore& p, std::size_t i, std::size_t j) {
  const Vec3 d = p.position[i] - p.position[j];
  return d.x * d.x + d.y * d.y + d.z * d.z;
}

/// Every pair with r <= f_c (R_i + R_j) + skin, not ghost-ghost, not the same id, as sorted ids.
std::vector<IdPair> brute_force(const ParticleStore& p, double fc, double skin) {
  std::vector<IdPair> out;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      if (i >= p.n_local && j >= p.n_local)
        continue;
      if (p.id[i] == p.id[j])
        continue;
      const double cut = fc * (p.radius[i] + p.radius[j]) + skin;
      if (dist2(p, i, j) <= cut * cut)
        out.emplace_back(std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j]));
    }
  std::sort(out.begin(), out.end());
  return out;
}

/// The list as sorted id pairs; checks every entry's invariants on the way.
std::vector<IdPair> listed(const PairList& list, const ParticleStore& p) {
  std::vector<IdPair> out;
  std::size_t bad_order = 0;
  std::size_t bad_ids = 0;
  std::size_t ghost_ghost = 0;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::size_t i = list.first(k);
    const std::size_t j = list.second(k);
    REQUIRE(i < p.size());
    REQUIRE(j < p.size());
    bad_order += p.id[i] < p.id[j] ? 0U : 1U;
    bad_ids += (list.first_id(k) == p.id[i] && list.second_id(k) == p.id[j]) ? 0U : 1U;
    ghost_ghost += (i >= p.n_local && j >= p.n_local) ? 1U : 0U;
    out.emplace_back(p.id[i], p.id[j]);
  }
  CHECK(bad_order == 0);
  CHECK(bad_ids == 0);
  CHECK(ghost_ghost == 0);
  std::sort(out.begin(), out.end());
  CHECK(std::adjacent_find(out.begin(), out.end()) == out.end()); // each pair once
  return out;
}

void check_against_brute_force(const ParticleStore& p, double fc, double skin) {
  PairList list(0);
  list.build(p, fc, skin);
  const auto expected = brute_force(p, fc, skin);
  const auto got = listed(list, p);
  CHECK(got.size() == expected.size());
  CHECK(got == expected);
}

/// Probability that two points uniform in a cube of side L are within t L (t <= 1): the
/// integral of the cube's autocorrelation (1 - |x|)(1 - |y|)(1 - |z|) over the ball of radius t.
double cube_pair_probability(double t) {
  const double pi = std::numbers::pi;
  return 4.0 * pi / 3.0 * t * t * t - 1.5 * pi * t * t * t * t + 1.6 * std::pow(t, 5) -
         std::pow(t, 6) / 6.0;
}

/// What a pair held before a rebuild.
struct Saved {
  bool active = false;
  std::array<double, 3> h{};
};

/// Distinct, exactly representable history for pair (a, b) (ids < 2^20).
std::array<double, 3> pattern(ParticleId a, ParticleId b) {
  const double v = static_cast<double>(a) * 1048576.0 + static_cast<double>(b);
  return {v, -v, 0.125 * v};
}

/// Fills the history of every pair with pattern() and marks active those with (a + b) % 3 != 0.
std::map<IdPair, Saved> fill_history(PairList& list) {
  std::map<IdPair, Saved> saved;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const ParticleId a = list.first_id(k);
    const ParticleId b = list.second_id(k);
    const auto h = pattern(a, b);
    std::copy(h.begin(), h.end(), list.history(k));
    const bool on = (a + b) % 3 != 0;
    list.set_active(k, on);
    saved[{a, b}] = {on, h};
  }
  return saved;
}

struct CarryCount {
  std::size_t carried = 0;        ///< active and still in range: history kept
  std::size_t dropped_active = 0; ///< active before but now beyond f_c (R_i + R_j): lost
  std::size_t wrong = 0;          ///< entries whose history or flag is not the expected one
};

/// Checks the rule: history kept iff the pair was active and is now within f_c (R_i + R_j).
CarryCount check_carry(const PairList& list, const ParticleStore& p, double fc,
                       const std::map<IdPair, Saved>& saved) {
  CarryCount c;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::size_t i = list.first(k);
    const std::size_t j = list.second(k);
    const auto it = saved.find({p.id[i], p.id[j]});
    const bool was_active = it != saved.end() && it->second.active;
    const double reach = fc * (p.radius[i] + p.radius[j]);
    const bool close = dist2(p, i, j) < reach * reach;
    const bool keep = was_active && close;
    c.carried += keep ? 1U : 0U;
    c.dropped_active += (was_active && !close) ? 1U : 0U;
    const double* h = list.history(k);
    bool ok = list.is_active(k) == keep;
    for (std::size_t m = 0; m < 3; ++m)
      ok = ok && h[m] == (keep ? it->second.h[m] : 0.0);
    c.wrong += ok ? 0U : 1U;
  }
  CHECK(list.active_count() == c.carried);
  return c;
}

} // namespace

TEST_CASE("pair list equals brute force: monodisperse random particles") {
  // 3000 spheres of R = 10 mm in a 0.5 m cube; cut-off 2R + skin = 24 mm.
  const double L = 0.5;
  const double R = 0.01;
  const double skin = 0.004;
  const std::size_t n = 3000;
  const ParticleStore p = random_store(n, {{0, 0, 0}, {L, L, L}, R, R}, 0, {}, 11);
  PairList list(0);
  list.build(p, 1.0, skin);
  const auto expected = brute_force(p, 1.0, skin);
  const auto got = listed(list, p);
  CHECK(got == expected);

  // The count agrees with the analytic pair probability of a uniform cube (a check that the
  // brute force itself is right): E = n (n - 1)/2 · P(r <= r_c) ≈ 1970. Pairs sharing a particle
  // are correlated: Var ≈ E (1 + 2 n P) ≈ (84)², so 15 % is about 3.5 standard deviations.
  const double E =
      0.5 * static_cast<double>(n * (n - 1)) * cube_pair_probability((2 * R + skin) / L);
  CHECK(static_cast<double>(got.size()) == doctest::Approx(E).epsilon(0.15));
}

TEST_CASE("pair list equals brute force: polydisperse random particles") {
  // Radii 2..20 mm (10:1), f_c = 1.1 (a ranged model): the cell edge must cover the largest
  // pair cut-off 1.1 · 40 mm + skin, or large-large pairs are lost.
  const double skin = 0.001;
  const double fc = 1.1;
  const ParticleStore p = random_store(5000, {{0, 0, 0}, {0.4, 0.4, 0.4}, 0.002, 0.02}, 0, {}, 12);
  PairList list(0);
  list.build(p, fc, skin);
  const auto expected = brute_force(p, fc, skin);
  CHECK(expected.size() > 5000);
  CHECK(listed(list, p) == expected);

  const double cutoff = largest_cutoff(p, fc, skin);
  CHECK(cutoff <= fc * 0.04 + skin);
  CHECK(cutoff > fc * 0.0399 + skin);
  const Vec3 e = list.cells().edge();
  CHECK(e.x >= cutoff);
  CHECK(e.y >= cutoff);
  CHECK(e.z >= cutoff);
  // Some listed pairs are further apart than any small-small cut-off could reach.
  std::size_t far = 0;
  for (std::size_t k = 0; k < list.size(); ++k)
    far += dist2(p, list.first(k), list.second(k)) > 0.03 * 0.03 ? 1U : 0U;
  CHECK(far > 0);
}

TEST_CASE("ghosts: owned-ghost pairs included once, ghost-ghost excluded") {
  // Owned particles in a 0.3 m cube, ghosts in a 0.06 m slab beyond x = 0.3 (a neighbour rank's
  // halo), denser than the owned region so ghost-ghost pairs in range certainly exist.
  const double skin = 0.003;
  const ParticleStore p = random_store(1500, {{0, 0, 0}, {0.3, 0.3, 0.3}, 0.008, 0.012}, 800,
                                       {{0.3, 0, 0}, {0.36, 0.3, 0.3}, 0.008, 0.012}, 13);
  PairList list(0);
  list.build(p, 1.0, skin);
  const auto got = listed(list, p); // checks: no ghost-ghost entry, each pair once
  CHECK(got == brute_force(p, 1.0, skin));

  std::size_t owned_ghost = 0;
  std::size_t ghost_first = 0;
  for (std::size_t k = 0; k < list.size(); ++k) {
    owned_ghost += (list.second(k) >= p.n_local || list.first(k) >= p.n_local) ? 1U : 0U;
    ghost_first += list.first(k) >= p.n_local ? 1U : 0U;
  }
  std::size_t ghost_ghost_in_range = 0;
  for (std::size_t i = p.n_local; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double cut = p.radius[i] + p.radius[j] + skin;
      ghost_ghost_in_range += dist2(p, i, j) <= cut * cut ? 1U : 0U;
    }
  CHECK(owned_ghost > 0);
  CHECK(ghost_first > 0);            // id ordering, not owned-first, decides the orientation
  CHECK(ghost_ghost_in_range > 100); // the exclusion above is not vacuous
}

TEST_CASE("ghosts: history of owned-ghost pairs survives the halo being rebuilt in a new order") {
  // The halo exchange drops and re-creates the ghosts at every rebuild, in any order; the
  // history stays with the (id, id) pair.
  const double skin = 0.003;
  ParticleStore p = random_store(1500, {{0, 0, 0}, {0.3, 0.3, 0.3}, 0.008, 0.012}, 800,
                                 {{0.3, 0, 0}, {0.36, 0.3, 0.3}, 0.008, 0.012}, 23);
  PairList list(3);
  list.build(p, 1.0, skin);
  const auto saved = fill_history(list);

  ParticleStore ghosts = p;
  p.clear_ghosts();
  for (std::size_t g = ghosts.size(); g-- > ghosts.n_local;)
    p.add_ghost(ghosts.id[g], 0, ghosts.radius[g], 1.0, ghosts.position[g], {}, {}, 0.0);
  REQUIRE(p.id[p.n_local] == ghosts.id.back());
  list.build(p, 1.0, skin);
  const CarryCount c = check_carry(list, p, 1.0, saved);
  CHECK(c.wrong == 0);
  std::size_t ghost_carried = 0;
  for (std::size_t k = 0; k < list.size(); ++k)
    ghost_carried +=
        (list.is_active(k) && (list.first(k) >= p.n_local || list.second(k) >= p.n_local)) ? 1U
                                                                                           : 0U;
  CHECK(ghost_carried > 20);
}

TEST_CASE("history is carried across rebuilds by global id") {
  const double fc = 1.0;
  const double skin = 0.004;
  ParticleStore p = random_store(2000, {{0, 0, 0}, {0.3, 0.3, 0.3}, 0.01, 0.02}, 0, {}, 14);
  PairList list(3);
  list.build(p, fc, skin);
  REQUIRE(list.size() > 1000);
  CHECK(list.active_count() == 0); // a fresh list holds no state
  for (std::size_t k = 0; k < list.size(); ++k)
    for (std::size_t m = 0; m < 3; ++m)
      REQUIRE(list.history(k)[m] == 0.0);
  auto saved = fill_history(list);

  SUBCASE("rebuild in place: active pairs in range keep it, inactive and skin-only pairs lose it") {
    list.build(p, fc, skin);
    const CarryCount c = check_carry(list, p, fc, saved);
    CHECK(c.wrong == 0);
    CHECK(c.carried > 300);
    CHECK(c.dropped_active > 0); // active but only within the skin: dropped
    // A second rebuild without a force pass in between keeps the carried state.
    std::map<IdPair, Saved> now;
    for (std::size_t k = 0; k < list.size(); ++k)
      now[{list.first_id(k), list.second_id(k)}] = {list.is_active(k),
                                                    pattern(list.first_id(k), list.second_id(k))};
    list.build(p, fc, skin);
    CHECK(check_carry(list, p, fc, now).wrong == 0);
  }

  SUBCASE("after permute_local(cell_order(...)) reorders the store") {
    const auto order = cell_order(p, largest_cutoff(p, fc, skin));
    std::size_t moved = 0;
    for (std::size_t k = 0; k < order.size(); ++k)
      moved += order[k] != k ? 1U : 0U;
    REQUIRE(moved > 1000);
    p.permute_local(order);
    list.build(p, fc, skin);
    const CarryCount c = check_carry(list, p, fc, saved);
    CHECK(c.wrong == 0);
    CHECK(c.carried > 300);
    CHECK(listed(list, p) == brute_force(p, fc, skin));
  }

  SUBCASE("after every particle was removed, with contacts active (a plate rig drained clean)") {
    REQUIRE(list.active_count() > 0);
    while (p.n_local > 0)
      p.remove_local(p.n_local - 1);
    list.build(p, fc, skin);
    CHECK(list.size() == 0);
    CHECK(list.active_count() == 0);
    p.add_local(1, 0, 0.01, 1.0, {0.1, 0.1, 0.1});
    p.add_local(2, 0, 0.01, 1.0, {0.1, 0.1, 0.115});
    list.build(p, fc, skin);
    CHECK(list.size() == 1);
    CHECK_FALSE(list.is_active(0));
  }

  SUBCASE("after particles were removed") {
    std::mt19937_64 rng(5);
    std::vector<ParticleId> removed;
    for (int r = 0; r < 300; ++r) {
      const std::size_t i = std::uniform_int_distribution<std::size_t>(0, p.n_local - 1)(rng);
      removed.push_back(p.id[i]);
      p.remove_local(i);
    }
    list.build(p, fc, skin);
    const CarryCount c = check_carry(list, p, fc, saved);
    CHECK(c.wrong == 0);
    CHECK(c.carried > 200);
    std::size_t stale = 0;
    for (std::size_t k = 0; k < list.size(); ++k)
      stale +=
          static_cast<std::size_t>(std::count(removed.begin(), removed.end(), list.first_id(k)) +
                                   std::count(removed.begin(), removed.end(), list.second_id(k)));
    CHECK(stale == 0);
    CHECK(listed(list, p) == brute_force(p, fc, skin));
  }

  SUBCASE("pairs that moved out of range or were marked inactive lose it") {
    // Take active pairs in contact with no particle in common; pull the second particle of the
    // first ten far away and push that of the next ten to just beyond contact (still inside the
    // list cut-off).
    std::vector<std::size_t> far;
    std::vector<std::size_t> near;
    std::vector<std::size_t> used;
    for (std::size_t k = 0; k < list.size() && near.size() < 10; ++k) {
      const std::size_t i = list.first(k);
      const std::size_t j = list.second(k);
      const double reach = p.radius[i] + p.radius[j];
      if (!list.is_active(k) || dist2(p, i, j) >= reach * reach ||
          std::count(used.begin(), used.end(), i) + std::count(used.begin(), used.end(), j) > 0)
        continue;
      used.push_back(i);
      used.push_back(j);
      (far.size() < 10 ? far : near).push_back(k);
    }
    REQUIRE(near.size() == 10);
    std::vector<IdPair> far_ids;
    std::vector<IdPair> near_ids;
    for (const std::size_t k : far) {
      far_ids.emplace_back(list.first_id(k), list.second_id(k));
      p.position[list.second(k)] += Vec3{5.0, 0.0, 0.0};
    }
    for (const std::size_t k : near) {
      const std::size_t i = list.first(k);
      const std::size_t j = list.second(k);
      near_ids.emplace_back(list.first_id(k), list.second_id(k));
      const Vec3 d = p.position[j] - p.position[i];
      const double target = p.radius[i] + p.radius[j] + 0.5 * skin;
      p.position[j] = p.position[i] + d * (target / std::sqrt(dist2(p, i, j)));
    }
    // And switch a few off as the force pass would (set twice: counted once).
    const std::size_t before = list.active_count();
    std::size_t switched = 0;
    for (std::size_t k = 0; k < list.size() && switched < 20; ++k)
      if (list.is_active(k)) {
        list.set_active(k, false);
        list.set_active(k, false);
        saved[{list.first_id(k), list.second_id(k)}].active = false;
        ++switched;
      }
    CHECK(list.active_count() == before - 20);

    list.build(p, fc, skin);
    const CarryCount c = check_carry(list, p, fc, saved);
    CHECK(c.wrong == 0);
    std::map<IdPair, std::size_t> index;
    for (std::size_t k = 0; k < list.size(); ++k)
      index[{list.first_id(k), list.second_id(k)}] = k;
    std::size_t far_present = 0;
    for (const auto& ids : far_ids)
      far_present += index.count(ids);
    CHECK(far_present == 0);
    std::size_t near_lost = 0;
    for (const auto& ids : near_ids) {
      const auto it = index.find(ids);
      if (it == index.end())
        continue;
      near_lost += !list.is_active(it->second) && list.history(it->second)[0] == 0.0 ? 1U : 0U;
    }
    CHECK(near_lost == 10); // still listed (within the skin), but inactive and zeroed
  }
}

TEST_CASE("needs_rebuild fires exactly when a particle moved more than skin/2") {
  // Dyadic numbers so that the displacement skin/2 is exact: skin = 0.5, R = 0.25.
  const double skin = 0.5;
  ParticleStore p;
  for (std::size_t i = 0; i < 10; ++i)
    p.add_local(100 - i, 0, 0.25, 1.0, {2.0 * static_cast<double>(i), 0.0, 0.0});
  PairList list(2);
  CHECK(list.needs_rebuild(p)); // never built
  list.build(p, 1.0, skin);
  CHECK_FALSE(list.needs_rebuild(p));

  p.position[3].x += 0.25; // exactly skin/2: not yet
  CHECK_FALSE(list.needs_rebuild(p));
  p.position[3].x += std::ldexp(1.0, -40); // just beyond
  CHECK(list.needs_rebuild(p));
  p.position[3].x = 6.0;
  CHECK_FALSE(list.needs_rebuild(p));

  const Vec3 diagonal = Vec3{1.0, 1.0, 1.0} / std::sqrt(3.0);
  p.position[7] += 0.49 * skin * diagonal;
  CHECK_FALSE(list.needs_rebuild(p));
  p.position[7] += 0.02 * skin * diagonal;
  CHECK(list.needs_rebuild(p));
  p.position[7] = {14.0, 0.0, 0.0};
  CHECK_FALSE(list.needs_rebuild(p));

  // Count changes.
  p.add_ghost(500, 0, 0.25, 1.0, {30.0, 0.0, 0.0}, {}, {}, 0.0);
  CHECK(list.needs_rebuild(p));
  p.clear_ghosts();
  CHECK_FALSE(list.needs_rebuild(p));
  p.remove_local(4);
  CHECK(list.needs_rebuild(p));
  list.build(p, 1.0, skin);
  CHECK_FALSE(list.needs_rebuild(p));
}

TEST_CASE("the skin/2 criterion never misses a contact, and is tight") {
  // Every particle moves by less than skin/2: no rebuild is asked for, and every pair within
  // interaction range at the new positions is already in the list.
  const double fc = 1.05;
  const double skin = 0.004;
  ParticleStore p = random_store(2000, {{0, 0, 0}, {0.3, 0.3, 0.3}, 0.008, 0.016}, 300,
                                 {{0.3, 0, 0}, {0.33, 0.3, 0.3}, 0.008, 0.016}, 15);
  PairList list(0);
  list.build(p, fc, skin);
  std::mt19937_64 rng(6);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 0.4999 * skin);
  for (std::size_t i = 0; i < p.size(); ++i) { // ghosts move too (their owner checks them)
    const Vec3 d{g(rng), g(rng), g(rng)};
    p.position[i] += d * (u(rng) / norm(d));
  }
  CHECK_FALSE(list.needs_rebuild(p));
  const auto have = listed(list, p);
  const auto need = brute_force(p, fc, 0.0);
  REQUIRE(need.size() > 500);
  CHECK(std::includes(have.begin(), have.end(), need.begin(), need.end()));

  // Tight: two spheres (R = 1) a hair beyond the list cut-off each move a hair more than skin/2
  // towards the other and end up overlapping although the list does not hold them.
  ParticleStore q;
  const double s = 0.5;
  q.add_local(1, 0, 1.0, 1.0, {0.0, 0.0, 0.0});
  q.add_local(2, 0, 1.0, 1.0, {2.0 + s + 1e-6, 0.0, 0.0});
  PairList two(0);
  two.build(q, 1.0, s);
  CHECK(two.size() == 0);
  q.position[0].x += 0.5 * s + 1e-6;
  q.position[1].x -= 0.5 * s + 1e-6;
  CHECK(q.position[1].x - q.position[0].x < 2.0); // overlapping
  CHECK(two.needs_rebuild(q));
}

TEST_CASE("cell_order is a permutation of the owned particles that groups them by cell") {
  ParticleStore p = random_store(3000, {{-1, 0, 2}, {1, 0.5, 2.7}, 0.01, 0.02}, 100,
                                 {{1, 0, 2}, {1.05, 0.5, 2.7}, 0.01, 0.02}, 16);
  const double h = 0.05;
  const auto order = cell_order(p, h);
  REQUIRE(order.size() == p.n_local);
  auto sorted = order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::size_t> iota(p.n_local);
  std::iota(iota.begin(), iota.end(), std::size_t{0});
  CHECK(sorted == iota);

  // Grouped: the cell key never decreases along the order, and each particle lies inside the
  // box of the cell it is filed under; every edge is at least the cell size.
  LinkedCells cells;
  cells.build(p, p.n_local, h);
  const Vec3 e = cells.edge();
  CHECK(e.x >= h);
  CHECK(e.y >= h);
  CHECK(e.z >= h);
  const Vec3 o = cells.origin();
  std::size_t decreasing = 0;
  std::size_t outside = 0;
  const double tol = 1e-12;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const Vec3 x = p.position[order[k]];
    if (k > 0 && cells.key_of(x) < cells.key_of(p.position[order[k - 1]]))
      ++decreasing;
    const auto c = cells.coords(cells.key_of(x));
    const std::array<double, 3> xs{x.x - o.x, x.y - o.y, x.z - o.z};
    const std::array<double, 3> es{e.x, e.y, e.z};
    for (std::size_t a = 0; a < 3; ++a) {
      const double lo = es[a] * c[a];
      const bool last = c[a] + 1 == cells.dims()[a];
      outside += (xs[a] < lo - tol || (!last && xs[a] > lo + es[a] + tol)) ? 1U : 0U;
    }
  }
  CHECK(decreasing == 0);
  CHECK(outside == 0);
  CHECK(cells.occupied_count() > 100);

  // Reordering keeps the ghosts where they are and the pair set unchanged.
  const std::vector<ParticleId> ghost_ids(p.id.begin() + static_cast<std::ptrdiff_t>(p.n_local),
                                          p.id.end());
  const auto before = brute_force(p, 1.0, 0.002);
  p.permute_local(order);
  CHECK(std::equal(ghost_ids.begin(), ghost_ids.end(),
                   p.id.begin() + static_cast<std::ptrdiff_t>(p.n_local)));
  check_against_brute_force(p, 1.0, 0.002);
  CHECK(brute_force(p, 1.0, 0.002) == before);
}

TEST_CASE("cell_order keeps tight clusters contiguous") {
  // 27 clusters (radius 10 mm) on a 1 m lattice, particles added in shuffled order; cells of
  // 0.35 m cannot split a cluster, so each must come out as one block.
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-0.01, 0.01);
  std::vector<std::size_t> cluster;
  for (std::size_t c = 0; c < 27; ++c)
    for (int k = 0; k < 20; ++k)
      cluster.push_back(c);
  std::shuffle(cluster.begin(), cluster.end(), rng);
  ParticleStore p;
  for (std::size_t k = 0; k < cluster.size(); ++k) {
    const std::size_t c = cluster[k];
    const std::size_t cx = c % 3, cy = (c / 3) % 3, cz = c / 9; // the 3 x 3 x 3 grid's cell
    const Vec3 centre{static_cast<double>(cx), static_cast<double>(cy), static_cast<double>(cz)};
    p.add_local(k, 0, 0.001, 1.0, centre + Vec3{u(rng), u(rng), u(rng)});
  }
  const auto order = cell_order(p, 0.35);
  std::size_t changes = 0;
  for (std::size_t k = 1; k < order.size(); ++k)
    changes += cluster[order[k]] != cluster[order[k - 1]] ? 1U : 0U;
  CHECK(changes == 26);
}

TEST_CASE("edge cases: empty, single, one cell, flat, sparse, coincident, self image") {
  SUBCASE("0 and 1 particles") {
    ParticleStore p;
    PairList list(3);
    list.build(p, 1.0, 0.1);
    CHECK(list.size() == 0);
    CHECK(list.active_count() == 0);
    CHECK_FALSE(list.needs_rebuild(p));
    CHECK(cell_order(p, 0.1).empty());
    p.add_local(1, 0, 0.1, 1.0, {1.0, 2.0, 3.0});
    CHECK(list.needs_rebuild(p));
    list.build(p, 1.0, 0.1);
    CHECK(list.size() == 0);
    CHECK(cell_order(p, 0.1) == std::vector<std::size_t>{0});
  }

  SUBCASE("all particles in one cell: every pair") {
    // 60 spheres (R = 10 mm) in a 10 mm cube: the farthest two are sqrt(3) · 10 mm < 2R apart.
    const ParticleStore p =
        random_store(60, {{0, 0, 0}, {0.01, 0.01, 0.01}, 0.01, 0.01}, 0, {}, 18);
    PairList list(1);
    list.build(p, 1.0, 0.0);
    CHECK(list.size() == 60 * 59 / 2);
    CHECK(list.cells().occupied_count() == 1);
    listed(list, p);
  }

  SUBCASE("a very flat domain (one layer) and a line") {
    ParticleStore flat = random_store(3000, {{0, 0, 0}, {2, 2, 0}, 0.01, 0.03}, 0, {}, 19);
    check_against_brute_force(flat, 1.0, 0.005);
    PairList list(0);
    list.build(flat, 1.0, 0.005);
    CHECK(list.cells().dims()[2] == 1);
    const ParticleStore thin = random_store(3000, {{0, 0, 0}, {2, 2, 1e-9}, 0.01, 0.03}, 0, {}, 20);
    check_against_brute_force(thin, 1.0, 0.005);
    const ParticleStore line = random_store(1000, {{0, 0, 0}, {0, 0, 5}, 0.01, 0.01}, 0, {}, 21);
    check_against_brute_force(line, 1.0, 0.001);
  }

  SUBCASE("a sparse domain: two clusters 1 km apart and one stray particle far away") {
    std::mt19937_64 rng(22);
    auto ids = shuffled_ids(2001, rng);
    ParticleStore p;
    scatter(p, 1000, {{0, 0, 0}, {0.2, 0.2, 0.2}, 0.01, 0.01}, rng, ids, false);
    scatter(p, 1000, {{1000, 1000, 0}, {1000.2, 1000.2, 0.2}, 0.01, 0.01}, rng, ids, false);
    p.add_local(ids.back(), 0, 0.01, 1.0, {1e12, -1e12, 1e12});
    PairList list(0);
    list.build(p, 1.0, 0.002);
    CHECK(listed(list, p) == brute_force(p, 1.0, 0.002));
    CHECK(list.cells().occupied_count() <= p.size());
    CHECK(list.cells().dims()[0] <= LinkedCells::max_cells_per_axis);
  }

  SUBCASE("coincident particles and a particle's own periodic image") {
    ParticleStore p;
    p.add_local(9, 0, 0.01, 1.0, {0.5, 0.5, 0.5});
    p.add_local(4, 0, 0.01, 1.0, {0.5, 0.5, 0.5});               // same place: r = 0 is a pair
    p.add_ghost(9, 0, 0.01, 1.0, {0.51, 0.5, 0.5}, {}, {}, 0.0); // image of id 9: no self pair
    PairList list(0);
    list.build(p, 1.0, 0.0);
    REQUIRE(list.size() == 2); // (4, 9) and (4, image of 9): the same ids twice (doc: L >= 2 r_c)
    CHECK(brute_force(p, 1.0, 0.0).size() == 2);
    for (std::size_t k = 0; k < list.size(); ++k) {
      CHECK(list.first(k) == 1);
      CHECK(list.first_id(k) == 4);
      CHECK(list.second_id(k) == 9);
    }
    CHECK(list.second(0) != list.second(1));
  }
}

TEST_CASE("bad arguments and non-finite positions are refused") {
  ParticleStore p;
  p.add_local(1, 0, 0.1, 1.0, {0.0, 0.0, 0.0});
  p.add_local(2, 0, 0.1, 1.0, {0.1, 0.0, 0.0});
  PairList list(0);
  CHECK_THROWS_AS(list.build(p, 0.9, 0.1), chute::InternalError);
  CHECK_THROWS_AS(list.build(p, 1.0, -0.1), chute::InternalError);
  CHECK_THROWS_AS(list.build(p, 1.0, std::numeric_limits<double>::quiet_NaN()),
                  chute::InternalError);
  CHECK_THROWS_AS(cell_order(p, -1.0), chute::InternalError);
  p.position[1].y = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH_AS(list.build(p, 1.0, 0.1), doctest::Contains("particle id 2"),
                       chute::InternalError);
}
