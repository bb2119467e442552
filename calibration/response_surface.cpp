#include "calibration/response_surface.h"

#include "core/errors.h"

#include <Eigen/QR>
#include <fmt/core.h>

#include <cmath>

namespace chute::calibration {

Eigen::VectorXd quadratic_basis(const Eigen::VectorXd& x) {
  const Eigen::Index d = x.size();
  Eigen::VectorXd b(static_cast<Eigen::Index>(quadratic_term_count(static_cast<std::size_t>(d))));
  b(0) = 1.0;
  for (Eigen::Index j = 0; j < d; ++j) {
    b(1 + j) = x(j);
    b(1 + d + j) = x(j) * x(j);
  }
  Eigen::Index k = 1 + 2 * d;
  for (Eigen::Index j = 0; j < d; ++j)
    for (Eigen::Index l = j + 1; l < d; ++l)
      b(k++) = x(j) * x(l);
  return b;
}

std::size_t SurfaceFit::dimensions() const {
  std::size_t d = 0;
  while (quadratic_term_count(d) < static_cast<std::size_t>(coefficients.size()))
    ++d;
  return d;
}

double SurfaceFit::value(const Eigen::VectorXd& coded) const {
  return coefficients.dot(quadratic_basis(coded));
}

Eigen::VectorXd SurfaceFit::gradient(const Eigen::VectorXd& coded) const {
  const Eigen::Index d = coded.size();
  Eigen::VectorXd g(d);
  for (Eigen::Index j = 0; j < d; ++j)
    g(j) = coefficients(1 + j) + 2.0 * coefficients(1 + d + j) * coded(j);
  Eigen::Index k = 1 + 2 * d;
  for (Eigen::Index j = 0; j < d; ++j)
    for (Eigen::Index l = j + 1; l < d; ++l, ++k) {
      g(j) += coefficients(k) * coded(l);
      g(l) += coefficients(k) * coded(j);
    }
  return g;
}

SurfaceFit fit_quadratic(const Eigen::MatrixXd& coded, const Eigen::VectorXd& y,
                         const std::string& response, const std::string& key) {
  const Eigen::Index n = coded.rows();
  const auto terms =
      static_cast<Eigen::Index>(quadratic_term_count(static_cast<std::size_t>(coded.cols())));
  if (y.size() != n)
    throw InternalError("fit_quadratic: " + std::to_string(n) + " points but " +
                        std::to_string(y.size()) + " responses");
  if (n < terms)
    throw InputError(key, fmt::format("has {} points, fewer than the {} terms of a quadratic "
                                      "surface in {} parameters (response {})",
                                      n, terms, coded.cols(), response));
  for (Eigen::Index i = 0; i < n; ++i)
    if (!std::isfinite(y(i)))
      throw InputError(
          key, fmt::format("point {}: response {} = {} is not a finite number", i, response, y(i)));
  Eigen::MatrixXd a(n, terms);
  for (Eigen::Index i = 0; i < n; ++i)
    a.row(i) = quadratic_basis(coded.row(i).transpose()).transpose();
  // Column-pivoted QR: a least-squares solve that also reports the rank, so a design that does
  // not determine a term is refused instead of returning an arbitrary coefficient.
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  if (qr.rank() < terms)
    throw InputError(key, fmt::format("does not determine the quadratic surface of {} (rank {} "
                                      "of {} terms: each parameter needs three distinct levels)",
                                      response, qr.rank(), terms));
  SurfaceFit fit;
  fit.response = response;
  fit.coefficients = qr.solve(y);
  fit.points = static_cast<std::size_t>(n);
  const Eigen::VectorXd residual = y - a * fit.coefficients;
  const double sse = residual.squaredNorm();
  const double sst = (y.array() - y.mean()).square().sum();
  fit.r_squared = sst > 0.0 ? 1.0 - sse / sst : 1.0;
  fit.rmse = std::sqrt(sse / static_cast<double>(n));
  fit.observed_min = y.minCoeff();
  fit.observed_max = y.maxCoeff();
  // Hat diagonal h_ii = |row i of Q_1|², Q_1 the first `terms` columns of Q (an orthonormal basis
  // of A's column space, pivoting or not).
  const Eigen::MatrixXd q1 = qr.householderQ() * Eigen::MatrixXd::Identity(n, terms);
  double press = 0.0;
  bool defined = true;
  for (Eigen::Index i = 0; i < n && defined; ++i) {
    const double h = q1.row(i).squaredNorm();
    if (h > 1.0 - 1e-9)
      defined = false;
    else
      press += std::pow(residual(i) / (1.0 - h), 2);
  }
  if (defined)
    fit.loo_rmse = std::sqrt(press / static_cast<double>(n));
  return fit;
}

} // namespace chute::calibration
