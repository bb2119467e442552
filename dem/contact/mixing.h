#pragma once
// Mixing rules shared by the normal models (docs/dem/contact-laws.md §3.1) and the contact-duration
// estimate (same section). Free functions, evaluated once per species pair at set-up.

#include "dem/contact/properties.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace chute::dem::mixing {

/// 1/E* = (1 − ν_a²)/E_a + (1 − ν_b²)/E_b.
inline double effective_youngs_modulus(const Material& a, const Material& b) {
  return 1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                (1.0 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
}

/// 1/G* = 2(2 − ν_a)(1 + ν_a)/E_a + 2(2 − ν_b)(1 + ν_b)/E_b (the corrected Di Renzo form).
inline double effective_shear_modulus(const Material& a, const Material& b) {
  return 1.0 / (2.0 * (2.0 - a.poisson_ratio) * (1.0 + a.poisson_ratio) / a.youngs_modulus +
                2.0 * (2.0 - b.poisson_ratio) * (1.0 + b.poisson_ratio) / b.youngs_modulus);
}

/// β = ln e / √(ln² e + π²); 0 for e = 1, negative for e < 1.
inline double damping_beta(double e) {
  const double l = std::log(e);
  return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

/// Duration of an undamped impact on the power-law spring F = k δ^n at approach speed v:
/// δ_max = ((n+1) m* v²/(2k))^{1/(n+1)}, t_c = (2 δ_max/v) ∫₀¹ du/√(1 − u^{n+1})
///       = (2 δ_max/v) √π Γ(1/p)/(p Γ(1/p + 1/2)), p = n + 1.
/// Hertz (k = 4/3 E*√R*, n = 3/2) gives t_c = 2.943 δ_max/v; n = 1 gives π √(m*/k) for any v.
/// For n > 1 and v <= 0 the duration is unbounded (+inf).
inline double power_law_contact_time(double k, double n, double m_star, double v) {
  const double p = n + 1.0;
  const double shape =
      std::sqrt(std::numbers::pi) * std::tgamma(1.0 / p) / (p * std::tgamma(1.0 / p + 0.5));
  if (n == 1.0)
    return 2.0 * shape * std::sqrt(m_star / k);
  if (!(v > 0.0))
    return std::numeric_limits<double>::infinity();
  const double delta_max = std::pow(p * m_star * v * v / (2.0 * k), 1.0 / p);
  return 2.0 * shape * delta_max / v;
}

} // namespace chute::dem::mixing
