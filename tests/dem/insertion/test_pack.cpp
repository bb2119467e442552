#include "tests/dem/insertion/helpers.h"

#include "dem/insertion/pack.h"
#include "dem/insertion/size_distribution.h"

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace chute::dem;
using chute::dem::testing::error_key;
using chute::dem::testing::input_error;
using chute::dem::testing::overlapping_pairs;

namespace {

constexpr double rho = 2500.0;

PackInsertion cube_pack(double side, std::uint64_t count, std::vector<SizeClass> sizes) {
  PackInsertion p;
  p.species = 1;
  p.sizes = std::move(sizes);
  p.region = {{0.0, 0.0, 0.0}, {side, side, side}};
  p.count = count;
  p.velocity = {0.0, -1.5, 0.25};
  return p;
}

/// Every particle from `first` on lies wholly inside `box`.
bool all_inside(const ParticleStore& s, std::size_t first, const Box& box) {
  for (std::size_t i = first; i < s.size(); ++i) {
    const Vec3& x = s.position[i];
    const double R = s.radius[i];
    if (x.x - R < box.lo.x || x.x + R > box.hi.x || x.y - R < box.lo.y || x.y + R > box.hi.y ||
        x.z - R < box.lo.z || x.z + R > box.hi.z)
      return false;
  }
  return true;
}

double volume_fraction(const ParticleStore& s, const Box& box) {
  double v = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i)
    v += sphere_volume(s.radius[i]);
  const Vec3 e = box.hi - box.lo;
  return v / (e.x * e.y * e.z);
}

} // namespace

TEST_SUITE("dem.insertion.pack") {

  TEST_CASE("a pack has count spheres, inside the region, none overlapping") {
    // 3 classes at a volume fraction near 0.25, well below the RSA jamming limit.
    const auto pack = cube_pack(0.16, 2500, {{3e-3, 0.3}, {5e-3, 0.3}, {7e-3, 0.4}});
    ParticleStore s;
    ParticleId next = 100;
    std::mt19937_64 rng(1);
    CHECK(insert_pack(s, pack, rho, next, rng, "dem.packs[0]") == 2500);
    REQUIRE(s.size() == 2500);
    CHECK(s.n_local == 2500);
    CHECK(next == 2600);
    CHECK(all_inside(s, 0, pack.region));
    CHECK(overlapping_pairs(s) == 0);
    for (std::size_t i = 0; i < s.size(); ++i) {
      CAPTURE(i);
      CHECK(s.id[i] == 100 + i);
      CHECK(s.species[i] == 1);
      CHECK(s.mass[i] ==
            doctest::Approx(rho * 4.0 / 3.0 * 3.141592653589793 * std::pow(s.radius[i], 3))
                .epsilon(1e-14));
      CHECK(s.velocity[i] == pack.velocity);
      CHECK(s.angular_velocity[i] == Vec3{});
    }
  }

  TEST_CASE("a monosized pack reaches a volume fraction of 0.30") {
    // Random sequential addition of equal spheres jams at 0.3841 (Torquato, Uche & Stillinger,
    // Phys. Rev. E 74 (2006) 061308); walls lower it a little. 0.30 must be reachable.
    const double R = 5e-3, side = 0.12;
    const double n = 0.30 * side * side * side / sphere_volume(R);
    const auto pack = cube_pack(side, static_cast<std::uint64_t>(n), {{R, 1.0}});
    ParticleStore s;
    ParticleId next = 0;
    std::mt19937_64 rng(3);
    insert_pack(s, pack, rho, next, rng, "p");
    CHECK(volume_fraction(s, pack.region) == doctest::Approx(0.30).epsilon(0.01));
    CHECK(overlapping_pairs(s) == 0);
  }

  TEST_CASE("a pack keeps clear of particles already in the store") {
    ParticleStore s;
    // A boulder larger than any new sphere in the middle, one small sphere near a corner and one
    // outside the region that reaches into it.
    s.add_local(0, 0, 0.03, 1.0, {0.05, 0.05, 0.05});
    s.add_local(1, 0, 4e-3, 1.0, {0.01, 0.01, 0.01});
    s.add_local(2, 0, 6e-3, 1.0, {0.05, 0.05, 0.102});
    const auto pack = cube_pack(0.1, 800, {{3e-3, 0.5}, {4e-3, 0.5}});
    ParticleId next = 3;
    std::mt19937_64 rng(11);
    insert_pack(s, pack, rho, next, rng, "p");
    REQUIRE(s.size() == 803);
    CHECK(all_inside(s, 3, pack.region));
    CHECK(overlapping_pairs(s) == 0);
  }

  TEST_CASE("the same seed gives the same pack, another seed another") {
    const auto pack = cube_pack(0.1, 500, {{3e-3, 0.5}, {5e-3, 0.5}});
    const auto make = [&](std::uint64_t seed) {
      ParticleStore s;
      ParticleId next = 0;
      std::mt19937_64 rng(seed);
      insert_pack(s, pack, rho, next, rng, "p");
      return s;
    };
    const ParticleStore a = make(5), b = make(5), c = make(6);
    CHECK(a.position == b.position);
    CHECK(a.radius == b.radius);
    std::size_t same = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      same += a.position[i] == c.position[i] ? 1U : 0U;
    CHECK(same == 0);
  }

  TEST_CASE("a 20k-sphere pack reproduces the mass fractions within 4 standard deviations") {
    const std::vector<SizeClass> classes{{2e-3, 0.2}, {4e-3, 0.3}, {6e-3, 0.5}};
    const SizeSampler sampler(classes, "s");
    // 20000 spheres at a volume fraction of 0.15.
    const double side = std::cbrt(20000.0 * sampler.mean_volume() / 0.15);
    const auto pack = cube_pack(side, 20000, classes);
    ParticleStore s;
    ParticleId next = 0;
    std::mt19937_64 rng(2024);
    insert_pack(s, pack, rho, next, rng, "p");
    REQUIRE(s.size() == 20000);
    CHECK(all_inside(s, 0, pack.region));
    std::array<double, 3> mass = {0, 0, 0};
    double total = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      for (std::size_t k = 0; k < 3; ++k)
        if (s.radius[i] == classes[k].radius)
          mass[k] += s.mass[i];
      total += s.mass[i];
    }
    CHECK(mass[0] + mass[1] + mass[2] == doctest::Approx(total).epsilon(1e-12));
    // Delta-method standard deviation of a mass fraction, as in test_size_distribution.cpp.
    double mu = 0.0;
    for (std::size_t j = 0; j < 3; ++j)
      mu += sampler.number_fraction(j) * sphere_volume(classes[j].radius);
    for (std::size_t k = 0; k < 3; ++k) {
      double var = 0.0;
      for (std::size_t j = 0; j < 3; ++j) {
        const double g = sphere_volume(classes[j].radius) / mu *
                         ((j == k ? 1.0 : 0.0) - classes[k].mass_fraction);
        var += sampler.number_fraction(j) * g * g;
      }
      CAPTURE(k);
      CHECK(std::abs(mass[k] / total - classes[k].mass_fraction) < 4.0 * std::sqrt(var / 20000.0));
    }
  }

  TEST_CASE("more spheres than a loose pack holds is an InputError on count") {
    // A volume fraction of 0.45 is above the RSA jamming limit 0.384.
    const double R = 5e-3, side = 0.08;
    const auto n = static_cast<std::uint64_t>(0.45 * side * side * side / sphere_volume(R));
    const auto pack = cube_pack(side, n, {{R, 1.0}});
    ParticleStore s;
    s.add_local(0, 0, 1e-3, 1.0, {1.0, 1.0, 1.0});
    ParticleId next = 1;
    std::mt19937_64 rng(9);
    const auto e = input_error([&] { insert_pack(s, pack, rho, next, rng, "dem.packs[2]"); });
    REQUIRE(e);
    CHECK(e->key() == "dem.packs[2].count");
    CHECK(chute::dem::testing::contains(e->detail(), "spheres do not fit: placed"));
    CHECK(chute::dem::testing::contains(e->detail(), "0.3-0.38"));
    // Nothing was added.
    CHECK(s.size() == 1);
    CHECK(next == 1);

    // A hopeless count fails at once.
    const auto huge = cube_pack(side, 100 * n, {{R, 1.0}});
    const auto hopeless = input_error([&] { insert_pack(s, huge, rho, next, rng, "q"); });
    REQUIRE(hopeless);
    CHECK(hopeless->key() == "q.count");
    // 100 times a 0.45 pack (rounded down to whole spheres): a volume fraction just under 45.
    CHECK(chute::dem::testing::contains(hopeless->detail(),
                                        "would fill the region to a volume fraction of 44.99"));
    // The count a loose pack holds: 0.35 of the region over one sphere's volume.
    const auto holds = static_cast<std::uint64_t>(0.35 * side * side * side / sphere_volume(R));
    CHECK(chute::dem::testing::contains(hopeless->detail(),
                                        "at most about " + std::to_string(holds) + " spheres"));
  }

  TEST_CASE("bad pack fields name the field") {
    ParticleStore s;
    ParticleId next = 0;
    std::mt19937_64 rng(1);
    const auto key_of = [&](const PackInsertion& p, double density = rho) {
      return error_key([&] { insert_pack(s, p, density, next, rng, "dem.packs[0]"); });
    };
    const auto good = cube_pack(0.1, 10, {{5e-3, 1.0}});
    CHECK(key_of(good).empty());
    auto p = good;
    p.count = 0;
    CHECK(key_of(p) == "dem.packs[0].count");
    p = good;
    p.region.hi.y = -1.0;
    CHECK(key_of(p) == "dem.packs[0].region");
    p = good;
    p.region.hi.z = 8e-3; // thinner than one diameter
    CHECK(key_of(p) == "dem.packs[0].region");
    p = good;
    p.sizes = {{5e-3, 0.7}};
    CHECK(key_of(p) == "dem.packs[0].sizes");
    p = good;
    p.velocity.x = std::nan("");
    CHECK(key_of(p) == "dem.packs[0].velocity");
    CHECK(key_of(good, 0.0) == "dem.packs[0].species");
    // Wider than the largest domain (1 km): a 1e300 m side overflowed the placement grid's cell
    // count (SIGSEGV, issue 17 corpus); 2 km is refused by the same check, 1 km is not.
    p = good;
    p.region.hi.x = 1e300;
    CHECK(key_of(p) == "dem.packs[0].region");
    p.region.hi.x = 2000.0;
    CHECK(key_of(p) == "dem.packs[0].region");
    p.region.hi.x = 1000.0;
    CHECK(key_of(p).empty());
  }
}
