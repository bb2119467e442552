#pragma once
// Rock-box alternative to the hood and spoon [DER sizing procedure on the §5 rock-box model]: a
// box with a horizontal floor below the head pulley, its lip toward the pulley and its back wall
// forward, sized so the stream lands on the retained (static) material, drains over the lip and
// falls onto the receiving belt. Reports plainly when a rock box is the wrong choice (wet and
// sticky ore whose static zone grows, a layer that does not drain).

#include "design/rock_box/rock_box.h"
#include "design/stream/trajectory.h"

#include <optional>

namespace chute::design {

struct RockBoxDesignInput {
  double floor_y = 0.0;      ///< height of the box floor in the trajectory frame [m]
  double ceiling_y = 0.0;    ///< the highest the retained material may reach [m]
  double lip_height = 0.3;   ///< h_s [m]
  double static_angle = 0.0; ///< gamma_s [rad]
  double margin = 0.1;       ///< the stream lands at least this far inside the static zone [m]
  double x_min = 0.3, x_max = 4.0;         ///< lip positions searched [m]
  double width_min = 0.5, width_max = 3.0; ///< box widths W_rb searched [m]
  double mdot = 0.0, rho_s = 0.0, b_w = 0.0;
  double mu_int = 0.0;     ///< stream over retained ore
  double tau_a = 0.0;      ///< adhesion drag between the flowing layer and the static zone [Pa]
  bool wet_sticky = false; ///< cohesive ore: the static zone grows
  double g = 9.81;
};

struct RockBoxDesign {
  RockBoxRecommendation recommendation = RockBoxRecommendation::trajectory_misses_static_zone;
  double lip_x = 0.0;   ///< lip position forward of the pulley centre [m]
  double width = 0.0;   ///< W_rb [m]
  RockBoxResult result; ///< the §5 sizing of the chosen box (its own frame: x from the lip)
  int candidates = 0;
};

/// Searches lip position x width for a box the stream lands in (suitable first, then the least
/// bad recommendation, preferring an impact near the middle of the static zone). The trajectory is
/// the stream centroid, flown freely. Throws InputError for an impossible box (ceiling below the
/// lip, gamma_s outside (0, 90 deg)).
RockBoxDesign design_rock_box(const RockBoxDesignInput& input, const Trajectory& centroid);

} // namespace chute::design
