#include "design/adhesion/carry_back.h"

#include "core/errors.h"
#include "design/adhesion/detail.h"

#include <cmath>

namespace chute::design {

using namespace adhesion_detail;

namespace {

void validate_film(const BeltFilm& f) {
  require_positive(f.rho, f.key + ".rho", "kg/m^3");
  require_wall_angle(f.phi_w, f.key + ".phi_w");
  require_non_negative(f.tau_wa, f.key + ".tau_wa", "Pa");
  require_non_negative(f.sigma_hold, f.key + ".sigma_hold", "Pa");
}

void validate_wrap(const BeltWrap& w, bool moving) {
  require_positive(w.R_s, "wrap.R_s", "m");
  if (moving)
    require_positive(w.V_b, "wrap.V_b", "m/s"); // V_b = 0: no transport (§3.3 edge cases)
  else
    require_non_negative(w.V_b, "wrap.V_b", "m/s");
  if (!(std::isfinite(w.theta_0) && w.theta_0 > -pi / 2 && w.theta_0 < pi / 2))
    out_of_range("wrap.theta_0", fmt::format("{:.6g} deg", w.theta_0 / deg),
                 "-90 deg < theta_0 < 90 deg (theta_0 = -alpha_b, |alpha_b| < 90 deg)");
  if (!(std::isfinite(w.theta_end) && w.theta_end > w.theta_0 && w.theta_end <= 2.0 * pi))
    out_of_range("wrap.theta_end", fmt::format("{:.6g} deg", w.theta_end / deg),
                 fmt::format("theta_0 = {:.6g} deg < theta_end <= 360 deg", w.theta_0 / deg));
}

// Margins of the carry-back element at (theta, t): tension, then shear.
struct BeltMargins {
  double tension, shear;
  bool holds() const { return tension >= 0.0 && shear >= 0.0; }
  bool strict() const { return tension > 0.0 && shear > 0.0; }
};

/// The wrap angle's trigonometry, evaluated once per angle (the thickness search calls
/// belt_margins a thousand times at each).
struct WrapAngle {
  double cos_theta, sin_theta, tan_phi_w;
};

BeltMargins belt_margins(const BeltFilm& f, const BeltWrap& w, double g, const WrapAngle& a,
                         double t) {
  Surface s;
  s.kind = Surface::Kind::convex;
  s.R_s = w.R_s;
  const ElementGeometry e = element_geometry(s, t);
  const double a_c = w.kinematics == BurdenKinematics::classical
                         ? w.V_b * w.V_b / e.R_t
                         : (w.V_b / w.R_s) * (w.V_b / w.R_s) * e.R_t;
  const double m = f.rho * t * e.kappa;
  const double sigma_n = m * (g * a.cos_theta - a_c);
  const double tau = m * g * a.sin_theta;
  return {sigma_n + f.sigma_hold, f.tau_wa + sigma_n * a.tan_phi_w - std::abs(tau)};
}

} // namespace

double holding_strength(double sigma_WA, double sigma_IPA, double tau_wa, double phi_w) {
  require_non_negative_or_inf(sigma_WA, "sigma_WA", "Pa");
  require_non_negative_or_inf(sigma_IPA, "sigma_IPA", "Pa");
  require_non_negative(tau_wa, "tau_wa", "Pa");
  require_wall_angle(phi_w, "phi_w");
  const double h = std::min({sigma_WA, sigma_IPA, phi_w > 0.0 ? tau_wa / std::tan(phi_w) : inf});
  if (!std::isfinite(h))
    throw InputError("sigma_WA", "and sigma_IPA are both missing with phi_w = 0; the holding "
                                 "strength needs at least one of them");
  return h;
}

CarryBackResult carry_back_exact(const BeltFilm& f, const BeltWrap& w, double g, double t_max,
                                 double theta_step) {
  validate_film(f);
  validate_wrap(w, false);
  require_gravity(g);
  require_positive(t_max, "t_max", "m");
  if (!(std::isfinite(theta_step) && theta_step > 0.0 && theta_step <= 0.25 * deg * (1 + 1e-12)))
    out_of_range("theta_step", fmt::format("{:.6g} deg", theta_step / deg),
                 "0 < theta_step <= 0.25 deg");

  std::vector<double> thetas;
  const auto n = static_cast<int>(std::ceil((w.theta_end - w.theta_0) / theta_step));
  for (int i = 0; i <= n; ++i)
    thetas.push_back(w.theta_0 + (w.theta_end - w.theta_0) * i / n);
  if (w.theta_0 < pi && pi < w.theta_end)
    thetas.push_back(pi); // the tension demand peaks here

  CarryBackResult r;
  r.status = CarryBackStatus::held_to_t_max;
  r.t_bc = t_max;
  r.theta_governing = w.theta_0;
  const std::vector<double> ts = adhesion_detail::scan_points(t_max); // the same at every angle
  const double tan_phi_w = std::tan(f.phi_w);
  for (const double theta : thetas) {
    const WrapAngle angle{std::cos(theta), std::sin(theta), tan_phi_w};
    const auto at = [&](double t) { return belt_margins(f, w, g, angle, t); };
    const auto holds = [&](double t) { return at(t).holds(); };
    const auto s = search_thickness(holds, at(0.0).strict(), ts);
    double t_here = 0.0, t_fail = 0.0;
    switch (s.outcome) {
    case ThicknessSearch::Outcome::unbounded:
      continue;
    case ThicknessSearch::Outcome::bounded:
      t_here = s.t;
      t_fail = s.t_fail;
      break;
    case ThicknessSearch::Outcome::fails_at_zero:
    case ThicknessSearch::Outcome::holds_thick: // a thin film parts here: nothing stays
      t_here = 0.0;
      t_fail = 1e-9 * t_max;
      break;
    }
    if (r.status == CarryBackStatus::held_to_t_max || t_here < r.t_bc) {
      r.t_bc = t_here;
      r.theta_governing = theta;
      const BeltMargins m = at(t_fail);
      r.governs = m.tension < 0.0 ? BondCriterion::tension : BondCriterion::shear;
      r.status = t_here > 0.0 ? CarryBackStatus::film : CarryBackStatus::clean;
    }
  }
  CHUTE_REQUIRE(std::isfinite(r.t_bc), "carry-back thickness must be finite");
  return r;
}

ThinLayerCarryBack carry_back_thin_layer(const BeltFilm& f, const BeltWrap& w, double g) {
  validate_film(f);
  validate_wrap(w, false);
  require_gravity(g);
  ThinLayerCarryBack r;
  r.theta_e = std::min(w.theta_end, pi);
  const double demand = w.V_b * w.V_b / w.R_s - g * std::cos(r.theta_e);
  if (demand > 0.0)
    r.t_bc = f.sigma_hold / (f.rho * demand);
  return r;
}

double carry_back_rate(double rho, double t_bc, double b_cb, double V_b) {
  require_positive(rho, "rho", "kg/m^3");
  require_non_negative(t_bc, "t_bc", "m");
  require_non_negative(b_cb, "b_cb", "m");
  require_non_negative(V_b, "V_b", "m/s");
  return rho * t_bc * b_cb * V_b;
}

namespace {

// Classifies a discharge parameter X (with or without adhesion) against the wrap (§3.2).
void classify(double X, const BeltWrap& w, DischargeStatus& status, std::optional<double>& theta) {
  if (X >= std::cos(w.theta_0)) {
    status = DischargeStatus::tangent_point;
    theta = w.theta_0;
  } else if (X >= -1.0 && std::acos(X) <= w.theta_end) {
    status = DischargeStatus::wraps;
    theta = std::acos(X);
  } else {
    status = DischargeStatus::carried_back;
    theta.reset();
  }
}

} // namespace

DischargeResult adhesion_delayed_discharge(const Burden& b, double sigma_hold, const BeltWrap& w,
                                           double g) {
  require_positive(b.rho_bulk, "burden.rho_bulk", "kg/m^3");
  require_non_negative(b.h_b, "burden.h_b", "m");
  if (b.y_c)
    require_non_negative(*b.y_c, "burden.y_c", "m");
  require_non_negative(sigma_hold, "sigma_hold", "Pa");
  validate_wrap(w, true);
  require_gravity(g);
  DischargeResult r;
  if (b.h_b == 0.0) { // m = 0: no burden, and sigma_hold / 0 would be meaningless
    r.status = DischargeStatus::no_burden;
    return r;
  }
  const double R_b = w.R_s + b.y_c.value_or(0.5 * b.h_b);
  const double V_c = w.kinematics == BurdenKinematics::classical ? w.V_b : w.V_b * R_b / w.R_s;
  r.X = V_c * V_c / (g * R_b);
  const double kappa_b = R_b / w.R_s;
  r.X_eff = sigma_hold == 0.0 ? r.X : r.X - sigma_hold / (b.rho_bulk * g * b.h_b * kappa_b);
  DischargeStatus free_status = DischargeStatus::no_burden;
  classify(r.X, w, free_status, r.theta_d_free);
  classify(r.X_eff, w, r.status, r.theta_d);
  r.delayed_by_adhesion =
      r.status != free_status || (r.theta_d && r.theta_d_free && *r.theta_d > *r.theta_d_free);
  return r;
}

const char* name_of(BurdenKinematics k) {
  return k == BurdenKinematics::classical ? "classical (V_c = V_b)" : "rigid rotation";
}

const char* name_of(CarryBackStatus s) {
  switch (s) {
  case CarryBackStatus::film:
    return "film carried back";
  case CarryBackStatus::clean:
    return "clean belt";
  case CarryBackStatus::held_to_t_max:
    return "held up to t_max";
  }
  return "?";
}

const char* name_of(DischargeStatus s) {
  switch (s) {
  case DischargeStatus::tangent_point:
    return "discharge at the tangent point";
  case DischargeStatus::wraps:
    return "wraps, then discharges";
  case DischargeStatus::carried_back:
    return "carried back, no discharge";
  case DischargeStatus::no_burden:
    return "no burden";
  }
  return "?";
}

} // namespace chute::design
