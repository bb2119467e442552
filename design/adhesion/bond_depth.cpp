#include "design/adhesion/bond_depth.h"

#include "core/errors.h"
#include "design/adhesion/detail.h"

#include <array>
#include <cmath>

namespace chute::design {

using namespace adhesion_detail;

namespace {

void validate_locus(const YieldLocus& l, std::string_view key) {
  using checks::JoinedKey;
  if (l.kind == YieldLocus::Kind::linear) {
    require_non_negative(l.b, JoinedKey(key, ".b"), "Pa");
    require_non_negative(l.tan_phi, JoinedKey(key, ".tan_phi"), "");
  } else {
    require_positive(l.C, JoinedKey(key, ".C"), "Pa");
    require_positive(l.T, JoinedKey(key, ".T"), "Pa");
    if (!(l.n >= 1.0 && l.n <= 2.0))
      out_of_range(JoinedKey(key, ".n"), with_unit(l.n, ""), "1 <= n <= 2");
  }
}

void validate_traction(const StreamTraction& tr) {
  require_non_negative(tr.p_s, "traction.p_s", "Pa");
  require_finite(tr.tau_s, "traction.tau_s", "Pa");
}

void validate_surface(const Surface& s) {
  if (s.kind != Surface::Kind::planar)
    require_positive(s.R_s, "surface.R_s", "m");
  require_finite(s.omega, "surface.omega", "rad/s");
}

// One linear criterion a + b t >= 0 of the planar element.
struct Linear {
  BondCriterion criterion;
  double a, b;
  bool fails_at_zero() const { return a < 0.0 || (a == 0.0 && b < 0.0); }
};

BondDepthResult finish_bounded(double t, BondCriterion governs, double t_min) {
  BondDepthResult r;
  r.governs = governs;
  if (t == inf) {
    r.status = BondDepthStatus::accumulates;
    r.t_b = inf;
    r.governs = BondCriterion::none;
  } else if (t <= 0.0) {
    r.status = BondDepthStatus::zero_bond_depth;
  } else {
    r.t_b = t;
    r.status = t < t_min ? BondDepthStatus::film_below_one_particle : BondDepthStatus::bonded;
  }
  CHUTE_REQUIRE(std::isfinite(r.t_b) || r.status == BondDepthStatus::accumulates,
                "infinite bond depth outside accumulation");
  return r;
}

// The margins of the three criteria at one state; each >= 0 where it holds.
struct Margins {
  double shear, up_slope, tension;
  bool holds() const { return shear >= 0.0 && up_slope >= 0.0 && tension >= 0.0; }
  bool strict() const { return shear > 0.0 && up_slope > 0.0 && tension > 0.0; }
  BondCriterion first_failing() const {
    if (shear < 0.0)
      return BondCriterion::shear;
    if (up_slope < 0.0)
      return BondCriterion::up_slope;
    if (tension < 0.0)
      return BondCriterion::tension;
    return BondCriterion::none;
  }
};

Margins margins(const AdhesionProperties& p, const ElementStress& s) {
  const double cap = p.tau_wa + s.sigma_n * std::tan(p.phi_w);
  return {cap - s.tau, cap + s.tau, s.sigma_n + p.sigma_cut_w};
}

} // namespace

void validate(const AdhesionProperties& p) {
  // The bond-depth searches call this for every trial thickness: the common case (every field
  // in range) tests the fields only; the keys are built for a failing one.
  const YieldLocus& l = p.bulk;
  const bool locus_ok =
      l.kind == YieldLocus::Kind::linear
          ? std::isfinite(l.b) && l.b >= 0.0 && std::isfinite(l.tan_phi) && l.tan_phi >= 0.0
          : std::isfinite(l.C) && l.C > 0.0 && std::isfinite(l.T) && l.T > 0.0 && l.n >= 1.0 &&
                l.n <= 2.0;
  if (locus_ok && std::isfinite(p.rho) && p.rho > 0.0 && std::isfinite(p.phi_w) && p.phi_w >= 0.0 &&
      p.phi_w < pi / 2 && std::isfinite(p.tau_wa) && p.tau_wa >= 0.0 && p.sigma_cut_w >= 0.0 &&
      p.sigma_cut_b >= 0.0 && std::isfinite(p.t_min) && p.t_min >= 0.0)
    return;
  using checks::JoinedKey;
  const std::string& k = p.key;
  require_positive(p.rho, JoinedKey(k, ".rho"), "kg/m^3");
  require_wall_angle(p.phi_w, JoinedKey(k, ".phi_w"));
  require_non_negative(p.tau_wa, JoinedKey(k, ".tau_wa"), "Pa");
  require_non_negative_or_inf(p.sigma_cut_w, JoinedKey(k, ".sigma_cut_w"), "Pa");
  validate_locus(p.bulk, JoinedKey(k, ".bulk"));
  require_non_negative_or_inf(p.sigma_cut_b, JoinedKey(k, ".sigma_cut_b"), "Pa");
  require_non_negative(p.t_min, JoinedKey(k, ".t_min"), "m");
}

double wall_tension_cutoff(double sigma_WA, double tau_wa, double phi_w) {
  require_non_negative_or_inf(sigma_WA, "sigma_WA", "Pa");
  require_non_negative(tau_wa, "tau_wa", "Pa");
  require_wall_angle(phi_w, "phi_w");
  const double extrapolated = phi_w > 0.0 ? tau_wa / std::tan(phi_w) : inf;
  return std::min(sigma_WA, extrapolated);
}

StreamTraction sliding_stream_traction(double rho_s, double h, double v, double R, double theta_n,
                                       double mu_int, double C_s, double g) {
  require_positive(rho_s, "rho_s", "kg/m^3");
  require_non_negative(h, "h", "m");
  require_finite(v, "v", "m/s");
  if (std::isnan(R) || R == 0.0)
    out_of_range("R", with_unit(R, "m"),
                 "R != 0 m (> 0 concave, < 0 convex, infinity for a planar surface)");
  require_angle(theta_n, 0.0, pi, "theta_n");
  require_non_negative(mu_int, "mu_int", "");
  require_non_negative(C_s, "C_s", "Pa");
  require_gravity(g);
  const double p = rho_s * h * (g * std::cos(theta_n) + v * v / R);
  if (!(p > 0.0))
    return {}; // the stream has left the surface (§2.2)
  const double sign = v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0);
  return {p, sign * (C_s + mu_int * p)};
}

StreamTraction impact_traction(double rho_s, double v, double phi_imp, double mu_int) {
  require_positive(rho_s, "rho_s", "kg/m^3");
  require_non_negative(v, "v", "m/s");
  require_angle(phi_imp, 0.0, pi / 2, "phi_imp");
  require_non_negative(mu_int, "mu_int", "");
  const double s = std::sin(phi_imp), c = std::cos(phi_imp);
  const double q = rho_s * v * v;
  return {q * s * s, q * s * std::min(mu_int * s, c)};
}

ElementGeometry element_geometry(const Surface& s, double t) {
  validate_surface(s);
  require_non_negative(t, "t", "m");
  const double R = s.R_s;
  switch (s.kind) {
  case Surface::Kind::planar:
    return {1.0, 1.0, inf};
  case Surface::Kind::convex:
    // R_t = (2/3)((R+t)^3 - R^3)/((R+t)^2 - R^2), divided through by t (no cancellation).
    return {1.0 + t / (2.0 * R), 1.0 + t / R,
            (2.0 / 3.0) * (3.0 * R * R + 3.0 * R * t + t * t) / (2.0 * R + t)};
  case Surface::Kind::concave:
    if (t > R)
      out_of_range("t", with_unit(t, "m"), "t <= R_s on a concave surface");
    return {1.0 - t / (2.0 * R), 1.0 - t / R,
            (2.0 / 3.0) * (3.0 * R * R - 3.0 * R * t + t * t) / (2.0 * R - t)};
  }
  CHUTE_REQUIRE(false, "unknown surface kind");
  return {};
}

ElementStress element_stress(double rho, const Surface& surface, double theta_n,
                             const StreamTraction& tr, double g, double t) {
  require_positive(rho, "rho", "kg/m^3");
  require_angle(theta_n, -pi, 2.0 * pi, "theta_n");
  validate_traction(tr);
  require_gravity(g);
  const ElementGeometry e = element_geometry(surface, t);
  double centrifugal = 0.0; // omega^2 R_t, signed toward the wall
  if (surface.kind == Surface::Kind::convex)
    centrifugal = -surface.omega * surface.omega * e.R_t;
  else if (surface.kind == Surface::Kind::concave)
    centrifugal = surface.omega * surface.omega * e.R_t;
  const double m = rho * t * e.kappa; // mass per unit wall area
  return {m * (g * std::cos(theta_n) + centrifugal) + tr.p_s * e.area_ratio,
          m * g * std::sin(theta_n) + tr.tau_s * e.area_ratio};
}

BondDepthResult bond_depth_planar(const AdhesionProperties& p, double theta_n,
                                  const StreamTraction& tr, double g) {
  validate(p);
  require_angle(theta_n, 0.0, pi, "theta_n");
  validate_traction(tr);
  require_gravity(g);
  return bond_depth_planar_trusted(p, theta_n, tr, g);
}

BondDepthResult bond_depth_planar_trusted(const AdhesionProperties& p, double theta_n,
                                          const StreamTraction& tr, double g) {
  const double tw = std::tan(p.phi_w), cw = std::cos(p.phi_w);
  const double N = p.tau_wa + tr.p_s * tw - tr.tau_s;
  const double D = p.rho * g * std::sin(theta_n - p.phi_w) / cw; // exactly 0 at theta_n = phi_w
  std::array<Linear, 3> c{};
  std::size_t n = 0;
  c[n++] = {BondCriterion::shear, N, -D}; // N - D t >= 0
  if (tr.tau_s < 0.0) {                   // up-slope stream: N_up + D_up t >= 0
    const double N_up = p.tau_wa + tr.p_s * tw + tr.tau_s;
    const double D_up = p.rho * g * std::sin(theta_n + p.phi_w) / cw;
    c[n++] = {BondCriterion::up_slope, N_up, D_up};
  }
  const double cos_n = std::cos(theta_n);
  if (cos_n < 0.0 && std::isfinite(p.sigma_cut_w)) // overhang: sigma_cut,w + p_s + rho g t cos >= 0
    c[n++] = {BondCriterion::tension, p.sigma_cut_w + tr.p_s, p.rho * g * cos_n};

  bool fails0 = false;
  BondCriterion first_fail = BondCriterion::none;
  for (std::size_t i = 0; i < n; ++i)
    if (c[i].fails_at_zero() && !fails0) {
      fails0 = true;
      first_fail = c[i].criterion;
    }
  // Upper end of the holding interval: the least a/(-b) over criteria that tighten with t.
  double t_hi = inf;
  BondCriterion hi_by = BondCriterion::none;
  for (std::size_t i = 0; i < n; ++i)
    if (c[i].b < 0.0 && c[i].a >= 0.0 && c[i].a / -c[i].b < t_hi) {
      t_hi = c[i].a / -c[i].b;
      hi_by = c[i].criterion;
    }
  if (!fails0)
    return finish_bounded(t_hi, hi_by, p.t_min);

  // Thin layers fail. Thick ones hold if every failing criterion relaxes with t (b > 0) and the
  // thickness where the last of them recovers is below the upper end (§2.4, N <= 0 with D < 0).
  BondDepthResult r;
  r.status = BondDepthStatus::zero_bond_depth;
  r.governs = first_fail;
  double t_lo = 0.0;
  bool recoverable = true;
  for (std::size_t i = 0; i < n; ++i) {
    if (!c[i].fails_at_zero())
      continue;
    if (c[i].b > 0.0)
      t_lo = std::max(t_lo, -c[i].a / c[i].b);
    else
      recoverable = false;
  }
  if (recoverable && t_lo <= t_hi) {
    r.status = BondDepthStatus::strips_thin_holds_thick;
    r.t_holds_above = t_lo;
  }
  return r;
}

BondDepthResult bond_depth_general(const AdhesionProperties& p, const Surface& surface,
                                   double theta_n, const StreamTraction& tr, double g,
                                   double t_max) {
  validate(p);
  validate_surface(surface);
  require_angle(theta_n, -pi, 2.0 * pi, "theta_n");
  validate_traction(tr);
  require_gravity(g);
  require_positive(t_max, "t_max", "m");
  const double t_top =
      surface.kind == Surface::Kind::concave ? std::min(t_max, surface.R_s) : t_max;

  const auto at = [&](double t) {
    return margins(p, element_stress(p.rho, surface, theta_n, tr, g, t));
  };
  const auto holds = [&](double t) { return at(t).holds(); };
  const auto s = search_thickness(holds, at(0.0).strict(), t_top);

  using O = ThicknessSearch::Outcome;
  switch (s.outcome) {
  case O::bounded:
    return finish_bounded(s.t, at(s.t_fail).first_failing(), p.t_min);
  case O::unbounded:
    return finish_bounded(inf, BondCriterion::none, p.t_min);
  case O::fails_at_zero:
  case O::holds_thick: {
    BondDepthResult r;
    // The criterion violated at t = 0, or (on equality there) at the first sample.
    r.governs = at(0.0).first_failing();
    if (r.governs == BondCriterion::none)
      r.governs = at(1e-9 * t_top).first_failing();
    r.status = s.outcome == O::holds_thick ? BondDepthStatus::strips_thin_holds_thick
                                           : BondDepthStatus::zero_bond_depth;
    if (s.outcome == O::holds_thick)
      r.t_holds_above = s.t;
    return r;
  }
  }
  CHUTE_REQUIRE(false, "unknown search outcome");
  return {};
}

const char* name_of(BondDepthStatus s) {
  switch (s) {
  case BondDepthStatus::zero_bond_depth:
    return "zero bond depth";
  case BondDepthStatus::film_below_one_particle:
    return "film below one particle";
  case BondDepthStatus::bonded:
    return "bonded";
  case BondDepthStatus::accumulates:
    return "accumulates";
  case BondDepthStatus::strips_thin_holds_thick:
    return "strips thin films, holds thick layers";
  }
  return "?";
}

const char* name_of(BondCriterion c) {
  switch (c) {
  case BondCriterion::none:
    return "none";
  case BondCriterion::shear:
    return "shear";
  case BondCriterion::up_slope:
    return "up-slope shear";
  case BondCriterion::tension:
    return "tension";
  }
  return "?";
}

const char* name_of(FailureLocation f) {
  return f == FailureLocation::adhesive ? "adhesive (liner left clean)" : "cohesive (coated liner)";
}

FailureLocationResult failure_location(const AdhesionProperties& p, double sigma_n) {
  validate(p);
  require_finite(sigma_n, "sigma_n", "Pa");
  const double tw = std::tan(p.phi_w);
  // Effective tension limits: the explicit cut-off or where the locus itself reaches tau = 0.
  const double cut_w = std::min(p.sigma_cut_w, tw > 0.0 ? p.tau_wa / tw : inf);
  const double cut_b = std::min(p.sigma_cut_b, -p.bulk.sigma_tension());
  FailureLocationResult r;
  r.tau_cap_w = sigma_n < -cut_w ? 0.0 : std::max(0.0, p.tau_wa + sigma_n * tw);
  r.tau_cap_b = sigma_n < -cut_b ? 0.0 : std::max(0.0, p.bulk.tau(sigma_n));
  const bool w_parts = sigma_n < -cut_w, b_parts = sigma_n < -cut_b;
  if (w_parts || b_parts) // beyond a cut-off: the plane with the lower one parts first
    r.location = cut_w < cut_b ? FailureLocation::adhesive : FailureLocation::cohesive;
  else
    r.location = r.tau_cap_w < r.tau_cap_b ? FailureLocation::adhesive : FailureLocation::cohesive;
  return r;
}

} // namespace chute::design
