#include "tests/dem/insertion/helpers.h"

#include "dem/insertion/pack.h"
#include "dem/insertion/stream.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace chute::dem;
using chute::dem::testing::contains;
using chute::dem::testing::error_key;
using chute::dem::testing::input_error;
using chute::dem::testing::overlapping_pairs;

namespace {

constexpr double rho = 3000.0;

/// A 0.2 m x 0.1 m rectangle in the plane y = 1 (normal −y), fed downward and sideways.
StreamInsertion chute_feed(double volume_fraction) {
  StreamInsertion s;
  s.species = 2;
  s.sizes = {{4e-3, 0.6}, {6e-3, 0.4}};
  s.centre = {0.0, 1.0, 0.0};
  s.half_u = {0.1, 0.0, 0.0};
  s.half_v = {0.0, 0.0, 0.05};
  s.velocity = {0.5, -2.0, 0.0};
  // Volume fraction = ṁ / (ρ |v·n| A_c), A_c = 4 (0.1 − R_max)(0.05 − R_max).
  const double area = 4.0 * (0.1 - 6e-3) * (0.05 - 6e-3);
  s.mass_flow_rate = volume_fraction * rho * 2.0 * area;
  s.start_time = 0.05;
  s.end_time = 0.35;
  return s;
}

double sphere_mass(double R) {
  return rho * sphere_volume(R);
}

/// Runs a stream with drift x += v dt between steps from t = 0 to t_end and checks, every step,
/// the mass due, the new particles' placement and velocity, and nothing outside [start, end).
void run_and_check(const StreamInsertion& st, double dt, double t_end, ParticleStore& store) {
  StreamInserter in(st, rho, "dem.streams[0]");
  std::mt19937_64 rng(42);
  ParticleId next = store.size();
  const double m_max = sphere_mass(in.sizes().largest_radius());
  const Vec3 n = in.flow_normal();
  const double vn = std::abs(dot(st.velocity, n));
  const double H = std::max(vn * dt, 4.0 * in.sizes().largest_radius());
  const std::size_t existing = store.size();
  const double u = std::sqrt(dot(st.half_u, st.half_u)), w = std::sqrt(dot(st.half_v, st.half_v));
  std::size_t bad_place = 0, bad_velocity = 0, bad_mass = 0, outside_window = 0;
  const auto steps = static_cast<std::size_t>(std::llround(t_end / dt));
  for (std::size_t k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    const std::size_t before = store.size();
    const std::size_t added = in.insert(store, t, dt, next, rng);
    if (store.size() != before + added)
      ++bad_mass;
    if (added > 0 && (t + dt <= st.start_time || t >= st.end_time))
      ++outside_window;
    // Rate exact to within one particle mass at every step.
    const double due =
        st.mass_flow_rate * std::clamp(t + dt - st.start_time, 0.0, st.end_time - st.start_time);
    if (std::abs(in.inserted_mass() - due) > m_max)
      ++bad_mass;
    for (std::size_t i = before; i < store.size(); ++i) {
      const Vec3 d = store.position[i] - st.centre;
      const double R = store.radius[i];
      const double depth = -dot(d, n); // upstream of the plane
      const double a = dot(d, st.half_u) / u, b = dot(d, st.half_v) / w;
      if (depth < R - 1e-12 || depth > R + H + 1e-12 || std::abs(a) > u - R + 1e-12 ||
          std::abs(b) > w - R + 1e-12)
        ++bad_place;
      if (!(store.velocity[i] == st.velocity) || !(store.angular_velocity[i] == Vec3{}) ||
          store.species[i] != st.species || store.id[i] != i)
        ++bad_velocity;
    }
    for (std::size_t i = 0; i < store.size(); ++i)
      store.position[i] += dt * store.velocity[i];
  }
  CHECK(bad_place == 0);
  CHECK(bad_velocity == 0);
  CHECK(bad_mass == 0);
  CHECK(outside_window == 0);
  double total = 0.0;
  for (std::size_t i = existing; i < store.size(); ++i)
    total += store.mass[i];
  CHECK(total == doctest::Approx(in.inserted_mass()).epsilon(1e-12));
  // At the end: ṁ (min(t_end, t_stop) − t_start) to within half the largest particle mass.
  const double t_stop = static_cast<double>(steps) * dt;
  CHECK(in.mass_due(t_stop) ==
        doctest::Approx(st.mass_flow_rate * (std::min(t_stop, st.end_time) - st.start_time))
            .epsilon(1e-12));
  CHECK(std::abs(in.inserted_mass() - in.mass_due(t_stop)) <= 0.5 * m_max);
}

} // namespace

TEST_SUITE("dem.insertion.stream") {

  TEST_CASE("a stream inserts rate x time, upstream, in the rectangle, without overlaps") {
    const auto st = chute_feed(0.15);
    ParticleStore store;
    run_and_check(st, 1e-4, 0.4, store);
    CHECK(store.size() > 3000);
    CHECK(overlapping_pairs(store) == 0);
  }

  TEST_CASE("a large step fills a slab |v.n| dt deep") {
    const auto st = chute_feed(0.15);
    ParticleStore store;
    run_and_check(st, 0.02, 0.4, store); // |v.n| dt = 4 cm > 4 R_max = 2.4 cm
    CHECK(overlapping_pairs(store) == 0);
  }

  TEST_CASE("a stream at a volume fraction of 0.29 still keeps its rate") {
    // Just below the 0.3 limit the constructor allows; random sequential addition jams at 0.384.
    auto st = chute_feed(0.29);
    st.sizes = {{5e-3, 1.0}};
    st.mass_flow_rate *= (0.1 - 5e-3) * (0.05 - 5e-3) / ((0.1 - 6e-3) * (0.05 - 6e-3));
    ParticleStore store;
    run_and_check(st, 2e-4, 0.2, store);
    CHECK(overlapping_pairs(store) == 0);
  }

  TEST_CASE("in batches of steps_per_batch steps a stream keeps its rate, slab and spacing") {
    // The run inserts every k-th step with k dt (dem/simulation_state.h): |v.n| = 2 m/s, dt =
    // 0.1 ms and R_max = 6 mm give 2 R_max / (|v.n| dt) = 60 steps, times 1 - 0.15 / 0.3 at a
    // volume fraction of 0.15: k = 30.
    auto st = chute_feed(0.15);
    st.sizes = {{6e-3, 1.0}};
    StreamInserter in(st, rho, "dem.streams[0]");
    const double dt = 1e-4;
    const std::uint64_t k = in.steps_per_batch(dt);
    CHECK(k == 30U);
    // Denser streams get shorter batches, down to one step at the limit; slow ones longer.
    CHECK(StreamInserter(chute_feed(0.29), rho, "s").steps_per_batch(dt) == 2U);
    CHECK(StreamInserter(chute_feed(0.01), rho, "s").steps_per_batch(dt) == 58U);
    const double batch = static_cast<double>(k) * dt;
    const double m = sphere_mass(6e-3);
    const Vec3 n = in.flow_normal();
    std::mt19937_64 rng(7);
    ParticleStore store;
    ParticleId next = 0;
    std::size_t bad_mass = 0, bad_depth = 0;
    double crossed = 0.0; // mass whose centre crossed the plane in [0.15 s, 0.30 s)
    std::vector<std::uint8_t> was_upstream;
    for (std::uint64_t step = 0; step < 4000; ++step) {
      const double t = static_cast<double>(step) * dt;
      if (step % k == 0) {
        const std::size_t before = store.size();
        in.insert(store, t, batch, next, rng);
        if (std::abs(in.inserted_mass() - in.mass_due(t + batch)) > 0.5 * m)
          ++bad_mass;
        for (std::size_t i = before; i < store.size(); ++i) {
          const double depth = -dot(store.position[i] - st.centre, n);
          bad_depth += depth < 6e-3 - 1e-12 || depth > 6e-3 + 4.0 * 6e-3 + 1e-12 ? 1U : 0U;
        }
        was_upstream.resize(store.size(), 1);
      }
      for (std::size_t i = 0; i < store.size(); ++i) {
        store.position[i] += dt * store.velocity[i];
        const bool upstream = dot(store.position[i] - st.centre, n) < 0.0;
        if (was_upstream[i] != 0 && !upstream) {
          was_upstream[i] = 0;
          crossed += t + dt >= 0.15 && t + dt < 0.30 ? store.mass[i] : 0.0;
        }
      }
    }
    CHECK(bad_mass == 0);
    CHECK(bad_depth == 0);
    CHECK(overlapping_pairs(store) == 0);
    CHECK(std::abs(in.inserted_mass() - in.mass_due(0.4)) <= 0.5 * m); // all in by the end
    // The spheres cross the rectangle as a steady stream at the rate, batches or not.
    CHECK(crossed == doctest::Approx(st.mass_flow_rate * 0.15).epsilon(0.03));
  }

  TEST_CASE("due() is insert()'s own test and leaves the random stream as insert() would") {
    const auto st = chute_feed(0.15);
    StreamInserter asked(st, rho, "dem.streams[0]"), plain(st, rho, "dem.streams[0]");
    std::mt19937_64 rng_a(3), rng_p(3);
    ParticleStore a, p;
    ParticleId next_a = 0, next_p = 0;
    std::size_t mismatched = 0, due_steps = 0;
    for (int step = 0; step < 2000; ++step) {
      const double t = 2e-4 * step;
      const bool due = asked.due(t, 2e-4, rng_a);
      due_steps += due ? 1U : 0U;
      const std::size_t added = asked.insert(a, t, 2e-4, next_a, rng_a);
      mismatched += (added > 0) != due ? 1U : 0U;
      plain.insert(p, t, 2e-4, next_p, rng_p);
      for (ParticleStore* q : {&a, &p})
        for (std::size_t i = 0; i < q->size(); ++i)
          q->position[i] += 2e-4 * q->velocity[i];
    }
    CHECK(mismatched == 0);
    CHECK(due_steps > 100);
    CHECK(due_steps < 2000); // steps with nothing due exist (a few spheres per step at most)
    REQUIRE(a.size() == p.size());
    for (std::size_t i = 0; i < a.size(); ++i)
      CHECK(a.position[i] == p.position[i]);
  }

  TEST_CASE("a stream keeps clear of particles already near the plane") {
    const auto st = chute_feed(0.15);
    ParticleStore store;
    // A boulder moving with the stream just behind the centre of the rectangle, and a sphere that
    // straddles the plane.
    store.add_local(0, 0, 0.02, 1.0, {0.0, 1.025, 0.0}, st.velocity);
    store.add_local(1, 0, 5e-3, 1.0, {0.05, 1.0, 0.02}, st.velocity);
    run_and_check(st, 1e-4, 0.12, store);
    CHECK(store.size() > 500);
    CHECK(overlapping_pairs(store) == 0);
  }

  TEST_CASE("a stream's mass fractions follow its size classes") {
    auto st = chute_feed(0.15);
    st.end_time = 1.0;
    StreamInserter in(st, rho, "s");
    ParticleStore store;
    ParticleId next = 0;
    std::mt19937_64 rng(8);
    for (int k = 0; k < 100; ++k) {
      in.insert(store, 0.01 * k, 0.01, next, rng);
      for (std::size_t i = 0; i < store.size(); ++i)
        store.position[i] += 0.01 * store.velocity[i];
    }
    double small = 0.0, total = 0.0;
    for (std::size_t i = 0; i < store.size(); ++i) {
      total += store.mass[i];
      small += store.radius[i] == 4e-3 ? store.mass[i] : 0.0;
    }
    // Delta-method standard deviation of the fraction for N spheres (two classes).
    const SizeSampler& s = in.sizes();
    const double m0 = sphere_volume(4e-3), m1 = sphere_volume(6e-3);
    const double p0 = s.number_fraction(0), p1 = s.number_fraction(1);
    const double mu = p0 * m0 + p1 * m1, f = 0.6;
    const double var = (p0 * std::pow(m0 / mu * (1 - f), 2) + p1 * std::pow(m1 / mu * f, 2)) /
                       static_cast<double>(store.size());
    CHECK(std::abs(small / total - f) < 4.0 * std::sqrt(var));
  }

  TEST_CASE("a slab blocked by particles that do not move is an InputError on the rate") {
    const auto st = chute_feed(0.15);
    ParticleStore store;
    // Fill the 2.4 cm slab behind the rectangle with a static pack at a volume fraction of 0.25.
    PackInsertion wall;
    wall.sizes = {{6e-3, 1.0}};
    wall.region = {{-0.1, 1.0, -0.05}, {0.1, 1.03, 0.05}};
    wall.count = static_cast<std::uint64_t>(0.25 * 0.2 * 0.03 * 0.1 / sphere_volume(6e-3));
    ParticleId next = 0;
    std::mt19937_64 rng(4);
    insert_pack(store, wall, rho, next, rng, "wall");
    StreamInserter in(st, rho, "dem.streams[3]");
    const auto e = input_error([&] {
      for (int k = 0; k < 4000; ++k)
        in.insert(store, 1e-4 * k, 1e-4, next, rng); // the pack never moves
    });
    REQUIRE(e);
    CHECK(e->key() == "dem.streams[3].mass_flow_rate");
    CHECK(contains(e->detail(), "do not fit"));
  }

  TEST_CASE("a rate too high for the rectangle and the speed is an InputError") {
    const auto st = chute_feed(0.5);
    const auto e = input_error([&] { StreamInserter(st, rho, "dem.streams[1]"); });
    REQUIRE(e);
    CHECK(e->key() == "dem.streams[1].mass_flow_rate");
    CHECK(contains(e->detail(), "kg/s"));
    CHECK(contains(e->detail(), "m/s"));
    CHECK(contains(e->detail(), "m^2"));
    CHECK(contains(e->detail(), "do not fit"));
  }

  TEST_CASE("bad stream fields name the field") {
    const auto key_of = [](const StreamInsertion& s, double density = rho) {
      return error_key([&] { StreamInserter(s, density, "dem.streams[0]"); });
    };
    const auto good = chute_feed(0.1);
    CHECK(key_of(good).empty());
    auto s = good;
    s.half_v = {};
    CHECK(key_of(s) == "dem.streams[0].half_v"); // zero area
    s = good;
    s.half_v = {0.2, 0.0, 0.0};
    CHECK(key_of(s) == "dem.streams[0].half_v"); // parallel sides
    s = good;
    s.half_v = {0.01, 0.0, 0.05};
    CHECK(key_of(s) == "dem.streams[0].half_v"); // not a rectangle
    s = good;
    s.half_u = {0.005, 0.0, 0.0};
    CHECK(key_of(s) == "dem.streams[0].half_u"); // narrower than a sphere
    s = good;
    s.velocity = {1.0, 0.0, 0.3};
    CHECK(key_of(s) == "dem.streams[0].velocity"); // in the plane
    s = good;
    s.mass_flow_rate = 0.0;
    CHECK(key_of(s) == "dem.streams[0].mass_flow_rate");
    s = good;
    s.mass_flow_rate = std::nan("");
    CHECK(key_of(s) == "dem.streams[0].mass_flow_rate");
    s = good;
    s.end_time = s.start_time;
    CHECK(key_of(s) == "dem.streams[0].end_time");
    s = good;
    s.start_time = -1.0;
    CHECK(key_of(s) == "dem.streams[0].start_time");
    s = good;
    s.sizes = {{-4e-3, 1.0}};
    CHECK(key_of(s) == "dem.streams[0].sizes[0].radius");
    s = good;
    s.centre.x = std::nan("");
    CHECK(key_of(s) == "dem.streams[0].centre");
    CHECK(key_of(good, -1.0) == "dem.streams[0].species");
    // Sides longer than half the largest domain (1 km): 1e300 m overflowed the area into NaN
    // speeds in the message (issue 17 corpus).
    s = good;
    s.half_u = {1e300, 0.0, 0.0};
    CHECK(key_of(s) == "dem.streams[0].half_u");
    s = good;
    s.half_v = {0.0, 0.0, 600.0};
    CHECK(key_of(s) == "dem.streams[0].half_v");
  }
}
