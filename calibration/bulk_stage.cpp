#include "calibration/bulk_stage.h"

#include "calibration/dem_rigs.h"
#include "calibration/lab_targets.h"

#include "core/errors.h"

#include <fmt/core.h>

#include <cmath>

namespace chute::calibration {

dem::rigs::ShearCellSetup stage_shear_cell(const BulkStage& stage) {
  dem::rigs::ShearCellSetup rig;
  rig.materials = stage.materials;
  rig.particle_radius = stage.particle_radius;
  rig.particle_count = stage.particle_count;
  // The rig's defaults (30 and 60 mm for R = 5 mm) in sphere radii: the cell keeps its shape in
  // diameters at any sphere size, so the packing's wall layers take the same share of it.
  rig.inner_radius = 6.0 * stage.particle_radius;
  rig.outer_radius = 12.0 * stage.particle_radius;
  return rig;
}

BulkCalibration bulk_calibration(const BulkStage& stage, const std::string& key) {
  if (stage.fields.size() != stage.parameters.size() || stage.fields.empty())
    throw InputError(key + ".vary", "is empty (expected at least one particle-particle property)");
  if (!(stage.particle_radius > 0.0) || !std::isfinite(stage.particle_radius))
    throw InputError(
        key + ".particle_diameter",
        fmt::format("= {} m is out of range (expected > 0)", 2 * stage.particle_radius));
  if (stage.replicates < 1 || stage.replicates > 10)
    throw InputError(key + ".replicates",
                     fmt::format("= {} is out of range (expected 1 to 10)", stage.replicates));
  if (!(stage.angle_tolerance > 0.0 && stage.angle_tolerance <= 10.0))
    throw InputError(key + ".tolerances.angle",
                     fmt::format("= {} deg is out of range (expected above 0 to 10 deg)",
                                 stage.angle_tolerance));
  if (!(stage.density_tolerance > 0.0 && stage.density_tolerance <= 0.5))
    throw InputError(
        key + ".tolerances.bulk_density",
        fmt::format("= {} is out of range (expected above 0 to 50 %)", stage.density_tolerance));
  BulkCalibration built;
  for (const std::string& f : stage.fields)
    built.rig_fields.push_back("particle_particle." + f);
  built.rig = matched_shear_cell_rig(stage_shear_cell(stage), stage.level, key + ".level");
  built.rigs = shear_cell_rig_set(built.rig, built.rig_fields);
  CalibrationPlan& plan = built.plan;
  plan.parameters = stage.parameters;
  plan.targets = shear_cell_targets(stage.level, stage.bulk_density, stage.name,
                                    stage.angle_tolerance, stage.density_tolerance);
  if (!stage.fit_bulk_density)
    for (Target& t : plan.targets)
      if (t.response == shear_cell_bulk_density_response)
        t.weight = 0.0; // reported against the confirmation runs, not fitted
  plan.design = stage.design;
  plan.design_replicates = stage.replicates;
  plan.confirmations = stage.confirmations;
  plan.threads = stage.threads;
  plan.cache_file = stage.cache_file;
  return built;
}

void check_bulk_stage(const BulkStage& stage, const std::string& key) {
  const BulkCalibration built = bulk_calibration(stage, key);
  check_plan(built.plan, built.rigs);
}

BulkOutcome run_bulk_calibration(const BulkStage& stage, BulkCalibration built,
                                 const std::function<void()>& after_run) {
  const RigSet rigs = with_after_run(std::move(built.rigs), after_run);
  RefinedCalibration refined = calibrate_refined(built.plan, rigs, stage.refinements);
  BulkOutcome out;
  out.result = std::move(refined.result);
  out.boxes = std::move(refined.boxes);
  out.first_boxes = std::move(refined.first_boxes);
  out.rig = built.rig;
  const dem::rigs::RigMaterials solved =
      solved_materials(stage.materials, built.rig_fields, out.result.inverse.parameters);
  out.calibrated = solved.particle_particle;
  return out;
}

BulkOutcome calibrate_bulk_stage(const BulkStage& stage, const std::string& key,
                                 const std::function<void()>& after_run) {
  return run_bulk_calibration(stage, bulk_calibration(stage, key), after_run);
}

} // namespace chute::calibration
