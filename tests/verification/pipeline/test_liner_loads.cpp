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

TEST_CASE("weighted quantile: weights shift the quantile, empty is 0") {
  // Values 1, 2, 3 with weights 1, 1, 8: 80 % of the weight is on 3, so the median is 3 and the
  // 0.1-quantile is 1, the 0.2-quantile 2.
  CHECK(verification::weighted_quantile({3.0, 1.0, 2.0}, {8.0, 1.0, 1.0}, 0.5) == 3.0);
  CHECK(verification::weighted_quantile({3.0, 1.0, 2.0}, {8.0, 1.0, 1.0}, 0.1) == 1.0);
  CHECK(verification::weighted_quantile({3.0, 1.0, 2.0}, {8.0, 1.0, 1.0}, 0.2) == 2.0);
  CHECK(verification::weighted_quantile({}, {}, 0.5) == 0.0);
}
