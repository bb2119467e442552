// The steady-state detector (verification/steady_state.h, docs/verification.md "Steady state"):
// MSER-5 truncation and the drift check on synthetic series.

#include "verification/steady_state.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

using chute::verification::detect_steady;
using chute::verification::SteadyWindow;

/// Samples every 20 ms over [0, t_end] of f(t) plus Gaussian noise of `sigma` (fixed seed).
template <class F>
void series(double t_end, double sigma, F f, std::vector<double>& t, std::vector<double>& y,
            unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  t.clear();
  y.clear();
  for (int k = 0; 0.02 * k <= t_end + 1e-12; ++k) {
    t.push_back(0.02 * k);
    y.push_back(f(0.02 * k) + (sigma > 0.0 ? noise(rng) : 0.0));
  }
}

} // namespace

TEST_CASE("steady state: a ramp then a noisy plateau is steady from the end of the ramp") {
  // 0 -> 1000 (kg/s) linearly over 2 s, then 1000 with 3 % noise to 6 s. MSER-5 truncates where
  // the batch means stop rising: within 0.3 s of the 2 s onset over a sweep of seeds.
  for (unsigned seed = 1; seed <= 10; ++seed) {
    CAPTURE(seed);
    std::vector<double> t, y;
    series(
        6.0, 30.0, [](double s) { return s < 2.0 ? 500.0 * s : 1000.0; }, t, y, seed);
    const SteadyWindow w = detect_steady(t, y);
    CHECK(w.reached);
    CHECK(w.onset == doctest::Approx(2.0).epsilon(0.15)); // 2 s +- 0.3 s
    CHECK(w.mean == doctest::Approx(1000.0).epsilon(0.01));
    CHECK(std::abs(w.drift) < 0.05);
  }
}

TEST_CASE("steady state: a pure ramp is never steady, with or without noise") {
  for (const double sigma : {0.0, 10.0, 50.0}) {
    CAPTURE(sigma);
    std::vector<double> t, y;
    series(
        6.0, sigma, [](double s) { return 100.0 + 150.0 * s; }, t, y);
    const SteadyWindow w = detect_steady(t, y);
    CHECK_FALSE(w.reached);
    CHECK_FALSE(w.reason.empty());
  }
  // A slow ramp whose noise hides it from MSER (1 % of the mean per second, 5 % noise): the drift
  // check catches it (the window's halves differ by about 2 %/s x half the window).
  std::vector<double> t, y;
  series(
      10.0, 50.0, [](double s) { return 1000.0 + 20.0 * s; }, t, y);
  chute::verification::SteadyCriteria tight;
  tight.drift_tolerance = 0.02;
  const SteadyWindow w = detect_steady(t, y, tight);
  CHECK_FALSE(w.reached);
}

TEST_CASE("steady state: a plateau from the start is steady from the start, too short a series "
          "is not") {
  std::vector<double> t, y;
  series(
      4.0, 20.0, [](double) { return 500.0; }, t, y);
  const SteadyWindow w = detect_steady(t, y);
  CHECK(w.reached);
  CHECK(w.onset < 2.0);
  series(
      0.5, 0.0, [](double) { return 500.0; }, t, y); // 26 samples: 5 batches < 8
  CHECK_FALSE(detect_steady(t, y).reached);
}

TEST_CASE("steady state: a constant series is steady, whatever its last digit does") {
  // 75 samples of 4.949332710806135, the first one ulp higher (a probe's two frames): the batch
  // means' spread is round-off, and summing raw values ranked the windows by it (MSER ended at
  // its limit, "not steady"). From deviations it is exactly 0 once the first batch is left out.
  std::vector<double> t, y;
  series(
      1.48, 0.0, [](double) { return 4.949332710806135; }, t, y);
  y.front() = std::nextafter(y.front(), 10.0);
  const SteadyWindow w = detect_steady(t, y);
  CHECK(w.reached);
  CHECK(w.onset <= 0.1 + 1e-12); // the first batch of 5 samples at most
  CHECK(w.mean == doctest::Approx(4.949332710806135).epsilon(1e-15));
  CHECK(w.drift == 0.0);
}
