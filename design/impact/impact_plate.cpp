#include "design/impact/impact_plate.h"

#include "core/errors.h"
#include "design/impact/detail.h"

#include <algorithm>
#include <cmath>

namespace chute::design {

using namespace impact_detail;

namespace {

// |t| below this is a normal impact: the tangential direction is 0/0.
constexpr double tangential_floor = 1e-12;
// |t-hat . down-slope| below this is a turn along the level line.
constexpr double turn_floor = 1e-12;

std::string prefixed(const std::string& prefix, const char* field) {
  return prefix.empty() ? std::string(field) : prefix + "." + field;
}

void validate_directions(const StreamDirection& s, const PlateOrientation& p,
                         const std::string& prefix) {
  require_angle(s.alpha_p, -pi / 2, pi / 2, prefixed(prefix, "alpha_p"));
  require_angle(s.theta_a, -2 * pi, 2 * pi, prefixed(prefix, "theta_a"));
  require_angle(p.beta_p, 0.0, pi / 2, prefixed(prefix, "beta_p"));
  require_angle(p.alpha_i, -2 * pi, 2 * pi, prefixed(prefix, "alpha_i"));
}

Vec3 scaled(const Vec3& a, double k) {
  return {a.x * k, a.y * k, a.z * k};
}
Vec3 minus(const Vec3& a, const Vec3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}

ImpactGeometry geometry_unchecked(const StreamDirection& s, const PlateOrientation& p) {
  ImpactGeometry g;
  g.d = stream_unit_vector(s);
  g.n = plate_normal(p);
  g.d_dot_n = dot(g.d, g.n);
  if (!(g.d_dot_n < 0.0)) {
    g.status = ImpactGeometryStatus::misses_plate;
    g.phi_imp = 0.0;
    g.t_hat = g.d;
    g.turn = TurnDirection::none;
    return g;
  }
  const Vec3 t = minus(g.d, scaled(g.n, g.d_dot_n));
  const double tn = norm(t);
  if (tn <= tangential_floor) {
    g.status = ImpactGeometryStatus::normal_impact;
    g.phi_imp = pi / 2;
    g.t_hat = plate_down_slope(p);
    g.turn = TurnDirection::none;
    return g;
  }
  g.status = ImpactGeometryStatus::hits;
  g.phi_imp = std::atan2(-g.d_dot_n, tn); // in (0, 90 deg): better conditioned than asin
  g.t_hat = scaled(t, 1.0 / tn);
  const double along = dot(g.t_hat, plate_down_slope(p));
  g.turn = along > turn_floor    ? TurnDirection::down_slope
           : along < -turn_floor ? TurnDirection::up_slope
                                 : TurnDirection::across;
  CHUTE_REQUIRE(g.phi_imp > 0.0 && g.phi_imp <= pi / 2, "impact angle outside (0, 90 deg]");
  return g;
}

} // namespace

double dot(const Vec3& a, const Vec3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
double norm(const Vec3& a) {
  return std::sqrt(dot(a, a));
}

Vec3 stream_unit_vector(const StreamDirection& s) {
  const double c = std::cos(s.alpha_p);
  return {c * std::cos(s.theta_a), c * std::sin(s.theta_a), -std::sin(s.alpha_p)};
}

Vec3 plate_normal(const PlateOrientation& p) {
  const double sb = std::sin(p.beta_p);
  return {sb * std::cos(p.alpha_i), sb * std::sin(p.alpha_i), std::cos(p.beta_p)};
}

Vec3 plate_down_slope(const PlateOrientation& p) {
  const double cb = std::cos(p.beta_p);
  return {cb * std::cos(p.alpha_i), cb * std::sin(p.alpha_i), -std::sin(p.beta_p)};
}

const char* name_of(ImpactGeometryStatus s) {
  switch (s) {
  case ImpactGeometryStatus::hits:
    return "hits";
  case ImpactGeometryStatus::normal_impact:
    return "normal_impact";
  case ImpactGeometryStatus::misses_plate:
    return "misses_plate";
  }
  return "?";
}

const char* name_of(TurnDirection t) {
  switch (t) {
  case TurnDirection::down_slope:
    return "down_slope";
  case TurnDirection::up_slope:
    return "up_slope";
  case TurnDirection::across:
    return "across";
  case TurnDirection::none:
    return "none";
  }
  return "?";
}

const char* name_of(PlateFacing f) {
  switch (f) {
  case PlateFacing::sloping_away:
    return "sloping_away";
  case PlateFacing::facing:
    return "facing";
  }
  return "?";
}

const char* name_of(ImpactExitStatus s) {
  switch (s) {
  case ImpactExitStatus::slides:
    return "slides";
  case ImpactExitStatus::stalls:
    return "stalls";
  }
  return "?";
}

const char* name_of(ImpactPlateStatus s) {
  switch (s) {
  case ImpactPlateStatus::slides:
    return "slides";
  case ImpactPlateStatus::stalls:
    return "stalls";
  case ImpactPlateStatus::misses_plate:
    return "misses_plate";
  }
  return "?";
}

ImpactGeometry impact_geometry(const StreamDirection& stream, const PlateOrientation& plate) {
  validate_directions(stream, plate, "");
  return geometry_unchecked(stream, plate);
}

PlanarImpact planar_impact(double alpha_p, double beta_p, PlateFacing facing) {
  require_angle(alpha_p, -pi / 2, pi / 2, "alpha_p");
  require_angle(beta_p, 0.0, pi / 2, "beta_p");
  PlanarImpact r;
  if (facing == PlateFacing::sloping_away) {
    const double phi = alpha_p - beta_p;
    if (!(phi > 0.0))
      return r; // beta_p >= alpha_p: the plate falls away faster than the stream
    r.phi_imp = phi;
    r.status = phi == pi / 2 ? ImpactGeometryStatus::normal_impact : ImpactGeometryStatus::hits;
    r.turn = phi == pi / 2 ? TurnDirection::none : TurnDirection::down_slope;
    return r;
  }
  const double sum = alpha_p + beta_p;
  if (!(sum > 0.0 && sum < pi))
    return r; // a stream rising more steeply than the plate, or falling along a vertical one
  if (sum < pi / 2) {
    r = {ImpactGeometryStatus::hits, sum, TurnDirection::up_slope};
  } else if (sum > pi / 2) {
    // Turned down the plate, back under its own path; not rejected (§4.4, §4.7).
    r = {ImpactGeometryStatus::hits, pi - sum, TurnDirection::down_slope};
  } else {
    r = {ImpactGeometryStatus::normal_impact, pi / 2, TurnDirection::none};
  }
  return r;
}

ImpactExit impact_exit(double v_in, double phi_imp, double mu, double C_R, double mdot_in,
                       double mdot_dep) {
  require_non_negative(v_in, "v_in", "m/s");
  require_angle(phi_imp, 0.0, pi / 2, "phi_imp");
  require_friction(mu, "mu");
  if (!(std::isfinite(C_R) && C_R > 0.0 && C_R <= 1.0))
    out_of_range("C_R", with_unit(C_R, ""), "0 < C_R <= 1");
  require_non_negative(mdot_in, "mdot_in", "kg/s");
  require_non_negative(mdot_dep, "mdot_dep", "kg/s");

  ImpactExit r;
  r.phi_prime = std::atan(mu);
  const double c = std::cos(phi_imp), s = std::sin(phi_imp);
  const double ratio = c - mu * s; // = cos(phi_imp + phi') / cos(phi')
  // Rounding noise of the difference: at phi_imp = 90 deg - atan(mu) the two terms are equal.
  if (ratio <= 8.0 * eps * (c + mu * s)) {
    r.status = ImpactExitStatus::stalls;
    r.v_out = 0.0;
  } else {
    r.status = ImpactExitStatus::slides;
    r.v_out = C_R * v_in * ratio;
  }
  r.mdot_out_clipped = mdot_dep > mdot_in;
  r.mdot_out = std::max(0.0, mdot_in - mdot_dep);
  return r;
}

ImpactPlateResult impact_plate(const ImpactPlateInput& in) {
  const std::string& k = in.key;
  validate_directions(in.stream, in.plate, k);
  require_non_negative(in.v_in, prefixed(k, "v_in"), "m/s");
  require_non_negative(in.mdot_in, prefixed(k, "mdot_in"), "kg/s");
  require_friction(in.mu, prefixed(k, "mu"));
  if (!(std::isfinite(in.C_R) && in.C_R > 0.0 && in.C_R <= 1.0))
    out_of_range(prefixed(k, "C_R"), with_unit(in.C_R, ""), "0 < C_R <= 1");
  require_non_negative(in.mdot_dep, prefixed(k, "mdot_dep"), "kg/s");

  ImpactPlateResult r;
  r.geometry = geometry_unchecked(in.stream, in.plate);
  if (r.geometry.status == ImpactGeometryStatus::misses_plate) {
    r.status = ImpactPlateStatus::misses_plate;
    r.exit.status = ImpactExitStatus::slides;
    r.exit.v_out = in.v_in;
    r.exit.phi_prime = std::atan(in.mu);
    r.exit.mdot_out = in.mdot_in;
    r.velocity_out = scaled(r.geometry.d, in.v_in);
    return r;
  }
  r.exit = impact_exit(in.v_in, r.geometry.phi_imp, in.mu, in.C_R, in.mdot_in, in.mdot_dep);
  r.status = r.exit.status == ImpactExitStatus::stalls ? ImpactPlateStatus::stalls
                                                       : ImpactPlateStatus::slides;
  r.velocity_out = scaled(r.geometry.t_hat, r.exit.v_out);
  return r;
}

} // namespace chute::design
