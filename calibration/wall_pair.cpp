#include "calibration/wall_pair.h"

#include "calibration/dem_rigs.h"

#include "core/errors.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace chute::calibration {

namespace {
constexpr double degree = std::numbers::pi / 180.0;
} // namespace

dem::rigs::WallShearSetup stage_wall_shear(const WallPairStage& stage) {
  dem::rigs::WallShearSetup rig;
  rig.materials = stage.materials;
  rig.particle_radius = stage.particle_radius;
  rig.particle_count = 300;
  rig.frame_half_length = 8.0 * stage.particle_radius;
  rig.normal_stresses = stage.normal_stresses;
  return rig;
}

dem::rigs::ResidualMassSetup stage_plate(const WallPairStage& stage) {
  dem::rigs::ResidualMassSetup rig;
  rig.materials = stage.materials;
  rig.particle_radius = stage.particle_radius;
  return rig;
}

namespace {

/// The stage's plan and rigs, checked as far as it can be without the rigs' own checks.
struct WallPairCalibration {
  WallPairOutcome out; ///< the rigs and loads filled in
  CalibrationPlan plan;
  RigSet rigs;
  std::vector<std::string> rig_fields;
};

WallPairCalibration wall_pair_calibration(const WallPairStage& stage, const std::string& key) {
  if (stage.fields.size() != stage.parameters.size() || stage.fields.empty())
    throw InputError(key + ".vary", "is empty (expected at least one particle-wall property)");
  if (!(stage.particle_radius > 0.0) || !std::isfinite(stage.particle_radius))
    throw InputError(
        key + ".particle_diameter",
        fmt::format("= {} m is out of range (expected > 0)", 2 * stage.particle_radius));
  std::vector<std::string> rig_fields;
  for (const std::string& f : stage.fields)
    rig_fields.push_back("particle_wall." + f);

  WallPairCalibration built;
  WallPairOutcome& out = built.out;
  CalibrationPlan& plan = built.plan;
  std::vector<RigSet> sets;
  plan.parameters = stage.parameters;
  out.wall_shear_rig = stage_wall_shear(stage);
  sets.push_back(wall_shear_rig_set(out.wall_shear_rig, rig_fields));
  for (const double sigma : stage.normal_stresses) {
    WallShearLoad load;
    load.normal_stress = sigma;
    load.target = wall_locus_slip_angle(stage.lab.phi_w, stage.lab.tau_wa, sigma);
    load.response = wall_shear_response(sigma);
    plan.targets.push_back(
        {fmt::format("wall friction on {} at {:g} kPa", stage.lab.liner, sigma / 1e3),
         load.response, load.target / degree, stage.slip_angle_tolerance / degree, 1.0});
    out.loads.push_back(load);
  }
  if (stage.lab.residual_mass) {
    out.residual_mass_rig = matched_residual_mass_rig(stage_plate(stage), *stage.lab.residual_mass,
                                                      key + ".residual_mass_tests");
    sets.push_back(residual_mass_rig_set(*out.residual_mass_rig, rig_fields));
    for (Target& t : residual_mass_targets(*stage.lab.residual_mass, *out.residual_mass_rig,
                                           stage.retained_mass_tolerance, stage.lab.liner))
      plan.targets.push_back(std::move(t));
  }
  plan.design = stage.design;
  plan.confirmations = stage.confirmations;
  plan.threads = stage.threads;
  plan.cache_file = stage.cache_file;
  built.rigs = combined_rig_set(sets);
  built.rig_fields = std::move(rig_fields);
  return built;
}

} // namespace

void check_wall_pair(const WallPairStage& stage, const std::string& key) {
  const WallPairCalibration built = wall_pair_calibration(stage, key);
  check_plan(built.plan, built.rigs);
}

WallPairOutcome calibrate_wall_pair(const WallPairStage& stage, const std::string& key,
                                    const std::function<void()>& after_run) {
  WallPairCalibration built = wall_pair_calibration(stage, key);
  WallPairOutcome out = std::move(built.out);
  const CalibrationPlan& plan = built.plan;
  const std::vector<std::string>& rig_fields = built.rig_fields;
  const RigSet rigs = with_after_run(std::move(built.rigs), after_run);
  RefinedCalibration refined = calibrate_refined(plan, rigs, stage.refinements);
  out.result = std::move(refined.result);
  out.boxes = std::move(refined.boxes);
  out.first_boxes = std::move(refined.first_boxes);
  const dem::rigs::RigMaterials solved =
      solved_materials(stage.materials, rig_fields, out.result.inverse.parameters);
  out.calibrated = solved.particle_wall;
  return out;
}

} // namespace chute::calibration
