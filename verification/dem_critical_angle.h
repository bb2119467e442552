#pragma once
// The critical liner angle by DEM (docs/verification.md "Critical angle by DEM", issue 22 item 7):
// the residual-mass plate rig (dem/rigs/residual_mass.h, the vertical impact test) run with the
// design's ore on the design's liner at plate angles around the analytic critical angle. Below
// the DEM's angle the plate keeps ore, above it the plate is clean; the analytic angle agrees when
// it falls in the bracket between the steepest retaining and the flattest clean plate.

#include "dem/rigs/residual_mass.h"

#include <optional>
#include <string>
#include <vector>

namespace chute::verification {

struct DemCriticalAngleInput {
  dem::rigs::RigMaterials materials; ///< the ore (species 0) on the liner (species 1)
  double particle_radius = 0.005;    ///< the rig's spheres, the calibration's size [m]
  double impact_velocity = 3.0;      ///< the stream's speed onto the liner [m/s]
  double analytic_angle = 0.0;       ///< the design's critical angle [rad]
  /// Plate angles β* + offset, clipped to [5, 85] deg [rad].
  std::vector<double> offsets = {-0.2618, -0.1745, -0.0873, 0.0, 0.0873, 0.1745, 0.2618};
};

struct DemCriticalAngle {
  std::vector<dem::rigs::ResidualMassPoint> points; ///< in rising plate angle
  double clean_limit = 0.0; ///< a plate keeping at most one sphere over its area is clean [kg/m²]
  /// The flattest plate from which every steeper plate tested is clean, and the steepest plate
  /// below it that keeps ore [rad]; the DEM's critical angle lies between them.
  std::optional<double> first_clean, last_retaining;
  /// "agrees", "the DEM cleans flatter", "the DEM retains steeper", or why no bracket exists.
  std::string verdict;
  /// How far the analytic angle lies outside the DEM's bracket (0 inside) [rad].
  double disagreement = 0.0;
};

/// Runs the plate at every angle (validates first: InputError naming critical_angle.<field>).
DemCriticalAngle dem_critical_angle(const DemCriticalAngleInput& input);

} // namespace chute::verification
