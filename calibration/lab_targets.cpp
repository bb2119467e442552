#include "calibration/lab_targets.h"

#include "calibration/dem_rigs.h"

#include "core/errors.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace chute::calibration {

namespace {
constexpr double degrees_per_radian = 180.0 / std::numbers::pi;

double sphere_mass(double radius, double density) {
  return 4.0 / 3.0 * std::numbers::pi * radius * radius * radius * density;
}
} // namespace

double coupon_normal_stress(const dem::rigs::TiltingCouponSetup& rig) {
  const double footprint = 4.0 * rig.bed_half_length * rig.bed_half_length;
  return static_cast<double>(rig.particle_count) *
         sphere_mass(rig.particle_radius, rig.materials.particle.density) * rig.gravity / footprint;
}

double wall_locus_slip_angle(double phi_w, double tau_wa, double sigma_n) {
  if (!(sigma_n > 0.0))
    throw Error(fmt::format("wall_locus_slip_angle: normal stress {} Pa is not positive", sigma_n));
  return std::atan(std::tan(phi_w) + tau_wa / sigma_n);
}

dem::rigs::ResidualMassSetup matched_residual_mass_rig(dem::rigs::ResidualMassSetup base,
                                                       const ResidualMassLab& lab,
                                                       const std::string& key) {
  if (!(lab.sample_area > 0.0))
    throw InputError(key + ".sample_area",
                     fmt::format("= {} m^2 is out of range (expected > 0)", lab.sample_area));
  if (lab.points.empty())
    throw InputError(key + ".tests", "is empty (expected at least one plate angle)");
  const double drop_speed_squared = 2.0 * base.gravity * base.drop_height;
  const double v_i = lab.impact_velocity;
  if (!(v_i * v_i > drop_speed_squared))
    throw InputError(key + ".impact_velocity",
                     fmt::format("= {:.3g} m/s is out of range for the rig (expected above {:.3g} "
                                 "m/s, the speed of a {:.3g} m drop alone)",
                                 v_i, std::sqrt(drop_speed_squared), base.drop_height));
  base.stream_speed = std::sqrt(v_i * v_i - drop_speed_squared);
  base.plate_half_length = 0.5 * std::sqrt(lab.sample_area);
  // The stream is narrower than the plate, as in the test: 0.4 of the plate's side.
  base.stream_half_width = std::min(base.stream_half_width, 0.4 * base.plate_half_length);
  base.plate_angles.clear();
  for (const ResidualMassLab::Point& p : lab.points)
    base.plate_angles.push_back(p.plate_angle);
  return base;
}

std::string residual_mass_target_prefix(const std::string& liner) {
  return "retained on " + liner + " at ";
}

std::vector<Target> residual_mass_targets(const ResidualMassLab& lab,
                                          const dem::rigs::ResidualMassSetup& rig,
                                          double relative_tolerance, const std::string& liner) {
  const double one_sphere =
      sphere_mass(rig.particle_radius, rig.materials.particle.density) / lab.sample_area;
  std::vector<Target> targets;
  for (const ResidualMassLab::Point& p : lab.points) {
    const double measured = p.retained_mass / lab.sample_area;
    const double deg = p.plate_angle * degrees_per_radian;
    targets.push_back({fmt::format("{}{:g} deg", residual_mass_target_prefix(liner), deg),
                       fmt::format("residual_mass.retained_per_area[{:g}deg]", deg), measured,
                       std::max(relative_tolerance * measured, one_sphere), 1.0});
  }
  return targets;
}

dem::rigs::ShearCellSetup matched_shear_cell_rig(dem::rigs::ShearCellSetup base,
                                                 const design::ShearTest& level,
                                                 const std::string& key) {
  if (level.points.empty())
    throw InputError(key + ".shear_points", "is empty (expected the level's shear points)");
  base.pre_shear_stress = level.pre_shear.sigma;
  base.shear_stresses.clear();
  for (const design::StressPoint& p : level.points)
    base.shear_stresses.push_back(p.sigma);
  return base;
}

std::vector<Target> shear_cell_targets(const design::ShearTest& level, double bulk_density,
                                       const std::string& name, double tolerance_deg,
                                       double density_tolerance) {
  const auto secant = [](const design::StressPoint& p) {
    return std::atan2(p.tau, p.sigma) * degrees_per_radian;
  };
  std::vector<Target> targets;
  targets.push_back({fmt::format("{} pre-shear at {:g} kPa", name, level.pre_shear.sigma / 1e3),
                     shear_cell_pre_shear_response, secant(level.pre_shear), tolerance_deg, 1.0});
  for (const design::StressPoint& p : level.points)
    targets.push_back({fmt::format("{} IYL point at {:g} kPa", name, p.sigma / 1e3),
                       shear_cell_response(p.sigma), secant(p), tolerance_deg, 1.0});
  if (bulk_density > 0.0)
    targets.push_back({fmt::format("{} bulk density", name), shear_cell_bulk_density_response,
                       bulk_density, density_tolerance * bulk_density, 1.0});
  return targets;
}

} // namespace chute::calibration
