#include "design/adhesion/critical_angle.h"

#include "core/errors.h"
#include "design/adhesion/detail.h"

#include <cmath>

namespace chute::design {

using namespace adhesion_detail;

StaticSheddingAngle static_shedding_angle(const AdhesionProperties& p, double t_ref, double g) {
  validate(p);
  require_positive(t_ref, "t_ref", "m");
  require_gravity(g);
  // tau_wa = 0 gives arg = 0 even if rho g t_ref underflows (0/0 would be NaN).
  const double arg = p.tau_wa == 0.0 ? 0.0 : p.tau_wa * std::cos(p.phi_w) / (p.rho * g * t_ref);
  StaticSheddingAngle r;
  if (arg > 1.0) {
    r.status = StaticSheddingStatus::never_sheds_by_shear;
    return r;
  }
  const double a = std::asin(arg);
  r.beta = p.phi_w + a;
  // sin(beta - phi_w) >= arg also holds up to beta - phi_w = 180 deg - asin(arg).
  r.beta_upper = std::min(pi, pi + p.phi_w - a);
  r.status =
      arg > std::cos(p.phi_w) ? StaticSheddingStatus::needs_overhang : StaticSheddingStatus::sheds;
  return r;
}

double psi(double phi, double mu_int, double phi_w) {
  require_angle(phi, 0.0, pi / 2, "phi_imp");
  require_non_negative(mu_int, "mu_int", "");
  require_wall_angle(phi_w, "phi_w");
  const double s = std::sin(phi), c = std::cos(phi);
  return s * (std::min(mu_int * s, c) - std::tan(phi_w) * s);
}

DynamicWindow dynamic_window(double rho_s, double v, double phi_w, double tau_wa, double mu_int,
                             std::optional<double> k_wa) {
  require_positive(rho_s, "rho_s", "kg/m^3");
  require_positive(v, "v", "m/s");
  require_wall_angle(phi_w, "phi_w");
  require_non_negative(tau_wa, "tau_wa", "Pa");
  require_non_negative(mu_int, "mu_int", "");
  double tw = std::tan(phi_w);
  if (k_wa) {
    require_finite(*k_wa, "k_wa", "");
    if (!(tw + *k_wa >= 0.0))
      out_of_range("k_wa", with_unit(*k_wa, ""), ">= -tan(phi_w), so that phi_w' >= 0");
    tw += *k_wa;
  }
  DynamicWindow r;
  const double pw = std::atan(tw);
  r.phi_w_eff = pw;
  r.Q = tau_wa == 0.0 ? 0.0 : tau_wa / (rho_s * v * v); // +inf if rho_s v^2 underflows: empty
  r.momentum_absorption_angle = std::atan(mu_int);      // = 90 deg - atan(1/mu_int)
  if (mu_int <= tw) {
    r.status = DynamicWindowStatus::never_self_cleaning;
    return r;
  }
  const double Q = r.Q;
  const auto Psi = [&](double phi) {
    const double s = std::sin(phi);
    return s * (std::min(mu_int * s, std::cos(phi)) - tw * s);
  };
  // Psi rises on the glancing branch (phi <= phi_c) and is [sin(2 phi + phi_w') - sin phi_w'] /
  // (2 cos phi_w') on the stall branch, peaking at 45 deg - phi_w'/2: unimodal on [0, 90 deg].
  const double phi_c = std::atan2(1.0, mu_int);
  const double phi_peak = std::max(phi_c, pi / 4 - pw / 2);
  r.psi_max = Psi(phi_peak);
  if (r.psi_max < Q) {
    r.status = DynamicWindowStatus::empty;
    return r;
  }
  const auto in_window = [&](double phi) { return Psi(phi) >= Q; };
  ImpingementWindow w;
  const double A = std::sin(pw) + 2.0 * Q * std::cos(pw);

  // Lower (glancing) edge.
  const double s_lo = std::sqrt(Q / (mu_int - tw));
  bool done = false;
  if (s_lo <= 1.0 && std::asin(s_lo) <= phi_c) {
    w.phi_lo = std::asin(s_lo);
    w.lo_method = EdgeMethod::glancing_closed_form;
    done = true;
  } else if (A <= 1.0) {
    const double lo = 0.5 * (std::asin(A) - pw);
    if (lo >= phi_c && lo <= phi_peak) {
      w.phi_lo = lo;
      w.lo_method = EdgeMethod::stall_closed_form;
      done = true;
    }
  }
  if (!done) {
    w.lo_method = EdgeMethod::numerical;
    w.phi_lo = in_window(0.0) ? 0.0 : bisect(in_window, phi_peak, 0.0).first;
  }

  // Upper (stall) edge.
  done = false;
  if (A <= 1.0) {
    const double hi = 0.5 * (pi - pw - std::asin(A));
    if (hi >= phi_c) {
      w.phi_hi = hi;
      w.hi_method = EdgeMethod::stall_closed_form;
      done = true;
    }
  }
  if (!done) {
    w.hi_method = EdgeMethod::numerical;
    w.phi_hi = in_window(pi / 2) ? pi / 2 : bisect(in_window, phi_peak, pi / 2).first;
  }
  if (w.phi_hi < w.phi_lo) // a single-point window met from two closed forms; keep it ordered
    w.phi_hi = w.phi_lo;
  w.beta_lo = pi / 2 - w.phi_hi;
  w.beta_hi = pi / 2 - w.phi_lo;
  w.beta_star_d = w.beta_lo;
  r.status = DynamicWindowStatus::window;
  r.edges = w;
  return r;
}

const char* name_of(StaticSheddingStatus s) {
  switch (s) {
  case StaticSheddingStatus::sheds:
    return "sheds";
  case StaticSheddingStatus::needs_overhang:
    return "sheds only on an overhang";
  case StaticSheddingStatus::never_sheds_by_shear:
    return "never sheds by shear";
  }
  return "?";
}

const char* name_of(DynamicWindowStatus s) {
  switch (s) {
  case DynamicWindowStatus::window:
    return "self-cleaning window";
  case DynamicWindowStatus::empty:
    return "empty window";
  case DynamicWindowStatus::never_self_cleaning:
    return "never self-cleaning";
  }
  return "?";
}

const char* name_of(EdgeMethod m) {
  switch (m) {
  case EdgeMethod::glancing_closed_form:
    return "glancing closed form";
  case EdgeMethod::stall_closed_form:
    return "stall closed form";
  case EdgeMethod::numerical:
    return "numerical";
  }
  return "?";
}

} // namespace chute::design
