#include "design/material/yield_locus.h"

#include "core/errors.h"

#include <Eigen/Dense>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <limits>

namespace chute::design {

YieldLocus YieldLocus::linear(double b, double phi_t) {
  YieldLocus l;
  l.kind = Kind::linear;
  l.b = b;
  l.tan_phi = std::tan(phi_t);
  return l;
}

YieldLocus YieldLocus::warren_spring(double C, double T, double n) {
  YieldLocus l;
  l.kind = Kind::warren_spring;
  l.C = C;
  l.T = T;
  l.n = n;
  return l;
}

double YieldLocus::tau(double sigma) const {
  if (kind == Kind::linear)
    return b + sigma * tan_phi;
  const double x = (sigma + T) / T;
  return x > 0.0 ? C * std::pow(x, 1.0 / n) : 0.0;
}

double YieldLocus::slope(double sigma) const {
  if (kind == Kind::linear)
    return tan_phi;
  const double x = (sigma + T) / T;
  return x > 0.0 ? C / (n * T) * std::pow(x, 1.0 / n - 1.0)
                 : std::numeric_limits<double>::infinity();
}

double YieldLocus::sigma_tension() const {
  if (kind == Kind::linear)
    return tan_phi > 0.0 ? -b / tan_phi : -std::numeric_limits<double>::infinity();
  return -T;
}

namespace {

void split(std::span<const StressPoint> points, std::vector<double>& s, std::vector<double>& t) {
  s.clear();
  t.clear();
  for (const auto& p : points) {
    s.push_back(p.sigma);
    t.push_back(p.tau);
  }
}

// Two-sided 95 % Student t quantiles for 1..30 degrees of freedom; beyond that 1.96.
double t95(int dof) {
  static constexpr std::array<double, 30> q{12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306,
                                            2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
                                            2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
                                            2.060,  2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof < 1)
    return 0.0;
  return dof <= 30 ? q[static_cast<std::size_t>(dof - 1)] : 1.96;
}

// The least-squares problem with C eliminated. For fixed (T, n) the model is linear in C:
// tau_i = C g_i with g_i = x_i^(1/n), x_i = (sigma_i + T)/T, so C = sum(tau g) / sum(g g).
// set_T() caches ln x_i, so each evaluation over n costs one exp per point.
struct Profile {
  std::span<const StressPoint> points;
  std::vector<double> ln_x, g;
  double T = 0.0;
  void set_T(double T_new) {
    T = T_new;
    ln_x.resize(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
      ln_x[i] = std::log((points[i].sigma + T) / T);
  }
  double best_C(double n) {
    g.resize(points.size());
    double tg = 0.0, gg = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      g[i] = std::exp(ln_x[i] / n);
      tg += points[i].tau * g[i];
      gg += g[i] * g[i];
    }
    return tg / gg;
  }
  double sse(double n) {
    const double C = best_C(n);
    double sum = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double r = points[i].tau - C * g[i];
      sum += r * r;
    }
    return sum;
  }
};

// Minimum of f on [lo, hi]: a coarse scan picks the best bracket (so a shallow second minimum
// does not capture the search), then Brent's method (Boost.Math) polishes it.
template <class F> double minimise_1d(F f, double lo, double hi, int scan) {
  double best_x = lo, best_f = std::numeric_limits<double>::infinity();
  const double step = (hi - lo) / scan;
  for (int i = 0; i <= scan; ++i) {
    const double x = lo + step * i;
    const double fx = f(x);
    if (fx < best_f) {
      best_f = fx;
      best_x = x;
    }
  }
  const double a = std::max(lo, best_x - step), b = std::min(hi, best_x + step);
  const auto [x, fx] =
      boost::math::tools::brent_find_minima(f, a, b, std::numeric_limits<double>::digits / 2);
  return fx <= best_f ? x : best_x;
}

} // namespace

LinearLocusFit fit_linear_locus(std::span<const StressPoint> points, const char* key) {
  std::vector<double> s, t;
  split(points, s, t);
  LinearLocusFit fit;
  fit.line = fit_line(s, t, key);
  fit.b = fit.line.intercept;
  fit.phi_t = std::atan(fit.line.slope);
  if (fit.line.slope <= 0.0)
    throw InputError(key, fmt::format("gives a yield locus with slope {:.3g} <= 0; shear stress "
                                      "must rise with normal stress",
                                      fit.line.slope));
  return fit;
}

WarrenSpringFit fit_warren_spring(std::span<const StressPoint> points, const char* key,
                                  double fixed_n) {
  const std::size_t min_points = fixed_n > 0.0 ? 2 : 3;
  if (points.size() < min_points)
    throw InputError(key, fmt::format("has {} point(s); the Warren Spring fit needs at least {}",
                                      points.size(), min_points));
  double sigma_min = std::numeric_limits<double>::infinity(), tau_max = 0.0, sst = 0.0,
         tau_mean = 0.0;
  for (const auto& p : points) {
    sigma_min = std::min(sigma_min, p.sigma);
    tau_max = std::max(tau_max, p.tau);
    tau_mean += p.tau / static_cast<double>(points.size());
  }
  for (const auto& p : points)
    sst += (p.tau - tau_mean) * (p.tau - tau_mean);

  // Every point must lie on the locus' domain sigma > -T.
  const double T_lo = std::max(0.0, -sigma_min) + 1e-6 * tau_max;
  const double T_hi = std::max(1e3 * tau_max, 10.0 * T_lo);
  const double lnT_lo = std::log(T_lo), lnT_hi = std::log(T_hi);
  Profile profile{points, {}, {}};

  // Outer search over ln T; for each T the best n in [1, 2] (or the fixed n).
  auto best_n = [&](double lnT) {
    profile.set_T(std::exp(lnT));
    return fixed_n > 0.0 ? fixed_n
                         : minimise_1d([&](double n) { return profile.sse(n); }, 1.0, 2.0, 4);
  };
  auto sse_of_lnT = [&](double lnT) {
    const double n = best_n(lnT);
    return profile.sse(n);
  };

  WarrenSpringFit fit;
  const double lnT = minimise_1d(sse_of_lnT, lnT_lo, lnT_hi, 40);
  fit.n = best_n(lnT);
  fit.T = profile.T;
  fit.C = profile.best_C(fit.n);
  const double sse = profile.sse(fit.n);
  fit.rmse = std::sqrt(sse / static_cast<double>(points.size()));
  fit.r_squared = sst > 0.0 ? 1.0 - sse / sst : 1.0;
  constexpr double bound_tol = 1e-6;
  fit.n_on_bound = fixed_n <= 0.0 && (fit.n < 1.0 + bound_tol || fit.n > 2.0 - bound_tol);
  if (fit.n_on_bound)
    fit.warnings.push_back(fmt::format("shear index held at the bound n = {:.0f}; the points ask "
                                       "for a value outside [1, 2]",
                                       std::round(fit.n)));
  if (lnT > lnT_hi - 1e-3)
    fit.warnings.emplace_back("tensile strength T ran to the search limit: the locus is nearly "
                              "straight and T is poorly determined");

  // Linearised confidence intervals from the Jacobian at the optimum (free parameters only).
  const int free_params = (fixed_n > 0.0 || fit.n_on_bound) ? 2 : 3;
  const int dof = static_cast<int>(points.size()) - free_params;
  if (dof > 0) {
    Eigen::MatrixXd J(static_cast<Eigen::Index>(points.size()), free_params);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double x = (points[i].sigma + fit.T) / fit.T;
      const double g = std::pow(x, 1.0 / fit.n);
      const auto r = static_cast<Eigen::Index>(i);
      J(r, 0) = g;
      J(r, 1) = fit.C * g / (fit.n * x) * (-points[i].sigma / (fit.T * fit.T));
      if (free_params == 3)
        J(r, 2) = -fit.C * g * std::log(x) / (fit.n * fit.n);
    }
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    Eigen::FullPivLU<Eigen::MatrixXd> lu(JtJ);
    if (lu.isInvertible()) {
      const Eigen::MatrixXd cov = (sse / dof) * lu.inverse();
      const double q = t95(dof);
      fit.C_ci95 = q * std::sqrt(std::max(0.0, cov(0, 0)));
      fit.T_ci95 = q * std::sqrt(std::max(0.0, cov(1, 1)));
      if (free_params == 3)
        fit.n_ci95 = q * std::sqrt(std::max(0.0, cov(2, 2)));
    }
  }
  return fit;
}

QuadraticLocusFit fit_quadratic_locus(std::span<const StressPoint> points, const char* key) {
  if (points.size() < 3)
    throw InputError(
        key, fmt::format("has {} point(s); a parabolic locus needs at least 3", points.size()));
  const auto n = static_cast<Eigen::Index>(points.size());
  // Scale sigma so the Vandermonde columns are of order one.
  double scale = 0.0, sigma_min = std::numeric_limits<double>::infinity(), mean = 0.0;
  for (const auto& p : points) {
    scale = std::max(scale, std::abs(p.sigma));
    sigma_min = std::min(sigma_min, p.sigma);
    mean += p.tau / static_cast<double>(n);
  }
  Eigen::MatrixXd A(n, 3);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double x = points[static_cast<std::size_t>(i)].sigma / scale;
    A(i, 0) = 1.0;
    A(i, 1) = x;
    A(i, 2) = x * x;
    b(i) = points[static_cast<std::size_t>(i)].tau;
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  QuadraticLocusFit fit;
  fit.c0 = c(0);
  fit.c1 = c(1) / scale;
  fit.c2 = c(2) / (scale * scale);
  const double sse = (b - A * c).squaredNorm();
  const double sst = (b.array() - mean).square().sum();
  fit.r_squared = sst > 0.0 ? 1.0 - sse / sst : 1.0;
  // Largest root below the smallest tested normal stress: where the extrapolated locus first
  // reaches tau = 0 when moving into tension.
  std::optional<double> root;
  auto consider = [&](double r) {
    if (std::isfinite(r) && r < sigma_min && (!root || r > *root))
      root = r;
  };
  if (std::abs(fit.c2) < 1e-14 * std::abs(fit.c1) / scale) {
    consider(-fit.c0 / fit.c1);
  } else {
    const double disc = fit.c1 * fit.c1 - 4.0 * fit.c2 * fit.c0;
    if (disc >= 0.0) {
      // Numerically stable pair of roots.
      const double q = -0.5 * (fit.c1 + std::copysign(std::sqrt(disc), fit.c1));
      consider(q / fit.c2);
      if (q != 0.0)
        consider(fit.c0 / q);
    }
  }
  if (root)
    fit.tension_intercept = std::max(0.0, -*root);
  return fit;
}

} // namespace chute::design
