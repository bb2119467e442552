#include "verification/dem_critical_angle.h"

#include "core/errors.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace chute::verification {

namespace {
constexpr double degree = std::numbers::pi / 180.0;
} // namespace

DemCriticalAngle dem_critical_angle(const DemCriticalAngleInput& input) {
  if (!(input.analytic_angle > 0.0 && input.analytic_angle < 0.5 * std::numbers::pi))
    throw InputError("critical_angle.analytic_angle",
                     fmt::format("= {:.4g} deg is out of range (expected 0 to 90 deg)",
                                 input.analytic_angle / degree));
  if (input.offsets.empty())
    throw InputError("critical_angle.offsets", "is empty (expected at least one plate angle)");
  dem::rigs::ResidualMassSetup rig;
  rig.materials = input.materials;
  rig.particle_radius = input.particle_radius;
  const double drop = 2.0 * rig.gravity * rig.drop_height;
  if (!(input.impact_velocity * input.impact_velocity > drop))
    throw InputError("critical_angle.impact_velocity",
                     fmt::format("= {:.3g} m/s is out of range (expected above {:.3g} m/s, the "
                                 "speed of the rig's {:g} m drop)",
                                 input.impact_velocity, std::sqrt(drop), rig.drop_height));
  rig.stream_speed = std::sqrt(input.impact_velocity * input.impact_velocity - drop);
  for (const double offset : input.offsets)
    rig.plate_angles.push_back(
        std::clamp(input.analytic_angle + offset, 5.0 * degree, 85.0 * degree));
  std::sort(rig.plate_angles.begin(), rig.plate_angles.end());
  rig.plate_angles.erase(std::unique(rig.plate_angles.begin(), rig.plate_angles.end()),
                         rig.plate_angles.end());
  rig.validate("critical_angle");

  DemCriticalAngle out;
  const dem::rigs::ResidualMassResult r = dem::rigs::run_residual_mass(rig);
  out.points = r.points;
  const double R = rig.particle_radius;
  out.clean_limit =
      rig.materials.particle.density * 4.0 / 3.0 * std::numbers::pi * R * R * R / r.plate_area;
  // From the steepest plate down: the run of clean plates ends at the first that keeps ore.
  for (auto it = out.points.rbegin(); it != out.points.rend(); ++it) {
    if (it->retained_mass_per_area <= out.clean_limit) {
      out.first_clean = it->plate_angle;
    } else {
      out.last_retaining = it->plate_angle;
      break;
    }
  }
  const double beta = input.analytic_angle;
  if (!out.first_clean) {
    out.verdict = fmt::format("the DEM retains ore on every plate up to {:.0f} deg: it is stickier "
                              "than the design's angle of {:.1f} deg says",
                              out.points.back().plate_angle / degree, beta / degree);
    out.disagreement = std::max(0.0, out.points.back().plate_angle - beta);
  } else if (!out.last_retaining) {
    out.verdict = fmt::format("every plate from {:.0f} deg is clean in the DEM: it cleans flatter "
                              "than the design's {:.1f} deg, or the test range starts too steep",
                              out.points.front().plate_angle / degree, beta / degree);
    out.disagreement = std::max(0.0, beta - out.points.front().plate_angle);
  } else if (beta < *out.last_retaining) {
    out.verdict = "the DEM retains steeper";
    out.disagreement = *out.last_retaining - beta;
  } else if (beta > *out.first_clean) {
    out.verdict = "the DEM cleans flatter";
    out.disagreement = beta - *out.first_clean;
  } else {
    out.verdict = "agrees";
  }
  return out;
}

} // namespace chute::verification
