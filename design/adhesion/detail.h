#pragma once
// Internals shared by the adhesion models (design/adhesion/*.cpp): input checks that throw
// InputError with a key, and the bracketed search for the largest thickness a "holds" predicate
// accepts. Not part of the API; include only from the adhesion sources.

#include "core/errors.h"
#include "design/checks.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace chute::design::adhesion_detail {

// The shared checks (design/checks.h).
using checks::deg;
using checks::out_of_range;
using checks::pi;
using checks::require_angle;
using checks::require_finite;
using checks::require_non_negative;
using checks::require_non_negative_or_inf;
using checks::require_positive;
using checks::with_unit;

constexpr double inf = std::numeric_limits<double>::infinity();

/// A wall friction angle: 0 <= phi_w < 90 deg.
inline void require_wall_angle(double phi_w, std::string_view key) {
  if (!(std::isfinite(phi_w) && phi_w >= 0.0 && phi_w < pi / 2))
    out_of_range(key, fmt::format("{:.6g} deg", phi_w / deg), "0 deg <= phi_w < 90 deg");
}

inline void require_gravity(double g) {
  require_positive(g, "g", "m/s^2");
}

// ---- bracketed thickness search ----

struct ThicknessSearch {
  enum class Outcome {
    bounded,       ///< holds on (0, t], fails just above: t is the bond depth
    unbounded,     ///< holds on (0, t_max]
    fails_at_zero, ///< fails for every sampled thickness
    holds_thick,   ///< fails for thin layers, holds from t upward (up to the next failure, if any)
  };
  Outcome outcome = Outcome::fails_at_zero;
  double t = 0.0;      ///< bounded: largest holding thickness; holds_thick: smallest one
  double t_fail = 0.0; ///< a failing thickness next to t (within the bisection tolerance)
};

/// Sample thicknesses in (0, t_max]: geometric from 1e-9 t_max (so thin films are resolved) merged
/// with a uniform grid (so thick ones are), 1600 points in all.
inline std::vector<double> scan_points(double t_max) {
  constexpr int n = 800;
  std::vector<double> ts;
  ts.reserve(2 * static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k)
    ts.push_back(std::min(t_max, t_max * std::pow(10.0, -9.0 + 9.0 * k / (n - 1))));
  for (int k = 1; k < n; ++k)
    ts.push_back(std::min(t_max, t_max * k / n)); // rounding must not step past t_max
  ts.push_back(t_max);
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
  return ts;
}

/// Bisection between `a` (where holds(a) == want_a) and `b` (where it is not); returns the pair
/// narrowed to a relative width of ~1e-15.
template <class Holds> std::pair<double, double> bisect(Holds&& holds, double a, double b) {
  const bool want_a = holds(a);
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (a + b);
    if (mid == a || mid == b || std::abs(b - a) <= 1e-15 * std::max(std::abs(a), std::abs(b)))
      break;
    if (holds(mid) == want_a)
      a = mid;
    else
      b = mid;
  }
  return {a, b};
}

/// Scan + bisection for the largest t in (0, t_max] such that holds() is true on all of (0, t].
/// `strict_at_zero` says the t = 0 state has slack in every criterion (then thin layers hold even
/// if the first sample does not). Margins are low-order polynomials in t, so a 1600-point scan
/// does not step over a failing band in practice.
/// `ts` = scan_points(t_max), which a caller searching many times may make once.
template <class Holds>
ThicknessSearch search_thickness(Holds&& holds, bool strict_at_zero, std::span<const double> ts) {
  using O = ThicknessSearch::Outcome;
  const double t_max = ts.back();
  if (strict_at_zero || holds(ts.front())) {
    double lo = strict_at_zero ? 0.0 : ts.front();
    for (const double t : ts) {
      if (holds(t)) {
        lo = t;
        continue;
      }
      const auto [a, b] = bisect(holds, lo, t);
      return {O::bounded, a, b};
    }
    return {O::unbounded, t_max, t_max};
  }
  for (std::size_t i = 1; i < ts.size(); ++i) {
    if (!holds(ts[i]))
      continue;
    const auto [a, b] = bisect(holds, ts[i - 1], ts[i]); // a fails, b holds
    return {O::holds_thick, b, a};
  }
  return {O::fails_at_zero, 0.0, ts.front()};
}

template <class Holds>
ThicknessSearch search_thickness(Holds&& holds, bool strict_at_zero, double t_max) {
  return search_thickness(std::forward<Holds>(holds), strict_at_zero, scan_points(t_max));
}

} // namespace chute::design::adhesion_detail
