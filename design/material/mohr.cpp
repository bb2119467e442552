#include "design/material/mohr.h"

#include "core/errors.h"

#include <fmt/format.h>

#include <cmath>

namespace chute::design {

StressPoint MohrCircle::on_plane(double alpha) const {
  return {centre + radius * std::cos(2.0 * alpha), radius * std::sin(2.0 * alpha)};
}

MohrCircle tangent_circle(const YieldLocus& locus, double sigma_T) {
  const double f = locus.tau(sigma_T), fp = locus.slope(sigma_T);
  return {sigma_T + f * fp, f * std::sqrt(1.0 + fp * fp)};
}

namespace {

// Bisection on a bracket [a, b] with g(a), g(b) of opposite sign.
template <class G> double bisect(G g, double a, double b) {
  double ga = g(a);
  for (int it = 0; it < 200 && std::abs(b - a) > 1e-13 * std::max(1.0, std::abs(a)); ++it) {
    const double m = 0.5 * (a + b), gm = g(m);
    if ((gm < 0.0) == (ga < 0.0)) {
      a = m;
      ga = gm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

std::optional<double> effective_angle(const MohrCircle& c) {
  if (c.centre > c.radius && c.centre > 0.0)
    return std::asin(c.radius / c.centre);
  return std::nullopt;
}

} // namespace

UnconfinedStrength unconfined_yield_strength(const YieldLocus& locus) {
  if (locus.kind == YieldLocus::Kind::linear) {
    if (locus.b <= 0.0)
      return {0.0, 0.0};
    const double phi = std::atan(locus.tan_phi);
    const double sigma_c = 2.0 * locus.b * std::cos(phi) / (1.0 - std::sin(phi));
    // Tangency of the circle (centre = radius = sigma_c / 2) with the line.
    return {sigma_c, 0.5 * sigma_c * (1.0 - std::sin(phi))};
  }
  if (locus.C <= 0.0)
    return {0.0, 0.0};
  // s = r, i.e. G_c(sigma_T) = sigma_T^2 + 2 sigma_T f f' - f^2 = 0 with G_c(0) = -C^2 < 0.
  auto G = [&](double s) {
    const double f = locus.tau(s), fp = locus.slope(s);
    return s * s + 2.0 * s * f * fp - f * f;
  };
  double hi = 50.0 * (locus.T + locus.C);
  for (int i = 0; i < 60 && G(hi) < 0.0; ++i)
    hi *= 2.0;
  if (G(hi) < 0.0)
    throw InternalError("unconfined_yield_strength: no bracket for the Warren Spring locus");
  const double sigma_T = bisect(G, 0.0, hi);
  return {2.0 * tangent_circle(locus, sigma_T).centre, sigma_T};
}

ConsolidationCircle major_consolidation_circle(const YieldLocus& locus, StressPoint P) {
  ConsolidationCircle out;
  const double f_P = locus.tau(P.sigma);

  auto end_point_fallback = [&]() {
    // P above the locus: the nearest admissible construction is the circle through P tangent to a
    // line of the locus' slope at P (docs/models.md §1.3, edge cases).
    const double fp = locus.slope(P.sigma);
    out.status = ConsolidationCircle::Status::end_point;
    out.circle = {P.sigma + P.tau * fp, P.tau * std::sqrt(1.0 + fp * fp)};
    out.sigma_T = P.sigma;
    out.tau_T = P.tau;
    out.warnings.push_back(fmt::format(
        "pre-shear point ({:.4g} Pa, {:.4g} Pa) lies above the yield locus (f = {:.4g} Pa): "
        "circle taken tangent at the pre-shear point",
        P.sigma, P.tau, f_P));
  };

  if (P.tau > f_P * (1.0 + 1e-12)) {
    end_point_fallback();
  } else if (locus.kind == YieldLocus::Kind::linear) {
    const double phi = std::atan(locus.tan_phi), c = std::cos(phi), s = std::sin(phi);
    const double B = P.sigma + locus.b * s * c;
    const double disc =
        B * B - c * c * (P.sigma * P.sigma + P.tau * P.tau - locus.b * locus.b * c * c);
    // Smaller root: the larger one touches the locus to the right of P, which is not physical.
    const double centre = (B - std::sqrt(std::max(0.0, disc))) / (c * c);
    const double radius = centre * s + locus.b * c;
    out.circle = {centre, radius};
    out.sigma_T = centre - radius * s;
    out.tau_T = radius * c;
  } else {
    auto G1 = [&](double sT) {
      const MohrCircle m = tangent_circle(locus, sT);
      return (P.sigma - m.centre) * (P.sigma - m.centre) + P.tau * P.tau - m.radius * m.radius;
    };
    // Scan down from P for the first sign change (the root nearest P), then bisect.
    const double lo = locus.sigma_tension();
    const int steps = 400;
    const double h = (P.sigma - lo) / steps;
    double a = P.sigma, ga = G1(a);
    bool found = ga == 0.0;
    double root = a;
    for (int i = 1; i < steps && !found; ++i) {
      const double b = P.sigma - h * i, gb = G1(b);
      if ((gb < 0.0) != (ga < 0.0)) {
        root = bisect(G1, b, a);
        found = true;
      }
      a = b;
      ga = gb;
    }
    if (!found) {
      out.status = ConsolidationCircle::Status::no_tangency;
      out.warnings.push_back(fmt::format(
          "no Mohr circle through the pre-shear point ({:.4g} Pa, {:.4g} Pa) is tangent to the "
          "Warren Spring locus on its domain sigma > -T = {:.4g} Pa",
          P.sigma, P.tau, lo));
      return out;
    }
    out.circle = tangent_circle(locus, root);
    out.sigma_T = root;
    out.tau_T = locus.tau(root);
  }
  out.delta = effective_angle(out.circle);
  if (!out.delta)
    out.warnings.emplace_back(
        "sigma_2 <= 0: no effective yield locus through the origin is tangent "
        "to the consolidation circle, so delta is undefined");
  return out;
}

} // namespace chute::design
