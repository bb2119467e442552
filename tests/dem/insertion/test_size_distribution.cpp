#include "tests/dem/insertion/helpers.h"

#include "dem/insertion/size_distribution.h"

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

using namespace chute::dem;

using chute::dem::testing::error_key;
using chute::dem::testing::input_error;

TEST_SUITE("dem.insertion.size_distribution") {

  TEST_CASE("number probability is the mass fraction over R cubed") {
    // w = 0.2, 0.3, 0.5 at R = 1, 2, 3 mm: p_k ∝ w_k / R_k³ = 0.2, 0.0375, 0.018519 (per mm³).
    const SizeSampler s({{1e-3, 0.2}, {2e-3, 0.3}, {3e-3, 0.5}}, "sizes");
    const std::array<double, 3> q = {0.2 / 1.0, 0.3 / 8.0, 0.5 / 27.0};
    const double sum = q[0] + q[1] + q[2];
    for (std::size_t k = 0; k < 3; ++k) {
      CAPTURE(k);
      CHECK(s.number_fraction(k) == doctest::Approx(q[k] / sum).epsilon(1e-14));
    }
    // Mean mass per sphere = total mass / number = ρ (4/3) π / Σ (w_k / R_k³).
    const double rho = 3000.0;
    CHECK(s.mean_mass(rho) ==
          doctest::Approx(rho * 4.0 / 3.0 * std::numbers::pi * 1e-9 / sum).epsilon(1e-14));
    CHECK(s.largest_radius() == 3e-3);
    CHECK(s.smallest_radius() == 1e-3);
  }

  TEST_CASE("20k draws reproduce the mass fractions within 4 standard deviations") {
    const std::vector<SizeClass> classes{{2e-3, 0.2}, {4e-3, 0.3}, {6e-3, 0.5}};
    const SizeSampler s(classes, "sizes");
    std::mt19937_64 rng(7);
    const std::size_t n = 20000;
    std::array<double, 3> mass = {0, 0, 0};
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = s.sample_class(rng);
      mass[k] += sphere_volume(s.radius(k));
    }
    const double total = mass[0] + mass[1] + mass[2];
    // Delta method for f_k = n_k m_k / Σ n_j m_j with multinomial counts:
    // Var f_k = (1/N) Σ_j p_j (m_j/μ)² (δ_jk − f_k)², μ = Σ p_j m_j.
    double mu = 0.0;
    for (std::size_t j = 0; j < 3; ++j)
      mu += s.number_fraction(j) * sphere_volume(s.radius(j));
    for (std::size_t k = 0; k < 3; ++k) {
      double var = 0.0;
      for (std::size_t j = 0; j < 3; ++j) {
        const double g =
            sphere_volume(s.radius(j)) / mu * ((j == k ? 1.0 : 0.0) - classes[k].mass_fraction);
        var += s.number_fraction(j) * g * g;
      }
      const double sigma = std::sqrt(var / static_cast<double>(n));
      CAPTURE(k);
      CAPTURE(sigma);
      CHECK(std::abs(mass[k] / total - classes[k].mass_fraction) < 4.0 * sigma);
    }
  }

  TEST_CASE("uniform01 stays within 0 <= u < 1 with mean 1/2") {
    std::mt19937_64 rng(1);
    double sum = 0.0, lo = 1.0, hi = 0.0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
      const double u = uniform01(rng);
      sum += u;
      lo = std::min(lo, u);
      hi = std::max(hi, u);
    }
    CHECK(lo >= 0.0);
    CHECK(hi < 1.0);
    // Standard error of the mean of U(0,1): 1/√(12 n) = 9.1e-4; 4σ.
    CHECK(std::abs(sum / n - 0.5) < 4.0 * 9.13e-4);
  }

  TEST_CASE("bad size classes name the field") {
    CHECK(error_key([] { static_cast<void>(SizeSampler({}, "dem.packs[0].sizes")); }) ==
          "dem.packs[0].sizes");
    CHECK(error_key([] { static_cast<void>(SizeSampler({{-1e-3, 1.0}}, "s")); }) == "s[0].radius");
    CHECK(error_key([] {
            static_cast<void>(SizeSampler({{1e-3, 0.5}, {std::nan(""), 0.5}}, "s"));
          }) == "s[1].radius");
    CHECK(error_key([] {
            static_cast<void>(SizeSampler({{1e-3, 0.0}, {2e-3, 1.0}}, "s"));
          }) == "s[0].mass_fraction");
    CHECK(error_key([] {
            static_cast<void>(SizeSampler({{1e-3, 0.5}, {2e-3, 0.4}}, "s"));
          }) == "s");
    CHECK(error_key([] {
            static_cast<void>(SizeSampler({{1e-3, 0.5}, {2e-3, 0.5 + 5e-7}}, "s"));
          }).empty());
    const auto e = input_error([] {
      static_cast<void>(SizeSampler({{1e-3, 0.5}, {2e-3, 0.4}}, "s"));
    });
    REQUIRE(e);
    CHECK(chute::dem::testing::contains(e->detail(), "sum to 0.9"));
  }
}
