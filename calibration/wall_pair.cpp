#include "calibration/wall_pair.h"

#include "calibration/dem_rigs.h"

#include "core/errors.h"

#include <fmt/core.h>

#include <cmath>
#include <numbers>

namespace chute::calibration {

namespace {
constexpr double degree = std::numbers::pi / 180.0;
} // namespace

dem::rigs::TiltingCouponSetup stage_coupon(const WallPairStage& stage, std::uint64_t particles) {
  dem::rigs::TiltingCouponSetup rig;
  rig.materials = stage.materials;
  const double R = stage.particle_radius;
  rig.particle_radius = R;
  rig.particle_count = particles;
  rig.bed_half_length = 8.0 * R;
  rig.coupon_half_length = 16.0 * R;
  rig.tilt_step = 0.5 * degree;
  rig.dwell = 0.15;
  rig.max_tilt = 80.0 * degree;
  return rig;
}

dem::rigs::ResidualMassSetup stage_plate(const WallPairStage& stage) {
  dem::rigs::ResidualMassSetup rig;
  rig.materials = stage.materials;
  rig.particle_radius = stage.particle_radius;
  return rig;
}

WallPairOutcome calibrate_wall_pair(const WallPairStage& stage, const std::string& key,
                                    const std::function<void()>& after_run) {
  if (stage.fields.size() != stage.parameters.size() || stage.fields.empty())
    throw InputError(key + ".vary", "is empty (expected at least one particle-wall property)");
  if (!(stage.particle_radius > 0.0) || !std::isfinite(stage.particle_radius))
    throw InputError(
        key + ".particle_diameter",
        fmt::format("= {} m is out of range (expected > 0)", 2 * stage.particle_radius));
  std::vector<std::string> rig_fields;
  for (const std::string& f : stage.fields)
    rig_fields.push_back("particle_wall." + f);

  WallPairOutcome out;
  std::vector<RigSet> sets;
  CalibrationPlan plan;
  plan.parameters = stage.parameters;
  for (const auto& [label, particles] :
       {std::pair<const char*, std::uint64_t>{"light", 150}, {"heavy", 600}}) {
    CouponLoad load;
    load.label = label;
    load.rig = stage_coupon(stage, particles);
    load.normal_stress = coupon_normal_stress(load.rig);
    load.target = wall_locus_slip_angle(stage.lab.phi_w, stage.lab.tau_wa, load.normal_stress);
    load.response = fmt::format("coupon.slip_angle[{}]", label);
    RigSet set = tilting_coupon_rig_set(load.rig, rig_fields, 3.0 * degree, true);
    set.responses = {load.response};
    set.identity = std::string(label) + " " + set.identity;
    sets.push_back(std::move(set));
    plan.targets.push_back({fmt::format("slip angle on {}, {} bed ({:.2g} kPa)", stage.lab.liner,
                                        label, load.normal_stress / 1e3),
                            load.response, load.target / degree,
                            stage.slip_angle_tolerance / degree, 1.0});
    out.coupons.push_back(std::move(load));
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
  plan.cache_file = stage.cache_file;
  RigSet rigs = combined_rig_set(sets);
  if (after_run) {
    rigs.evaluate = [run = rigs.evaluate, after_run](const std::vector<double>& p,
                                                     std::size_t replicate) {
      std::vector<double> y = run(p, replicate);
      after_run();
      return y;
    };
  }
  out.result = calibrate(plan, rigs);
  out.calibrated = stage.materials.particle_wall;
  dem::rigs::RigMaterials solved = stage.materials;
  for (std::size_t j = 0; j < rig_fields.size(); ++j)
    set_rig_material(solved, rig_fields[j], out.result.inverse.parameters[j]);
  out.calibrated = solved.particle_wall;
  return out;
}

} // namespace chute::calibration
