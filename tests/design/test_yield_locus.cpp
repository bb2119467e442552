#include "core/errors.h"
#include "design/material/yield_locus.h"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

using namespace chute::design;

namespace {
constexpr double deg = std::numbers::pi / 180.0;

std::vector<StressPoint> sample(const YieldLocus& l, const std::vector<double>& sigmas) {
  std::vector<StressPoint> p;
  p.reserve(sigmas.size());
  for (const double s : sigmas)
    p.push_back({s, l.tau(s)});
  return p;
}
} // namespace

TEST_SUITE("design.material.yield_locus") {
  TEST_CASE("linear fit recovers cohesion and angle from exact points") {
    const auto pts = sample(YieldLocus::linear(800.0, 35 * deg), {1000, 2500, 4000, 5500});
    const auto fit = fit_linear_locus(pts, "k");
    CHECK(fit.b == doctest::Approx(800.0).epsilon(1e-10));
    CHECK(fit.phi_t == doctest::Approx(35 * deg).epsilon(1e-10));
    CHECK(fit.line.r_squared == doctest::Approx(1.0));
  }

  TEST_CASE("Warren Spring fit recovers C, T and n from exact points") {
    for (const double n : {1.0, 1.3, 1.7, 2.0}) {
      CAPTURE(n);
      const YieldLocus truth = YieldLocus::warren_spring(1200.0, 900.0, n);
      const auto fit = fit_warren_spring(sample(truth, {800, 1800, 3000, 4200, 5000}), "k");
      // The profile search converges to ~1e-9 in ln T and n; 1e-5 leaves room for flat valleys.
      CHECK(fit.n == doctest::Approx(n).epsilon(1e-5));
      CHECK(fit.C == doctest::Approx(1200.0).epsilon(1e-5));
      CHECK(fit.T == doctest::Approx(900.0).epsilon(1e-4));
      CHECK(fit.r_squared == doctest::Approx(1.0).epsilon(1e-10));
    }
  }

  TEST_CASE("Warren Spring with n = 1 equals the linear locus") {
    const double b = 650.0, phi = 32 * deg;
    const YieldLocus lin = YieldLocus::linear(b, phi);
    const YieldLocus ws = YieldLocus::warren_spring(b, b / std::tan(phi), 1.0);
    for (const double s : {-500.0, 0.0, 1234.0, 9000.0}) {
      CHECK(ws.tau(s) == doctest::Approx(lin.tau(s)).epsilon(1e-12));
      CHECK(ws.slope(s) == doctest::Approx(lin.slope(s)).epsilon(1e-12));
    }
    // ... and fitting n = 1 to straight data returns the least-squares line.
    const auto pts = sample(lin, {900, 2100, 3300, 4800});
    const auto fit = fit_warren_spring(pts, "k", 1.0);
    CHECK(fit.C == doctest::Approx(b).epsilon(1e-6));
    CHECK(fit.C / fit.T == doctest::Approx(std::tan(phi)).epsilon(1e-6));
  }

  TEST_CASE("the shear index is held in [1, 2] and the bound is reported") {
    const YieldLocus steep = YieldLocus::warren_spring(1000.0, 400.0, 3.0);
    const auto fit = fit_warren_spring(sample(steep, {500, 1500, 2500, 3500}), "k");
    CHECK(fit.n == doctest::Approx(2.0));
    CHECK(fit.n_on_bound);
    CHECK_FALSE(fit.warnings.empty());
  }

  TEST_CASE("confidence intervals cover the truth on noisy data") {
    std::mt19937 rng(42);
    std::normal_distribution<double> noise(0.0, 15.0);
    const YieldLocus truth = YieldLocus::warren_spring(1500.0, 1100.0, 1.4);
    std::vector<StressPoint> pts;
    for (const double s : {500.0, 1000.0, 1500.0, 2000.0, 2500.0, 3000.0, 3500.0, 4000.0})
      pts.push_back({s, truth.tau(s) + noise(rng)});
    const auto fit = fit_warren_spring(pts, "k");
    CHECK(fit.C_ci95 > 0.0);
    CHECK(std::abs(fit.C - 1500.0) <= fit.C_ci95);
    CHECK(std::abs(fit.n - 1.4) <= fit.n_ci95);
    CHECK(fit.r_squared > 0.99);
  }

  TEST_CASE("the parabolic fit recovers an exact parabola and its tension intercept") {
    // tau = c0 + c1 s + c2 s^2 with roots at s = -1000 and s = 40000 (concave down).
    const double c2 = -2e-5, r1 = -1000.0, r2 = 40000.0;
    std::vector<StressPoint> pts;
    for (const double s : {500.0, 1500.0, 2500.0, 4000.0})
      pts.push_back({s, c2 * (s - r1) * (s - r2)});
    const auto fit = fit_quadratic_locus(pts, "k");
    CHECK(fit.c2 == doctest::Approx(c2).epsilon(1e-8));
    REQUIRE(fit.tension_intercept);
    CHECK(*fit.tension_intercept == doctest::Approx(1000.0).epsilon(1e-8));
  }

  TEST_CASE("for a concave-down locus sigma_a(par) < sigma_a(lin)") {
    const YieldLocus ws = YieldLocus::warren_spring(900.0, 600.0, 1.5);
    const auto pts = sample(ws, {1000, 2000, 3000, 4000});
    const auto lin = fit_linear_locus(pts, "k");
    const auto par = fit_quadratic_locus(pts, "k");
    REQUIRE(par.tension_intercept);
    CHECK(*par.tension_intercept < lin.b / std::tan(lin.phi_t));
    CHECK(*par.tension_intercept > 0.0);
  }

  TEST_CASE("too few points are input errors") {
    const std::vector<StressPoint> two{{1000, 900}, {2000, 1500}};
    CHECK_THROWS_AS(fit_warren_spring(two, "k"), chute::InputError);
    CHECK_THROWS_AS(fit_quadratic_locus(two, "k"), chute::InputError);
    const std::vector<StressPoint> one{{1000, 900}};
    CHECK_THROWS_AS(fit_linear_locus(one, "k"), chute::InputError);
    const std::vector<StressPoint> falling{{1000, 900}, {2000, 500}};
    CHECK_THROWS_AS(fit_linear_locus(falling, "k"), chute::InputError);
  }
}
