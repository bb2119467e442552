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

TEST_CASE("DEM critical angle: a DMT wall pull captures a striking stream only through the "
          "damping, so a lower wall restitution keeps more ore") {
  // Example 05's calibrated LCID on ceramic (10 mm spheres, DMT Δγ = 31.5 J/m², μ_pw 0.364) hit
  // at the liner study's 6 m/s. A constant pull F = 2π Δγ R does on the way out the work it did
  // on the way in, so a sphere that rebounds with e v escapes unless the damping leaves too little
  // of it (docs/calibration.md §8): at e_pw = 0.3 the plate keeps almost nothing, at e_pw = 0.1 it
  // keeps ore on the flatter plates and never less than at 0.3.
  DemCriticalAngleInput in;
  in.materials.particle = {"LCID", 100e6, 0.3, 7305.75, 0.0, 0.0, false};
  in.materials.wall = {"ceramic", 1000e6, 0.25, 0.0, 0.0, 0.0, true};
  in.materials.particle_particle = {0.3, 0.6, 0.1, 3768.01e3};
  in.materials.particle_wall = {0.3, 0.364, 0.3, 0.0};
  in.materials.particle_wall.surface_energy = 31.5;
  in.materials.model = {NormalModel::hertz, CohesionModel::sjkr_dmt, RollingModel::epsd2};
  in.particle_radius = 0.005;
  in.impact_velocity = 6.0;
  in.analytic_angle = 38.7 * deg;
  in.offsets = {-15.0 * deg, -5.0 * deg, 5.0 * deg};
  const DemCriticalAngle bouncy = dem_critical_angle(in);
  in.materials.particle_wall.restitution = 0.1;
  const DemCriticalAngle dead = dem_critical_angle(in);
  REQUIRE(bouncy.points.size() == 3);
  REQUIRE(dead.points.size() == 3);
  double kept_bouncy = 0.0, kept_dead = 0.0;
  for (std::size_t k = 0; k < 3; ++k) {
    MESSAGE("beta " << dead.points[k].plate_angle / deg << " deg: e 0.3 "
                    << bouncy.points[k].retained_mass_per_area << ", e 0.1 "
                    << dead.points[k].retained_mass_per_area << " kg/m^2");
    kept_bouncy += bouncy.points[k].retained_mass_per_area;
    kept_dead += dead.points[k].retained_mass_per_area;
  }
  CHECK(kept_dead > kept_bouncy + 2.0 * dead.clean_limit);
  CHECK(dead.points[0].retained_mass_per_area > dead.clean_limit);
  if (bouncy.first_clean && dead.first_clean)
    CHECK(*dead.first_clean >= *bouncy.first_clean);
}
