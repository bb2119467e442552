// One small real calibration (docs/calibration.md §5.5): the wall friction μ_pw of the tilting
// coupon from a target slip angle. The "laboratory" value is the rig's own slip angle at
// μ_pw = 0.33 (between design points, so the surface is tested, not a stored run); a 5-point
// design over [0.2, 0.5], a 1-D quadratic, the inverse and a confirmation run must give
// μ_pw = 0.33 back.
//
// The rig (calibration/dem_rigs.h's coupon rig set): one sphere kept from rolling (μ_r = 0.6 >
// μ_pw), for which the slip angle is atan μ_pw (Coulomb; tests/dem/rigs) to the tilt step, 0.1 deg
// here. Tolerance on the target: one tilt step, the rig's resolution. On μ_pw: dθ/dμ = cos²θ = 0.89
// rad at μ = 0.33, so one step (1.75e-3 rad) is 0.002 in μ; atan's departure from a quadratic over
// [0.2, 0.5] (its third derivative −0.92 at 0.35 over a half-width 0.15: under 0.05 deg) adds less.
// The test allows 0.005.

#include "calibration/calibration.h"
#include "calibration/dem_rigs.h"

#include "core/errors.h"
#include "dem/rigs/tilting_coupon.h"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

using namespace chute::calibration;
using namespace chute::dem;
using namespace chute::dem::rigs;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

/// One soft ore-like sphere (R = 5 mm, E = 5 MPa) on a liner coupon, kept from rolling
/// (μ_r = 0.6), tilted in steps of 0.1 deg held 0.15 s each.
TiltingCouponSetup one_sphere_coupon() {
  TiltingCouponSetup rig;
  rig.materials.particle = {"ore", 5.0e6, 0.3, 2500.0, 0.0, 0.0, false};
  rig.materials.wall = {"liner", 5.0e6, 0.3, 0.0, 0.0, 0.0, true};
  rig.materials.particle_particle.restitution = 0.3;
  rig.materials.particle_particle.friction = 0.8;
  rig.materials.particle_particle.rolling_friction = 0.6;
  rig.materials.particle_wall.restitution = 0.3;
  rig.materials.particle_wall.friction = 0.35;
  rig.materials.particle_wall.rolling_friction = 0.6;
  rig.materials.model.rolling = RollingModel::epsd2;
  rig.particle_count = 1;
  rig.bed_half_length = 0.01;
  rig.coupon_half_length = 0.05;
  rig.settle_time = 0.1;
  rig.tilt_step = 0.1 * deg;
  rig.dwell = 0.15;
  return rig;
}

} // namespace

TEST_CASE("calibration: μ_pw of the tilting coupon from a target slip angle") {
  // Each run tilts quickly to 2 deg below atan μ_pw, then steps (as a laboratory does).
  const RigSet coupon =
      tilting_coupon_rig_set(one_sphere_coupon(), {"particle_wall.friction"}, 2.0 * deg);
  REQUIRE(coupon.responses == std::vector<std::string>{"coupon.slip_angle"});
  // The set-up is in the identity the cache file records: another tilt step is another rig.
  TiltingCouponSetup coarser = one_sphere_coupon();
  coarser.tilt_step = 0.25 * deg;
  CHECK(tilting_coupon_rig_set(coarser, {"particle_wall.friction"}, 2.0 * deg).identity !=
        coupon.identity);
  CHECK(coupon.identity.find("tilting_coupon") == 0);
  constexpr double known_mu = 0.33;
  // atan(0.33) = 18.26 deg; the rig reads a little above (the step that first reaches v_th).
  const double measured = coupon.evaluate({known_mu}, 0)[0];
  CHECK(measured >= std::atan(known_mu) / deg);
  CHECK(measured <= std::atan(known_mu) / deg + 0.3);

  std::size_t runs = 0;
  RigSet counted = coupon;
  counted.evaluate = [&runs, &coupon](const std::vector<double>& p, std::size_t replicate) {
    ++runs;
    return coupon.evaluate(p, replicate);
  };
  CalibrationPlan plan;
  plan.parameters = {{"mu_pw", "interactions[ore,liner].friction", 0.2, 0.5, false}};
  plan.targets = {{"slip angle on the liner", "coupon.slip_angle", measured, 0.1, 1.0}};
  plan.design.levels = 5; // 0.2, 0.275, 0.35, 0.425, 0.5
  const CalibrationResult r = calibrate(plan, counted);
  INFO(r.summary);
  MESSAGE("coupon calibration: target " << measured << " deg, mu_pw " << r.inverse.parameters[0]
                                        << ", achieved " << r.targets[0].achieved << " deg, R^2 "
                                        << r.surfaces[0].r_squared << ", rmse "
                                        << r.surfaces[0].rmse << " deg");
  CHECK(runs == 6); // the design and the confirmation
  CHECK(r.surfaces[0].r_squared > 0.999);
  CHECK(r.surfaces[0].rmse < 0.1); // deg: the tilt step
  CHECK(std::abs(r.inverse.parameters[0] - known_mu) < 0.005);
  CHECK(r.targets[0].status == TargetStatus::met);
  CHECK(std::abs(r.targets[0].achieved - measured) <= 0.1);
  CHECK(r.all_met);
  CHECK(r.warnings.empty());
}

TEST_CASE("calibration: a box the rig cannot run is refused before any run") {
  const RigSet coupon = tilting_coupon_rig_set(
      one_sphere_coupon(), {"particle_wall.friction", "particle_wall.restitution"}, 2.0 * deg);
  std::size_t runs = 0;
  RigSet counted = coupon;
  counted.evaluate = [&runs, &coupon](const std::vector<double>& p, std::size_t replicate) {
    ++runs;
    return coupon.evaluate(p, replicate);
  };
  CalibrationPlan plan;
  plan.parameters = {{"mu_pw", "interactions[ore,liner].friction", 0.2, 0.5, false},
                     {"e_pw", "interactions[ore,liner].restitution", 0.01, 0.5, false}};
  plan.targets = {{"slip angle", "coupon.slip_angle", 18.0, 0.1, 1.0}};
  plan.cache_file = std::filesystem::temp_directory_path() / "chute_calibration_refused_box.csv";
  std::filesystem::remove(plan.cache_file);
  try {
    calibrate(plan, counted);
    FAIL("expected an InputError");
  } catch (const chute::InputError& e) {
    // e = 0.01 at the box's lower corner is below the solver's 0.05 < e <= 1.
    CHECK(e.key() == "tilting_coupon.materials.particle_wall.restitution");
  }
  CHECK(runs == 0);
  CHECK_FALSE(std::filesystem::exists(plan.cache_file)); // no file for a refused plan

  // A field no rig has, and one set twice, are refused when the rig set is made.
  CHECK_THROWS_WITH_AS(tilting_coupon_rig_set(one_sphere_coupon(), {"particle_wall.frcition"}),
                       doctest::Contains("calibration.rig_fields[0]"), chute::InputError);
  CHECK_THROWS_WITH_AS(tilting_coupon_rig_set(one_sphere_coupon(),
                                              {"particle_wall.friction", "particle_wall.friction"}),
                       doctest::Contains("set by two parameters"), chute::InputError);
}

TEST_CASE("calibration: rig material fields and combined rig sets") {
  RigMaterials m;
  set_rig_material(m, "particle_wall.cohesion_energy_density", 2.5e5);
  set_rig_material(m, "particle.youngs_modulus", 7e6);
  set_rig_material(m, "particle_particle.rolling_friction", 0.3);
  CHECK(m.particle_wall.cohesion_energy_density == 2.5e5);
  CHECK(m.particle.youngs_modulus == 7e6);
  CHECK(m.particle_particle.rolling_friction == 0.3);
  CHECK(rig_material_fields().size() == 19);
  CHECK_THROWS_AS(set_rig_material(m, "wall.density", 1.0), chute::InputError);

  RigSet a, b;
  a.responses = {"a"};
  a.evaluate = [](const std::vector<double>& p, std::size_t) { return std::vector<double>{p[0]}; };
  b.responses = {"b1", "b2"};
  b.evaluate = [](const std::vector<double>& p, std::size_t r) {
    return std::vector<double>{2 * p[0], static_cast<double>(r)};
  };
  const RigSet ab = combined_rig_set({a, b});
  CHECK(ab.responses == std::vector<std::string>{"a", "b1", "b2"});
  CHECK(ab.evaluate({1.5}, 3) == std::vector<double>{1.5, 3.0, 3.0});
  a.identity = "rig a";
  b.identity = "rig b";
  CHECK(combined_rig_set({a, b}).identity == "rig a | rig b");
  CHECK_THROWS_AS(combined_rig_set({a, a}), chute::InputError);
}

TEST_CASE("calibration: the rigs take the law's global settings from the case, and their caches "
          "tell them apart") {
  // A case's dem section: an Easo ore on a liner, with its own liquid bridge, EEPA exponents and
  // switches that are not the defaults.
  chute::dem::SimulationSetup s;
  s.model.cohesion = chute::dem::CohesionModel::easo;
  s.properties.species = {{"ore", 5e6, 0.3, 2500.0, 0.35, 0.02, false},
                          {"liner", 5e8, 0.25, 0.0, 0.1, 0.0, true}};
  s.properties.interactions.assign(4, chute::dem::Interaction{});
  s.properties.liquid.surface_tension = 0.05;
  s.properties.liquid.viscosity = 0.02;
  s.properties.eepa.overlap = 1.4;
  s.properties.options.tangential_reduce = true;
  const RigMaterials m = chute::dem::rigs::materials_of(s, 0, 1);
  CHECK(m.particle.liquid_content == 0.02);
  CHECK(m.particle.contact_angle == 0.35);
  CHECK(m.wall.is_wall);
  const chute::dem::ContactProperties p = m.properties();
  CHECK(p.liquid.surface_tension == 0.05);
  CHECK(p.liquid.viscosity == 0.02);
  CHECK(p.eepa.overlap == 1.4);
  CHECK(p.options.tangential_reduce);
  CHECK(p.species[0].liquid_content == 0.02);

  // The cache identity lists the bridge for a liquid law, so a changed surface tension never
  // reuses another's runs; a dry law at the default switches adds nothing.
  RigMaterials other = m;
  other.liquid.surface_tension = 0.072;
  CHECK(describe(other) != describe(m));
  CHECK(describe_settings(m).find("gamma 0.05") != std::string::npos);
  RigMaterials dry;
  CHECK(describe_settings(dry).empty());
  dry.options.limit_force = true;
  CHECK(describe_settings(dry) == "; options 110");

  // The liquid values are checked with the rig's key before any run.
  RigMaterials wet = m;
  wet.particle.liquid_content = 1.5;
  try {
    wet.validate("shear_cell.materials");
    FAIL("a liquid content of 1.5 was accepted");
  } catch (const chute::InputError& e) {
    CHECK(e.key() == "shear_cell.materials.particle.liquid_content");
  }
  wet = m;
  wet.liquid.viscosity = -1.0;
  CHECK_THROWS_AS(wet.validate("shear_cell.materials"), chute::InputError);
  // A dry law does not read them.
  RigMaterials dry_with_liquid = m;
  dry_with_liquid.model.cohesion = chute::dem::CohesionModel::sjkr;
  dry_with_liquid.particle.liquid_content = 1.5;
  CHECK_NOTHROW(dry_with_liquid.validate("shear_cell.materials"));
}
