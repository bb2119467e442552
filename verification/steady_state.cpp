#include "verification/steady_state.h"

#include "core/errors.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace chute::verification {

SteadyWindow detect_steady(const std::vector<double>& t, const std::vector<double>& y,
                           const SteadyCriteria& c) {
  CHUTE_REQUIRE(t.size() == y.size(), "a time for every sample");
  CHUTE_REQUIRE(c.batch >= 1 && c.min_batches >= 2, "MSER needs batches");
  SteadyWindow w;
  const std::size_t k = y.size() / c.batch; // whole batches; the first samples left over drop
  if (k < 2 * c.min_batches) {
    w.reason = fmt::format("{} samples: too few for {} batches of {}", y.size(), 2 * c.min_batches,
                           c.batch);
    return w;
  }
  // Batches are counted from the end so the newest samples are always in one: the skipped
  // remainder is at the start, inside any warm-up.
  const std::size_t skip = y.size() - k * c.batch;
  std::vector<double> means(k, 0.0);
  for (std::size_t j = 0; j < k; ++j) {
    for (std::size_t i = 0; i < c.batch; ++i)
      means[j] += y[skip + j * c.batch + i];
    means[j] /= static_cast<double>(c.batch);
  }
  // MSER(d) for d = k / 2 down to 0, with running sums from the end. The search stops at half
  // the batches: MSER's known end effect (a few last batch means close together by chance give
  // a small statistic) would otherwise truncate a steady series late.
  const std::size_t d_max = k / 2;
  // Sums of deviations from the newest batch mean (MSER is shift-free): summing raw values would
  // leave round-off of the mean's size in a constant series' spread and rank its windows by it.
  const double ref = means[k - 1];
  for (double& m : means)
    m -= ref;
  double sum = 0.0, sum_sq = 0.0;
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_d = 0;
  for (std::size_t j = k; j-- > 0;) {
    sum += means[j];
    sum_sq += means[j] * means[j];
    const std::size_t left = k - j;
    if (j > d_max)
      continue;
    const auto n = static_cast<double>(left);
    const double ss = std::max(0.0, sum_sq - sum * sum / n); // sum of squared deviations
    const double mser = ss / (n * n);
    if (mser <= best) { // ties go to the earlier truncation (the longer window)
      best = mser;
      best_d = j;
    }
  }
  w.first = skip + best_d * c.batch;
  w.onset = t[w.first];
  const std::size_t left = k - best_d;
  double first_half = 0.0, second_half = 0.0, all = 0.0;
  const std::size_t half = left / 2;
  for (std::size_t j = 0; j < left; ++j) {
    const double m = means[best_d + j];
    all += m;
    if (j < half)
      first_half += m;
    else if (j >= left - half)
      second_half += m;
  }
  w.mean = all / static_cast<double>(left) + ref;
  first_half /= static_cast<double>(half);
  second_half /= static_cast<double>(half);
  const double magnitude = std::max({std::abs(w.mean), c.scale, 1e-300});
  w.drift = (second_half - first_half) / magnitude;
  if (best_d == d_max) {
    w.reason = fmt::format("the warm-up does not end in the first half of the run (MSER-5 "
                           "truncates at its limit, t = {:.3g} s)",
                           w.onset);
    return w;
  }
  if (std::abs(w.drift) > c.drift_tolerance) {
    w.reason = fmt::format("still changing: the window's halves differ by {:.1f} % (allowed "
                           "{:.1f} %)",
                           100.0 * w.drift, 100.0 * c.drift_tolerance);
    return w;
  }
  w.reached = true;
  return w;
}

} // namespace chute::verification
