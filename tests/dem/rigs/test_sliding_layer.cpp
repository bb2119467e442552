// The sliding layer (docs/calibration.md §2c) against closed forms: on a frictionless plane a
// periodic layer slides at dV/dt = g sin θ, so τ/p = 0; on a plane of friction μ_pw under a layer
// that cannot shear (μ_pp and rolling resistance above the wall's) it slides as a block at
// τ/p = μ_pw, whatever its speed (Coulomb friction has no rate).

#include "core/errors.h"
#include "dem/rigs/sliding_layer.h"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <vector>

using namespace chute::dem;
using namespace chute::dem::rigs;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

/// 300 spheres of 5 mm (E = 100 MPa) in a 6 cm x 5 cm period on a 30 deg slope at 1 kPa.
SlidingLayerSetup small_layer(double mu_pw, double aed) {
  SlidingLayerSetup rig;
  rig.materials.particle = {"ore", 1e8, 0.3, 3500.0, 0.0, 0.0, false};
  rig.materials.wall = {"liner", 1e9, 0.25, 0.0, 0.0, 0.0, true};
  rig.materials.particle_particle = {0.3, 0.8, 0.6, 0.0};
  rig.materials.particle_wall = {0.3, mu_pw, mu_pw > 0.0 ? 0.6 : 0.0, aed};
  rig.materials.model = {NormalModel::hertz, CohesionModel::sjkr, RollingModel::epsd2};
  rig.particle_count = 300;
  rig.box_length = 0.06;
  rig.box_width = 0.05;
  rig.slope = 30.0 * deg;
  rig.normal_stress = 1000.0;
  rig.settle_time = 0.25;
  rig.run_time = 0.3;
  return rig;
}

} // namespace

TEST_CASE("sliding layer: on a frictionless plane the layer slides at g sin θ, τ/p = 0") {
  const SlidingLayerResult r = run_sliding_layer(small_layer(0.0, 0.0));
  CHECK(r.slid);
  // The stress the gravity was set for, from the layer's own mass.
  CHECK(r.normal_stress == doctest::Approx(1000.0).epsilon(1e-9));
  REQUIRE(r.points.size() >= 4);
  // No tangential force anywhere on the plane: only the settled layer's last jolt (a few 1e-5 of
  // g in the first window) separates dV/dt from g sin θ.
  for (const SlidingLayerPoint& p : r.points) {
    CAPTURE(p.time);
    CHECK(p.acceleration == doctest::Approx(r.gravity * std::sin(30.0 * deg)).epsilon(1e-3));
    CHECK(std::abs(p.shear_over_pressure) < 1e-3);
  }
  // The closed form itself: tan 30 deg − g sin 30 deg / (g cos 30 deg) = 0; a = 0 gives tan θ.
  CHECK(sliding_shear_over_pressure(30.0 * deg, 9.81, 9.81 * 0.5) == doctest::Approx(0.0));
  CHECK(sliding_shear_over_pressure(30.0 * deg, 9.81, 0.0) ==
        doctest::Approx(std::tan(30.0 * deg)));
}

TEST_CASE("sliding layer: a layer that cannot shear slides at tau/p = mu_pw at every speed") {
  SlidingLayerSetup rig = small_layer(0.3, 0.0);
  rig.run_time = 0.5;
  const SlidingLayerResult r = run_sliding_layer(rig);
  CHECK(r.slid);
  // While the tangential springs load after the tilt the wall layer lags the layer (measured:
  // 0.01 and 0.05 m/s under 0.05 and 0.09 m/s over the first two windows, τ/p 0.33 and 0.44);
  // from then on the layer slides on the plane as a block, every window at μ_pw.
  std::vector<const SlidingLayerPoint*> block;
  for (const SlidingLayerPoint& p : r.points) {
    MESSAGE("t " << p.time << " s: V " << p.speed << " m/s, wall layer " << p.wall_speed
                 << " m/s, tau/p " << p.shear_over_pressure);
    if (p.wall_speed >= 0.9 * p.speed && p.speed > 0.0)
      block.push_back(&p);
  }
  REQUIRE(block.size() >= 4);
  for (const SlidingLayerPoint* p : block) {
    CAPTURE(p->speed);
    CHECK(p->shear_over_pressure == doctest::Approx(0.3).epsilon(0.03));
  }
  CHECK(block.back()->speed > 2.5 * block.front()->speed); // a sweep of speeds, not one
}

TEST_CASE("sliding layer: bad input is refused naming the key") {
  SlidingLayerSetup rig = small_layer(0.3, 0.0);
  rig.box_length = 0.04; // 4 diameters
  CHECK_THROWS_WITH_AS(rig.validate(), doctest::Contains("sliding_layer.box_length"),
                       chute::InputError);
  rig = small_layer(0.3, 0.0);
  rig.slope = 1.6;
  CHECK_THROWS_WITH_AS(rig.validate(), doctest::Contains("sliding_layer.slope"), chute::InputError);
  rig = small_layer(0.3, 0.0);
  rig.window = 2;
  CHECK_THROWS_WITH_AS(rig.validate(), doctest::Contains("sliding_layer.window"),
                       chute::InputError);
  rig = small_layer(0.3, 0.0);
  rig.run_time = 0.01;
  CHECK_THROWS_WITH_AS(rig.validate(), doctest::Contains("sliding_layer.run_time"),
                       chute::InputError);
  rig = small_layer(0.3, 0.0);
  rig.normal_stress = 1e9;
  CHECK_THROWS_WITH_AS(rig.validate(), doctest::Contains("sliding_layer.normal_stress"),
                       chute::InputError);
}
