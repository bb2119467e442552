#pragma once
// Steady state of a sampled series (docs/verification.md "Steady state"): the MSER-5 truncation
// rule (White 1997; White, Cobb and Spratt 2000; recommended by Hoad, Robinson and Davies 2010)
// finds where the warm-up ends, and a drift check on what is left says whether the rest is steady
// or still changing.

#include <cstddef>
#include <string>
#include <vector>

namespace chute::verification {

struct SteadyCriteria {
  std::size_t batch = 5;       ///< samples per batch mean (the "5" of MSER-5)
  std::size_t min_batches = 4; ///< a series needs at least 2 x this many batches
  /// The means of the steady window's two halves may differ by this fraction of the window's
  /// mean magnitude (or of `scale` when larger) [-].
  double drift_tolerance = 0.05;
  double scale = 0.0; ///< a floor for the magnitude the drift is measured against (units of y)
};

struct SteadyWindow {
  bool reached = false;
  std::size_t first = 0; ///< index of the window's first sample (the truncation point)
  double onset = 0.0;    ///< t of that sample [s]
  double mean = 0.0;     ///< of y over the window
  double drift = 0.0;    ///< (mean of the second half - mean of the first half) / magnitude [-]
  std::string reason;    ///< why not steady, empty when it is
};

/// MSER-5 on y(t) (t increasing, equally spaced or not): batch means of `batch` samples, the
/// truncation d* minimising MSER(d) = sum_{j>d} (Y_j - Ybar_d)^2 / (k - d)^2 over the k batch
/// means, searched over d <= k / 2. Not steady when the series is too short (k < 2 min_batches),
/// when d* is k / 2, the search's limit (White et al.: a truncation beyond half the run means the
/// warm-up is not over within it), or when the window's halves drift apart by more than the
/// tolerance.
SteadyWindow detect_steady(const std::vector<double>& t, const std::vector<double>& y,
                           const SteadyCriteria& criteria = {});

} // namespace chute::verification
