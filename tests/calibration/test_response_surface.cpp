// Quadratic response surfaces (docs/calibration.md §5.2): an exact quadratic is recovered to
// round-off with R² = 1 and zero (leave-one-out) residuals; a noisy one within its noise; too few
// points or a design without three levels is refused.

#include "calibration/design_of_experiments.h"
#include "calibration/response_surface.h"

#include "core/errors.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

using namespace chute::calibration;

namespace {

/// y = 3 + 0.5 x1 − 2 x2 + 1.5 x1² − 0.7 x2² + 0.9 x1 x2 (basis order 1, x1, x2, x1², x2², x1x2).
double known_quadratic(double x1, double x2) {
  return 3.0 + 0.5 * x1 - 2.0 * x2 + 1.5 * x1 * x1 - 0.7 * x2 * x2 + 0.9 * x1 * x2;
}
const Eigen::Vector<double, 6> known_coefficients(3.0, 0.5, -2.0, 1.5, -0.7, 0.9);

std::vector<Parameter> two_parameters() {
  return {{"a", "interactions[ore,liner].friction", 0.2, 0.8, false},
          {"b", "materials.ore.youngs_modulus", 1e6, 1e8, true}};
}

} // namespace

TEST_CASE("response surface: the basis and the term count") {
  CHECK(quadratic_term_count(1) == 3);
  CHECK(quadratic_term_count(2) == 6);
  CHECK(quadratic_term_count(3) == 10);
  Eigen::VectorXd x(3);
  x << 2.0, 3.0, 5.0;
  const Eigen::VectorXd b = quadratic_basis(x);
  // 1, x1, x2, x3, x1², x2², x3², x1x2, x1x3, x2x3
  const Eigen::Vector<double, 10> expected(1, 2, 3, 5, 4, 9, 25, 6, 10, 15);
  REQUIRE(b.size() == 10);
  for (Eigen::Index k = 0; k < 10; ++k)
    CHECK(b(k) == expected(k));
}

TEST_CASE("response surface: a known quadratic is recovered exactly") {
  DesignPlan plan; // 5 x 5 full factorial
  const Eigen::MatrixXd physical = design_points(two_parameters(), plan);
  REQUIRE(physical.rows() == 25);
  // The log-scale parameter's levels are even in log: 1e6, 3.16e6, 1e7, 3.16e7, 1e8.
  CHECK(physical(0, 1) == doctest::Approx(1e6));
  CHECK(physical(2, 1) == doctest::Approx(1e7));
  CHECK(physical(24, 0) == doctest::Approx(0.8));
  const Eigen::MatrixXd coded = coded_points(two_parameters(), physical);
  Eigen::VectorXd y(coded.rows());
  for (Eigen::Index i = 0; i < coded.rows(); ++i)
    y(i) = known_quadratic(coded(i, 0), coded(i, 1));
  const SurfaceFit fit = fit_quadratic(coded, y, "y");
  for (Eigen::Index k = 0; k < 6; ++k)
    CHECK(fit.coefficients(k) == doctest::Approx(known_coefficients(k)).epsilon(1e-12));
  CHECK(fit.r_squared == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(fit.rmse < 1e-12);
  REQUIRE(fit.loo_rmse.has_value());
  CHECK(*fit.loo_rmse < 1e-11);
  Eigen::VectorXd x(2);
  x << 0.3, -0.4;
  CHECK(fit.value(x) == doctest::Approx(known_quadratic(0.3, -0.4)));
  // ∂y/∂x1 = 0.5 + 3 x1 + 0.9 x2 = 0.5 + 0.9 − 0.36 = 1.04; ∂y/∂x2 = −2 − 1.4 x2 + 0.9 x1 = −1.17
  const Eigen::VectorXd g = fit.gradient(x);
  CHECK(g(0) == doctest::Approx(1.04));
  CHECK(g(1) == doctest::Approx(-1.17));
}

TEST_CASE("response surface: three parameters on a Latin hypercube") {
  const std::vector<Parameter> parameters = {
      {"a", "k.a", 0.0, 1.0, false}, {"b", "k.b", -2.0, 2.0, false}, {"c", "k.c", 1.0, 10.0, true}};
  DesignPlan plan; // automatic: a Latin hypercube of 2 x 10 points
  CHECK(resolved_kind(plan, 3) == DesignKind::latin_hypercube);
  const Eigen::MatrixXd physical = design_points(parameters, plan);
  REQUIRE(physical.rows() == 20);
  for (Eigen::Index i = 0; i < 20; ++i) {
    CHECK(physical(i, 0) > 0.0);
    CHECK(physical(i, 0) < 1.0);
    CHECK(physical(i, 2) > 1.0);
    CHECK(physical(i, 2) < 10.0);
  }
  const Eigen::MatrixXd coded = coded_points(parameters, physical);
  // y = 1 − x1 + 2 x3 + 0.5 x2² − x1 x3 + 0.25 x2 x3
  Eigen::VectorXd y(20);
  for (Eigen::Index i = 0; i < 20; ++i) {
    const double a = coded(i, 0), b = coded(i, 1), c = coded(i, 2);
    y(i) = 1.0 - a + 2.0 * c + 0.5 * b * b - a * c + 0.25 * b * c;
  }
  const SurfaceFit fit = fit_quadratic(coded, y, "y");
  const Eigen::Vector<double, 10> expected(1, -1, 0, 2, 0, 0.5, 0, 0, -1, 0.25);
  for (Eigen::Index k = 0; k < 10; ++k)
    CHECK(fit.coefficients(k) == doctest::Approx(expected(k)).epsilon(1e-9).scale(1.0));
}

TEST_CASE("response surface: a noisy quadratic is recovered within its noise") {
  // 7 x 7 factorial (n = 49, p = 6 terms), Gaussian noise σ = 0.05 on the known quadratic. The
  // RMS residual estimates σ √((n − p)/n) = 0.937 σ; the leave-one-out RMS exceeds it. The
  // largest standard error is the squares': per level x² ∈ {1, 4/9, 1/9, 0, ...}, mean 4/9,
  // Σ (x² − 4/9)² = 84/81 over seven levels, 7.26 over the 49 points, so σ/√7.26 = 0.019 (the
  // constant's is 0.27 σ = 0.014, the linear and cross terms' smaller still).
  DesignPlan plan;
  plan.levels = 7;
  const Eigen::MatrixXd coded =
      coded_points(two_parameters(), design_points(two_parameters(), plan));
  constexpr double sigma = 0.05;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, sigma);
  Eigen::VectorXd y(coded.rows());
  for (Eigen::Index i = 0; i < coded.rows(); ++i)
    y(i) = known_quadratic(coded(i, 0), coded(i, 1)) + noise(rng);
  const SurfaceFit fit = fit_quadratic(coded, y, "y");
  for (Eigen::Index k = 0; k < 6; ++k)
    CHECK(std::abs(fit.coefficients(k) - known_coefficients(k)) < 4.0 * 0.019);
  CHECK(fit.rmse > 0.6 * sigma);
  CHECK(fit.rmse < 1.3 * sigma);
  REQUIRE(fit.loo_rmse.has_value());
  CHECK(*fit.loo_rmse > fit.rmse);
  CHECK(*fit.loo_rmse < 1.5 * sigma);
  CHECK(fit.r_squared < 1.0);
  CHECK(fit.r_squared > 0.99);
}

TEST_CASE("response surface: too few points or levels are refused") {
  Eigen::MatrixXd coded(2, 1);
  coded << -1.0, 1.0;
  Eigen::VectorXd y(2);
  y << 1.0, 2.0;
  CHECK_THROWS_WITH_AS(fit_quadratic(coded, y, "slip_angle"),
                       doctest::Contains("fewer than the 3 terms"), chute::InputError);
  // Four points on two levels: x² is the constant's column, rank 2 of 3.
  Eigen::MatrixXd two_levels(4, 1);
  two_levels << -1.0, 1.0, -1.0, 1.0;
  Eigen::VectorXd y4(4);
  y4 << 1.0, 2.0, 1.1, 2.1;
  CHECK_THROWS_WITH_AS(fit_quadratic(two_levels, y4, "slip_angle"),
                       doctest::Contains("does not determine"), chute::InputError);
  // Exactly as many points as terms: an exact fit whose prediction error cannot be estimated.
  Eigen::MatrixXd three(3, 1);
  three << -1.0, 0.0, 1.0;
  Eigen::VectorXd y3(3);
  y3 << 1.0, 0.0, 3.0;
  const SurfaceFit fit = fit_quadratic(three, y3, "y");
  CHECK_FALSE(fit.loo_rmse.has_value());
  // y = 0 + 1 x + 2 x²: through (−1, 1), (0, 0), (1, 3).
  CHECK(fit.coefficients(1) == doctest::Approx(1.0));
  CHECK(fit.coefficients(2) == doctest::Approx(2.0));
}

TEST_CASE("design of experiments: bad plans are refused naming the key") {
  DesignPlan plan;
  plan.levels = 2;
  CHECK_THROWS_WITH_AS(design_points(two_parameters(), plan), doctest::Contains("levels"),
                       chute::InputError);
  DesignPlan lhs;
  lhs.kind = DesignKind::latin_hypercube;
  lhs.samples = 5; // a quadratic in two parameters has 6 terms
  try {
    design_points(two_parameters(), lhs);
    FAIL("expected an InputError");
  } catch (const chute::InputError& e) {
    CHECK(e.key() == "calibration.design.samples");
  }
}
