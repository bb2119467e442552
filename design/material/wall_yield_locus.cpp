#include "design/material/wall_yield_locus.h"

#include "core/errors.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <vector>

namespace chute::design {

double WallLocusFit::sigma_wa_extrapolated() const {
  const double t = std::tan(phi_w);
  if (tau_wa <= 0.0)
    return 0.0;
  return t > 0.0 ? tau_wa / t : std::numeric_limits<double>::infinity();
}

double WallLocusFit::secant_angle(double sigma_w) const {
  return std::atan(std::tan(phi_w) + tau_wa / sigma_w);
}

WallLocusFit fit_wall_locus(std::span<const StressPoint> points, const char* key) {
  std::vector<double> s, t;
  for (const auto& p : points) {
    s.push_back(p.sigma);
    t.push_back(p.tau);
  }
  WallLocusFit fit;
  fit.line = fit_line(s, t, key);
  if (fit.line.slope < 0.0)
    throw InputError(key, fmt::format("gives a wall yield locus with slope {:.3g} < 0; wall shear "
                                      "stress must not fall as normal stress rises",
                                      fit.line.slope));
  fit.phi_w = std::atan(fit.line.slope);
  fit.tau_wa = fit.line.intercept;
  return fit;
}

} // namespace chute::design
