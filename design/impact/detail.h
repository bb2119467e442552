#pragma once
// Internals shared by design/impact/, design/buildup/ and design/rock_box/: input checks that
// throw InputError with a key path, and a bisection. Not part of the API; include only from those
// sources.

#include "core/errors.h"
#include "design/checks.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace chute::design::impact_detail {

// The shared checks (design/checks.h).
using checks::bisect_root;
using checks::deg;
using checks::out_of_range;
using checks::pi;
using checks::require_angle;
using checks::require_angle_below;
using checks::require_angle_open;
using checks::require_finite;
using checks::require_non_negative;
using checks::require_positive;
using checks::unit_suffix;
using checks::with_unit;

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double eps = std::numeric_limits<double>::epsilon();

/// A friction coefficient: finite and >= 0.
inline void require_friction(double mu, const std::string& key) {
  require_non_negative(mu, key, "");
}

inline void require_gravity(double g, const std::string& key) {
  require_positive(g, key, "m/s^2");
}

} // namespace chute::design::impact_detail
