#include "design/adhesion/calibration.h"

#include "core/errors.h"
#include "design/adhesion/detail.h"

#include <cmath>
#include <map>

namespace chute::design {

using namespace adhesion_detail;

namespace {

void validate_tests(std::span<const ResidualMassTest> tests, const std::string& key) {
  if (tests.empty())
    throw InputError(key, "is empty; give at least one residual-mass test");
  for (std::size_t i = 0; i < tests.size(); ++i) {
    const std::string k = fmt::format("{}[{}]", key, i);
    const ResidualMassTest& t = tests[i];
    require_angle(t.beta, 0.0, pi, k + ".beta");
    require_non_negative(t.m_1, k + ".m_1", "kg");
    require_positive(t.A_ws, k + ".A_ws", "m^2");
    require_non_negative(t.traction.p_s, k + ".traction.p_s", "Pa");
    require_finite(t.traction.tau_s, k + ".traction.tau_s", "Pa");
  }
}

} // namespace

TauWaCalibration back_calculate_tau_wa(std::span<const ResidualMassTest> tests, double rho_bulk,
                                       double phi_w, double g, const std::string& key) {
  validate_tests(tests, key);
  require_positive(rho_bulk, "rho_bulk", "kg/m^3");
  require_wall_angle(phi_w, "phi_w");
  require_gravity(g);
  const double tw = std::tan(phi_w);
  TauWaCalibration r;
  double sum = 0.0;
  for (const ResidualMassTest& t : tests) {
    TauWaBackCalculation b;
    b.beta = t.beta;
    b.areal_mass = t.m_1 / t.A_ws;
    b.t_meas = b.areal_mass / rho_bulk;
    // N - D t_meas = 0 solved for tau_wa (§2.4 planar criterion at the measured thickness).
    const double D = rho_bulk * g * std::sin(t.beta - phi_w) / std::cos(phi_w);
    b.tau_wa_eff = D * b.t_meas - t.traction.p_s * tw + t.traction.tau_s;
    if (t.m_1 == 0.0)
      b.bound = TauWaBound::upper_bound;
    else if (!(D > 0.0))
      b.bound = TauWaBound::lower_bound;
    else {
      b.bound = TauWaBound::estimate;
      ++r.n_estimates;
      sum += b.tau_wa_eff;
    }
    r.tests.push_back(b);
  }
  if (r.n_estimates == 0)
    return r;
  const auto n = static_cast<double>(r.n_estimates);
  r.mean = sum / n;
  if (r.n_estimates >= 2) {
    double ss = 0.0;
    for (const auto& b : r.tests)
      if (b.bound == TauWaBound::estimate)
        ss += (b.tau_wa_eff - *r.mean) * (b.tau_wa_eff - *r.mean);
    r.std_dev = std::sqrt(ss / (n - 1.0));
    if (*r.mean != 0.0)
      r.cv = *r.std_dev / std::abs(*r.mean);
  }
  return r;
}

EffectiveAngleFromTests effective_angle_from_tests(std::span<const ResidualMassTest> tests,
                                                   double rho_bulk, double d50,
                                                   const std::string& key) {
  validate_tests(tests, key);
  require_positive(rho_bulk, "rho_bulk", "kg/m^3");
  require_positive(d50, "d50", "m");
  // Mean areal mass per distinct angle, in increasing beta.
  std::map<double, std::pair<double, int>> by_angle;
  for (const ResidualMassTest& t : tests) {
    auto& [sum, count] = by_angle[t.beta];
    sum += t.m_1 / t.A_ws;
    ++count;
  }
  std::vector<std::pair<double, double>> pts; // (beta, mean areal mass)
  pts.reserve(by_angle.size());
  for (const auto& [beta, sc] : by_angle)
    pts.emplace_back(beta, sc.first / sc.second);

  CHUTE_REQUIRE(!pts.empty(), "validated tests give at least one angle");
  EffectiveAngleFromTests r;
  r.threshold = rho_bulk * d50;
  const double thr = r.threshold;
  if (pts[0].second < thr) {
    r.status = EffectiveAngleStatus::below_at_every_angle;
    r.beta = pts[0].first;
    for (std::size_t j = 1; j < pts.size(); ++j)
      if (pts[j].second >= thr)
        r.non_monotonic = true;
  } else {
    r.status = EffectiveAngleStatus::above_at_every_angle;
    r.beta = pts.back().first;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const auto [b0, m0] = pts[i];
      const auto [b1, m1] = pts[i + 1];
      if (m0 >= thr && m1 < thr) {
        r.status = EffectiveAngleStatus::interpolated;
        r.beta = b0 + (thr - m0) * (b1 - b0) / (m1 - m0);
        for (std::size_t j = i + 2; j < pts.size(); ++j)
          if (pts[j].second >= thr)
            r.non_monotonic = true;
        break;
      }
    }
  }
  return r;
}

const char* name_of(TauWaBound b) {
  switch (b) {
  case TauWaBound::estimate:
    return "estimate";
  case TauWaBound::lower_bound:
    return "lower bound";
  case TauWaBound::upper_bound:
    return "upper bound";
  }
  return "?";
}

const char* name_of(EffectiveAngleStatus s) {
  switch (s) {
  case EffectiveAngleStatus::interpolated:
    return "interpolated";
  case EffectiveAngleStatus::below_at_every_angle:
    return "below one particle layer at every test angle";
  case EffectiveAngleStatus::above_at_every_angle:
    return "above one particle layer at every test angle";
  }
  return "?";
}

} // namespace chute::design
