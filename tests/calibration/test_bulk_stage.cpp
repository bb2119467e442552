// The bulk (particle-particle) stage (docs/calibration.md §7): the shear cell's targets from a
// Jenike level, the plan with replicate packings per point, and the inverse through the whole
// stage on closed-form shear cell responses made from a known (μ_pp, CED) recovering it; bad
// stages refused before any rig runs.

#include "calibration/bulk_stage.h"
#include "calibration/dem_rigs.h"

#include "core/errors.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

using namespace chute::calibration;

namespace {

constexpr double deg = 180.0 / std::numbers::pi;

/// A closed-form stand-in for the shear cell, linear Coulomb loci: the IYL τ = C + σ tan φ_t with
/// tan φ_t = 0.25 + 0.5 μ_pp and C = 0.004 m · CED (600 Pa at 150 kJ/m³), the pre-shear point
/// on a steeper line, tan φ_P = tan φ_t + 0.05, and ρ_b = 1800 − 0.001 s²/m² · CED. Replicate r
/// adds +0.3° (r even) or −0.3° (r odd) to every angle: two packings then average to the exact
/// value, the packing scatter a DEM cell has and a fit through the means removes.
struct ClosedFormCell {
  static double tan_phi_t(double mu) { return 0.25 + 0.5 * mu; }
  static double cohesion(double ced) { return 0.004 * ced; }
  static double density(double ced) { return 1800.0 - 0.001 * ced; }
};

chute::design::ShearTest level_of(double mu, double ced) {
  // The LCID 12 % low level's stresses (examples/library/ores/lcid.yaml): σ_P = 2.01 kPa,
  // σ_sh = 0.403, 0.803, 1.22, 1.63 kPa.
  chute::design::ShearTest level;
  const double c = ClosedFormCell::cohesion(ced), t = ClosedFormCell::tan_phi_t(mu);
  level.pre_shear = {2010.0, c + 2010.0 * (t + 0.05)};
  for (const double sigma : {403.0, 803.0, 1220.0, 1630.0})
    level.points.push_back({sigma, c + sigma * t});
  return level;
}

BulkStage stage_for(const chute::design::ShearTest& level, double bulk_density) {
  BulkStage stage;
  stage.materials.particle.density = 3500.0;
  stage.materials.particle.youngs_modulus = 100e6;
  stage.materials.particle.poisson_ratio = 0.3;
  stage.materials.wall = stage.materials.particle;
  stage.materials.wall.is_wall = true;
  stage.materials.particle_particle.friction = 0.6;
  stage.materials.particle_particle.rolling_friction = 0.3;
  stage.materials.particle_particle.restitution = 0.3;
  stage.materials.particle_wall = stage.materials.particle_particle;
  stage.materials.model.cohesion = chute::dem::CohesionModel::sjkr;
  stage.fields = {"friction", "cohesion_energy_density"};
  stage.parameters = {{"friction (bulk)", "dem.interactions[LCID,LCID].friction", 0.1, 0.9, false},
                      {"cohesion_energy_density (bulk)",
                       "dem.interactions[LCID,LCID].cohesion_energy_density", 0.0, 300e3, false}};
  stage.level = level;
  stage.bulk_density = bulk_density;
  stage.name = "LCID 12 %";
  stage.particle_radius = 0.005;
  stage.replicates = 2;
  stage.confirmations = 2;
  stage.refinements = 1;
  stage.design.levels = 5;
  return stage;
}

/// The stage's plan with the closed form in place of the DEM cell; `runs` counts evaluations.
BulkCalibration closed_form(const BulkStage& stage, std::atomic<std::size_t>& runs) {
  BulkCalibration built = bulk_calibration(stage, "calibration.bulk");
  const std::vector<double> stresses = built.rig.shear_stresses;
  const double sigma_p = built.rig.pre_shear_stress;
  built.rigs.evaluate = [stresses, sigma_p, &runs](const std::vector<double>& p,
                                                   std::size_t replicate) {
    ++runs;
    const double t = ClosedFormCell::tan_phi_t(p[0]), c = ClosedFormCell::cohesion(p[1]);
    const double noise = replicate % 2 == 0 ? 0.3 : -0.3;
    std::vector<double> y{std::atan(t + 0.05 + c / sigma_p) * deg + noise};
    for (const double sigma : stresses)
      y.push_back(std::atan(t + c / sigma) * deg + noise);
    y.push_back(ClosedFormCell::density(p[1]));
    return y;
  };
  return built;
}

/// The rig test's cell (tests/dem/rigs/test_shear_cell.cpp): 500 spheres of R = 5 mm, E = 10 MPa,
/// rho_p = 2500 kg/m^3, SJKR and EPSD2; the ore-ore interaction is the test's.
BulkStage rig_test_cell() {
  BulkStage stage;
  stage.materials.particle = {"ore", 1e7, 0.3, 2500.0, 0.0, 0.0, false};
  stage.materials.wall = stage.materials.particle;
  stage.materials.wall.is_wall = true;
  stage.materials.particle_wall = {0.3, 0.3, 0.1, 0.0};
  stage.materials.model = {chute::dem::NormalModel::hertz, chute::dem::CohesionModel::sjkr,
                           chute::dem::RollingModel::epsd2};
  stage.particle_radius = 0.005;
  stage.particle_count = 500;
  stage.threads = 0;
  return stage;
}

/// Two synthetic Jenike levels four times apart (sigma_P 2 and 8 kPa, shear points at a quarter
/// to three quarters of it): C = 350 and 600 Pa at tan phi_t = 0.4.
std::vector<chute::design::ShearTest> synthetic_levels() {
  std::vector<chute::design::ShearTest> levels(2);
  levels[0].pre_shear = {2000.0, 1250.0};
  levels[1].pre_shear = {8000.0, 4000.0};
  for (const double f : {0.25, 0.5, 0.75}) {
    levels[0].points.push_back({2000.0 * f, 350.0 + 0.4 * 2000.0 * f});
    levels[1].points.push_back({8000.0 * f, 600.0 + 0.4 * 8000.0 * f});
  }
  return levels;
}

} // namespace

TEST_CASE("bulk stage: the plan from a Jenike level, replicates and the density reported only") {
  const BulkStage stage = stage_for(level_of(0.45, 150e3), 1650.0);
  const BulkCalibration built = bulk_calibration(stage, "calibration.bulk");
  CHECK(built.rig.pre_shear_stress == 2010.0);
  REQUIRE(built.rig.shear_stresses.size() == 4);
  // The cell in sphere radii: 6 R to 12 R, the rig's 30 to 60 mm at R = 5 mm.
  CHECK(built.rig.inner_radius == doctest::Approx(0.03));
  CHECK(built.rig.outer_radius == doctest::Approx(0.06));
  CHECK(built.rig_fields[0] == "particle_particle.friction");
  CHECK(built.plan.design_replicates == 2);
  // Targets: pre-shear, four IYL points, ρ_b; the density of weight 0 unless fitted.
  REQUIRE(built.plan.targets.size() == 6);
  CHECK(built.plan.targets[5].response == shear_cell_bulk_density_response);
  CHECK(built.plan.targets[5].weight == 0.0);
  CHECK(built.plan.targets[5].tolerance == doctest::Approx(0.05 * 1650.0));
  // Hand: C = 600 Pa, tan φ_t = 0.475; at σ = 403 Pa τ = 600 + 191.4 = 791.4 Pa, atan(791.4 /
  // 403) = 63.01°.
  CHECK(built.plan.targets[1].measured == doctest::Approx(63.01).epsilon(1e-3));
  CHECK(built.plan.targets[1].tolerance == 2.0);
  BulkStage fitted = stage;
  fitted.fit_bulk_density = true;
  CHECK(bulk_calibration(fitted, "calibration.bulk").plan.targets[5].weight == 1.0);
  CHECK_NOTHROW(check_bulk_stage(stage, "calibration.bulk"));
}

TEST_CASE("bulk stage: synthetic shear cell responses from a known set recover it") {
  // Known set μ_pp = 0.45, CED = 150 kJ/m³ inside the box [0.1, 0.9] x [0, 300] kJ/m³; the
  // level's targets are the closed form's values there, so every angle target is reachable and
  // the two parameters are separated: μ_pp sets the slope of the locus, CED its intercept.
  const double mu = 0.45, ced = 150e3;
  const BulkStage stage = stage_for(level_of(mu, ced), ClosedFormCell::density(ced));
  std::atomic<std::size_t> runs{0};
  const BulkOutcome out = run_bulk_calibration(stage, closed_form(stage, runs));
  const CalibrationResult& r = out.result;
  INFO(r.summary);
  // 25 design points x 2 packings: the ±0.3° of the two packings cancel in the fit; their pooled
  // scatter √(Σ_i Σ_r (y_ir − ȳ_i)² / (n (R − 1))) = √(25 · 2 · 0.09 / 25) = 0.4243°.
  CHECK(r.experiments.size() == 50);
  CHECK(runs.load() == 52); // and two confirmation packings; every target met: no refinement
  CHECK(out.first_boxes.empty());
  REQUIRE(r.replicate_scatter.size() == 6);
  CHECK(r.replicate_scatter[0] == doctest::Approx(std::sqrt(0.18)));
  CHECK(r.replicate_scatter[5] == doctest::Approx(0.0).epsilon(1e-12)); // density: no noise
  // The confirmations average packings 0 and 1: their spread is that of ±0.3°, √(2 · 0.09).
  REQUIRE(r.targets.size() == 6);
  CHECK(r.targets[0].achieved_spread == doctest::Approx(std::sqrt(0.18)));
  for (const ConfirmedTarget& t : r.targets) {
    CAPTURE(t.name);
    CHECK(t.status == TargetStatus::met);
  }
  CHECK(r.all_met);
  // Recovery within 2 % of each box's width (0.016 on μ_pp, 6 kJ/m³ on CED): the secant angles
  // are not quadratic in CED (atan of C/σ), so the surfaces' error moves the solution; 0.016 in
  // μ_pp moves the 1.63 kPa secant by 0.5 · 0.016 / (1 + 0.84²) rad = 0.27°, well inside 2°.
  CHECK(out.calibrated.friction == doctest::Approx(mu).epsilon(0.016 / mu));
  CHECK(out.calibrated.cohesion_energy_density == doctest::Approx(ced).epsilon(6e3 / ced));
  // The values not varied stay as the stage gave them.
  CHECK(out.calibrated.rolling_friction == 0.3);
  CHECK(out.calibrated.restitution == 0.3);
}

namespace {

/// A Jenike level of the closed form at pre-shear stress sigma_P with shear points at 0.2, 0.4,
/// 0.6 and 0.8 of it, its cohesion c [Pa] given (the lab's may grow with consolidation).
chute::design::ShearTest closed_form_level(double sigma_p, double mu, double c) {
  chute::design::ShearTest level;
  const double t = ClosedFormCell::tan_phi_t(mu);
  level.pre_shear = {sigma_p, c + sigma_p * (t + 0.05)};
  for (const double f : {0.2, 0.4, 0.6, 0.8})
    level.points.push_back({f * sigma_p, c + f * sigma_p * t});
  return level;
}

/// closed_form() for a stage with more levels: every matched cell's responses in turn.
BulkCalibration closed_form_levels(const BulkStage& stage) {
  BulkCalibration built = bulk_calibration(stage, "calibration.bulk");
  std::vector<chute::dem::rigs::ShearCellSetup> cells{built.rig};
  cells.insert(cells.end(), built.more_rigs.begin(), built.more_rigs.end());
  built.rigs.evaluate = [cells](const std::vector<double>& p, std::size_t) {
    const double t = ClosedFormCell::tan_phi_t(p[0]), c = ClosedFormCell::cohesion(p[1]);
    std::vector<double> y;
    for (const auto& cell : cells) {
      y.push_back(std::atan(t + 0.05 + c / cell.pre_shear_stress) * deg);
      for (const double sigma : cell.shear_stresses)
        y.push_back(std::atan(t + c / sigma) * deg);
      y.push_back(ClosedFormCell::density(p[1]));
    }
    return y;
  };
  return built;
}

} // namespace

TEST_CASE("bulk stage: more Jenike levels fitted at once, a cell each") {
  // Three levels of the closed form at mu_pp = 0.45, CED = 150 kJ/m^3 (C = 600 Pa at every
  // level, as a contact law without memory of consolidation gives): 2, 5 and 10 kPa.
  const double mu = 0.45, ced = 150e3, c = ClosedFormCell::cohesion(ced);
  BulkStage stage = stage_for(closed_form_level(2000.0, mu, c), 0.0);
  stage.more_levels = {closed_form_level(5000.0, mu, c), closed_form_level(10000.0, mu, c)};
  stage.replicates = 1;
  stage.confirmations = 1;
  const BulkCalibration built = bulk_calibration(stage, "calibration.bulk");
  // One cell per level, matched to its stresses; 6 responses each (pre-shear, four secants,
  // density), the later levels' prefixed; 5 targets each (no density target).
  REQUIRE(built.more_rigs.size() == 2);
  CHECK(built.more_rigs[0].pre_shear_stress == 5000.0);
  CHECK(built.more_rigs[1].shear_stresses.back() == doctest::Approx(8000.0));
  REQUIRE(built.rigs.responses.size() == 18);
  CHECK(built.rigs.responses[0] == shear_cell_pre_shear_response);
  CHECK(built.rigs.responses[6] == more_level_prefix(0) + shear_cell_pre_shear_response);
  CHECK(built.rigs.responses[17] ==
        more_level_prefix(1) + std::string(shear_cell_bulk_density_response));
  CHECK(more_level_prefix(0) == "level[2].");
  CHECK(without_level_prefix(built.rigs.responses[6]) == shear_cell_pre_shear_response);
  CHECK(without_level_prefix(shear_cell_response(403.0)) == shear_cell_response(403.0));
  REQUIRE(built.plan.targets.size() == 15);
  CHECK(built.plan.targets[5].response == more_level_prefix(0) + shear_cell_pre_shear_response);
  CHECK(built.plan.targets[5].name == "LCID 12 % level 2 pre-shear at 5 kPa");
  CHECK(built.plan.targets[14].response == more_level_prefix(1) + shear_cell_response(8000.0));
  // The known set is recovered from all three levels' targets.
  const BulkOutcome out = run_bulk_calibration(stage, closed_form_levels(stage));
  INFO(out.result.summary);
  CHECK(out.result.all_met);
  CHECK(out.calibrated.friction == doctest::Approx(mu).epsilon(0.016 / mu));
  CHECK(out.calibrated.cohesion_energy_density == doctest::Approx(ced).epsilon(6e3 / ced));
  // A level the cell cannot match is refused by its own key.
  BulkStage bad = stage;
  bad.more_levels[1].points.back().sigma = 12000.0; // above its pre-shear
  CHECK_THROWS_WITH_AS(bulk_calibration(bad, "calibration.bulk"),
                       doctest::Contains("shear_stresses"), chute::InputError);
}

TEST_CASE("bulk stage: with the lab's cohesion rising with consolidation, the fit over both "
          "levels misses less over both than the lowest level's fit") {
  // The lab's C grows from 400 Pa at 2 kPa to 800 Pa at 10 kPa (its flow function rises); the
  // closed form's C does not depend on the level (C = 0.004 m CED), as SJKR's does not. Fitted
  // at 2 kPa alone the set meets that level and misses the 10 kPa one; fitted over both it
  // trades (here a steeper locus, mu_pp up, and less CED) and its summed squared misfit, in
  // tolerances, over all ten targets is smaller, judged by the closed form itself.
  const double mu = 0.45;
  BulkStage low = stage_for(closed_form_level(2000.0, mu, 400.0), 0.0);
  low.replicates = 1;
  low.confirmations = 1;
  BulkStage both = low;
  both.more_levels = {closed_form_level(10000.0, mu, 800.0)};
  const BulkOutcome one = run_bulk_calibration(low, closed_form_levels(low));
  CHECK(one.result.all_met);
  const BulkOutcome two = run_bulk_calibration(both, closed_form_levels(both));
  INFO(two.result.summary);
  CHECK_FALSE(two.result.all_met);
  const BulkCalibration judge = closed_form_levels(both);
  const auto misfit = [&judge](double friction, double ced) {
    const std::vector<double> y = judge.rigs.evaluate({friction, ced}, 0);
    double sum = 0.0;
    for (const Target& t : judge.plan.targets) {
      const auto at =
          std::find(judge.rigs.responses.begin(), judge.rigs.responses.end(), t.response);
      REQUIRE(at != judge.rigs.responses.end());
      const double r =
          (y[static_cast<std::size_t>(at - judge.rigs.responses.begin())] - t.measured) /
          t.tolerance;
      sum += t.weight * r * r;
    }
    return sum;
  };
  const double m_one = misfit(one.calibrated.friction, one.calibrated.cohesion_energy_density);
  const double m_two = misfit(two.calibrated.friction, two.calibrated.cohesion_energy_density);
  CAPTURE(m_one);
  CAPTURE(m_two);
  CHECK(m_two < 0.5 * m_one);
  CHECK(two.calibrated.friction > one.calibrated.friction);
}

TEST_CASE("bulk stage: a bulk density out of reach is reported plainly, without refining") {
  // The lab's 2190 kg/m³ against the closed form's 1500-1800: out of reach at every point of
  // the box. Reported (weight 0), it does not pull the fit off the angles, and the box is not
  // refined for it once the angles are met.
  const double mu = 0.45, ced = 150e3;
  BulkStage stage = stage_for(level_of(mu, ced), 2190.0);
  stage.refinements = 1;
  std::atomic<std::size_t> runs{0};
  const BulkOutcome out = run_bulk_calibration(stage, closed_form(stage, runs));
  const CalibrationResult& r = out.result;
  INFO(r.summary);
  CHECK_FALSE(r.all_met);
  CHECK(r.targets[5].status == TargetStatus::out_of_reach);
  CHECK(r.summary.find("bulk density out of reach") != std::string::npos);
  CHECK(out.first_boxes.empty()); // the angles are met on the first design: no refinement
  CHECK(runs.load() == 25 * 2 + 2);
  for (std::size_t i = 0; i < 5; ++i)
    CHECK(r.targets[i].status == TargetStatus::met);
}

TEST_CASE("bulk stage: the sphere density calibrated against the bulk density with the CED") {
  // Bulk calibration of the particle density (docs/calibration.md §8): a closed-form cell whose
  // angles depend on the CED alone (μ_pp 0.45) and whose pack has the solid fraction
  // φ = 0.55 − 5e-7 m³/J · CED, so ρ_b = φ ρ_p. Known set CED = 150 kJ/m³ (φ = 0.475) and
  // ρ_p = 4600 kg/m³: ρ_b = 2185 kg/m³, which no sphere density of the ore's 3500 reaches
  // (1662.5 kg/m³ there). The box [3500, 6000] kg/m³ holds it.
  const double mu = 0.45, ced = 150e3, rho_p = 4600.0;
  const auto phi = [](double c) { return 0.55 - 5e-7 * c; };
  BulkStage stage = stage_for(level_of(mu, ced), phi(ced) * rho_p);
  stage.fields = {"cohesion_energy_density", "density"};
  stage.parameters = {{"cohesion_energy_density (bulk)",
                       "dem.interactions[LCID,LCID].cohesion_energy_density", 0.0, 300e3, false},
                      {"density (bulk)", "dem.species[LCID].density", 3500.0, 6000.0, false}};
  stage.fit_bulk_density = true;
  BulkCalibration built = bulk_calibration(stage, "calibration.bulk");
  CHECK(built.rig_fields ==
        std::vector<std::string>{"particle_particle.cohesion_energy_density", "particle.density"});
  CHECK(built.plan.targets[5].weight == 1.0);
  const std::vector<double> stresses = built.rig.shear_stresses;
  const double sigma_p = built.rig.pre_shear_stress;
  built.rigs.evaluate = [stresses, sigma_p, phi, mu](const std::vector<double>& p, std::size_t) {
    const double t = ClosedFormCell::tan_phi_t(mu), c = ClosedFormCell::cohesion(p[0]);
    std::vector<double> y{std::atan(t + 0.05 + c / sigma_p) * deg};
    for (const double sigma : stresses)
      y.push_back(std::atan(t + c / sigma) * deg);
    y.push_back(phi(p[0]) * p[1]);
    return y;
  };
  const BulkOutcome out = run_bulk_calibration(stage, built);
  const CalibrationResult& r = out.result;
  INFO(r.summary);
  for (const ConfirmedTarget& t : r.targets) {
    CAPTURE(t.name);
    CHECK(t.status == TargetStatus::met);
  }
  // Within 2 % of each box's width (6 kJ/m³, 50 kg/m³); ρ_b within 1 % of its target.
  CHECK(out.calibrated.cohesion_energy_density == doctest::Approx(ced).epsilon(6e3 / ced));
  CHECK(out.particle_density == doctest::Approx(rho_p).epsilon(50.0 / rho_p));
  CHECK(r.targets[5].achieved == doctest::Approx(phi(ced) * rho_p).epsilon(0.01));
  // Without it the sphere density is the stage's own.
  const BulkStage plain = stage_for(level_of(mu, ced), 1650.0);
  std::atomic<std::size_t> runs{0};
  CHECK(run_bulk_calibration(plain, closed_form(plain, runs)).particle_density == 3500.0);
  // Varied but not fitted: only ρ_b pins it, so the stage is refused.
  stage.fit_bulk_density = false;
  CHECK_THROWS_WITH_AS(check_bulk_stage(stage, "calibration.bulk"),
                       doctest::Contains("calibration.bulk.vary.density"), chute::InputError);
}

TEST_CASE("bulk stage: bad stages are refused before any rig runs") {
  const BulkStage good = stage_for(level_of(0.45, 150e3), 1650.0);
  BulkStage s = good;
  s.replicates = 0;
  CHECK_THROWS_WITH_AS(check_bulk_stage(s, "calibration.bulk"),
                       doctest::Contains("calibration.bulk.replicates"), chute::InputError);
  s = good;
  s.fields.clear();
  s.parameters.clear();
  CHECK_THROWS_WITH_AS(check_bulk_stage(s, "calibration.bulk"),
                       doctest::Contains("calibration.bulk.vary"), chute::InputError);
  // A friction box reaching below 0: the shear cell's own check at the box's corner.
  s = good;
  s.parameters[0].lower = -0.1;
  CHECK_THROWS_WITH_AS(check_bulk_stage(s, "shear_cell"),
                       doctest::Contains("shear_cell.materials.particle_particle.friction"),
                       chute::InputError);
  // A level whose pre-shear stress squeezes E = 0.5 MPa spheres past 5 % overlap: E* = 0.5 MPa /
  // (2 (1 − 0.3²)) = 0.275 MPa, δ/R = (3 · 2010 / 0.275e6)^(2/3) = 0.078.
  s = good;
  s.materials.particle.youngs_modulus = 0.5e6;
  CHECK_THROWS_WITH_AS(check_bulk_stage(s, "shear_cell"),
                       doctest::Contains("shear_cell.pre_shear_stress"), chute::InputError);
}

TEST_CASE("flow function: a level's σ_c and σ_1 by the linear construction, by hand") {
  // Points on τ = 500 Pa + 0.5 σ: C = 500 Pa, φ_t = atan 0.5 = 26.565°, sin φ_t = 0.44721,
  // cos φ_t = 0.89443; σ_c = 2 C cos φ_t / (1 − sin φ_t) = 1000 × 0.89443 / 0.55279 = 1618.0 Pa.
  // The pre-shear point (4000, 2500) lies on the locus (500 + 0.5 × 4000), so the major circle is
  // tangent there: centre p = σ_P + τ_P tan φ_t = 4000 + 1250 = 5250 Pa, radius
  // τ_P / cos φ_t = 2795.1 Pa, σ_1 = 8045.1 Pa.
  chute::design::ShearTest level;
  level.pre_shear = {4000.0, 2500.0};
  for (const double sigma : {1000.0, 2000.0, 3000.0})
    level.points.push_back({sigma, 500.0 + 0.5 * sigma});
  const ShearCellFit fit = fit_level(level, "level");
  CHECK(fit.cohesion == doctest::Approx(500.0).epsilon(1e-9));
  CHECK(fit.sigma_c == doctest::Approx(1618.03).epsilon(1e-5));
  CHECK(fit.sigma_1 == doctest::Approx(8045.1).epsilon(1e-4));
  CHECK(fit.ff_c == doctest::Approx(8045.1 / 1618.03).epsilon(1e-4));
}

TEST_CASE("flow function: the DEM cell's σ_c rises with σ_1 for a cohesive pack") {
  // The rig test's cell (tests/dem/rigs/test_shear_cell.cpp: 500 spheres of R = 5 mm, E = 10 MPa,
  // ρ_p = 2500 kg/m³, μ_pp 0.5, μ_r 0.1 EPSD2) with SJKR at 300 kJ/m³, matched to two Jenike
  // levels four times apart (σ_P 2 and 8 kPa, shear points at a quarter to three quarters of
  // it), one packing each. SJKR's pull grows with the contact area, which grows with the load
  // (a ∝ (F R / E*)^{1/3}), so the consolidated cell's cohesion and σ_c rise with σ_1 as a wet
  // ore's flow function does; at 4 kPa §2b measured σ_c = 1648 ± 418 Pa over three packings.
  // The lab levels are synthetic: C = 350 and 600 Pa at tan φ_t = 0.4.
  BulkStage stage = rig_test_cell();
  const chute::dem::Interaction cohesive{0.3, 0.5, 0.1, 300e3};
  const std::vector<chute::design::ShearTest> levels = synthetic_levels();
  std::atomic<std::size_t> runs{0};
  const std::vector<FlowFunctionPoint> ff =
      flow_function(stage, cohesive, levels, 1, "calibration.bulk", [&runs] { ++runs; });
  REQUIRE(ff.size() == 2);
  CHECK(runs == 2);
  for (const FlowFunctionPoint& p : ff)
    MESSAGE("sigma_P " << p.lab.sigma_P << " Pa: lab sigma_1 " << p.lab.sigma_1 << ", sigma_c "
                       << p.lab.sigma_c << "; DEM sigma_1 " << p.dem_sigma_1 << ", sigma_c "
                       << p.dem_sigma_c << ", C " << p.dem.front().cohesion << " Pa, phi_t "
                       << p.dem.front().phi_t * deg << " deg");
  // The lab side by hand: σ_c = 2 C cos φ_t / (1 − sin φ_t), tan φ_t = 0.4 (sin 0.37139,
  // cos 0.92848): 2 × 350 × 0.92848 / 0.62861 = 1033.9 Pa and 1772.4 Pa at C = 600 Pa.
  CHECK(ff[0].lab.sigma_c == doctest::Approx(1033.9).epsilon(1e-4));
  CHECK(ff[1].lab.sigma_c == doctest::Approx(1772.4).epsilon(1e-4));
  // The DEM side: σ_1 follows the level (σ_1 > σ_P at both), and σ_c at four times the
  // consolidation exceeds the low level's by more than one packing's scatter (±25 %, §2b).
  CHECK(ff[0].dem_sigma_1 > 2000.0);
  CHECK(ff[1].dem_sigma_1 > 3.0 * ff[0].dem_sigma_1);
  CHECK(ff[0].dem_sigma_c > 0.0);
  CHECK(ff[1].dem_sigma_c > 1.5 * ff[0].dem_sigma_c);
  CHECK_THROWS_AS(flow_function(stage, cohesive, levels, 0, "calibration.bulk"), chute::InputError);
}

TEST_CASE("flow function: the DEM's strength against the test's flow function, by hand") {
  // The test's levels (σ_1, σ_c) = (4, 2), (10, 4), (18, 6) kPa, listed out of order; the DEM's
  // (σ_1, σ_c) = (3, 1.8): beyond the first segment, the test's σ_c there 2 + (3 − 4) · 2/6 =
  // 1.6667 kPa, ratio 1.08; (10, 7.2): on a level, 7.2/4 = 1.8; (14, 5): 4 + 4 · 2/8 = 5, ratio 1.
  const auto point = [](double lab_1, double lab_c, double dem_1, double dem_c) {
    FlowFunctionPoint p;
    p.lab.sigma_1 = lab_1;
    p.lab.sigma_c = lab_c;
    p.dem_sigma_1 = dem_1;
    p.dem_sigma_c = dem_c;
    return p;
  };
  const std::vector<FlowFunctionPoint> points = {
      point(10e3, 4e3, 10e3, 7.2e3), point(4e3, 2e3, 3e3, 1.8e3), point(18e3, 6e3, 14e3, 5e3)};
  const std::vector<double> r = flow_function_strength_ratio(points);
  REQUIRE(r.size() == 3);
  CHECK(r[0] == doctest::Approx(1.8));
  CHECK(r[1] == doctest::Approx(1.8 / (2.0 - 2.0 / 6.0)));
  CHECK(r[2] == doctest::Approx(1.0));
  // Outside the band only the first: 1.8 > 1.25 > 1.08.
  CHECK(r[0] > flow_function_strength_band);
  CHECK(r[1] < flow_function_strength_band);
  // One level is no trend.
  CHECK(std::isnan(flow_function_strength_ratio({points[0]}).front()));
}

TEST_CASE("flow function: a level the cell refuses is refused before any run") {
  // At E = 10 MPa the cell refuses a pre-shear stress above 20.5 kPa (§2b: the Hertz overlap
  // δ/R = (3 σ_P / E*)^{2/3} would pass 5 %); a 30 kPa level is refused by check_flow_function,
  // which runs nothing, naming the rig's key; a level with one shear point cannot carry a line.
  BulkStage stage;
  stage.materials.particle = {"ore", 1e7, 0.3, 2500.0, 0.0, 0.0, false};
  stage.materials.wall = stage.materials.particle;
  stage.materials.wall.is_wall = true;
  stage.materials.particle_particle = {0.3, 0.5, 0.1, 300e3};
  stage.materials.particle_wall = {0.3, 0.3, 0.1, 0.0};
  stage.materials.model = {chute::dem::NormalModel::hertz, chute::dem::CohesionModel::sjkr,
                           chute::dem::RollingModel::epsd2};
  std::vector<chute::design::ShearTest> levels(2);
  levels[0].pre_shear = {2000.0, 1250.0};
  levels[1].pre_shear = {30000.0, 15000.0};
  for (const double f : {0.25, 0.5, 0.75}) {
    levels[0].points.push_back({2000.0 * f, 350.0 + 0.4 * 2000.0 * f});
    levels[1].points.push_back({30000.0 * f, 600.0 + 0.4 * 30000.0 * f});
  }
  try {
    check_flow_function(stage, levels, 2, "shear_cell");
    FAIL("a 30 kPa level at E = 10 MPa was accepted");
  } catch (const chute::InputError& e) {
    CHECK(e.key() == "shear_cell.pre_shear_stress");
  }
  levels.resize(1);
  CHECK_NOTHROW(check_flow_function(stage, levels, 2, "shear_cell"));
  levels[0].points.resize(1);
  CHECK_THROWS_AS(check_flow_function(stage, levels, 2, "shear_cell"), chute::InputError);
}

TEST_CASE("flow function: a DEM locus the fit refuses is the DEM's failure, not the case's") {
  // A bed prepared without cohesion and sheared at 600 kJ/m³ (docs/calibration.md §2b
  // "Preparation"): at the 2 kPa level its locus falls with normal stress (slope -0.61), which
  // the linear-IYL fit refuses. That packing is left out; with none left at the level the flow
  // function has no answer there and says so (NoSolution naming the level and the fit's reason),
  // where it used to blame the case's shear points (an InputError on calibration.bulk.levels[0]).
  BulkStage stage = rig_test_cell();
  stage.cohesionless_preparation = true;
  const chute::dem::Interaction cohesive{0.3, 0.5, 0.1, 600e3};
  const std::vector<chute::design::ShearTest> levels = synthetic_levels();
  std::string message;
  bool input_error = false;
  try {
    (void)flow_function(stage, cohesive, levels, 1, "calibration.bulk");
  } catch (const chute::NoSolution& e) {
    message = e.what();
  } catch (const chute::InputError&) {
    input_error = true;
  }
  CHECK_FALSE(input_error);
  CAPTURE(message);
  CHECK(message.find("calibration.bulk.levels[0]") != std::string::npos);
  CHECK(message.find("could not be fitted in any of its 1 packing(s)") != std::string::npos);
  CHECK(message.find("packing 0: gives a yield locus with slope") != std::string::npos);
}
