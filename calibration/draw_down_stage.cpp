#include "calibration/draw_down_stage.h"

#include "calibration/dem_rigs.h"

#include "core/errors.h"

#include <fmt/core.h>

#include <cmath>
#include <numbers>

namespace chute::calibration {

namespace {
constexpr double degrees_per_radian = 180.0 / std::numbers::pi;
} // namespace

double beverloo_slot_coefficient(double mass_flow, double bulk_density, double gravity,
                                 double slot_length, double slot_width, double particle_diameter,
                                 bool end_annulus) {
  const double open_width = slot_width - draw_down_annulus_k * particle_diameter;
  const double open_length =
      end_annulus ? slot_length - draw_down_annulus_k * particle_diameter : slot_length;
  if (!(open_width > 0.0) || !(open_length > 0.0) || !(bulk_density > 0.0) || !(gravity > 0.0))
    throw InternalError(fmt::format("beverloo_slot_coefficient: B − k d = {} m, L = {} m, ρ_b = "
                                    "{} kg/m³, g = {} m/s²",
                                    open_width, open_length, bulk_density, gravity));
  return mass_flow / (bulk_density * std::sqrt(gravity) * open_length * std::pow(open_width, 1.5));
}

dem::rigs::SlotDischargeSetup stage_slot_discharge(const DrawDownStage& stage) {
  dem::rigs::SlotDischargeSetup rig;
  rig.materials = stage.materials;
  rig.particle_radius = stage.particle_radius;
  const double d = 2.0 * stage.particle_radius;
  rig.slot_width = stage.lab.slot_width;
  // §4a's box in sphere diameters around the lab's slot: 8 d of stagnant flank each side (the
  // drained angle is fitted on them) and 3 d of periodic depth.
  rig.box_width = stage.lab.slot_width + 16.0 * d;
  rig.box_depth = 3.0 * d;
  rig.particle_count = stage.particle_count > 0
                           ? stage.particle_count
                           : static_cast<std::uint64_t>(std::lround(50.0 * rig.box_width / d));
  rig.gravity = stage.lab.gravity;
  return rig;
}

DrawDownCalibration draw_down_calibration(const DrawDownStage& stage, const std::string& key) {
  if (stage.fields.size() != stage.parameters.size() || stage.fields.empty())
    throw InputError(key + ".vary", "is empty (expected at least one particle-particle property)");
  if (!(stage.particle_radius > 0.0) || !std::isfinite(stage.particle_radius))
    throw InputError(
        key + ".particle_diameter",
        fmt::format("= {} m is out of range (expected > 0)", 2 * stage.particle_radius));
  const DrawDownLab& lab = stage.lab;
  const double d = 2.0 * stage.particle_radius;
  if (!(lab.slot_width >= draw_down_min_slot_diameters * d))
    throw InputError(
        key + ".slot_width",
        fmt::format("= {:.4g} mm is {:.3g} DEM sphere diameters of {:.4g} mm "
                    "(calibration.particle_diameter); the slot-discharge rig needs at least {:g} "
                    "(narrower slots jam intermittently and fall below Beverloo's rate): use "
                    "spheres of at most {:.4g} mm, or a lab test with a slot of at least {:.4g} mm",
                    1e3 * lab.slot_width, lab.slot_width / d, 1e3 * d, draw_down_min_slot_diameters,
                    1e3 * lab.slot_width / draw_down_min_slot_diameters,
                    1e3 * draw_down_min_slot_diameters * d));
  if (!lab.mass_flow && !lab.drained_angle)
    throw InputError(key, "has no target (expected mass_flow with slot_length, drained_angle, or "
                          "both)");
  if (stage.replicates < 1 || stage.replicates > 10)
    throw InputError(key + ".replicates",
                     fmt::format("= {} is out of range (expected 1 to 10)", stage.replicates));
  if (!(stage.flow_tolerance >= 0.01 && stage.flow_tolerance <= 0.5))
    throw InputError(key + ".tolerances.mass_flow",
                     fmt::format("= {:.3g} % is out of range (expected 1 % to 50 %)",
                                 100 * stage.flow_tolerance));
  if (!(stage.angle_tolerance >= 0.1 && stage.angle_tolerance <= 10.0))
    throw InputError(key + ".tolerances.drained_angle",
                     fmt::format("= {:.3g} deg is out of range (expected 0.1 deg to 10 deg)",
                                 stage.angle_tolerance));
  DrawDownCalibration built;
  for (const std::string& f : stage.fields)
    built.rig_fields.push_back("particle_particle." + f);
  built.rig = stage_slot_discharge(stage);
  // A wide lab slot against fine spheres fills the box with more spheres than a calibration's
  // hundreds of runs can afford (the cost grows linearly with them).
  constexpr std::uint64_t max_particles = 20000;
  if (built.rig.particle_count > max_particles)
    throw InputError(
        key + (stage.particle_count > 0 ? ".particles" : ".slot_width"),
        fmt::format("needs {} spheres in a box of {:.4g} mm (B + 16 d, d = {:.4g} mm), more than "
                    "{} (expected fewer; use coarser spheres, down to B / 6 = {:.4g} mm)",
                    built.rig.particle_count, 1e3 * built.rig.box_width, 1e3 * d, max_particles,
                    1e3 * lab.slot_width / draw_down_min_slot_diameters));
  CalibrationPlan& plan = built.plan;
  const std::string slot = fmt::format("B = {:.4g} mm", 1e3 * lab.slot_width);
  if (lab.mass_flow) {
    const double open = draw_down_annulus_k * lab.particle_diameter;
    if (!(lab.slot_width > open))
      throw InputError(key + ".slot_width",
                       fmt::format("= {:.4g} mm leaves no opening after Beverloo's empty annulus "
                                   "k d = {:g} × {:.4g} mm of the ore's d50",
                                   1e3 * lab.slot_width, draw_down_annulus_k,
                                   1e3 * lab.particle_diameter));
    if (!(lab.slot_length > open))
      throw InputError(key + ".slot_length",
                       fmt::format("= {:.4g} mm leaves no opening after Beverloo's empty annulus "
                                   "k d = {:g} × {:.4g} mm of the ore's d50",
                                   1e3 * lab.slot_length, draw_down_annulus_k,
                                   1e3 * lab.particle_diameter));
    if (!(lab.bulk_density > 0.0))
      throw InputError(key + ".mass_flow", "is given, but the sample has no bulk_density to turn "
                                           "it into Beverloo's coefficient");
    built.lab_flow_coefficient =
        beverloo_slot_coefficient(*lab.mass_flow, lab.bulk_density, lab.gravity, lab.slot_length,
                                  lab.slot_width, lab.particle_diameter, true);
    plan.targets.push_back({fmt::format("{}: draw-down flow coefficient C ({})", stage.name, slot),
                            draw_down_flow_coefficient_response, built.lab_flow_coefficient,
                            stage.flow_tolerance * built.lab_flow_coefficient, stage.flow_weight});
  }
  if (lab.drained_angle)
    plan.targets.push_back(
        {fmt::format("{}: drained angle ({})", stage.name, slot), draw_down_drained_angle_response,
         *lab.drained_angle * degrees_per_radian, stage.angle_tolerance, stage.angle_weight});
  bool fitted = false;
  for (const Target& t : plan.targets)
    fitted = fitted || t.weight > 0.0;
  if (!fitted)
    throw InputError(key + ".weights", "gives every target weight 0 (expected at least one "
                                       "fitted target)");

  // The rig set: an arching point is censored (W = 0, ε_D = 90°) so that a box reaching into
  // arching ground still runs; W becomes C at the DEM's spheres, in a periodic slot (no end
  // annulus), so that the target does not carry the coarse spheres' wider empty annulus.
  const RigSet slot_rigs = slot_discharge_rig_set(built.rig, built.rig_fields, true);
  RigSet& rigs = built.rigs;
  rigs.responses = {draw_down_flow_coefficient_response, draw_down_drained_angle_response,
                    draw_down_bulk_density_response};
  rigs.identity = slot_rigs.identity + fmt::format(" | draw_down C k {}", draw_down_annulus_k);
  rigs.check = slot_rigs.check;
  const double g = built.rig.gravity, length = built.rig.box_depth, width = built.rig.slot_width;
  rigs.evaluate = [run = slot_rigs.evaluate, g, length, width, d](const std::vector<double>& p,
                                                                  std::size_t replicate) {
    const std::vector<double> y = run(p, replicate); // W, ε_D, ρ_b
    const double c = y[0] > 0.0 && y[2] > 0.0
                         ? beverloo_slot_coefficient(y[0], y[2], g, length, width, d, false)
                         : 0.0;
    return std::vector<double>{c, y[1], y[2]};
  };
  plan.parameters = stage.parameters;
  plan.design = stage.design;
  plan.design_replicates = stage.replicates;
  plan.confirmations = stage.confirmations;
  plan.threads = stage.threads;
  plan.cache_file = stage.cache_file;
  return built;
}

void check_draw_down_stage(const DrawDownStage& stage, const std::string& key) {
  const DrawDownCalibration built = draw_down_calibration(stage, key);
  check_plan(built.plan, built.rigs);
}

DrawDownOutcome run_draw_down_calibration(const DrawDownStage& stage, DrawDownCalibration built,
                                          const std::function<void()>& after_run) {
  const RigSet rigs = with_after_run(std::move(built.rigs), after_run);
  RefinedCalibration refined = calibrate_refined(built.plan, rigs, stage.refinements);
  DrawDownOutcome out;
  out.result = std::move(refined.result);
  out.boxes = std::move(refined.boxes);
  out.first_boxes = std::move(refined.first_boxes);
  out.rig = built.rig;
  out.lab_flow_coefficient = built.lab_flow_coefficient;
  const dem::rigs::RigMaterials solved =
      solved_materials(stage.materials, built.rig_fields, out.result.inverse.parameters);
  out.calibrated = solved.particle_particle;
  return out;
}

DrawDownOutcome calibrate_draw_down_stage(const DrawDownStage& stage, const std::string& key,
                                          const std::function<void()>& after_run) {
  return run_draw_down_calibration(stage, draw_down_calibration(stage, key), after_run);
}

} // namespace chute::calibration
