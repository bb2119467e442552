#pragma once
// Internals shared by design/stream/ and design/flow/: input checks that throw InputError with a
// key path, and a bisection. Not part of the API; include only from those sources.

#include "core/errors.h"
#include "design/checks.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <string>

namespace chute::design::stream_detail {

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

inline void require_gravity(double g) {
  require_positive(g, "g", "m/s^2");
}

} // namespace chute::design::stream_detail
