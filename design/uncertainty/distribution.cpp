#include "design/uncertainty/distribution.h"

#include "core/errors.h"
#include "design/checks.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/triangular.hpp>
#include <boost/math/distributions/uniform.hpp>
#include <cmath>
#include <limits>

namespace chute::design::uncertainty {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
/// Least probability a truncation interval must hold: below it the quantile loses its digits.
constexpr double min_truncated_mass = 1e-9;

const boost::math::normal_distribution<double> standard_normal{0.0, 1.0};

// Phi and its complement at +-infinity without asking Boost (whose policy may raise there).
double phi_cdf(double z) {
  if (z == -inf)
    return 0.0;
  if (z == inf)
    return 1.0;
  return boost::math::cdf(standard_normal, z);
}
double phi_cdf_complement(double z) {
  if (z == -inf)
    return 1.0;
  if (z == inf)
    return 0.0;
  return boost::math::cdf(boost::math::complement(standard_normal, z));
}
double phi_pdf(double z) {
  return std::isinf(z) ? 0.0 : boost::math::pdf(standard_normal, z);
}

/// Phi(b) - Phi(a) for a <= b, from the tail where it keeps its digits.
double normal_mass(double a, double b) {
  return a > 0.0 ? phi_cdf_complement(a) - phi_cdf_complement(b) : phi_cdf(b) - phi_cdf(a);
}

/// Standardised truncation bounds (z_lo, z_hi) of a normal or lognormal (on ln x).
struct StandardBounds {
  double lo = -inf, hi = inf;
};

StandardBounds standard_bounds(const Distribution& d) {
  StandardBounds z;
  if (d.kind == Distribution::Kind::normal) {
    if (d.lower)
      z.lo = (*d.lower - d.mu) / d.sigma;
    if (d.upper)
      z.hi = (*d.upper - d.mu) / d.sigma;
  } else { // lognormal: bounds at or below 0 cut nothing from below and everything from above
    if (d.lower && *d.lower > 0.0)
      z.lo = (std::log(*d.lower) - d.mu) / d.sigma;
    if (d.upper)
      z.hi = *d.upper > 0.0 ? (std::log(*d.upper) - d.mu) / d.sigma : -inf;
  }
  return z;
}

/// Quantile of the standard normal truncated to [z.lo, z.hi]: Phi^-1(Phi(lo) + u (Phi(hi) -
/// Phi(lo))), evaluated through the complement in the upper half so that u near 1 and bounds far
/// in the upper tail keep their digits. Untruncated, it is Phi^-1(u) exactly.
double truncated_standard_quantile(StandardBounds z, double u) {
  const double mass = normal_mass(z.lo, z.hi);
  const double p = phi_cdf(z.lo) + u * mass;
  double x = 0.0;
  if (p < 0.5 && z.lo <= 0.0) {
    x = boost::math::quantile(standard_normal, p);
  } else {
    const double q = phi_cdf_complement(z.hi) + (1.0 - u) * mass;
    x = boost::math::quantile(boost::math::complement(standard_normal, q));
  }
  return std::clamp(x, z.lo, z.hi);
}

double total_weight(const std::vector<double>& w) {
  double sum = 0.0;
  for (const double v : w)
    sum += v;
  return sum;
}

std::string num(double v, std::string_view unit) {
  return unit.empty() ? fmt::format("{:.4g}", v) : fmt::format("{:.4g} {}", v, unit);
}

std::string truncation_text(const Distribution& d, std::string_view unit) {
  const bool lo = d.lower && std::isfinite(*d.lower);
  const bool hi = d.upper && std::isfinite(*d.upper);
  if (lo && hi)
    return fmt::format(" truncated to [{}, {}]", num(*d.lower, unit), num(*d.upper, unit));
  if (lo)
    return fmt::format(" truncated below {}", num(*d.lower, unit));
  if (hi)
    return fmt::format(" truncated above {}", num(*d.upper, unit));
  return {};
}

/// describe() at scale 1.
std::string described(const Distribution& d, std::string_view unit) {
  switch (d.kind) {
  case Distribution::Kind::fixed:
    return fmt::format("fixed {}", num(d.value, unit));
  case Distribution::Kind::uniform:
    return fmt::format("uniform {} to {}", num(d.low, unit), num(d.high, unit));
  case Distribution::Kind::triangular:
    return fmt::format("triangular {} to {}, mode {}", num(d.low, unit), num(d.high, unit),
                       num(d.mode, unit));
  case Distribution::Kind::normal:
    return fmt::format("normal (mean {}, sd {}){}", num(d.mu, unit), num(d.sigma, unit),
                       truncation_text(d, unit));
  case Distribution::Kind::lognormal:
    return fmt::format("lognormal (median {}, sigma_ln {:.4g}){}", num(std::exp(d.mu), unit),
                       d.sigma, truncation_text(d, unit));
  case Distribution::Kind::histogram:
    return fmt::format("histogram of {} bins on [{}, {}]", d.weights.size(),
                       num(d.edges.empty() ? 0.0 : d.edges.front(), unit),
                       num(d.edges.empty() ? 0.0 : d.edges.back(), unit));
  }
  return "unknown distribution";
}

} // namespace

Distribution Distribution::fixed(double v) {
  Distribution d;
  d.kind = Kind::fixed;
  d.value = v;
  return d;
}

Distribution Distribution::uniform(double lo, double hi) {
  if (lo == hi)
    return fixed(lo);
  Distribution d;
  d.kind = Kind::uniform;
  d.low = lo;
  d.high = hi;
  return d;
}

Distribution Distribution::normal(double mean, double sd, std::optional<double> lower,
                                  std::optional<double> upper) {
  Distribution d = sd == 0.0 ? fixed(mean) : Distribution{};
  if (sd != 0.0) {
    d.kind = Kind::normal;
    d.mu = mean;
    d.sigma = sd;
  }
  d.lower = lower;
  d.upper = upper;
  return d;
}

Distribution Distribution::lognormal(double median, double sigma_ln, std::optional<double> lower,
                                     std::optional<double> upper) {
  Distribution d = sigma_ln == 0.0 ? fixed(median) : Distribution{};
  if (sigma_ln != 0.0) {
    d.kind = Kind::lognormal;
    // A non-positive median is kept as NaN so that validate() reports it.
    d.mu = median > 0.0 ? std::log(median) : std::numeric_limits<double>::quiet_NaN();
    d.value = median;
    d.sigma = sigma_ln;
  }
  d.lower = lower;
  d.upper = upper;
  return d;
}

Distribution Distribution::lognormal_from_mean_sd(double mean, double sd,
                                                  std::optional<double> lower,
                                                  std::optional<double> upper) {
  const double cv = sd / mean;
  const double s2 = std::log1p(cv * cv);
  // The sign of sd is kept so that validate() refuses a negative one.
  return lognormal(mean / std::sqrt(1.0 + cv * cv), std::copysign(std::sqrt(s2), sd), lower, upper);
}

Distribution Distribution::triangular(double lo, double mode_, double hi) {
  if (lo == hi && mode_ == lo)
    return fixed(lo);
  Distribution d;
  d.kind = Kind::triangular;
  d.low = lo;
  d.mode = mode_;
  d.high = hi;
  return d;
}

Distribution Distribution::histogram(std::vector<double> edges_, std::vector<double> weights_) {
  Distribution d;
  d.kind = Kind::histogram;
  d.edges = std::move(edges_);
  d.weights = std::move(weights_);
  return d;
}

double Distribution::quantile(double u) const {
  CHUTE_REQUIRE(u > 0.0 && u < 1.0, "Distribution::quantile needs 0 < u < 1");
  switch (kind) {
  case Kind::fixed:
    return value;
  case Kind::uniform:
    return boost::math::quantile(boost::math::uniform_distribution<double>(low, high), u);
  case Kind::triangular:
    return boost::math::quantile(boost::math::triangular_distribution<double>(low, mode, high), u);
  case Kind::normal: {
    const double x = mu + sigma * truncated_standard_quantile(standard_bounds(*this), u);
    return std::clamp(x, lower.value_or(-inf), upper.value_or(inf));
  }
  case Kind::lognormal: {
    const double x = std::exp(mu + sigma * truncated_standard_quantile(standard_bounds(*this), u));
    return std::clamp(x, lower.value_or(0.0), upper.value_or(inf));
  }
  case Kind::histogram: {
    // Walk the cumulative weight; zero-weight bins are never chosen.
    const double target = u * total_weight(weights);
    double below = 0.0;
    std::size_t last_positive = 0;
    for (std::size_t i = 0; i < weights.size(); ++i) {
      if (weights[i] <= 0.0)
        continue;
      last_positive = i;
      if (target <= below + weights[i]) {
        const double f = std::clamp((target - below) / weights[i], 0.0, 1.0);
        return edges[i] + f * (edges[i + 1] - edges[i]);
      }
      below += weights[i];
    }
    return edges[last_positive + 1]; // target beyond the rounded total
  }
  }
  throw InternalError("Distribution::quantile: unknown kind");
}

double Distribution::mean() const {
  switch (kind) {
  case Kind::fixed:
    return value;
  case Kind::uniform:
    return 0.5 * (low + high);
  case Kind::triangular:
    return (low + mode + high) / 3.0;
  case Kind::normal: {
    // Truncated normal: mu + sigma (phi(a) - phi(b)) / (Phi(b) - Phi(a)).
    const StandardBounds z = standard_bounds(*this);
    return mu + sigma * (phi_pdf(z.lo) - phi_pdf(z.hi)) / normal_mass(z.lo, z.hi);
  }
  case Kind::lognormal: {
    // E[x | a < z < b] = exp(mu + sigma^2/2) (Phi(b - sigma) - Phi(a - sigma)) / (Phi(b) - Phi(a)).
    const StandardBounds z = standard_bounds(*this);
    return std::exp(mu + 0.5 * sigma * sigma) * normal_mass(z.lo - sigma, z.hi - sigma) /
           normal_mass(z.lo, z.hi);
  }
  case Kind::histogram: {
    double sum = 0.0;
    for (std::size_t i = 0; i < weights.size(); ++i)
      sum += weights[i] * 0.5 * (edges[i] + edges[i + 1]);
    return sum / total_weight(weights);
  }
  }
  throw InternalError("Distribution::mean: unknown kind");
}

double Distribution::median() const {
  return kind == Kind::fixed ? value : quantile(0.5);
}

std::string Distribution::describe(std::string_view unit, double scale) const {
  if (scale != 1.0 && scale > 0.0) { // the same distribution of scale * x, in the display unit
    Distribution d = *this;
    for (double* v : {&d.value, &d.low, &d.high, &d.mode})
      *v *= scale;
    if (kind == Kind::lognormal)
      d.mu += std::log(scale);
    else
      d.mu *= scale;
    if (kind != Kind::lognormal)
      d.sigma *= scale;
    for (double& e : d.edges)
      e *= scale;
    for (auto* b : {&d.lower, &d.upper})
      if (*b)
        **b *= scale;
    return described(d, unit);
  }
  return described(*this, unit);
}

void validate(const Distribution& d, std::string_view key) {
  using checks::require;
  using K = Distribution::Kind;
  const auto g = [](double v) { return fmt::format("{:.6g}", v); };
  const auto finite = [&](double v, const char* what) {
    require(std::isfinite(v), key, fmt::format("{} with {} {}", d.describe(), what, g(v)),
            fmt::format("a finite {}", what));
  };
  // Truncation bounds: not NaN, ordered; +-infinity means no bound.
  const auto check_bounds = [&] {
    if (d.lower)
      require(!std::isnan(*d.lower) && *d.lower != inf, key,
              fmt::format("{} with lower bound {}", d.describe(), g(*d.lower)),
              "a lower bound < +infinity");
    if (d.upper)
      require(!std::isnan(*d.upper) && *d.upper != -inf, key,
              fmt::format("{} with upper bound {}", d.describe(), g(*d.upper)),
              "an upper bound > -infinity");
    if (d.lower && d.upper)
      require(*d.lower < *d.upper, key,
              fmt::format("{} with bounds [{}, {}]", d.describe(), g(*d.lower), g(*d.upper)),
              "lower bound < upper bound");
  };

  switch (d.kind) {
  case K::fixed:
    finite(d.value, "value");
    check_bounds();
    require(d.value >= d.lower.value_or(-inf) && d.value <= d.upper.value_or(inf), key,
            fmt::format("{} with bounds [{}, {}]", d.describe(), g(d.lower.value_or(-inf)),
                        g(d.upper.value_or(inf))),
            "a zero-width distribution whose value lies within its bounds");
    return;
  case K::uniform:
    finite(d.low, "low");
    finite(d.high, "high");
    require(d.low < d.high, key, d.describe(), "low < high (or equal, for a fixed value)");
    return;
  case K::triangular:
    finite(d.low, "low");
    finite(d.mode, "mode");
    finite(d.high, "high");
    require(d.low < d.high, key, d.describe(), "low < high (or all three equal)");
    require(d.low <= d.mode && d.mode <= d.high, key, d.describe(), "low <= mode <= high");
    return;
  case K::normal:
  case K::lognormal: {
    const bool normal = d.kind == K::normal;
    if (normal) {
      finite(d.mu, "mean");
    } else {
      require(std::isfinite(d.mu), key, fmt::format("lognormal with median {}", g(d.value)),
              "a finite median > 0 (a mean > 0)");
    }
    require(std::isfinite(d.sigma) && d.sigma >= 0.0, key,
            fmt::format("{} with {} {}", normal ? "normal" : "lognormal",
                        normal ? "sd" : "sigma_ln", g(d.sigma)),
            normal ? "sd >= 0 (0 for a fixed value)" : "sigma_ln >= 0 (0 for a fixed value)");
    check_bounds();
    const StandardBounds z = standard_bounds(d);
    const double mass = normal_mass(z.lo, z.hi);
    require(mass >= min_truncated_mass, key,
            fmt::format("{} (probability {:.3g} between its bounds)", d.describe(), mass),
            fmt::format("truncation bounds holding a probability >= {:g}", min_truncated_mass));
    return;
  }
  case K::histogram: {
    require(d.edges.size() >= 2 && d.weights.size() + 1 == d.edges.size(), key,
            fmt::format("histogram with {} edges and {} weights", d.edges.size(), d.weights.size()),
            "k + 1 edges for k >= 1 weights");
    for (std::size_t i = 0; i < d.edges.size(); ++i) {
      finite(d.edges[i], fmt::format("edge[{}]", i).c_str());
      if (i > 0)
        require(d.edges[i] > d.edges[i - 1], key,
                fmt::format("histogram with edge[{}] = {} after edge[{}] = {}", i, g(d.edges[i]),
                            i - 1, g(d.edges[i - 1])),
                "strictly increasing edges");
    }
    for (std::size_t i = 0; i < d.weights.size(); ++i)
      require(std::isfinite(d.weights[i]) && d.weights[i] >= 0.0, key,
              fmt::format("histogram with weight[{}] = {}", i, g(d.weights[i])),
              "finite weights >= 0");
    require(total_weight(d.weights) > 0.0, key, "histogram with all weights 0",
            "weights with a positive sum");
    return;
  }
  }
}

Eigen::Vector2d FitCoefficients::draw(double u_a, double u_b, double u_chi) const {
  if (dof <= 0 || covariance.isZero(0.0))
    return estimate;
  // Square root of the scale matrix: Cholesky when positive definite; a semi-definite one (a
  // perfectly correlated pair) through its eigen decomposition with negative rounding clipped.
  Eigen::Matrix2d root;
  const Eigen::LLT<Eigen::Matrix2d> llt(covariance);
  if (llt.info() == Eigen::Success) {
    root = llt.matrixL();
  } else {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig;
    eig.computeDirect(covariance);
    root = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  }
  const Eigen::Vector2d z(boost::math::quantile(standard_normal, u_a),
                          boost::math::quantile(standard_normal, u_b));
  const double w = boost::math::quantile(boost::math::chi_squared_distribution<double>(dof), u_chi);
  return estimate + root * z * std::sqrt(static_cast<double>(dof) / w);
}

FitCoefficients fit_coefficients(const LineFit& fit) {
  FitCoefficients c;
  c.estimate = Eigen::Vector2d(fit.intercept, fit.slope);
  c.dof = fit.points - 2;
  if (c.dof > 0) {
    c.covariance(0, 0) = fit.intercept_stderr * fit.intercept_stderr;
    c.covariance(1, 1) = fit.slope_stderr * fit.slope_stderr;
    c.covariance(0, 1) = c.covariance(1, 0) = fit.slope_intercept_covariance;
  }
  return c;
}

std::pair<double, double> support(const Distribution& d) {
  using K = Distribution::Kind;
  switch (d.kind) {
  case K::fixed:
    return {d.value, d.value};
  case K::uniform:
  case K::triangular:
    return {d.low, d.high};
  case K::histogram:
    return {d.edges.front(), d.edges.back()};
  case K::normal:
  case K::lognormal:
    return {d.lower.value_or(d.kind == K::lognormal ? 0.0 : -inf), d.upper.value_or(inf)};
  }
  return {-inf, inf};
}

} // namespace chute::design::uncertainty
