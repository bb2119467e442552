#include "design/material/mohr.h"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

using namespace chute::design;

namespace {
constexpr double deg = std::numbers::pi / 180.0;

// Distance from the circle centre to the locus point must equal the radius at tangency.
void check_tangent_and_through(const ConsolidationCircle& c, const YieldLocus& l, StressPoint P) {
  const double dP = std::hypot(P.sigma - c.circle.centre, P.tau);
  CHECK(dP == doctest::Approx(c.circle.radius).epsilon(1e-9));
  const double dT = std::hypot(c.sigma_T - c.circle.centre, l.tau(c.sigma_T));
  CHECK(dT == doctest::Approx(c.circle.radius).epsilon(1e-9));
  CHECK(c.sigma_T <= P.sigma);
}
} // namespace

TEST_SUITE("design.material.mohr") {
  TEST_CASE("plane stresses: alpha = 0 gives sigma_1, alpha = 90 deg gives sigma_2") {
    const MohrCircle m{5000.0, 3000.0};
    CHECK(m.on_plane(0).sigma == doctest::Approx(8000.0));
    CHECK(m.on_plane(std::numbers::pi / 2).sigma == doctest::Approx(2000.0));
    CHECK(m.on_plane(std::numbers::pi / 4).tau == doctest::Approx(3000.0));
  }

  TEST_CASE("unconfined yield strength of a linear locus: the two closed forms") {
    for (const double phi : {5.0, 25.0, 40.0, 60.0}) {
      CAPTURE(phi);
      const double b = 700.0;
      const auto u = unconfined_yield_strength(YieldLocus::linear(b, phi * deg));
      CHECK(u.sigma_c == doctest::Approx(2 * b * std::tan((45 + phi / 2) * deg)).epsilon(1e-12));
      // The general root search on the identical Warren Spring n = 1 locus agrees.
      const auto g =
          unconfined_yield_strength(YieldLocus::warren_spring(b, b / std::tan(phi * deg), 1.0));
      CHECK(g.sigma_c == doctest::Approx(u.sigma_c).epsilon(1e-9));
    }
    CHECK(unconfined_yield_strength(YieldLocus::linear(0.0, 30 * deg)).sigma_c == 0.0);
    // phi_t -> 0: sigma_c -> 2b
    CHECK(unconfined_yield_strength(YieldLocus::linear(500.0, 1e-9)).sigma_c ==
          doctest::Approx(1000.0));
  }

  TEST_CASE("unconfined yield strength of a parabolic (n = 2) locus: sigma_c = 2C + C^2/T") {
    const double C = 1100.0, T = 700.0;
    const auto u = unconfined_yield_strength(YieldLocus::warren_spring(C, T, 2.0));
    CHECK(u.sigma_c == doctest::Approx(2 * C + C * C / T).epsilon(1e-10));
    CHECK(u.sigma_T == doctest::Approx(C).epsilon(1e-10));
  }

  TEST_CASE("major consolidation circle on a linear locus") {
    const YieldLocus l = YieldLocus::linear(800.0, 33 * deg);
    const StressPoint P{6000.0, l.tau(6000.0) * 0.98};
    const auto c = major_consolidation_circle(l, P);
    CHECK(c.status == ConsolidationCircle::Status::tangent);
    check_tangent_and_through(c, l, P);
    REQUIRE(c.delta);
    CHECK(*c.delta == doctest::Approx(std::asin(c.circle.radius / c.circle.centre)));
    // The general root search on the same locus written as Warren Spring n = 1 gives the same
    // circle.
    const YieldLocus ws = YieldLocus::warren_spring(800.0, 800.0 / std::tan(33 * deg), 1.0);
    const auto g = major_consolidation_circle(ws, P);
    CHECK(g.circle.centre == doctest::Approx(c.circle.centre).epsilon(1e-9));
    CHECK(g.circle.radius == doctest::Approx(c.circle.radius).epsilon(1e-9));
  }

  TEST_CASE("major consolidation circle on a parabolic locus: closed form") {
    const double C = 900.0, T = 500.0;
    const YieldLocus l = YieldLocus::warren_spring(C, T, 2.0);
    const StressPoint P{7000.0, l.tau(7000.0) * 0.97};
    const auto c = major_consolidation_circle(l, P);
    const double sigma_T = P.sigma - std::sqrt(C * C * (P.sigma + T) / T - P.tau * P.tau);
    CHECK(c.sigma_T == doctest::Approx(sigma_T).epsilon(1e-9));
    CHECK(c.circle.centre == doctest::Approx(sigma_T + C * C / (2 * T)).epsilon(1e-9));
    CHECK(c.circle.radius ==
          doctest::Approx(std::sqrt(C * C * (sigma_T + T) / T + std::pow(C, 4) / (4 * T * T)))
              .epsilon(1e-9));
    check_tangent_and_through(c, l, P);
  }

  TEST_CASE("a pre-shear point above the locus falls back to the end-point circle") {
    const YieldLocus l = YieldLocus::linear(500.0, 30 * deg);
    const StressPoint P{4000.0, l.tau(4000.0) * 1.2};
    const auto c = major_consolidation_circle(l, P);
    CHECK(c.status == ConsolidationCircle::Status::end_point);
    CHECK_FALSE(c.warnings.empty());
    CHECK(std::hypot(P.sigma - c.circle.centre, P.tau) == doctest::Approx(c.circle.radius));
  }

  TEST_CASE("sigma_2 <= 0 leaves delta undefined, never NaN") {
    // Very cohesive, lightly consolidated: the circle reaches into tension.
    const YieldLocus l = YieldLocus::linear(3000.0, 20 * deg);
    const auto c = major_consolidation_circle(l, {1000.0, l.tau(1000.0) * 0.999});
    CHECK(c.circle.sigma_2() <= 0.0);
    CHECK_FALSE(c.delta.has_value());
  }
}
