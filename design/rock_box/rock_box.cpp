#include "design/rock_box/rock_box.h"

#include "core/errors.h"
#include "design/impact/detail.h"

#include <algorithm>
#include <cmath>

namespace chute::design {

using namespace impact_detail;

namespace {

std::string prefixed(const std::string& prefix, const std::string& field) {
  return prefix.empty() ? field : prefix + "." + field;
}

void validate(const RockBoxInput& in) {
  const std::string& k = in.key;
  // W_rb, h_s, H_avail and gamma_s are checked by static_zone().
  if (in.gamma_d)
    require_angle_open(*in.gamma_d, 0.0, pi / 2, prefixed(k, "gamma_d"));
  require_positive(in.H_clear, prefixed(k, "H_clear"), "m");
  require_non_negative(in.margin, prefixed(k, "margin"), "m");
  require_positive(in.mdot, prefixed(k, "mdot"), "kg/s");
  require_positive(in.rho_s, prefixed(k, "rho_s"), "kg/m^3");
  require_positive(in.b_w, prefixed(k, "b_w"), "m");
  require_friction(in.mu_int, prefixed(k, "mu_int"));
  require_non_negative(in.tau_a, prefixed(k, "tau_a"), "Pa");
  if (!(std::isfinite(in.C_R) && in.C_R > 0.0 && in.C_R <= 1.0))
    out_of_range(prefixed(k, "C_R"), with_unit(in.C_R, ""), "0 < C_R <= 1");
  if (in.W_d)
    require_non_negative(*in.W_d, prefixed(k, "W_d"), "m");
  require_gravity(in.g, prefixed(k, "g"));
}

ImpactPointStatus classify(const StaticZone& zone, double x, double margin) {
  return x > 0.0 && x <= zone.W_s - margin ? ImpactPointStatus::on_static_surface
                                           : ImpactPointStatus::beyond_margin;
}

// The sizing steps 2-5 of §5 once the impact point is known.
RockBoxResult evaluate(const RockBoxInput& in, const StaticZone& zone,
                       const RockBoxImpactPoint& ip) {
  RockBoxResult r;
  r.zone = zone;
  r.impact_point = ip;
  r.gamma_d = in.gamma_d.value_or(std::atan(in.mu_int));
  if (ip.status == ImpactPointStatus::misses)
    return r; // trajectory_misses_static_zone

  const double gs = zone.gamma_s, sg = std::sin(gs), cg = std::cos(gs);
  // The static surface descends toward the lip (-x): a stream travelling toward the back wall
  // meets it as a facing plate (§4.4, project decision).
  const PlateFacing facing = ip.toward_back_wall ? PlateFacing::facing : PlateFacing::sloping_away;
  r.impact = planar_impact(std::clamp(ip.alpha_p, -pi / 2, pi / 2), gs, facing);
  if (r.impact.status == ImpactGeometryStatus::misses_plate) {
    r.impact_point.status = ImpactPointStatus::misses; // grazing at rounding level
    return r;
  }
  r.exit = impact_exit(ip.v, r.impact.phi_imp, in.mu_int, in.C_R, in.mdot, 0.0);
  r.W_d = in.W_d.value_or(ip.x);
  r.shear_band_length = ip.x / cg;

  const double v_out = r.exit.v_out;
  r.mu_eff = in.mu_int;
  if (v_out > 0.0) {
    r.h_d = in.mdot / (in.rho_s * in.b_w * v_out);
    const double sigma_n = in.rho_s * in.g * *r.h_d * cg;
    r.mu_eff = in.mu_int + in.tau_a / sigma_n;
  }
  r.drain_angle = std::atan(r.mu_eff);

  // Flow toward the lip (straight chute, constant mu, §4.2).
  double v_start = v_out;
  r.flow_start_x = ip.x;
  if (r.impact.turn == TurnDirection::up_slope) {
    // Climbs toward the back wall, stops and returns from rest.
    const double decel_up = in.g * (sg + r.mu_eff * cg);
    const double s_up = v_out * v_out / (2.0 * decel_up);
    double x_top = ip.x + s_up * cg;
    if (x_top >= zone.W_s) {
      r.climbs_to_back_wall = true;
      x_top = zone.W_s;
    }
    r.flow_start_x = x_top;
    v_start = 0.0;
  }
  r.flow_length = r.flow_start_x / cg;
  double a = in.g * (sg - r.mu_eff * cg); // v dv/ds down the static surface
  double v2_lip = v_start * v_start + 2.0 * a * r.flow_length;
  if (!r.h_d && v2_lip > 0.0) {
    // A stalled impact (the usual rock-box case: the retained ore absorbs the stream's momentum)
    // drains from rest; its layer thickness, and with it the adhesion term, is the one at the lip.
    r.h_d = in.mdot / (in.rho_s * in.b_w * std::sqrt(v2_lip));
    r.mu_eff = in.mu_int + in.tau_a / (in.rho_s * in.g * *r.h_d * cg);
    r.drain_angle = std::atan(r.mu_eff);
    a = in.g * (sg - r.mu_eff * cg);
    v2_lip = v_start * v_start + 2.0 * a * r.flow_length;
  }
  if (v2_lip > 0.0) {
    r.lip_status = LipFlowStatus::reaches_lip;
    r.v_lip = std::sqrt(v2_lip);
    r.h_d_lip = in.mdot / (in.rho_s * in.b_w * r.v_lip);
  } else {
    r.lip_status = LipFlowStatus::stalls;
    r.v_lip = 0.0;
    r.s_stop = a < 0.0 ? v_start * v_start / (-2.0 * a) : 0.0;
  }

  r.self_draining = gs > r.drain_angle && r.lip_status == LipFlowStatus::reaches_lip;

  if (r.h_d) {
    r.top_of_dynamic_layer = zone.y_back() + *r.h_d;
    r.overfills = *r.top_of_dynamic_layer > in.H_clear;
  }

  using R = RockBoxRecommendation;
  if (ip.status != ImpactPointStatus::on_static_surface)
    r.recommendation = R::trajectory_misses_static_zone;
  else if (in.wet_sticky && (r.overfills || !r.self_draining))
    r.recommendation = R::wrong_choice_for_wet_sticky;
  else if (r.overfills)
    r.recommendation = R::overfills_clearance;
  else if (!r.self_draining)
    r.recommendation = R::not_self_draining;
  else
    r.recommendation = R::suitable;
  return r;
}

} // namespace

double StaticZone::y(double x) const {
  return h_s + x * std::tan(gamma_s);
}

const char* name_of(StaticZoneLimit l) {
  switch (l) {
  case StaticZoneLimit::back_wall:
    return "back_wall";
  case StaticZoneLimit::height:
    return "height";
  case StaticZoneLimit::no_room:
    return "no_room";
  }
  return "?";
}

const char* name_of(ImpactPointStatus s) {
  switch (s) {
  case ImpactPointStatus::on_static_surface:
    return "on_static_surface";
  case ImpactPointStatus::beyond_margin:
    return "beyond_margin";
  case ImpactPointStatus::misses:
    return "misses";
  }
  return "?";
}

const char* name_of(RockBoxRecommendation r) {
  switch (r) {
  case RockBoxRecommendation::suitable:
    return "suitable";
  case RockBoxRecommendation::not_self_draining:
    return "not_self_draining";
  case RockBoxRecommendation::overfills_clearance:
    return "overfills_clearance";
  case RockBoxRecommendation::trajectory_misses_static_zone:
    return "trajectory_misses_static_zone";
  case RockBoxRecommendation::wrong_choice_for_wet_sticky:
    return "wrong_choice_for_wet_sticky";
  }
  return "?";
}

const char* name_of(LipFlowStatus s) {
  switch (s) {
  case LipFlowStatus::reaches_lip:
    return "reaches_lip";
  case LipFlowStatus::stalls:
    return "stalls";
  }
  return "?";
}

StaticZone static_zone(double W_rb, double h_s, double H_avail, double gamma_s,
                       const std::string& key) {
  require_non_negative(W_rb, prefixed(key, "W_rb"), "m");
  require_non_negative(h_s, prefixed(key, "h_s"), "m");
  require_non_negative(H_avail, prefixed(key, "H_avail"), "m");
  require_angle_open(gamma_s, 0.0, pi / 2, prefixed(key, "gamma_s"));
  StaticZone z;
  z.W_rb = W_rb;
  z.h_s = h_s;
  z.H_avail = H_avail;
  z.gamma_s = gamma_s;
  if (W_rb == 0.0 || H_avail <= h_s) {
    z.W_s = 0.0;
    z.limit = StaticZoneLimit::no_room;
    return z;
  }
  const double W_height = (H_avail - h_s) / std::tan(gamma_s);
  if (W_height >= W_rb) {
    z.W_s = W_rb;
    z.limit = StaticZoneLimit::back_wall;
  } else {
    z.W_s = W_height;
    z.limit = StaticZoneLimit::height;
  }
  return z;
}

RockBoxImpactPoint find_impact_point(const StaticZone& zone,
                                     std::span<const TrajectoryPoint> polyline, double margin,
                                     const std::string& key) {
  if (polyline.size() < 2)
    out_of_range(prefixed(key, "trajectory"), fmt::format("{} points", polyline.size()),
                 ">= 2 points");
  for (std::size_t i = 0; i < polyline.size(); ++i) {
    const std::string k = prefixed(key, fmt::format("trajectory[{}]", i));
    require_finite(polyline[i].x, k + ".x", "m");
    require_finite(polyline[i].y, k + ".y", "m");
    require_non_negative(polyline[i].v, k + ".v", "m/s");
  }
  require_non_negative(margin, prefixed(key, "margin"), "m");

  RockBoxImpactPoint ip;
  if (!(zone.W_s > 0.0))
    return ip;
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
    const TrajectoryPoint& p0 = polyline[i];
    const TrajectoryPoint& p1 = polyline[i + 1];
    const auto at = [&](double u) { return p0.x + u * (p1.x - p0.x); };
    const auto f = [&](double u) { return p0.y + u * (p1.y - p0.y) - zone.y(at(u)); };
    if (!(f(0.0) > 0.0 && f(1.0) <= 0.0))
      continue;
    const double u = bisect_root(f, 0.0, 1.0);
    const double x = at(u);
    if (x < 0.0 || x > zone.W_s)
      continue; // crosses the extended line in front of the lip or beyond the static zone
    const double dx = p1.x - p0.x, dy = p1.y - p0.y;
    ip.x = x;
    ip.y = zone.y(x);
    ip.alpha_p = std::atan2(-dy, std::abs(dx));
    ip.toward_back_wall = dx >= 0.0;
    ip.v = p0.v + u * (p1.v - p0.v);
    ip.segment = i;
    ip.status = classify(zone, x, margin);
    return ip;
  }
  return ip;
}

RockBoxImpactPoint find_impact_point(const StaticZone& zone, const ExplicitTrajectory& path,
                                     double margin, const std::string& key) {
  const std::string k = prefixed(key, "trajectory");
  if (!path.y)
    throw InputError(k + ".y", "is required (the path y(x))");
  require_finite(path.x_start, k + ".x_start", "m");
  require_finite(path.x_end, k + ".x_end", "m");
  if (path.x_start == path.x_end)
    out_of_range(k + ".x_end", with_unit(path.x_end, "m"), "x_end != x_start");
  require_non_negative(path.v_start, k + ".v_start", "m/s");
  require_gravity(path.g, k + ".g");
  if (path.samples < 2)
    out_of_range(k + ".samples", fmt::format("{}", path.samples), ">= 2");
  require_non_negative(margin, prefixed(key, "margin"), "m");

  const auto y_of = [&](double x) {
    const double y = path.y(x);
    if (!std::isfinite(y))
      out_of_range(k + ".y", with_unit(y, "m"), fmt::format("finite at x = {:.6g} m", x));
    return y;
  };
  RockBoxImpactPoint ip;
  if (!(zone.W_s > 0.0))
    return ip;
  const double span = path.x_end - path.x_start;
  const auto f = [&](double x) { return y_of(x) - zone.y(x); };
  double x_prev = path.x_start, f_prev = f(x_prev);
  for (int j = 1; j <= path.samples; ++j) {
    const double x_j = j == path.samples ? path.x_end : path.x_start + span * j / path.samples;
    const double f_j = f(x_j);
    const bool crosses = f_prev > 0.0 && f_j <= 0.0;
    const double x_lo = x_prev;
    x_prev = x_j;
    f_prev = f_j;
    if (!crosses)
      continue;
    const double x = bisect_root(f, x_lo, x_j);
    if (x < 0.0 || x > zone.W_s)
      continue;
    // Path angle from a central difference inside [x_start, x_end].
    const double lo = std::min(path.x_start, path.x_end), hi = std::max(path.x_start, path.x_end);
    const double dx = 1e-6 * std::abs(span);
    const double a = std::max(lo, x - dx), b = std::min(hi, x + dx);
    const double slope = (y_of(b) - y_of(a)) / (b - a);
    const double s = span > 0.0 ? 1.0 : -1.0;
    const double y_imp = zone.y(x);
    const double v2 = path.v_start * path.v_start + 2.0 * path.g * (y_of(path.x_start) - y_imp);
    if (v2 < 0.0)
      out_of_range(k + ".v_start", with_unit(path.v_start, "m/s"),
                   fmt::format("enough to reach the impact point at y = {:.6g} m", y_imp));
    ip.x = x;
    ip.y = y_imp;
    ip.alpha_p = std::atan2(-s * slope, 1.0);
    ip.toward_back_wall = s > 0.0;
    ip.v = std::sqrt(v2);
    ip.status = classify(zone, x, margin);
    return ip;
  }
  return ip;
}

RockBoxResult rock_box(const RockBoxInput& in, std::span<const TrajectoryPoint> trajectory) {
  const StaticZone zone = static_zone(in.W_rb, in.h_s, in.H_avail, in.gamma_s, in.key);
  validate(in);
  return evaluate(in, zone, find_impact_point(zone, trajectory, in.margin, in.key));
}

RockBoxResult rock_box(const RockBoxInput& in, const ExplicitTrajectory& trajectory) {
  const StaticZone zone = static_zone(in.W_rb, in.h_s, in.H_avail, in.gamma_s, in.key);
  validate(in);
  return evaluate(in, zone, find_impact_point(zone, trajectory, in.margin, in.key));
}

} // namespace chute::design
