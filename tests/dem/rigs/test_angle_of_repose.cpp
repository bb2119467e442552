// The angle-of-repose rig (docs/calibration.md §4): the profile measurement against cones built by
// hand, and the lifted-cylinder heap against the trend the literature fixes for spheres (Zhou et
// al. 2001; El-Kassem et al. 2021): the static angle rises with rolling resistance, which
// dominates it.

#include "tests/support/release_only.h"

#include "core/errors.h"
#include "dem/rigs/angle_of_repose.h"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

using namespace chute::dem;
using namespace chute::dem::rigs;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

/// 600 soft spheres (R = 3 mm, E = 5 MPa, e = 0.3, μ_pp = 0.6) in a cylinder of radius 27 mm on a
/// rough base (μ_pw = 0.8, μ_r,pw = 0.5), lifted at 50 mm/s.
AngleOfReposeSetup rig_for(double mu_r) {
  AngleOfReposeSetup rig;
  rig.materials.particle = {"ore", 5.0e6, 0.3, 2500.0, 0.0, 0.0, false};
  rig.materials.wall = {"base", 5.0e6, 0.3, 0.0, 0.0, 0.0, true};
  rig.materials.particle_particle.restitution = 0.3;
  rig.materials.particle_particle.friction = 0.6;
  rig.materials.particle_particle.rolling_friction = mu_r;
  rig.materials.particle_wall.restitution = 0.3;
  rig.materials.particle_wall.friction = 0.8;
  rig.materials.particle_wall.rolling_friction = 0.5;
  rig.materials.model.rolling = RollingModel::epsd2;
  return rig;
}

/// A cone of spheres built by hand: centres on a 2 mm grid over a disc of radius 0.06 m, each
/// column's top sphere touching the surface h(r) = H − r tan θ (never below one sphere on the
/// base), with two more spheres under it.
void cone(double theta, std::vector<Vec3>& centres, std::vector<double>& radii) {
  const double R = 0.003;
  const double H = 0.04;
  for (double x = -0.06; x <= 0.06; x += 0.002)
    for (double z = -0.06; z <= 0.06; z += 0.002) {
      const double r = std::hypot(x, z);
      if (r > 0.06)
        continue;
      const double top = std::max(H - r * std::tan(theta), 2.0 * R);
      for (int layer = 0; layer < 3; ++layer) {
        const double y = top - R - 2.0 * R * layer;
        if (y < R)
          break;
        centres.push_back({x, y, z});
        radii.push_back(R);
      }
    }
}

} // namespace

TEST_CASE("angle of repose: the profile fit recovers a hand-built cone's angle") {
  for (const double theta_deg : {20.0, 35.0}) {
    CAPTURE(theta_deg);
    std::vector<Vec3> centres;
    std::vector<double> radii;
    cone(theta_deg * deg, centres, radii);
    const HeapProfile p = heap_profile(centres, radii, 0.06, 0.006);
    // Each bin's surface is the grid column nearest its inner edge in each sector: a constant
    // offset below the cone, which moves the line but not its slope.
    CHECK(p.apex_height == doctest::Approx(0.04).epsilon(0.02));
    CHECK(p.fitted_bins >= 3);
    CHECK(p.slope_angle / deg == doctest::Approx(theta_deg).epsilon(0.02));
    CHECK(p.fit_r2 > 0.99);
  }
  // Spheres off the disc or below the base do not count; no flank, no angle.
  const std::vector<Vec3> off{{0.1, 0.01, 0.0}, {0.0, -0.01, 0.0}};
  const std::vector<double> r{0.003, 0.003};
  const HeapProfile none = heap_profile(off, r, 0.06, 0.006);
  CHECK(none.bin_radius.empty());
  CHECK(none.slope_angle == 0.0);
  CHECK(none.fitted_bins == 0);
}

TEST_CASE("angle of repose: the heap stands steeper with more rolling resistance" *
          chute::testing::release_only()) {
  const AngleOfReposeResult smooth = run_angle_of_repose(rig_for(0.05));
  const AngleOfReposeResult resisting = run_angle_of_repose(rig_for(0.5));
  for (const AngleOfReposeResult* r : {&smooth, &resisting}) {
    MESSAGE("repose angle " << r->repose_angle / deg << " deg (R² " << r->profile.fit_r2 << ", "
                            << r->profile.fitted_bins << " bins, apex "
                            << r->profile.apex_height * 1e3 << " mm), " << r->heap_particles
                            << " spheres, rest after " << r->rest_time << " s, " << r->wall_seconds
                            << " s");
    CHECK(r->settled);
    CHECK(r->heap_particles == 600); // the base is wide enough: nothing rolled off
    CHECK(r->profile.fitted_bins >= 4);
    CHECK(r->profile.fit_r2 > 0.9);
    CHECK(r->repose_angle > 10.0 * deg);
    CHECK(r->repose_angle < 45.0 * deg);
  }
  // Measured 19.3 and 32.6 deg; three seeds at μ_r = 0.2 gave 20.7-23.6 deg, so a margin of 6 deg
  // is four times the seed scatter.
  CHECK(resisting.repose_angle > smooth.repose_angle + 6.0 * deg);
}

TEST_CASE("angle of repose: bad input is refused naming the key") {
  const auto refused = [](const AngleOfReposeSetup& rig, const std::string& key) {
    try {
      rig.validate();
    } catch (const chute::InputError& e) {
      CHECK(e.key() == key);
      return;
    }
    FAIL("accepted, expected an InputError on " << key);
  };
  const AngleOfReposeSetup rig = rig_for(0.2);
  rig.validate();
  AngleOfReposeSetup bad = rig;
  bad.base_radius = 0.03;
  refused(bad, "angle_of_repose.base_radius");
  bad = rig;
  bad.cylinder_radius = 0.005;
  refused(bad, "angle_of_repose.cylinder_radius");
  bad = rig;
  bad.lift_speed = 0.0;
  refused(bad, "angle_of_repose.lift_speed");
  bad = rig;
  bad.segments = 4;
  refused(bad, "angle_of_repose.segments");
  bad = rig;
  bad.materials.particle_particle.restitution = 0.0;
  refused(bad, "angle_of_repose.materials.particle_particle.restitution");
  CHECK_THROWS_AS(run_angle_of_repose(bad), chute::InputError);
}
