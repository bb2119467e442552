#pragma once
// Test cases that run in the Release test pass only: the longest DEM runs (rigs of thousands of
// spheres, full verification pipelines), which under AddressSanitizer and UBSan cost minutes
// each and put the sanitized pass past its time budget. The sanitized pass still runs every
// other case, including smaller runs of the same code. doctest does not list a skipped case, so
// the sanitizer build's ctest does not register these at all (tests/CMakeLists.txt).

#include <doctest/doctest.h>

namespace chute::testing {

#ifdef CHUTE_SANITIZED_BUILD
inline constexpr bool sanitized_build = true;
#else
inline constexpr bool sanitized_build = false;
#endif

/// Decorator: TEST_CASE("..." * chute::testing::release_only()).
inline doctest::skip release_only() {
  return {sanitized_build};
}

} // namespace chute::testing
