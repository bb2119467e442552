// The wall shear test (docs/calibration.md §2a) against Coulomb: without adhesion every wall
// contact of a steadily sliding bed is at its Coulomb limit, so the coupon's shear over normal
// force is μ_pw at every normal stress; with SJKR wall adhesion the ratio exceeds μ_pw and falls
// as the stress rises (the pull k A grows only as the contact force to the 2/3 under Hertz); with
// DMT wall adhesion, a constant pull per contact, the locus is straight with slope μ_pw.

#include "core/errors.h"
#include "dem/rigs/wall_shear.h"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

using namespace chute::dem;
using namespace chute::dem::rigs;

namespace {

/// 150 spheres of 5 mm (E = 100 MPa, LCID's density) in a 6 cm frame; μ_pp = 0.8 > μ_pw and a
/// rolling resistance that keeps the wall layer from rolling, so the bed slides at the wall.
WallShearSetup small_bed(double mu_pw, double aed, double surface_energy = 0.0) {
  WallShearSetup rig;
  rig.materials.particle = {"ore", 1e8, 0.3, 3500.0, 0.0, 0.0, false};
  rig.materials.wall = {"liner", 1e9, 0.25, 0.0, 0.0, 0.0, true};
  rig.materials.particle_particle = {0.3, 0.8, 0.6, 0.0};
  rig.materials.particle_wall = {0.3, mu_pw, 0.6, aed};
  rig.materials.particle_wall.surface_energy = surface_energy;
  rig.materials.model = {NormalModel::hertz,
                         surface_energy > 0.0 ? CohesionModel::sjkr_dmt : CohesionModel::sjkr,
                         RollingModel::epsd2};
  rig.particle_count = 150;
  rig.frame_half_length = 0.03;
  return rig;
}

} // namespace

TEST_CASE("wall shear: a cohesionless bed slides at tan θ = μ_pw at every stress") {
  const WallShearResult r = run_wall_shear(small_bed(0.45, 0.0));
  REQUIRE(r.points.size() == 2);
  for (const WallShearPoint& p : r.points) {
    MESSAGE("σ " << p.normal_stress << " Pa, τ " << p.shear_stress << " Pa");
    // The frame is frictionless: the whole weight reaches the coupon, σ as asked to 1 %.
    CHECK(p.normal_stress == doctest::Approx(p.target_stress).epsilon(0.01));
    CHECK(p.shear_stress / p.normal_stress == doctest::Approx(0.45).epsilon(0.01));
  }
}

TEST_CASE("wall shear: adhesion raises the secant friction, more at low stress") {
  const WallShearResult dry = run_wall_shear(small_bed(0.3, 0.0));
  const WallShearResult sticky = run_wall_shear(small_bed(0.3, 5e5));
  REQUIRE(sticky.points.size() == 2);
  const double low = sticky.points[0].shear_stress / sticky.points[0].normal_stress;
  const double high = sticky.points[1].shear_stress / sticky.points[1].normal_stress;
  MESSAGE("μ_pw 0.3, k 500 kJ/m³: τ/σ " << low << " at 1 kPa, " << high << " at 4 kPa");
  CHECK(low > 0.3 + 0.05);
  CHECK(high > 0.3 + 0.02);
  CHECK(low > high);
  // The locus through the two points has a positive intercept τ_wa.
  const auto& a = sticky.points[0];
  const auto& b = sticky.points[1];
  const double slope = (b.shear_stress - a.shear_stress) / (b.normal_stress - a.normal_stress);
  CHECK(a.shear_stress - slope * a.normal_stress > 0.0);
  CHECK(dry.points[0].shear_stress / dry.points[0].normal_stress ==
        doctest::Approx(0.3).epsilon(0.015));
}

TEST_CASE("wall shear: DMT wall adhesion gives a straight locus of slope μ_pw") {
  // Every wall contact at its Coulomb limit carries μ_pw (N_i + F_o), F_o = 2π Δγ R: τ = μ_pw
  // (σ + n_c F_o) with n_c the wall contacts per area, which the load hardly changes. Δγ = 3 J/m²:
  // F_o = 0.094 N, about 0.6 kPa of pull over the bed's some 6400 contacts per m².
  WallShearSetup rig = small_bed(0.3, 0.0, 3.0);
  rig.normal_stresses = {1000.0, 2000.0, 4000.0};
  const WallShearResult r = run_wall_shear(rig);
  REQUIRE(r.points.size() == 3);
  // The 2 kPa point's excess over the chord through 1 and 4 kPa, over the chord's value.
  const auto bend = [](const WallShearResult& res, double* slope, double* intercept) {
    const auto& a = res.points[0];
    const auto& b = res.points[2];
    *slope = (b.shear_stress - a.shear_stress) / (b.normal_stress - a.normal_stress);
    *intercept = a.shear_stress - *slope * a.normal_stress;
    const double on_chord = *intercept + *slope * res.points[1].normal_stress;
    return res.points[1].shear_stress / on_chord - 1.0;
  };
  double slope = 0.0;
  double intercept = 0.0;
  const double dmt_bend = bend(r, &slope, &intercept);
  MESSAGE("DMT: tau " << r.points[0].shear_stress << ", " << r.points[1].shear_stress << ", "
                      << r.points[2].shear_stress << " Pa; slope " << slope << ", tau_wa "
                      << intercept << " Pa, bend " << dmt_bend);
  CHECK(slope == doctest::Approx(0.3).epsilon(0.05));
  CHECK(intercept > 0.3 * 300.0);
  CHECK(std::abs(dmt_bend) < 0.03);
  // SJKR's pull grows with the load: its locus is steeper than μ_pw and bends (the 2 kPa point
  // above the chord).
  WallShearSetup sjkr = small_bed(0.3, 2e6);
  sjkr.normal_stresses = rig.normal_stresses;
  const WallShearResult s = run_wall_shear(sjkr);
  REQUIRE(s.points.size() == 3);
  const double sjkr_bend = bend(s, &slope, &intercept);
  MESSAGE("SJKR 2000 kJ/m³: tau " << s.points[0].shear_stress << ", " << s.points[1].shear_stress
                                  << ", " << s.points[2].shear_stress << " Pa; slope " << slope
                                  << ", bend " << sjkr_bend);
  CHECK(slope > 1.2 * 0.3);
  CHECK(sjkr_bend > dmt_bend + 0.02);
}

TEST_CASE("wall shear: refused set-ups name the field") {
  WallShearSetup rig = small_bed(0.45, 0.0);
  rig.normal_stresses = {};
  CHECK_THROWS_WITH_AS(rig.validate(), doctest::Contains("wall_shear.normal_stresses"),
                       chute::InputError);
  rig = small_bed(0.45, 0.0);
  rig.normal_stresses = {1000.0, 1.0e6}; // 1 MPa on 150 small spheres needs over 1000 g
  CHECK_THROWS_WITH_AS(rig.validate(), doctest::Contains("wall_shear.normal_stresses[1]"),
                       chute::InputError);
  rig = small_bed(0.45, 0.0);
  rig.frame_half_length = 0.01;
  CHECK_THROWS_WITH_AS(rig.validate(), doctest::Contains("wall_shear.frame_half_length"),
                       chute::InputError);
  rig = small_bed(0.45, 0.0);
  rig.shear_speed = 5.0;
  CHECK_THROWS_WITH_AS(rig.validate(), doctest::Contains("wall_shear.shear_speed"),
                       chute::InputError);
}
