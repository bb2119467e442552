#include "design/uncertainty/statistics.h"

#include "core/errors.h"

#include <algorithm>
#include <boost/math/distributions/binomial.hpp>
#include <boost/math/special_functions/beta.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace chute::design::uncertainty {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double tail_95 = 0.025; // each side of a two-sided 95 % interval

bool any_nan(std::span<const double> v) {
  return std::any_of(v.begin(), v.end(), [](double x) { return std::isnan(x); });
}

/// Average ranks (1-based), ties sharing the mean of their ranks.
std::vector<double> average_ranks(std::span<const double> v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> rank(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i + 1;
    while (j < order.size() && v[order[j]] == v[order[i]])
      ++j;
    const double mean_rank = 0.5 * static_cast<double>(i + 1 + j); // ranks i+1 .. j
    for (std::size_t k = i; k < j; ++k)
      rank[order[k]] = mean_rank;
    i = j;
  }
  return rank;
}

} // namespace

ProbabilityEstimate probability(std::size_t events, std::size_t samples) {
  CHUTE_REQUIRE(samples >= 1 && events <= samples, "probability needs 0 <= events <= samples >= 1");
  ProbabilityEstimate e;
  e.events = events;
  e.samples = samples;
  const auto k = static_cast<double>(events);
  const auto n = static_cast<double>(samples);
  e.p = k / n;
  e.standard_error = std::sqrt(e.p * (1.0 - e.p) / n);
  // Clopper-Pearson: the bounds are beta quantiles, B(a/2; k, n-k+1) and B(1-a/2; k+1, n-k).
  e.lower95 = events == 0 ? 0.0 : boost::math::ibeta_inv(k, n - k + 1.0, tail_95);
  e.upper95 = events == samples ? 1.0 : boost::math::ibeta_inv(k + 1.0, n - k, 1.0 - tail_95);
  return e;
}

QuantileEstimate quantile(std::span<const double> values, double level) {
  CHUTE_REQUIRE(!values.empty(), "quantile needs at least one value");
  CHUTE_REQUIRE(level > 0.0 && level < 1.0, "quantile needs 0 < level < 1");
  CHUTE_REQUIRE(!any_nan(values), "quantile refuses NaN values");
  std::vector<double> x(values.begin(), values.end());
  std::sort(x.begin(), x.end());
  const std::size_t n = x.size();

  QuantileEstimate q;
  q.level = level;
  // Type 7: h = (n - 1) level, between x[j] and x[j + 1] (0-based).
  const double h = static_cast<double>(n - 1) * level;
  const auto j = static_cast<std::size_t>(std::floor(h));
  const double f = h - static_cast<double>(j);
  if (j + 1 >= n || f == 0.0 || x[j] == x[j + 1] || std::isinf(x[j]))
    q.value = x[j];
  else if (std::isinf(x[j + 1]))
    q.value = x[j + 1];
  else
    q.value = x[j] + f * (x[j + 1] - x[j]);

  // Order-statistic interval: P(x_(r) <= xi) = P(Bin(n, level) >= r). With B(k) the binomial
  // cdf, the lower rank is l = k_lo + 1 for the largest k_lo with B(k_lo) <= 2.5 %, the upper
  // rank u = k_hi + 1 for the smallest k_hi with B(k_hi) >= 97.5 %; coverage B(k_hi) - B(k_lo)
  // >= 95 %. In 0-based indices the bounds are x[k_lo] and x[k_hi].
  const boost::math::binomial_distribution<double> bin(static_cast<double>(n), level);
  const auto cdf = [&](std::size_t k) { return boost::math::cdf(bin, static_cast<double>(k)); };
  // Largest k in [0, n] with cdf(k) <= tail, or none: binary search on the monotone cdf.
  std::size_t lo = 0, hi = n + 1; // answer + 1 lies in [lo, hi)
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (cdf(mid) <= tail_95)
      lo = mid + 1;
    else
      hi = mid;
  }
  q.lower95 = lo == 0 ? -inf : x[lo - 1]; // lo - 1 = k_lo
  // Smallest k in [0, n] with cdf(k) >= 1 - tail (cdf(n) = 1).
  lo = 0;
  hi = n;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (cdf(mid) >= 1.0 - tail_95)
      hi = mid;
    else
      lo = mid + 1;
  }
  q.upper95 = lo >= n ? inf : x[lo];
  return q;
}

MeanEstimate mean_of(std::span<const double> values) {
  CHUTE_REQUIRE(!values.empty(), "mean_of needs at least one value");
  MeanEstimate m;
  double mean = 0.0, m2 = 0.0;
  std::size_t count = 0;
  for (const double v : values) {
    CHUTE_REQUIRE(std::isfinite(v), "mean_of needs finite values");
    ++count;
    const double delta = v - mean;
    mean += delta / static_cast<double>(count);
    m2 += delta * (v - mean);
  }
  m.samples = count;
  m.mean = mean;
  m.standard_deviation = count > 1 ? std::sqrt(m2 / static_cast<double>(count - 1)) : 0.0;
  m.standard_error = m.standard_deviation / std::sqrt(static_cast<double>(count));
  return m;
}

ConditionalSwing conditional_probability(std::span<const double> input, std::span<const char> event,
                                         double tail) {
  CHUTE_REQUIRE(input.size() == event.size() && input.size() >= 2,
                "conditional_probability needs matching input and event, at least 2 samples");
  CHUTE_REQUIRE(tail > 0.0 && tail <= 0.5, "conditional_probability needs 0 < tail <= 0.5");
  CHUTE_REQUIRE(!any_nan(input), "conditional_probability refuses NaN inputs");
  const std::size_t n = input.size();
  ConditionalSwing s;
  const auto [min_it, max_it] = std::minmax_element(input.begin(), input.end());
  if (*min_it == *max_it) {
    const auto events = static_cast<std::size_t>(
        std::count_if(event.begin(), event.end(), [](char e) { return e != 0; }));
    s.low_cut = s.high_cut = *min_it;
    s.p_low = s.p_high = probability(events, n);
    return s;
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return input[a] < input[b]; });
  const std::size_t m =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::floor(tail * static_cast<double>(n))));
  std::size_t low_events = 0, high_events = 0;
  for (std::size_t i = 0; i < m; ++i) {
    low_events += event[order[i]] != 0 ? 1u : 0u;
    high_events += event[order[n - 1 - i]] != 0 ? 1u : 0u;
  }
  s.low_cut = input[order[m - 1]];
  s.high_cut = input[order[n - m]];
  s.p_low = probability(low_events, m);
  s.p_high = probability(high_events, m);
  return s;
}

double spearman_rank_correlation(std::span<const double> x, std::span<const double> y) {
  CHUTE_REQUIRE(x.size() == y.size() && x.size() >= 2,
                "spearman_rank_correlation needs matching samples, at least 2");
  CHUTE_REQUIRE(!any_nan(x) && !any_nan(y), "spearman_rank_correlation refuses NaN");
  const std::vector<double> rx = average_ranks(x), ry = average_ranks(y);
  // Every rank vector has mean (n + 1) / 2.
  const double centre = 0.5 * static_cast<double>(x.size() + 1);
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < rx.size(); ++i) {
    const double dx = rx[i] - centre, dy = ry[i] - centre;
    sxy += dx * dy;
    sxx += dx * dx;
    syy += dy * dy;
  }
  if (sxx == 0.0 || syy == 0.0)
    return 0.0;
  return sxy / std::sqrt(sxx * syy);
}

} // namespace chute::design::uncertainty
