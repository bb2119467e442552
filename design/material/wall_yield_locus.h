#pragma once
// Wall yield locus tau_w = tau_wa + sigma_w tan(phi_w) per liner [STD; ASTM D6128 definitions]
// (docs/models.md §1.6).

#include "design/material/yield_locus.h"

#include <span>

namespace chute::design {

struct WallLocusFit {
  double phi_w = 0.0;  ///< wall friction angle (slope of the WYL) [rad]
  double tau_wa = 0.0; ///< wall adhesion intercept, cohesive stress at the wall [Pa]
  LineFit line;        ///< slope = tan(phi_w), intercept = tau_wa
  /// Tensile wall adhesion extrapolated from the WYL, tau_wa / tan(phi_w) [DER]; infinite at phi_w
  /// = 0.
  double sigma_wa_extrapolated() const;
  /// Secant wall friction angle at normal stress sigma_w, atan(tau_w / sigma_w) (ASTM's
  /// definition).
  double secant_angle(double sigma_w) const;
};

/// Least-squares WYL through the wall shear points. Needs >= 2 points.
WallLocusFit fit_wall_locus(std::span<const StressPoint> points, const char* key);

} // namespace chute::design
