// The falling stream's acceleration (verification/falling_stream.h, docs/verification.md "The
// falling stream"): particles tracked from sample to sample in a band of heights, clear of every
// surface, against g; and the share of g a stream held back by its tensile strength keeps.

#include "verification/falling_stream.h"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

namespace {

using namespace chute;

constexpr double g = 9.81;

/// n particles at x = 0.1 i, height y, velocity (u, w), masses 1 + i (mixed, so that the
/// weighting shows).
dem::ParticleStore falling(std::size_t n, double y, double u, double w) {
  dem::ParticleStore p;
  for (std::size_t i = 0; i < n; ++i)
    p.add_local(static_cast<dem::ParticleId>(i), 0, 0.01, 1.0 + static_cast<double>(i),
                {0.1 * static_cast<double>(i), y, 0.0}, {u, w, 0.0});
  return p;
}

} // namespace

TEST_CASE("falling stream: a ballistic stream gains g, a held one less, over the tracked pairs") {
  const verification::FallZone zone{-1.0, -3.0, 0.1};
  verification::FallTracker tracker;
  const std::vector<bool> clear(10, true);
  // Ten particles at (0.5, -4) m/s at t = 1 s, then after 0.02 s of free fall.
  const double dt = 0.02;
  CHECK(tracker.sample(1.0, zone, falling(10, -1.5, 0.5, -4.0), clear).pairs == 0);
  const auto first = tracker.sample(1.0 + dt, zone, falling(10, -1.6, 0.5, -4.0 - g * dt), clear);
  CHECK(first.pairs == 10);
  // Then 0.02 s at 0.96 g and a drag of 0.5 m/s^2 on v_x.
  const auto second = tracker.sample(
      1.0 + 2 * dt, zone, falling(10, -1.7, 0.5 - 0.5 * dt, -4.0 - g * dt - 0.96 * g * dt), clear);
  const auto ballistic = verification::fall_acceleration({first});
  REQUIRE(ballistic);
  CHECK(ballistic->pairs == 10);
  CHECK(ballistic->a_y == doctest::Approx(-g).epsilon(1e-9));
  CHECK(ballistic->a_x == doctest::Approx(0.0).scale(1.0));
  CHECK(ballistic->mean_speed == doctest::Approx(std::hypot(0.5, 4.0 + g * dt)).epsilon(1e-12));
  CHECK(ballistic->mean_down == doctest::Approx(4.0 + g * dt).epsilon(1e-12));
  // Both intervals together: the mean of g and 0.96 g over equal mass-times.
  const auto both = verification::fall_acceleration({first, second});
  REQUIRE(both);
  CHECK(both->pairs == 20);
  CHECK(both->a_y == doctest::Approx(-0.98 * g).epsilon(1e-9));
  CHECK(both->a_x == doctest::Approx(-0.25).epsilon(1e-9));
  // Nothing tracked: no acceleration.
  CHECK_FALSE(verification::fall_acceleration({}));
  CHECK_FALSE(verification::fall_acceleration({verification::FallSums{}}));
}

TEST_CASE("falling stream: only particles in the zone, clear, moving down, at both samples") {
  const verification::FallZone zone{-1.0, -3.0, 0.1};
  verification::FallTracker tracker;
  // 0: tracked; 1: touching a surface at the second sample; 2: below the zone at the second;
  // 3: rising; 4: at rest; 5: new at the second sample. Each row: id, then y and v_y at each.
  struct Row {
    dem::ParticleId id;
    double y0, vy0, y1, vy1;
  };
  const std::vector<Row> rows{{0, -1.5, -4.0, -1.6, -4.2},
                              {1, -1.5, -4.0, -1.6, -4.2},
                              {2, -2.95, -4.0, -3.05, -4.2},
                              {3, -1.5, 2.0, -1.46, 1.8},
                              {4, -1.5, -0.01, -1.5, -0.01}};
  dem::ParticleStore p, q;
  for (const Row& r : rows) {
    p.add_local(r.id, 0, 0.01, 1.0, {0.0, r.y0, 0.0}, {0.0, r.vy0, 0.0});
    q.add_local(r.id, 0, 0.01, 1.0, {0.0, r.y1, 0.0}, {0.0, r.vy1, 0.0});
  }
  q.add_local(5, 0, 0.01, 1.0, {0.0, -1.6, 0.0}, {0.0, -4.2, 0.0});
  tracker.sample(0.0, zone, p, std::vector<bool>(5, true));
  std::vector<bool> clear(6, true);
  clear[1] = false;
  const auto s = tracker.sample(0.02, zone, q, clear);
  CHECK(s.pairs == 1);
  CHECK(s.momentum_y == doctest::Approx(-0.2).epsilon(1e-12));
  CHECK(s.mass_time == doctest::Approx(0.02).epsilon(1e-12));
  // A sample at the same time pairs nothing (no elapsed time).
  CHECK(tracker.sample(0.02, zone, q, clear).pairs == 0);
}

TEST_CASE("falling stream: the speed a stream's tensile strength can take, against the DEM's") {
  // LCID 12 % at its lowest Jenike level: sigma_t <= C / tan phi = 0.87 kPa; entering at
  // 6.44 m/s at 2190 kg/m^3 a stream can lose at most 870 / (2190 x 6.44) = 0.0617 m/s.
  CHECK(verification::tension_limited_loss(870.0, 2190.0, 6.44) ==
        doctest::Approx(870.0 / (2190.0 * 6.44)).epsilon(1e-12));
  CHECK(verification::tension_limited_loss(0.0, 2190.0, 6.44) == 0.0);
  // The bound grows with the strength and falls with the speed (a faster stream is thinner).
  double previous = 0.0;
  for (double sigma = 500.0; sigma <= 4000.0; sigma += 500.0) {
    const double loss = verification::tension_limited_loss(sigma, 2190.0, 6.44);
    CHECK(loss > previous);
    CHECK(verification::tension_limited_loss(sigma, 2190.0, 8.0) < loss);
    previous = loss;
  }
  // A band 1 m high crossed at a mean 7 m/s downward (7.1 m/s in all) at 0.85 g: t = 1/7 s,
  // 0.15 g t = 0.2102 m/s short of free fall, entering at 7.1 - 0.85 g t / 2 = 6.5044 m/s.
  const verification::FallZone zone{-2.0, -3.0, 0.1};
  const verification::FallAcceleration a{1000, 0.0, -0.85 * g, 7.1, 7.0};
  const auto f = verification::judge_fall(a, zone, g, 585.0, std::atan(0.672), 2190.0);
  CHECK(f.share_of_g == doctest::Approx(0.85).epsilon(1e-12));
  CHECK(f.band_time == doctest::Approx(1.0 / 7.0).epsilon(1e-12));
  CHECK(f.speed_loss == doctest::Approx(0.15 * g / 7.0).epsilon(1e-12));
  CHECK(f.entry_speed == doctest::Approx(7.1 - 0.5 * 0.85 * g / 7.0).epsilon(1e-12));
  REQUIRE(f.tensile_strength);
  CHECK(*f.tensile_strength == doctest::Approx(585.0 / 0.672).epsilon(1e-12));
  REQUIRE(f.loss_at_tensile_bound);
  CHECK(*f.loss_at_tensile_bound ==
        doctest::Approx(585.0 / 0.672 / (2190.0 * f.entry_speed)).epsilon(1e-12));
  CHECK(f.held_beyond_strength());
  // A stream falling at 0.99 g loses 0.014 m/s, within the 0.061 m/s the strength allows.
  const auto near_free = verification::judge_fall({1000, 0.0, -0.99 * g, 7.1, 7.0}, zone, g, 585.0,
                                                  std::atan(0.672), 2190.0);
  CHECK_FALSE(near_free.held_beyond_strength());
  // Without a locus there is no bound, and no verdict.
  const auto no_locus = verification::judge_fall(a, zone, g, std::nullopt, std::nullopt, 2190.0);
  CHECK_FALSE(no_locus.tensile_strength);
  CHECK_FALSE(no_locus.held_beyond_strength());
}
