// Liner loads and wear (verification/liner_loads.h, docs/verification.md "Liner loads and
// wear"): triangle pressure and shear from impulses, area-weighted percentiles per part, and the
// Archard indicator p x v_slip.

#include "verification/liner_loads.h"

#include <doctest/doctest.h>

#include <vector>

namespace {

using namespace chute;

/// A wall of `n` right triangles with legs 1 m x 2 m (area 1 m^2 each) side by side in z = 0.
dem::MeshWall strip(const std::string& part, int n) {
  geometry::TriMesh m;
  m.part = part;
  for (int k = 0; k < n; ++k) {
    const auto base = static_cast<std::uint32_t>(m.vertices.size());
    const double x = 3.0 * k;
    m.vertices.push_back({x, 0.0, 0.0});
    m.vertices.push_back({x + 1.0, 0.0, 0.0});
    m.vertices.push_back({x, 2.0, 0.0});
    m.triangles.push_back({base, base + 1, base + 2});
  }
  return {m, 0};
}

} // namespace

TEST_CASE("liner loads: pressure, shear and the Archard indicator per triangle, percentiles by "
          "area per part") {
  // Part A: 100 triangles of 1 m^2 with normal impulses 1, 2, ..., 100 N s over 2 s: pressures
  // 0.5, 1, ..., 50 Pa. Area-weighted quantiles of 100 equal weights: the q-quantile is the
  // smallest value with at least q of the weight at or below it: p50 = the 50th = 25 Pa, p95 =
  // 47.5 Pa, p99 = 49.5 Pa. Shear impulses 0.4 x normal: shear 0.4 x pressure. Slip 0.3 m/s on
  // every triangle: the mean-field Archard p v = 0.3 p. Sliding work 0.25 x normal impulse [J]
  // (contacts slipping at 0.25 m/s while they press): per contact I = 0.25 p, p99 = 12.375 W/m^2.
  // Part B: two triangles, one unloaded (not in the percentiles), one at 10 N s: 5 Pa.
  const std::vector<dem::MeshWall> walls = {strip("A", 100), strip("B", 2)};
  dem::Simulation::WallLoads loads;
  loads.duration = 2.0;
  for (int k = 1; k <= 100; ++k) {
    loads.normal_impulse.push_back(k);
    loads.shear_impulse.push_back(0.4 * k);
    loads.sliding_work.push_back(0.25 * k);
  }
  loads.sliding_work.insert(loads.sliding_work.end(), {0.0, 2.5});
  loads.normal_impulse.insert(loads.normal_impulse.end(), {0.0, 10.0});
  loads.shear_impulse.insert(loads.shear_impulse.end(), {0.0, 1.0});
  const std::vector<double> slip(102, 0.3);
  const verification::TriangleLoads t = verification::triangle_loads(walls, loads, slip);
  REQUIRE(t.pressure.size() == 102);
  CHECK(t.area[0] == doctest::Approx(1.0));
  CHECK(t.pressure[9] == doctest::Approx(5.0));
  CHECK(t.shear[9] == doctest::Approx(2.0));
  CHECK(t.archard_mean_field[9] == doctest::Approx(1.5));
  CHECK(t.archard[9] == doctest::Approx(1.25));
  const auto parts = verification::part_loads(walls, t);
  REQUIRE(parts.size() == 2);
  const auto& a = parts[0];
  CHECK(a.loaded_area == doctest::Approx(100.0));
  CHECK(a.mean_pressure == doctest::Approx(25.25)); // (0.5 + 50) / 2
  CHECK(a.pressure_p50 == doctest::Approx(25.0));
  CHECK(a.pressure_p95 == doctest::Approx(47.5));
  CHECK(a.pressure_p99 == doctest::Approx(49.5));
  CHECK(a.max_pressure == doctest::Approx(50.0));
  CHECK(a.shear_p95 == doctest::Approx(0.4 * 47.5));
  CHECK(a.archard_p99 == doctest::Approx(0.25 * 49.5));
  const auto& b = parts[1];
  CHECK(b.loaded_area == doctest::Approx(1.0));
  CHECK(b.pressure_p50 == doctest::Approx(5.0));
  CHECK(b.pressure_p99 == doctest::Approx(5.0));
  CHECK(b.mean_pressure == doctest::Approx(5.0));
}

TEST_CASE("wall friction in the run: the DEM's shear against the wall yield locus's at the same "
          "pressures, by band") {
  // Part "hood": 4 triangles of 1 m^2 at 1, 3, 8 and 15 kPa (one per band: <2, 2-5, 5-10,
  // 10-20 kPa), shearing at 1.2 times the locus tau_w = 300 Pa + 0.5 p: the DEM drags 20 % more
  // than the locus in every band, and overall. By hand, band by band, tau_w(p) / p = 0.8, 0.6,
  // 0.5375, 0.52. A fifth triangle unloaded, a second part "spoon" shearing at 0.9 times the
  // locus at 12 kPa: -10 %. A part not among the walls, or an unloaded one: no answer.
  const std::vector<dem::MeshWall> walls = {strip("hood", 5), strip("spoon", 1), strip("back", 1)};
  const verification::WallLocus locus{0.5, 300.0};
  const auto tau_w = [&](double p) { return locus.tau_wa + locus.tan_phi_w * p; };
  verification::TriangleLoads t;
  for (const double p : {1e3, 3e3, 8e3, 15e3, 0.0, 12e3, 0.0}) {
    t.area.push_back(1.0);
    t.pressure.push_back(p);
    t.shear.push_back(p > 0.0 ? (t.pressure.size() == 6 ? 0.9 : 1.2) * tau_w(p) : 0.0);
  }
  const auto hood = verification::wall_friction(walls, t, "hood", locus);
  REQUIRE(hood);
  CHECK(hood->loaded_area == doctest::Approx(4.0));
  CHECK(hood->excess == doctest::Approx(0.2));
  REQUIRE(hood->bands.size() == 4);
  const double by_hand[] = {0.8, 0.6, 0.5375, 0.52};
  for (std::size_t b = 0; b < 4; ++b) {
    CAPTURE(b);
    CHECK(hood->bands[b].locus_ratio == doctest::Approx(by_hand[b]));
    CHECK(hood->bands[b].dem_ratio == doctest::Approx(1.2 * by_hand[b]));
    CHECK(hood->bands[b].area == doctest::Approx(1.0));
  }
  CHECK(hood->bands[1].p_low == 2e3);
  CHECK(hood->bands[1].p_high == 5e3);
  CHECK(hood->bands[2].mean_pressure == doctest::Approx(8e3));
  const auto spoon = verification::wall_friction(walls, t, "spoon", locus);
  REQUIRE(spoon);
  CHECK(spoon->excess == doctest::Approx(-0.1));
  REQUIRE(spoon->bands.size() == 1);
  CHECK(spoon->bands[0].p_low == 10e3);
  CHECK_FALSE(verification::wall_friction(walls, t, "back", locus));
  CHECK_FALSE(verification::wall_friction(walls, t, "chute", locus));
}

TEST_CASE("weighted quantile: weights shift the quantile, empty is 0") {
  // Values 1, 2, 3 with weights 1, 1, 8: 80 % of the weight is on 3, so the median is 3 and the
  // 0.1-quantile is 1, the 0.2-quantile 2.
  CHECK(verification::weighted_quantile({3.0, 1.0, 2.0}, {8.0, 1.0, 1.0}, 0.5) == 3.0);
  CHECK(verification::weighted_quantile({3.0, 1.0, 2.0}, {8.0, 1.0, 1.0}, 0.1) == 1.0);
  CHECK(verification::weighted_quantile({3.0, 1.0, 2.0}, {8.0, 1.0, 1.0}, 0.2) == 2.0);
  CHECK(verification::weighted_quantile({}, {}, 0.5) == 0.0);
}
