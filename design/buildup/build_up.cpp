#include "design/buildup/build_up.h"

#include "core/errors.h"
#include "design/impact/detail.h"

#include <algorithm>
#include <cmath>

namespace chute::design {

using namespace impact_detail;

namespace {

std::string prefixed(const std::string& prefix, const char* field) {
  return prefix.empty() ? std::string(field) : prefix + "." + field;
}

void validate(const BuildUpInput& in) {
  const std::string& k = in.key;
  require_non_negative(in.mdot, prefixed(k, "mdot"), "kg/s");
  require_non_negative(in.v_0, prefixed(k, "v_0"), "m/s");
  require_non_negative(in.h_o, prefixed(k, "h_o"), "m");
  require_angle_below(in.beta_p, 0.0, pi / 2, prefixed(k, "beta_p"));
  require_finite(in.beta_o, prefixed(k, "beta_o"), "rad");
  const double theta = in.beta_p + in.beta_o;
  if (!(theta >= 0.0 && theta < pi / 2))
    out_of_range(prefixed(k, "beta_o"), fmt::format("{:.6g} deg", in.beta_o / deg),
                 fmt::format("0 deg <= theta = beta_p + beta_o < 90 deg, i.e. {:.6g} deg <= "
                             "beta_o < {:.6g} deg",
                             -in.beta_p / deg, (pi / 2 - in.beta_p) / deg));
  require_angle(in.alpha_p, -pi / 2, pi / 2, prefixed(k, "alpha_p"));
  require_positive(in.rho_s, prefixed(k, "rho_s"), "kg/m^3");
  require_positive(in.rho_bulk, prefixed(k, "rho_bulk"), "kg/m^3");
  if (!in.tau_wa)
    throw InputError(prefixed(k, "tau_wa"), "is required (a wall adhesion law tau_wa(sigma_1c))");
  if (!in.C_h)
    throw InputError(prefixed(k, "C_h"), "is required (a cohesion law C_h(sigma_1c))");
  require_angle_below(in.phi_w, 0.0, pi / 2, prefixed(k, "phi_w"));
  require_angle_below(in.phi_t, 0.0, pi / 2, prefixed(k, "phi_t"));
  require_friction(in.mu_w, prefixed(k, "mu_w"));
  require_friction(in.mu_int, prefixed(k, "mu_int"));
  require_non_negative(in.t_min, prefixed(k, "t_min"), "m");
  require_positive(in.dt_max, prefixed(k, "dt_max"), "m");
  require_positive(in.H_max, prefixed(k, "H_max"), "m");
  require_gravity(in.g, prefixed(k, "g"));
  if (in.max_increments == 0)
    out_of_range(prefixed(k, "max_increments"), "0", ">= 1");
}

double strength_at(const StrengthLaw& law, double sigma_1c, const std::string& key) {
  const double s = law(sigma_1c);
  if (!(std::isfinite(s) && s >= 0.0))
    out_of_range(key, with_unit(s, "Pa"),
                 fmt::format("finite and >= 0 Pa at sigma_1c = {:.6g} Pa", sigma_1c));
  return s;
}

} // namespace

const char* name_of(BuildUpStatus s) {
  switch (s) {
  case BuildUpStatus::stops_at_h_crit:
    return "stops_at_h_crit";
  case BuildUpStatus::blocked_by_clearance:
    return "blocked_by_clearance";
  case BuildUpStatus::blocked_drop_height_zero:
    return "blocked_drop_height_zero";
  case BuildUpStatus::unlimited:
    return "unlimited";
  case BuildUpStatus::misses_surface:
    return "misses_surface";
  case BuildUpStatus::increment_limit:
    return "increment_limit";
  }
  return "?";
}

BuildUpResult build_up(const BuildUpInput& in) {
  validate(in);
  BuildUpResult r;
  r.theta = in.beta_p + in.beta_o;
  r.mdot_out = in.mdot;

  const PlanarImpact imp = planar_impact(in.alpha_p, r.theta, in.facing);
  if (imp.status == ImpactGeometryStatus::misses_plate) {
    r.status = BuildUpStatus::misses_surface;
    return r;
  }
  // impact_traction() gives the shear in the direction the stream is turned; the bond depth wants
  // it positive down-slope.
  const double shear_sign = imp.turn == TurnDirection::up_slope ? -1.0 : 1.0;
  const double cos_theta = std::cos(r.theta);
  CHUTE_REQUIRE(cos_theta > 0.0, "theta must be below 90 deg");

  for (std::size_t i = 0;; ++i) {
    if (i >= in.max_increments) {
      r.status = BuildUpStatus::increment_limit;
      break;
    }
    const double h = in.h_o - r.H_b;
    if (!(h > 0.0)) {
      r.status = BuildUpStatus::blocked_drop_height_zero;
      break;
    }
    BuildUpIncrement inc;
    inc.i = i;
    inc.h = h;
    inc.v = std::sqrt(in.v_0 * in.v_0 + 2.0 * in.g * h);
    inc.phi_imp = imp.phi_imp;
    const StreamTraction tr = impact_traction(in.rho_s, inc.v, imp.phi_imp, in.mu_int);
    inc.p = tr.p_s; // sigma_1c ~ p_imp
    inc.tau_s = shear_sign * tr.tau_s;

    AdhesionProperties props;
    props.key = in.key;
    props.rho = in.rho_bulk;
    props.t_min = in.t_min;
    if (i == 0) {
      inc.strength = strength_at(in.tau_wa, inc.p, prefixed(in.key, "tau_wa"));
      props.phi_w = in.phi_w;
    } else {
      inc.strength = strength_at(in.C_h, inc.p, prefixed(in.key, "C_h"));
      props.phi_w = in.phi_t; // material on material
    }
    props.tau_wa = inc.strength;
    inc.bond = bond_depth_planar(props, r.theta, {inc.p, inc.tau_s}, in.g);
    inc.t_b = inc.bond.effective_t_b();
    inc.v_out = impact_exit(inc.v, imp.phi_imp, i == 0 ? in.mu_w : in.mu_int).v_out;
    inc.h_i = r.H_b;
    r.v_out = inc.v_out;

    if (inc.t_b <= in.t_min) {
      r.status = BuildUpStatus::stops_at_h_crit;
      r.h_crit = r.H_b;
      r.final_layer = inc;
      break;
    }
    const double t = std::min(inc.t_b, in.dt_max);
    inc.dh = t / cos_theta;
    r.H_b += inc.dh;
    inc.h_i = r.H_b;
    r.history.push_back(inc);
    if (r.H_b >= in.H_max) {
      r.status =
          std::isinf(inc.t_b) ? BuildUpStatus::unlimited : BuildUpStatus::blocked_by_clearance;
      r.final_layer = inc;
      break;
    }
  }
  CHUTE_REQUIRE(std::isfinite(r.H_b) && r.H_b >= 0.0, "build-up height must be finite");
  return r;
}

} // namespace chute::design
