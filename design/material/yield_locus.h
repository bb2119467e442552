#pragma once
// Instantaneous yield loci from Jenike direct-shear points (docs/models.md §1.1-1.2):
// linear (b, phi_t), Warren Spring (C, T, n) and the n = 2 parabola used for sigma_a(par).
// Stresses in Pa, compression positive; angles in rad.

#include "design/material/regression.h"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace chute::design {

/// A point (sigma, tau) on a shear test [Pa].
struct StressPoint {
  double sigma = 0.0; ///< normal stress
  double tau = 0.0;   ///< shear stress
};

/// A yield locus as a function tau = f(sigma), defined for sigma > sigma_tension().
struct YieldLocus {
  enum class Kind { linear, warren_spring };
  Kind kind = Kind::linear;
  // linear: tau = b + sigma * tan_phi
  double b = 0.0;       ///< cohesion, shear intercept [Pa]
  double tan_phi = 0.0; ///< tan(phi_t)
  // Warren Spring: (tau / C)^n = (sigma + T) / T
  double C = 0.0; ///< shear stress at sigma = 0 [Pa]
  double T = 0.0; ///< tensile strength; the locus meets tau = 0 at sigma = -T [Pa]
  double n = 1.0; ///< shear index, 1 (linear) ... 2 (parabola)

  static YieldLocus linear(double b, double phi_t);
  static YieldLocus warren_spring(double C, double T, double n);

  double tau(double sigma) const;   ///< f(sigma)
  double slope(double sigma) const; ///< f'(sigma)
  /// The tension end of the locus: tau = 0 there (-infinity for a linear locus with phi_t = 0).
  double sigma_tension() const;
};

struct LinearLocusFit {
  double b = 0.0;     ///< cohesion (shear intercept) [Pa]
  double phi_t = 0.0; ///< angle of internal friction [rad]
  LineFit line;       ///< slope = tan(phi_t), intercept = b, with R^2 and standard errors
};

/// Linear IYL by ordinary least squares on the shear points [STD]. Needs >= 2 points.
LinearLocusFit fit_linear_locus(std::span<const StressPoint> points, const char* key);

struct WarrenSpringFit {
  double C = 0.0, T = 0.0, n = 1.0;
  double r_squared = 0.0;
  double rmse = 0.0; ///< [Pa]
  /// Half-widths of the 95 % confidence intervals (Student t, linearised); 0 when the fit has
  /// no residual degrees of freedom or the parameter sits on a bound.
  double C_ci95 = 0.0, T_ci95 = 0.0, n_ci95 = 0.0;
  bool n_on_bound = false; ///< n was held at 1 or 2: the data asked for a value outside [1, 2]
  std::vector<std::string> warnings;
  YieldLocus locus() const { return YieldLocus::warren_spring(C, T, n); }
};

/// Warren Spring IYL fitted by least squares on tau with 1 <= n <= 2 [PUB form, fit DER].
/// C enters linearly, so it is solved exactly for every (T, n) and the search runs over (ln T, n).
/// `fixed_n` > 0 holds n at that value. Needs >= 3 points (2 with fixed n).
WarrenSpringFit fit_warren_spring(std::span<const StressPoint> points, const char* key,
                                  double fixed_n = 0.0);

struct QuadraticLocusFit {
  double c0 = 0.0, c1 = 0.0, c2 = 0.0; ///< tau = c0 + c1 sigma + c2 sigma^2 [Pa, -, 1/Pa]
  double r_squared = 0.0;
  /// |sigma| where the parabola, extrapolated towards tension, reaches tau = 0: sigma_a(par).
  /// Empty when it never does (a convex locus whose vertex lies above the sigma axis).
  std::optional<double> tension_intercept;
};

/// Least-squares parabola through the shear points, extrapolated to tau = 0 on the tension side
/// [DER: our reading of the thesis' "parabolic" IYL extrapolation]. Needs >= 3 points.
QuadraticLocusFit fit_quadratic_locus(std::span<const StressPoint> points, const char* key);

} // namespace chute::design
