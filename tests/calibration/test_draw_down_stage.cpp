// The draw-down / slot-discharge stage (docs/calibration.md §7): Beverloo's coefficient of a lab
// rate by hand, the rig sized around the lab's slot in DEM diameters, the refusal of a slot too
// narrow for the DEM spheres, and the inverse through the whole stage on closed-form responses
// made from a known (μ_r,pp, CED) recovering it.

#include "calibration/draw_down_stage.h"

#include "core/errors.h"

#include <doctest/doctest.h>

#include <atomic>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

using namespace chute::calibration;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

/// A closed-form stand-in for the slot-discharge rig, linear in (μ_r,pp, CED [kJ/m³]) with the
/// trends §4a measured: rolling resistance slows the discharge and steepens the flanks (C 0.845
/// at μ_r 0.1 against 0.66 at 0.5; ε_D 24.1° against 39.6°), cohesion does both too:
/// C = 0.89 − 0.46 μ_r − 0.002 CED, ε_D = 20° + 39° μ_r + 0.05° CED. The two responses move the
/// parameters in different ratios (Jacobian determinant −0.46 · 0.05 + 0.002 · 39 = 0.055 ≠ 0),
/// so both are fixed. Replicate r adds +0.01 / +1° (r even) or −0.01 / −1° (r odd): two packings
/// average to the exact value.
struct ClosedFormSlot {
  static double coefficient(double mu_r, double ced) { return 0.89 - 0.46 * mu_r - 0.002 * ced; }
  static double angle(double mu_r, double ced) { return 20.0 + 39.0 * mu_r + 0.05 * ced; }
};

/// The lab test: B = 60 mm, L = 0.5 m, ρ_b = 2190 kg/m³, d50 = 2.5 mm. ρ_b √g (L − k d) (B − k
/// d)^{3/2} = 2190 · 3.13209 · 0.49625 · 0.0133409 = 45.4112 kg/s per unit C.
constexpr double lab_rate_per_coefficient = 45.4112;

DrawDownStage stage_for(double mass_flow, double drained_angle_deg) {
  DrawDownStage stage;
  stage.materials.particle.density = 3500.0;
  stage.materials.particle.youngs_modulus = 100e6;
  stage.materials.particle.poisson_ratio = 0.3;
  stage.materials.wall = stage.materials.particle;
  stage.materials.wall.is_wall = true;
  stage.materials.particle_particle.friction = 0.6;
  stage.materials.particle_particle.rolling_friction = 0.2;
  stage.materials.particle_particle.restitution = 0.3;
  stage.materials.particle_wall = stage.materials.particle_particle;
  stage.materials.model.cohesion = chute::dem::CohesionModel::sjkr;
  stage.fields = {"rolling_friction", "cohesion_energy_density"};
  stage.parameters = {{"rolling_friction (draw-down)",
                       "dem.interactions[LCID,LCID].rolling_friction", 0.05, 0.6, false},
                      {"cohesion_energy_density (draw-down)",
                       "dem.interactions[LCID,LCID].cohesion_energy_density", 0.0, 100e3, false}};
  stage.lab.slot_width = 0.06;
  stage.lab.slot_length = 0.5;
  stage.lab.mass_flow = mass_flow;
  stage.lab.drained_angle = drained_angle_deg * deg;
  stage.lab.bulk_density = 2190.0;
  stage.lab.particle_diameter = 0.0025;
  stage.name = "LCID 12 %";
  stage.particle_radius = 0.005;
  stage.replicates = 2;
  stage.confirmations = 2;
  stage.refinements = 1;
  stage.design.levels = 5;
  return stage;
}

DrawDownCalibration closed_form(const DrawDownStage& stage, std::atomic<std::size_t>& runs) {
  DrawDownCalibration built = draw_down_calibration(stage, "calibration.draw_down");
  built.rigs.evaluate = [&runs](const std::vector<double>& p, std::size_t replicate) {
    ++runs;
    const double sign = replicate % 2 == 0 ? 1.0 : -1.0;
    const double ced = p[1] / 1e3;
    return std::vector<double>{ClosedFormSlot::coefficient(p[0], ced) + 0.01 * sign,
                               ClosedFormSlot::angle(p[0], ced) + 1.0 * sign, 2000.0};
  };
  return built;
}

} // namespace

TEST_CASE("draw-down stage: Beverloo's coefficient of a lab rate by hand") {
  // §4a's hand value: ρ_b = 1500, L = 0.018 m, B = 0.036 m, d = 6 mm, C = 1.03, k = 1.5 give
  // W = 0.38644 kg/s through a periodic slot (no end annulus): the coefficient returns C.
  CHECK(beverloo_slot_coefficient(0.38644, 1500.0, 9.81, 0.018, 0.036, 0.006, false) ==
        doctest::Approx(1.03).epsilon(1e-4));
  // The lab slot with ends: W = 30 kg/s through B = 60 mm, L = 0.5 m, d50 = 2.5 mm, ρ_b = 2190:
  // C = 30 / 45.4112 = 0.66062.
  CHECK(beverloo_slot_coefficient(30.0, 2190.0, 9.81, 0.5, 0.06, 0.0025) ==
        doctest::Approx(0.66062).epsilon(1e-4));
  // Without the ore's size the annulus is left out: C = 30 / (2190 · 3.13209 · 0.5 · 0.06^1.5)
  // = 30 / 50.405 = 0.59518.
  CHECK(beverloo_slot_coefficient(30.0, 2190.0, 9.81, 0.5, 0.06, 0.0) ==
        doctest::Approx(0.59518).epsilon(1e-4));
  CHECK_THROWS_AS(beverloo_slot_coefficient(1.0, 2190.0, 9.81, 0.5, 0.003, 0.0025),
                  chute::InternalError);
  // The sweep Beverloo's form fixes: a rate made at one C through any slot (B from 6 to 40 d50,
  // L from 0.1 to 2 m, ρ_b from 1500 to 2500, g on Earth and the Moon) gives that C back, and a
  // rate ∝ B^{3/2} without the annulus gives a C that rises with B towards it (the annulus
  // weighs less in a wider slot).
  const double d50 = 0.0025, c = 0.58;
  double previous = 0.0;
  for (const double b : {0.015, 0.03, 0.06, 0.1}) {
    for (const double l : {0.1, 0.5, 2.0})
      for (const double rho : {1500.0, 2500.0})
        for (const double g : {9.81, 1.62}) {
          const double w = c * rho * std::sqrt(g) * (l - 1.5 * d50) * std::pow(b - 1.5 * d50, 1.5);
          CHECK(beverloo_slot_coefficient(w, rho, g, l, b, d50) == doctest::Approx(c));
        }
    const double plain = c * 2000.0 * std::sqrt(9.81) * 0.5 * std::pow(b, 1.5);
    const double seen = beverloo_slot_coefficient(plain, 2000.0, 9.81, 0.5, b, d50);
    CHECK(seen > c);
    CHECK(seen < (previous > 0.0 ? previous : 10.0));
    previous = seen;
  }
}

TEST_CASE("draw-down stage: the plan and the rig in DEM diameters around the lab's slot") {
  const DrawDownStage stage = stage_for(30.0, 38.0);
  const DrawDownCalibration built = draw_down_calibration(stage, "calibration.draw_down");
  // d = 10 mm: box B + 16 d = 220 mm, depth 3 d = 30 mm, 50 spheres per d of width = 1100.
  CHECK(built.rig.slot_width == doctest::Approx(0.06));
  CHECK(built.rig.box_width == doctest::Approx(0.22));
  CHECK(built.rig.box_depth == doctest::Approx(0.03));
  CHECK(built.rig.particle_count == 1100);
  CHECK(built.rig_fields[1] == "particle_particle.cohesion_energy_density");
  CHECK(built.plan.design_replicates == 2);
  REQUIRE(built.plan.targets.size() == 2);
  CHECK(built.plan.targets[0].response == draw_down_flow_coefficient_response);
  CHECK(built.plan.targets[0].measured == doctest::Approx(0.66062).epsilon(1e-4));
  CHECK(built.plan.targets[0].tolerance == doctest::Approx(0.066062).epsilon(1e-4));
  CHECK(built.plan.targets[1].response == draw_down_drained_angle_response);
  CHECK(built.plan.targets[1].measured == doctest::Approx(38.0));
  CHECK(built.plan.targets[1].tolerance == 3.0);
  CHECK(built.rigs.responses.size() == 3);
  CHECK(built.rigs.identity.find("draw_down C k 1.5") != std::string::npos);
  CHECK_NOTHROW(check_draw_down_stage(stage, "calibration.draw_down"));
  // Only the angle: one target.
  DrawDownStage angle_only = stage;
  angle_only.lab.mass_flow.reset();
  CHECK(draw_down_calibration(angle_only, "calibration.draw_down").plan.targets.size() == 1);
}

TEST_CASE("draw-down stage: synthetic slot-discharge responses from a known set recover it") {
  // Known set μ_r,pp = 0.3, CED = 40 kJ/m³ inside [0.05, 0.6] x [0, 100] kJ/m³: C = 0.89 − 0.138
  // − 0.08 = 0.672, ε_D = 20 + 11.7 + 2 = 33.7°. The lab rate is the one that gives C = 0.672,
  // W = 0.672 · 45.4112 kg/s.
  const double mu_r = 0.3, ced = 40e3;
  const DrawDownStage stage =
      stage_for(ClosedFormSlot::coefficient(mu_r, 40.0) * lab_rate_per_coefficient,
                ClosedFormSlot::angle(mu_r, 40.0));
  std::atomic<std::size_t> runs{0};
  const DrawDownOutcome out = run_draw_down_calibration(stage, closed_form(stage, runs));
  const CalibrationResult& r = out.result;
  INFO(r.summary);
  CHECK(out.lab_flow_coefficient == doctest::Approx(0.672).epsilon(1e-4));
  // 25 points x 2 packings, then 2 confirmations; every target met: no refinement. The pooled
  // scatter of ±1° between two packings: √(25 · 2 · 1 / 25) = √2°.
  CHECK(r.experiments.size() == 50);
  CHECK(runs.load() == 52);
  CHECK(out.first_boxes.empty());
  REQUIRE(r.replicate_scatter.size() == 3);
  CHECK(r.replicate_scatter[1] == doctest::Approx(std::sqrt(2.0)));
  REQUIRE(r.targets.size() == 2);
  for (const ConfirmedTarget& t : r.targets) {
    CAPTURE(t.name);
    CHECK(t.status == TargetStatus::met);
  }
  CHECK(r.all_met);
  // Linear responses are exact on quadratic surfaces and the packings cancel in the means, so
  // the recovery is limited by the optimiser only: 0.5 % of each box's width (0.00275 on μ_r,
  // 0.5 kJ/m³ on CED).
  CHECK(out.calibrated.rolling_friction == doctest::Approx(mu_r).epsilon(0.00275 / mu_r));
  CHECK(out.calibrated.cohesion_energy_density == doctest::Approx(ced).epsilon(0.5e3 / ced));
  CHECK(out.calibrated.friction == 0.6); // not varied
}

TEST_CASE("draw-down stage: a target out of reach is said so") {
  // ε_D = 70° needs μ_r = (70 − 20 − 0.05 CED) / 39 > 1.28: beyond the box at any CED.
  const DrawDownStage stage = stage_for(0.672 * lab_rate_per_coefficient, 70.0);
  std::atomic<std::size_t> runs{0};
  const DrawDownOutcome out = run_draw_down_calibration(stage, closed_form(stage, runs));
  CHECK_FALSE(out.result.all_met);
  REQUIRE(out.result.targets.size() == 2);
  CHECK(out.result.targets[1].status == TargetStatus::out_of_reach);
}

TEST_CASE("draw-down stage: bad stages are refused before any rig runs") {
  const DrawDownStage good = stage_for(30.0, 38.0);
  // A 50 mm slot is 5 diameters of 10 mm spheres: refused with the numbers and the remedy
  // (spheres of at most 50 / 6 = 8.333 mm, or a slot of at least 60 mm).
  DrawDownStage s = good;
  s.lab.slot_width = 0.05;
  CHECK_THROWS_WITH_AS(check_draw_down_stage(s, "calibration.draw_down"),
                       doctest::Contains("calibration.draw_down.slot_width"), chute::InputError);
  try {
    check_draw_down_stage(s, "calibration.draw_down");
  } catch (const chute::InputError& e) {
    const std::string what = e.what();
    CHECK(what.find("5 DEM sphere diameters of 10 mm") != std::string::npos);
    CHECK(what.find("at most 8.333 mm") != std::string::npos);
    CHECK(what.find("at least 60 mm") != std::string::npos);
  }
  // A 1 m slot with 10 mm spheres: a 1160 mm box of 5800 spheres is fine; with 2 mm spheres,
  // 1032 mm of box needs 50 × 516 = 25800 spheres: refused.
  s = good;
  s.lab.slot_width = 1.0;
  CHECK_NOTHROW(draw_down_calibration(s, "calibration.draw_down"));
  s.particle_radius = 0.001;
  CHECK_THROWS_WITH_AS(draw_down_calibration(s, "calibration.draw_down"),
                       doctest::Contains("needs 25800 spheres"), chute::InputError);
  s = good;
  s.lab.mass_flow.reset();
  s.lab.drained_angle.reset();
  CHECK_THROWS_WITH_AS(check_draw_down_stage(s, "calibration.draw_down"),
                       doctest::Contains("has no target"), chute::InputError);
  s = good;
  s.replicates = 0;
  CHECK_THROWS_WITH_AS(check_draw_down_stage(s, "calibration.draw_down"),
                       doctest::Contains("calibration.draw_down.replicates"), chute::InputError);
  s = good;
  s.flow_weight = 0.0;
  s.angle_weight = 0.0;
  CHECK_THROWS_WITH_AS(check_draw_down_stage(s, "calibration.draw_down"),
                       doctest::Contains("calibration.draw_down.weights"), chute::InputError);
  s = good;
  s.lab.bulk_density = 0.0;
  CHECK_THROWS_WITH_AS(check_draw_down_stage(s, "calibration.draw_down"),
                       doctest::Contains("calibration.draw_down.mass_flow"), chute::InputError);
  // A rolling-friction box reaching below 0: the rig's own check at the box's corner.
  s = good;
  s.parameters[0].lower = -0.1;
  CHECK_THROWS_WITH_AS(
      check_draw_down_stage(s, "calibration.draw_down"),
      doctest::Contains("slot_discharge.materials.particle_particle.rolling_friction"),
      chute::InputError);
}
