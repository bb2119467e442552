// The critical angle by DEM (docs/verification.md "Critical angle by DEM") against the closed
// form of a cohesionless plate: a sphere of the stream can rest on the plate only where
// tan β <= min(μ_pw, μ_r,pw) (dem/rigs' single_sphere_retention_limit), so with μ_pw = 0.2 the
// DEM's bracket holds atan 0.2 = 11.3 deg and an analytic angle of 40 deg is 25 deg too steep.

#include "verification/dem_critical_angle.h"

#include "core/errors.h"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

using namespace chute::dem;
using namespace chute::verification;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

/// tests/dem/rigs' fast plate: soft spheres (R = 4 mm, E = 5 MPa) on a low-friction liner.
DemCriticalAngleInput dry_plate(double analytic, std::vector<double> offsets) {
  DemCriticalAngleInput in;
  in.materials.particle = {"ore", 5.0e6, 0.3, 2500.0, 0.0, 0.0, false};
  in.materials.wall = {"liner", 5.0e6, 0.3, 0.0, 0.0, 0.0, true};
  in.materials.particle_particle = {0.3, 0.6, 0.3, 0.0};
  in.materials.particle_wall = {0.3, 0.2, 0.3, 0.0};
  in.materials.model.rolling = RollingModel::epsd2;
  in.particle_radius = 0.004;
  in.impact_velocity = 1.72; // 1 m/s through the stream plane plus the 0.1 m drop
  in.analytic_angle = analytic;
  in.offsets = std::move(offsets);
  return in;
}

} // namespace

TEST_CASE("DEM critical angle: the bracket holds the cohesionless closed form") {
  const double limit = std::atan(0.2);
  const DemCriticalAngle a =
      dem_critical_angle(dry_plate(limit, {-6.0 * deg, 0.0, 6.0 * deg, 12.0 * deg}));
  REQUIRE(a.points.size() == 4);
  for (const auto& p : a.points)
    MESSAGE("beta " << p.plate_angle / deg << " deg: " << p.retained_mass_per_area << " kg/m^2");
  REQUIRE(a.first_clean);
  REQUIRE(a.last_retaining);
  CHECK(*a.last_retaining <= limit + 1e-9);
  CHECK(*a.first_clean >= limit - 1e-9);
  CHECK(*a.first_clean - *a.last_retaining <= 6.0 * deg + 1e-9);
  CHECK(a.verdict == "agrees");
  CHECK(a.disagreement == 0.0);
}

TEST_CASE("DEM critical angle: a design angle far above the DEM's is named, with the gap") {
  const DemCriticalAngle a =
      dem_critical_angle(dry_plate(40.0 * deg, {-30.0 * deg, -25.0 * deg, 0.0}));
  REQUIRE(a.first_clean);
  CHECK(*a.first_clean == doctest::Approx(15.0 * deg));
  CHECK(a.verdict == "the DEM cleans flatter");
  CHECK(a.disagreement == doctest::Approx(25.0 * deg));
  CHECK_THROWS_WITH_AS(dem_critical_angle(dry_plate(0.0, {0.0})),
                       doctest::Contains("critical_angle.analytic_angle"), chute::InputError);
  DemCriticalAngleInput slow = dry_plate(0.3, {0.0});
  slow.impact_velocity = 1.0;
  CHECK_THROWS_WITH_AS(dem_critical_angle(slow),
                       doctest::Contains("critical_angle.impact_velocity"), chute::InputError);
}
