#include "design/head_chute/head_chute.h"

#include "core/errors.h"
#include "design/adhesion/critical_angle.h"
#include "design/checks.h"
#include "design/head_chute/head_chute_stages.h"
#include "design/impact/flow_round.h"
#include "design/impact/impact_plate.h"
#include "design/physical_ranges.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <nlopt.hpp>
#include <numbers>

namespace chute::design {
namespace head_chute_stages {

namespace {
/// The extension's upstream end: `length` back along the deflector's entry tangent (slope `psi`
/// below horizontal at `entry`, rising upstream), halved until the upper envelope passes below the
/// plate over its whole span, so the plate never cuts into the predicted stream.
Point2 extension_start(const Point2& entry, double psi, const Trajectory& upper, double length) {
  const double c = std::cos(psi), s = std::sin(psi);
  for (double L = length; L >= 0.02; L *= 0.5) {
    const Point2 start{entry.x - L * c, entry.y + L * s};
    bool clear = true;
    for (const TrajectoryStation& st : upper.stations)
      if (st.x > start.x && st.x < entry.x) {
        // Height of the plate above x, on the line through the entry with slope -tan(psi).
        const double y_plate = entry.y + (entry.x - st.x) * s / c;
        clear = clear && st.y < y_plate;
      }
    if (clear)
      return start;
  }
  return entry;
}
} // namespace

using checks::require;

namespace {
std::string metres(double v) {
  return fmt::format("{:.4g} m", v);
}
std::string degrees(double v) {
  return fmt::format("{:.4g} deg", v / deg);
}

std::optional<PathPoint> at_x(const Trajectory& t, double x) {
  for (std::size_t i = 1; i < t.stations.size(); ++i) {
    const auto& a = t.stations[i - 1];
    const auto& b = t.stations[i];
    if ((a.x - x) * (b.x - x) <= 0.0 && a.x != b.x) {
      const double f = (x - a.x) / (b.x - a.x);
      return PathPoint{x, a.y + f * (b.y - a.y), a.u + f * (b.u - a.u), a.w + f * (b.w - a.w)};
    }
  }
  return std::nullopt;
}
} // namespace

WallStrength wall_strength(const HeadChuteInput& in) {
  if (const auto& b = in.build_up)
    return {std::tan(b->phi_w), b->k_wa, b->tau_wa0};
  return {in.liner.mu_w, 0.0, in.liner.tau_wa};
}

namespace {
// The flattest slope on which a deposit (or a stream) at normal stress p slides with adhesion
// (§2.6a, sliding_slope_at); vertical where nothing presses it on.
double required_slope(const WallStrength& ws, double p) {
  return sliding_slope_at(p, std::atan(ws.tan_phi_w), ws.tau_wa0, ws.k_wa).beta.value_or(0.5 * pi);
}
} // namespace

// Weight of the free fall in the objective: small beside the landing terms (~0.05-0.2).
constexpr double free_fall_weight = 0.02;

// The deflector part of a candidate: the entry point's free fall.
void set_free_fall(const HeadChuteInput& in, const Trajectory& upper, Candidate& c) {
  c.free_fall_drop = upper.stations.front().y - c.entry.y;
  c.margin[free_fall] = in.limits.max_free_fall_to_hood - c.free_fall_drop;
}

namespace {
// The hood part of a candidate: it depends on the entry point, R_1 and psi_2 only, so it is
// evaluated once for every spoon tried after it.
Candidate evaluate_hood(const HeadChuteInput& in, const Trajectory& upper, const PathPoint& entry,
                        double R1, double psi_b, double b_stream) {
  const double g = in.g, mu = in.liner.mu_w, phi = in.limits.impingement;
  Candidate c;
  c.entry_x = entry.x;
  c.entry = entry;
  c.R1 = R1;
  c.psi_b = psi_b;
  c.margin[plate] = 1.0; // not an impact plate: satisfied
  set_free_fall(in, upper, c);
  // Hood: entry slope deflected by the impingement angle; glancing impact loss.
  c.psi_a = entry.slope() + phi;
  c.v_hood_in = entry.speed() * std::max(0.0, std::cos(phi) - mu * std::sin(phi));
  if (!(psi_b > c.psi_a) || c.v_hood_in <= 0.0) {
    // A lip flatter than the entry is no hood: the shortfall is the missing turn.
    c.margin[hood_contact] = -g * (1.0 + std::max(0.0, c.psi_a - psi_b));
    return c;
  }
  double contact = inf;
  for (int k = 0; k <= 16; ++k) {
    const double psi = c.psi_a + (psi_b - c.psi_a) * k / 16.0;
    const double w = hood_v2(c.v_hood_in, c.psi_a, psi, mu, R1, g);
    contact = std::min(contact, w / R1 - g * std::cos(psi));
    if (w <= 0.0) {
      c.margin[hood_contact] = std::min(contact, -g);
      c.v_hood_in = 0.0; // stalls on the hood
      return c;
    }
  }
  c.margin[hood_contact] = contact;
  c.margin[coating] = 1.0; // satisfied without the ore's strengths
  if (const auto& a = in.adhesion) {
    // The §4.8b running layer at 9 hood stations (deposit on the underside, theta_n = 180 deg -
    // psi), the landing's impact tractions over its footprint h / sin(phi).
    const double h_in = in.load.mdot / (a->rho_s * b_stream * c.v_hood_in);
    const StreamTraction hit = impact_traction(a->rho_s, entry.speed(), phi, a->mu_int);
    double worst = 0.0;
    for (int k = 0; k <= 8; ++k) {
      const double psi = c.psi_a + (psi_b - c.psi_a) * k / 8.0, theta_n = pi - psi;
      const double v = std::sqrt(std::max(0.0, hood_v2(c.v_hood_in, c.psi_a, psi, mu, R1, g)));
      const double h = in.load.mdot / (a->rho_s * b_stream * v);
      double t = running_layer_planar(
          *a, theta_n, sliding_stream_traction(a->rho_s, h, v, R1, theta_n, a->mu_int, a->C_s, g),
          g);
      if (R1 * (psi - c.psi_a) < h_in / std::sin(phi))
        t = std::min(t, running_layer_planar(*a, theta_n, hit, g));
      worst = std::max(worst, t);
    }
    c.margin[coating] = a->props.t_min - std::min(worst, coating_cap);
  }
  c.v_hood_out = std::sqrt(hood_v2(c.v_hood_in, c.psi_a, psi_b, mu, R1, g));
  // Hood lip: the arc's centre is on the stream side (below-behind the surface).
  const double cx = entry.x - R1 * std::sin(c.psi_a), cy = entry.y - R1 * std::cos(c.psi_a);
  c.lip = {cx + R1 * std::sin(psi_b), cy + R1 * std::cos(psi_b), c.v_hood_out * std::cos(psi_b),
           -c.v_hood_out * std::sin(psi_b)};
  return c;
}
} // namespace

// The line of a flat plate through `entry` at slope psi below horizontal, long enough to cross
// every boundary of the stream it deflects.
std::vector<Point2> plate_line(const Point2& entry, double psi) {
  const double c = std::cos(psi), s = std::sin(psi);
  return {{entry.x - 2.0 * c, entry.y + 2.0 * s}, {entry.x + 20.0 * c, entry.y - 20.0 * s}};
}

// Position and velocity where a flown trajectory crosses a line, interpolated in the crossing
// segment.
std::optional<PathPoint> crossing(const Trajectory& t, const std::vector<Point2>& line) {
  const auto hit = first_crossing(t, line);
  if (!hit)
    return std::nullopt;
  const TrajectoryStation &a = t.stations[hit->station - 1], &b = t.stations[hit->station];
  const double span = std::hypot(b.x - a.x, b.y - a.y);
  const double f = span > 0.0 ? std::hypot(hit->at.x - a.x, hit->at.y - a.y) / span : 0.0;
  return PathPoint{hit->at.x, hit->at.y, a.u + f * (b.u - a.u), a.w + f * (b.w - a.w)};
}

// The impact-plate part of a candidate (§4.8a): the plate through the upper boundary's point
// `entry` at slope psi_p, the centroid's impact on its underside, and the stream leaving along it.
// `impact`: where the centroid path crosses the plate's line, empty where it does not.
Candidate evaluate_plate(const HeadChuteInput& in, const Trajectory& upper,
                         const std::optional<PathPoint>& impact, const PathPoint& entry,
                         double psi_p) {
  const ImpactPlateLimits& pl = *in.impact_plate;
  Candidate c;
  c.entry_x = entry.x;
  c.entry = entry;
  c.psi_a = c.psi_b = psi_p;
  c.margin[hood_contact] = 1.0; // nothing holds the stream on a flat plate; not a constraint
  c.margin[coating] = 1.0; // the plate's impact is judged by its window; the spoon adds its own
  set_free_fall(in, upper, c);
  // Not a constraint on a flat plate: struck within max_impact_angle at a slope below 90 deg, it
  // needs the stream turned down to psi_p - phi_imp, a fall its geometry fixes (§4.8a); the
  // drop is reported.
  c.margin[free_fall] = 1.0;
  const std::optional<PathPoint>& p = impact;
  c.phi_imp = p ? psi_p - p->slope() : psi_p - entry.slope();
  double m = std::min(c.phi_imp, pl.max_impact_angle - c.phi_imp);
  c.margin[plate] = m;
  if (!p || c.phi_imp <= 0.0)
    return c; // the plate is not steeper than the stream: it misses
  c.impact = *p;
  c.v_hood_in = p->speed();
  const ImpactExit out = impact_exit(c.v_hood_in, c.phi_imp, in.liner.mu_w);
  m = std::min(m, 90.0 * deg - c.phi_imp - out.phi_prime);
  // Sliding with adhesion at the impact pressure rho_s v_in^2 sin^2 phi_imp (the plate's only
  // normal stress: nothing presses the stream on after the impact), plus the margin.
  const WallStrength ws = wall_strength(in);
  const double p_imp = in.rho_s * std::pow(c.v_hood_in * std::sin(c.phi_imp), 2);
  c.plate_sliding = psi_p - in.limits.spoon_exit_margin - required_slope(ws, p_imp);
  m = std::min(m, *c.plate_sliding);
  c.margin[plate] = m;
  if (out.status == ImpactExitStatus::stalls)
    return c;
  c.v_hood_out = out.v_out;
  c.lip = {p->x, p->y, out.v_out * std::cos(psi_p), -out.v_out * std::sin(psi_p)};
  // The impact strips the plate where its tractions beat the wall adhesion (§2.7): phi_imp must
  // lie inside the window, or every impact leaves a bonded layer that builds up.
  if (const auto& b = in.build_up) {
    const DynamicWindow w =
        dynamic_window(in.rho_s, c.v_hood_in, b->phi_w, b->tau_wa0, b->mu_int, b->k_wa);
    c.self_cleaning =
        w.edges ? std::min(c.phi_imp - w.edges->phi_lo, w.edges->phi_hi - c.phi_imp) : -90.0 * deg;
    c.margin[plate] = std::min(*c.margin[plate], *c.self_cleaning);
  }
  return c;
}

// The landing and lip margins of a candidate from its exit speed (closed form or CVODE), the lip
// slope, the spoon radius and the lip's stream thickness.
LipState lip_state(const HeadChuteInput& in, double v_exit, double beta, double h, double fall) {
  const WallStrength ws = wall_strength(in);
  LipState l;
  // Quasi-static sliding (§4.8 (d), §4.8b): the stream's weight only; the centrifugal term is a
  // moving stream's and goes with the momentum the criterion asks about.
  l.p = stream_normal_stress(in.rho_s, h, beta, v_exit, std::numeric_limits<double>::infinity(),
                             in.g);
  l.required = required_slope(ws, l.p);
  // The receiving belt is horizontal: v_n = v_exit sin(beta), grown by the fall from the lip to
  // the burden's top; the along-belt component is unchanged by the fall (ballistic).
  const double vn_lip = v_exit * std::sin(beta);
  l.v_normal = std::sqrt(vn_lip * vn_lip + 2.0 * in.g * std::max(0.0, fall));
  l.ratio = v_exit * std::cos(beta) / in.receiving.speed;
  return l;
}

double receiving_burden_depth(const HeadChuteInput& in, double b_s) {
  if (!(in.load.mdot > 0.0 && b_s > 0.0))
    return 0.0;
  return in.load.mdot / (in.load.rho_bulk * in.receiving.speed * b_s);
}

// Below the burden's top the stream leaves the spoon into its own pile: it slows at the lip and
// backs up (seen in the DEM, docs/models.md §4.8 "Lip height").
double lip_target_y(const HeadChuteInput& in, double b_s) {
  return in.receiving.surface_y + receiving_burden_depth(in, b_s) + in.receiving.clearance;
}

// Room for a spoon of radius R_2 and lip slope beta under a stream leaving the deflector at
// `lip`: the height left above the lip's target height y_lip when the spoon starts right at the
// deflector [m]; a spoon entry flatter than its lip turns nothing, and the shortfall is then the
// missing turn [m of radius times angle].
double spoon_room(const HeadChuteInput& in, const PathPoint& lip, double R2, double beta,
                  double y_lip) {
  const double phi = in.limits.impingement;
  const double cos_psi_c =
      (lip.u * std::cos(phi) - lip.w * std::sin(phi)) / std::sqrt(lip.u * lip.u + lip.w * lip.w);
  double room = lip.y - R2 * (std::cos(beta) - cos_psi_c) - y_lip;
  const double turn_room = std::atan2(-lip.w, lip.u) - phi - beta;
  if (room >= 0.0 && turn_room > 0.0)
    return room;
  if (turn_room <= 0.0)
    room = std::min(room, R2 * turn_room);
  return room;
}

namespace {
// Adds the spoon (R_2, beta_exit) to a deflector candidate.
Candidate evaluate_spoon(const HeadChuteInput& in, Candidate c, double R2, double beta,
                         double speed_factor, double b_stream, double coating_offset) {
  const double g = in.g, mu = in.liner.mu_w, phi = in.limits.impingement;
  const auto& l = in.limits;
  c.R2 = R2;
  c.beta = beta;
  if (c.v_hood_out <= 0.0)
    return c;
  const double xb = c.lip.x, yb = c.lip.y, ub = c.lip.u, wb = c.lip.w;
  // Free fall, then the spoon entry time t2 that puts the spoon lip at the target height. The
  // spoon's entry slope is the stream's less phi; cos(psi_f - phi) from the velocity, no atan2.
  const double y_lip = lip_target_y(in, b_stream);
  const double cos_phi = std::cos(phi), sin_phi = std::sin(phi), cos_beta = std::cos(beta);
  auto lip_gap = [&](double t) {
    const double u = ub, w = wb - g * t, speed = std::sqrt(u * u + w * w);
    const double cos_psi_c = (u * cos_phi - w * sin_phi) / speed; // psi_f = atan2(-w, u)
    return yb + wb * t - 0.5 * g * t * t - R2 * (cos_beta - cos_psi_c) - y_lip;
  };
  c.margin[spoon_height] = spoon_room(in, c.lip, R2, beta, y_lip);
  if (*c.margin[spoon_height] < 0.0 || std::atan2(-wb, ub) - phi - beta <= 0.0)
    return c;
  // Time to fall to the lip height bounds the search.
  const double t_hi = (wb + std::sqrt(wb * wb + 2.0 * g * (yb - y_lip))) / g;
  double lo = 0.0, hi = t_hi;
  if (lip_gap(hi) > 0.0) {
    c.margin[spoon_height] = -lip_gap(hi);
    return c;
  }
  // The root of the smooth, monotone-near-the-root gap: false position with the Illinois
  // halving (superlinear; a few steps where bisection takes 40), bracket kept throughout.
  double g_lo = lip_gap(lo), g_hi = lip_gap(hi);
  double t = hi;
  int side = 0;
  for (int it = 0; it < 60 && hi - lo > 1e-10 * t_hi; ++it) {
    t = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
    const double g_t = lip_gap(t);
    if (g_t > 0.0) {
      lo = t;
      g_lo = g_t;
      if (side == -1)
        g_hi *= 0.5;
      side = -1;
    } else {
      hi = t;
      g_hi = g_t;
      if (side == 1)
        g_lo *= 0.5;
      side = 1;
    }
    if (std::abs(g_t) < 1e-10)
      break;
  }
  c.t2 = t;
  const PathPoint p2{xb + ub * c.t2, yb + wb * c.t2 - 0.5 * g * c.t2 * c.t2, ub, wb - g * c.t2};
  c.psi_c = p2.slope() - phi;
  c.x2 = p2.x;
  c.y2 = p2.y;
  c.x_lip = p2.x + R2 * (std::sin(c.psi_c) - std::sin(beta));
  c.spoon_built = true;
  c.margin[zone] = std::min(c.x_lip - in.receiving.x_min, in.receiving.x_max - c.x_lip);
  c.v_spoon_in = p2.speed() * std::max(0.0, cos_phi - mu * sin_phi);
  // Spoon: concave, stream on top; the closed form uses theta = 90 deg - psi. Stall check on 4
  // stations of the arc (the CVODE verification locates any stall exactly).
  const double th0 = 90 * deg - c.psi_c, th1 = 90 * deg - beta;
  double v2_min = c.v_spoon_in * c.v_spoon_in;
  for (int k = 1; k <= 4; ++k)
    v2_min =
        std::min(v2_min, concave_v2(c.v_spoon_in, th0, th0 + (th1 - th0) * k / 4.0, mu, R2, g));
  c.margin[spoon_flow] = v2_min;
  if (v2_min <= 0.0)
    return c;
  if (const auto& a = in.adhesion) {
    // The §4.8b running layer at 5 spoon stations (theta_n = psi), the landing's impact over its
    // footprint; the deflector's part is already in the margin.
    const double h_in = in.load.mdot / (a->rho_s * b_stream * c.v_spoon_in);
    const StreamTraction hit = impact_traction(a->rho_s, p2.speed(), phi, a->mu_int);
    double worst = 0.0;
    for (int k = 0; k <= 4; ++k) {
      const double th = th0 + (th1 - th0) * k / 4.0, psi = 90 * deg - th;
      const double v = std::sqrt(std::max(0.0, concave_v2(c.v_spoon_in, th0, th, mu, R2, g)));
      const double h = in.load.mdot / (a->rho_s * b_stream * v);
      double t_run = running_layer_planar(
          *a, psi, sliding_stream_traction(a->rho_s, h, v, R2, psi, a->mu_int, a->C_s, g), g);
      if (R2 * (th - th0) < h_in / std::sin(phi))
        t_run = std::min(t_run, running_layer_planar(*a, psi, hit, g));
      worst = std::max(worst, t_run);
    }
    c.margin[coating] =
        std::min(c.margin[coating].value_or(1.0), a->props.t_min - std::min(worst, coating_cap)) -
        coating_offset;
  }
  c.v_exit = speed_factor * std::sqrt(concave_v2(c.v_spoon_in, th0, th1, mu, R2, g));
  // The lip: the stream's thickness across its width (the verification's b_w).
  const double h_lip = in.load.mdot / (in.rho_s * b_stream * c.v_exit);
  const LipState ls = lip_state(in, c.v_exit, beta, h_lip, in.receiving.clearance);
  c.lip_p = ls.p;
  c.lip_required = ls.required;
  c.v_normal = ls.v_normal;
  c.ratio = ls.ratio;
  c.margin[lip_sliding] = beta - ls.required - l.spoon_exit_margin;
  c.margin[landing_normal] = l.max_landing_normal_speed - ls.v_normal;
  c.margin[speed_ratio] = std::min(ls.ratio - l.speed_ratio_min, l.speed_ratio_max - ls.ratio);
  // Feasible for the search with half its slack in hand (the verification may differ by a little).
  c.feasible = c.miss(0.5 * search_slack) == 0.0;
  const double V = in.receiving.speed;
  // Match the belt speed along the belt; soften the landing normal to it. Then, weakly, the free
  // fall (before the hood and from its lip to the spoon) as a fraction of the whole drop: design-
  // criteria.md §B "reduce free fall", less impact wear and dust. It also makes the optimum
  // unique where the landing alone leaves the hood free (the lip on its sliding bound, the ratio
  // slack): without it the search wanders along a valley of equal landings.
  const double drop = c.entry.y + c.free_fall_drop - y_lip;
  const double falls = c.free_fall_drop + std::max(0.0, c.lip.y - c.y2);
  c.objective = std::pow(ls.ratio - 1.0, 2) + 0.1 * std::pow(ls.v_normal / V, 2) +
                free_fall_weight * falls / drop;
  return c;
}

// The §4.8b constraints from the bond depth along the verified surfaces.
void add_surface_constraints(HeadChuteDesign& d, const SurfaceAdhesionInput& props, double g) {
  const SurfaceAdhesionResult& a = d.adhesion.emplace(surface_adhesion(d, props, g));
  d.constraints.push_back({"no station of the deflector or spoon builds up under flow (§4.8b)",
                           -static_cast<double>(a.building_stations), "stations"});
  d.constraints.push_back({"no station coats beyond t_min under flow (§4.8b)",
                           props.props.t_min - a.thickest_bounded_layer, "m"});
  if (a.sliding_margin)
    d.constraints.push_back({"stream slides with adhesion at every spoon station (§4.8b)",
                             *a.sliding_margin / deg, "deg"});
}
} // namespace

// ---- The stages shared by the design's verification and the judging of a built chute ----

// The verification's outputs: cleared before a pass (a second pass overwrites the first).
void clear_verification(HeadChuteDesign& d) {
  d.spoon_build_up.reset();
  d.hood_flow = {};
  d.spoon_flow = {};
  d.fall = {};
  d.hood_exit_speed = d.spoon_entry_speed = d.max_pressure = 0.0;
  d.lip_normal_stress.reset();
  d.lip_required_angle.reset();
  d.landing_normal_speed.reset();
  d.landing_speed_ratio.reset();
  d.free_fall_to_deflector.reset();
}

// The flat impact plate's stream values at the candidate's impact (§4.8a); its line and lip are
// the geometry's.
void set_plate_stream(const HeadChuteInput& in, const Candidate& c, FlatImpactPlate& fp) {
  fp.impact = {c.impact.x, c.impact.y};
  fp.stream_slope = c.impact.slope();
  fp.phi_imp = c.phi_imp;
  fp.v_in = c.v_hood_in;
  fp.v_out = c.v_hood_out;
  fp.v_out_flow_round = flow_round_gravity_free_v_a(fp.v_in, in.liner.mu_w, fp.phi_imp);
  fp.pressure = in.rho_s * std::pow(fp.v_in * std::sin(fp.phi_imp), 2);
}

namespace {
// The design's geometry from its chosen candidate: the deflector (hood arc, or the impact plate
// reaching run_out beyond the centroid's and the lower boundary's impacts), the spoon arc, its
// lead-in and the hood's extension. Returns the lead-in's length [m].
double place_candidate(const HeadChuteInput& in, const Candidate& c, HeadChuteDesign& d) {
  const HeadChuteLimits& l = in.limits;
  d.impact_plate.reset();
  d.hood_entry_x = c.entry_x;
  if (in.impact_plate) {
    FlatImpactPlate fp;
    fp.entry = {c.entry.x, c.entry.y};
    fp.slope = c.psi_a;
    set_plate_stream(in, c, fp);
    // The plate reaches run_out beyond the farther of the centroid's and the lower boundary's
    // impacts, measured along it from the entry.
    const std::vector<Point2> line = plate_line(fp.entry, fp.slope);
    const double cs = std::cos(fp.slope), sn = std::sin(fp.slope);
    const auto along = [&](const Point2& q) {
      return (q.x - fp.entry.x) * cs - (q.y - fp.entry.y) * sn;
    };
    double reach = std::max(0.0, along(fp.impact));
    if (const auto low = crossing(*d.envelopes.lower, line))
      reach = std::max(reach, along({low->x, low->y}));
    reach += in.impact_plate->run_out;
    fp.lip = {fp.entry.x + reach * cs, fp.entry.y - reach * sn};
    d.impact_plate = fp;
  } else {
    d.hood.radius = c.R1;
    d.hood.underside = true;
    d.hood.psi_start = c.psi_a;
    d.hood.psi_end = c.psi_b;
    d.hood.x_start = c.entry.x;
    d.hood.y_start = c.entry.y;
    d.hood.centre_x = c.entry.x - c.R1 * std::sin(c.psi_a);
    d.hood.centre_y = c.entry.y - c.R1 * std::cos(c.psi_a);
    d.hood.x_end = d.hood.centre_x + c.R1 * std::sin(c.psi_b);
    d.hood.y_end = d.hood.centre_y + c.R1 * std::cos(c.psi_b);
  }
  d.spoon_built = c.spoon_built;
  d.deflector_built = c.margin[free_fall].has_value() && (in.impact_plate || c.psi_b > c.psi_a);
  d.spoon.radius = c.R2;
  d.spoon.psi_start = c.psi_c;
  d.spoon.psi_end = c.beta;
  d.spoon.x_start = c.x2;
  d.spoon.y_start = c.y2;
  d.spoon.centre_x = c.x2 + c.R2 * std::sin(c.psi_c);
  d.spoon.centre_y = c.y2 + c.R2 * std::cos(c.psi_c);
  d.spoon.x_end = c.x_lip;
  d.spoon.y_end = d.spoon.centre_y - c.R2 * std::cos(c.beta);
  d.spoon_lead_in_end = {c.x2, c.y2};
  // The back plate reaches half-way back up the fall from the hood (or the length asked for, at
  // most that): a longer one would run into the stream still under the hood. The falling stream
  // spreads beyond its continuity thickness and its far part lands high up the lead-in. Below
  // an impact plate the stream scatters, and a lead-in reaching up into the scatter throws it
  // out over the chute's front: there it is 0.5 m (docs/models.md §4.8, "Lead-in").
  const double longest = 0.5 * std::hypot(c.x2 - c.lip.x, c.y2 - c.lip.y);
  const double by_default = in.impact_plate ? std::min(plate_lead_in, longest) : longest;
  const double lead_in = l.spoon_lead_in ? std::min(*l.spoon_lead_in, longest) : by_default;
  d.spoon_lead_in_start = {c.x2 - lead_in * std::cos(c.psi_c), c.y2 + lead_in * std::sin(c.psi_c)};
  d.hood_extension_start =
      extension_start({c.entry.x, c.entry.y}, c.psi_a, *d.envelopes.upper, l.hood_extension);
  d.exit_angle = c.beta;
  d.hood_entry_speed = c.v_hood_in;
  d.objective = c.objective;
  d.liner_study_angle = in.liner.critical_angle;
  return lead_in;
}
} // namespace

VerificationOptions verification_options(double g) {
  VerificationOptions o;
  o.flight.g = g;
  o.flight.t_max = 1.5;
  o.flight.output_interval = 0.01;
  o.flight.rtol = 1e-9;
  o.flight.atol = 1e-11;
  o.flow = {g, 1e-3, 40, 1e-8, 1e-10};
  return o;
}

namespace {
// The verification's options: CVODE on hood and spoon, with side walls once the stream fills the
// chute and the adhesion drag.
ChuteFriction verification_friction(const HeadChuteInput& in, const HeadChuteDesign& d) {
  return {"chute.liner", in.liner.mu_w, d.stream.confined ? in.liner.K_v : 0.0, 1.0,
          in.liner.tau_wa};
}
} // namespace

// The CVODE flow on the hood from where the stream meets it (`hood`: the rest of the hood from
// there) at speed v_in; true when the stream runs to the lip.
bool verify_hood(const HeadChuteInput& in, HeadChuteDesign& d, const ChuteProfile& hood,
                 double v_in, const FlowOptions& options) {
  d.hood_flow = chute_flow(hood, {"chute.hood", in.load.mdot, in.rho_s, d.stream.b_s, v_in},
                           verification_friction(in, d), options);
  return d.hood_flow.status == FlowStatus::exits;
}

// The stream leaving the deflector (the hood's lip, or the impact point on a plate) flown onto
// the spoon as built, the build-up where it lands (§4.6) and the CVODE flow from there to the
// lip; true when the stream lands on the spoon and runs off its lip. `lead_in` is the back
// plate's length [m].
bool verify_fall_and_spoon(const HeadChuteInput& in, HeadChuteDesign& d, const LaunchState& leaving,
                           double lead_in, const VerificationOptions& o) {
  const double b_w = d.stream.b_s;
  d.hood_exit_speed = std::hypot(leaving.u, leaving.w);
  const std::vector<Point2> spoon_points = d.spoon_outline(0.01);
  d.fall = fly(leaving, {in.load.mdot, in.rho_s, b_w}, in.drag, Target{"chute.spoon", spoon_points},
               o.flight);
  if (d.fall.status != TrajectoryStatus::hits)
    return false;
  const auto& hit = *d.fall.hit;
  const Point2 pa = spoon_points[hit.segment], pb = spoon_points[hit.segment + 1];
  const double psi_hit = std::atan2(-(pb.y - pa.y), pb.x - pa.x);
  d.spoon_entry_speed = hit.at.speed * std::max(0.0, std::cos(hit.impingement) -
                                                         in.liner.mu_w * std::sin(hit.impingement));
  ChuteProfile spoon{"chute.spoon", psi_hit, hit.at.x, hit.at.y, {}, false};
  // On the back plate: the rest of it, then the arc. A rest under 1 mm (the stream lands at the
  // arc's start) is no segment: its output would be rows of one point.
  if (hit.segment == 0 && lead_in - hit.along > 1e-3)
    spoon.segments.push_back(ChuteSegment::straight(lead_in - hit.along));
  spoon.segments.push_back(ChuteSegment::concave(
      d.spoon.radius,
      std::max(1e-6, (hit.segment == 0 ? d.spoon.psi_start : psi_hit) - d.spoon.psi_end)));
  if (in.build_up && d.spoon_entry_speed > 0.0) {
    const BuildUpProperties& props = *in.build_up;
    BuildUpInput bu;
    bu.key = "design.build_up";
    bu.mdot = in.load.mdot;
    bu.v_0 = d.hood_exit_speed;
    bu.h_o = std::max(1e-3, leaving.y - hit.at.y);
    bu.beta_p = std::clamp(psi_hit, 0.0, 89.0 * deg);
    bu.alpha_p = std::clamp(std::atan2(-hit.at.w, hit.at.u), bu.beta_p, 90.0 * deg);
    bu.facing = PlateFacing::sloping_away;
    bu.rho_s = in.rho_s;
    bu.rho_bulk = props.rho_bulk;
    bu.tau_wa = LinearStrength{props.tau_wa0, props.k_wa};
    bu.phi_w = props.phi_w;
    bu.C_h = LinearStrength{props.C_h, 0.0};
    bu.phi_t = props.phi_t;
    bu.mu_w = in.liner.mu_w;
    bu.mu_int = props.mu_int;
    bu.t_min = props.t_min;
    bu.dt_max = std::max(props.t_min, 5e-3);
    bu.H_max = props.clearance;
    bu.g = in.g;
    d.spoon_build_up = build_up(bu);
  }
  if (d.spoon_entry_speed <= 0.0)
    return false;
  d.spoon_flow =
      chute_flow(spoon, {"chute.spoon", in.load.mdot, in.rho_s, b_w, d.spoon_entry_speed},
                 verification_friction(in, d), o.flow);
  return d.spoon_flow.status == FlowStatus::exits;
}

// The lip as verified: the CVODE exit speed and thickness, the largest pressure on the surfaces,
// and the lip's sliding and landing state.
LipState verified_lip(const HeadChuteInput& in, HeadChuteDesign& d) {
  d.exit_speed = d.spoon_flow.end.v;
  d.exit_thickness = d.spoon_flow.end.h;
  for (const auto& st : d.hood_flow.stations)
    d.max_pressure = std::max(d.max_pressure, st.p);
  for (const auto& st : d.spoon_flow.stations)
    d.max_pressure = std::max(d.max_pressure, st.p);
  if (d.impact_plate)
    d.max_pressure = std::max(d.max_pressure, d.impact_plate->pressure);
  return lip_state(in, d.exit_speed, d.exit_angle, d.exit_thickness,
                   d.lip_over_burden(in.receiving.surface_y));
}

// The lip's values in the design, where the stream reaches the lip.
void record_lip(HeadChuteDesign& d, const LipState& lip, bool lip_exists) {
  d.exit_speed_along_belt = d.exit_speed * std::cos(d.exit_angle);
  if (lip_exists) {
    d.lip_normal_stress = lip.p;
    d.lip_required_angle = lip.required;
    d.landing_normal_speed = lip.v_normal;
    d.landing_speed_ratio = lip.ratio;
  }
}

// The design's constraints, in their order, each with its margin: the deflector's from `c`
// (closed forms in the design, the built chute's own values when judging one), the lip's from
// `lip` (verified where the verification completed). `active`: the margins on which the search's
// optimum sits (none when judging a built chute).
void put_constraints(const HeadChuteInput& in, const Candidate& c, bool verified,
                     const LipState& lip, const std::array<bool, n_margins>& active,
                     HeadChuteDesign& d) {
  const HeadChuteLimits& l = in.limits;
  const auto put = [&](std::string name, std::optional<double> margin, std::string unit,
                       std::optional<Margin> k) {
    DesignConstraint dc{std::move(name), margin, std::move(unit)};
    dc.active = k && active[*k];
    d.constraints.push_back(std::move(dc));
  };
  const auto in_deg = [](std::optional<double> rad) {
    return rad ? std::optional<double>(*rad / deg) : std::nullopt;
  };
  if (const auto& plate = in.impact_plate) {
    // The plate's parts of the combined margin, each by name.
    const double phi_prime = std::atan(in.liner.mu_w);
    const bool struck = c.phi_imp > 0.0 && c.v_hood_in > 0.0;
    put("impact plate steeper than the stream (the stream meets it)", c.phi_imp / deg, "deg",
        std::nullopt);
    put("impact angle no larger than the allowed maximum",
        (plate->max_impact_angle - c.phi_imp) / deg, "deg", std::nullopt);
    put("stream does not stall at the impact plate (phi_imp + atan mu_w < 90 deg)",
        struck ? std::optional<double>((90.0 * deg - c.phi_imp - phi_prime) / deg) : std::nullopt,
        "deg", std::nullopt);
    if (in.build_up)
      put("impact angle inside the dynamic self-cleaning window (§2.7)", in_deg(c.self_cleaning),
          "deg", std::nullopt);
    put("impact plate steeper than sliding with adhesion needs at the impact pressure + margin",
        in_deg(c.plate_sliding), "deg", std::nullopt);
  } else {
    put("stream stays on the hood (v^2/R - g cos psi >= 0)", c.margin[hood_contact], "m/s^2",
        hood_contact);
    put(fmt::format("free fall before the hood at most {:.3g} m (catch the stream near the top "
                    "of its trajectory)",
                    l.max_free_fall_to_hood),
        c.margin[free_fall], "m", free_fall);
  }
  put("room for the spoon above the receiving belt", c.margin[spoon_height], "m", spoon_height);
  // Met by construction in the design (the lip is placed there); a chute judged under a larger
  // flow or a slower belt can fail it. The name stays the same whatever h_rb: the uncertainty
  // study counts failures by name.
  put("spoon lip clears the burden it lays on the receiving belt (h_rb)",
      d.spoon_built ? std::optional<double>(d.lip_over_burden(in.receiving.surface_y))
                    : std::nullopt,
      "m", std::nullopt);
  put("spoon lip over the receiving belt's loading zone", c.margin[zone], "m", zone);
  put("stream does not stall on the spoon (closed-form v^2 > 0)", c.margin[spoon_flow], "m^2/s^2",
      spoon_flow);
  // The lip's own requirement, from the verification when it completed.
  const bool lip_exists = d.lip_required_angle.has_value();
  const auto if_lip = [&](double margin) {
    return lip_exists ? std::optional<double>(margin) : std::nullopt;
  };
  put("spoon lip steeper than sliding with adhesion needs at the lip's stress + margin",
      if_lip((d.exit_angle - lip.required - l.spoon_exit_margin) / deg), "deg", lip_sliding);
  put("sliding with adhesion at the lip possible below the steepest allowed lip",
      if_lip((l.spoon_exit_max - lip.required - l.spoon_exit_margin) / deg), "deg", std::nullopt);
  put(fmt::format("normal landing speed on the receiving belt at most {:.3g} m/s",
                  l.max_landing_normal_speed),
      if_lip(l.max_landing_normal_speed - lip.v_normal), "m/s", landing_normal);
  put(fmt::format("along-belt speed within [{:.3g}, {:.3g}] of the belt speed", l.speed_ratio_min,
                  l.speed_ratio_max),
      if_lip(std::min(lip.ratio - l.speed_ratio_min, l.speed_ratio_max - lip.ratio)), "-",
      speed_ratio);
  put("verification (CVODE with side walls and adhesion) completes", verified ? 1.0 : -1.0, "-",
      std::nullopt);
}

// The §4.8b constraints on the verified surfaces, then the status from every constraint.
void finish_constraints(const HeadChuteInput& in, bool verified, HeadChuteDesign& d) {
  if (in.adhesion && verified)
    add_surface_constraints(d, *in.adhesion, in.g);
  const bool ok = std::all_of(d.constraints.begin(), d.constraints.end(),
                              [](const DesignConstraint& k) { return k.satisfied(); });
  d.status = ok ? HeadChuteDesign::Status::designed : HeadChuteDesign::Status::constrained;
}

namespace {
// A free parameter of the search: its range [SI].
struct Param {
  double lo, hi;
};

// The parameters of the chosen candidate `best_x` on a bound of their range, and whether the
// bound is physical. `n_deflector`: the deflector's parameters after the entry (1 plate, 2 hood).
std::vector<ParameterOnBound> parameters_on_bounds(const std::vector<Param>& params,
                                                   const std::vector<double>& best_x, bool plate,
                                                   double beta_lo, std::size_t n_deflector) {
  std::vector<ParameterOnBound> out;
  const double tol = 2e-3; // of the range: COBYLA's last steps are of this order
  const auto on = [&](std::size_t k, const char* what, const char* key_lo, bool physical_lo,
                      const char* why_lo, const char* key_hi, bool physical_hi,
                      const char* why_hi) {
    const double span = params[k].hi - params[k].lo;
    if (best_x.empty())
      return; // no candidate reached the envelope: no parameter was chosen
    const double v = best_x[k];
    const bool lo = v - params[k].lo <= tol * span;
    const bool hi = !lo && params[k].hi - v <= tol * span;
    if (lo)
      out.push_back({what, key_lo, v, false, physical_lo, why_lo});
    else if (hi)
      out.push_back({what, key_hi, v, true, physical_hi, why_hi});
  };
  const char* range = "a range of the case (or its default), not physics: a wider range may do "
                      "better";
  if (plate) {
    on(0, "impact plate entry beyond the pulley's face", "design.impact_plate.entry", false, range,
       "design.impact_plate.entry", false, range);
    const bool phi_w_floor = params[1].lo == beta_lo;
    on(1, "impact plate slope", "design.impact_plate.slope", phi_w_floor,
       phi_w_floor ? "nothing slides below phi_w: the flattest plate is phi_w + margin" : range,
       "design.impact_plate.slope", false, range);
  } else {
    on(0, "hood entry beyond the pulley's face", "design.hood_entry", false, range,
       "design.hood_entry", false, range);
    on(1, "hood radius", "design.hood_radius", false, range, "design.hood_radius", false, range);
    const bool vertical = params[2].hi >= 89.0 * deg - 1e-12;
    on(2, "hood lip slope", "design.hood_exit_angle", false, range, "design.hood_exit_angle",
       vertical,
       vertical ? "the lip is vertical to within 1 deg: a steeper one turns the stream back "
                  "toward the pulley"
                : range);
  }
  on(n_deflector + 1, "spoon radius", "design.spoon_radius", false, range, "design.spoon_radius",
     false, range);
  on(n_deflector + 2, "spoon lip slope", "design.spoon_exit_margin", true,
     "nothing slides below phi_w: the flattest lip is phi_w + margin", "design.spoon_exit_max",
     false, range);
  return out;
}

std::vector<double> grid(double lo, double hi, int n) {
  std::vector<double> v;
  if (n <= 1 || hi <= lo) {
    v.push_back(lo);
    return v;
  }
  for (int i = 0; i < n; ++i)
    v.push_back(lo + (hi - lo) * i / (n - 1));
  return v;
}
} // namespace

} // namespace head_chute_stages

using namespace head_chute_stages;

const char* name_of(HeadChuteDesign::Status s) {
  switch (s) {
  case HeadChuteDesign::Status::designed:
    return "designed: every constraint met";
  case HeadChuteDesign::Status::constrained:
    return "no design meets every constraint";
  case HeadChuteDesign::Status::no_discharge:
    return "no discharge: the burden is carried back";
  }
  return "?";
}

double hood_v2(double v_0, double psi_0, double psi, double mu, double R, double g) {
  const double A = 6.0 * g * R * mu / (1.0 + 4.0 * mu * mu);
  const double B = -2.0 * g * R * (1.0 - 2.0 * mu * mu) / (1.0 + 4.0 * mu * mu);
  const double K =
      (v_0 * v_0 - A * std::sin(psi_0) - B * std::cos(psi_0)) * std::exp(2.0 * mu * psi_0);
  return A * std::sin(psi) + B * std::cos(psi) + K * std::exp(-2.0 * mu * psi);
}

std::vector<Point2> ChuteArc::points(double step) const {
  const double sweep = std::abs(psi_end - psi_start);
  const int n = std::max(2, static_cast<int>(std::ceil(radius * sweep / step)));
  std::vector<Point2> out;
  for (int i = 0; i <= n; ++i) {
    const double psi = psi_start + (psi_end - psi_start) * i / n;
    // Hood: centre on the stream side below; spoon: centre above the surface.
    out.push_back(
        underside ? Point2{centre_x + radius * std::sin(psi), centre_y + radius * std::cos(psi)}
                  : Point2{centre_x - radius * std::sin(psi), centre_y - radius * std::cos(psi)});
  }
  return out;
}

std::vector<Point2> HeadChuteDesign::hood_outline(double step) const {
  std::vector<Point2> out{hood_extension_start};
  for (const Point2& p : deflector_surface(step))
    out.push_back(p);
  return out;
}

std::vector<Point2> HeadChuteDesign::deflector_surface(double step) const {
  if (impact_plate)
    return {impact_plate->entry, impact_plate->lip};
  return hood.points(step);
}

Point2 HeadChuteDesign::deflector_entry() const {
  return impact_plate ? impact_plate->entry : Point2{hood.x_start, hood.y_start};
}

double HeadChuteDesign::deflector_entry_slope() const {
  return impact_plate ? impact_plate->slope : hood.psi_start;
}

Point2 HeadChuteDesign::deflector_stream_side() const {
  if (!impact_plate)
    return {hood.centre_x, hood.centre_y};
  // The stream runs below the plate: 1 m from its middle along the downward normal.
  const FlatImpactPlate& p = *impact_plate;
  return {0.5 * (p.entry.x + p.lip.x) - std::sin(p.slope),
          0.5 * (p.entry.y + p.lip.y) - std::cos(p.slope)};
}

std::vector<Point2> HeadChuteDesign::spoon_outline(double step) const {
  std::vector<Point2> out{spoon_lead_in_start};
  for (const Point2& p : spoon.points(step))
    out.push_back(p);
  return out;
}

void validate(const HeadChuteInput& in) {
  const auto& r = in.receiving;
  const auto& l = in.limits;
  require(r.speed > 0.0 && r.speed <= ranges::max_belt_speed, "receiving_belt.speed",
          fmt::format("{:.4g} m/s", r.speed),
          fmt::format("> 0 m/s and <= {:.3g} m/s", ranges::max_belt_speed));
  const double R_s = in.pulley.R_h + in.pulley.t_belt;
  require(r.surface_y + r.clearance < -R_s, "receiving_belt.elevation", metres(r.surface_y),
          fmt::format("below the head pulley by more than its radius plus the lip clearance "
                      "(< {:.4g} m)",
                      -R_s - r.clearance));
  require(r.clearance >= 0.0, "receiving_belt.lip_clearance", metres(r.clearance), ">= 0 m");
  require(r.x_max > r.x_min, "receiving_belt.loading_zone",
          fmt::format("[{}, {}]", metres(r.x_min), metres(r.x_max)), "x_min < x_max");
  require(r.x_max > 0.0, "receiving_belt.loading_zone",
          fmt::format("[{}, {}]", metres(r.x_min), metres(r.x_max)),
          "ahead of the head pulley (x_max > 0 m)");
  require(in.chute_width >= ranges::min_chute_width && in.chute_width <= ranges::max_chute_width,
          "design.chute_width", metres(in.chute_width),
          fmt::format("{:.3g} m to {:.3g} m", ranges::min_chute_width, ranges::max_chute_width));
  if (in.adhesion)
    validate(*in.adhesion);
  if (in.stream_width)
    require(*in.stream_width > 0.0 && *in.stream_width <= in.chute_width, "design.stream_width",
            metres(*in.stream_width),
            fmt::format("0 m < width <= design.chute_width = {}", metres(in.chute_width)));
  require(in.rho_s > 0.0, "design.stream_density", fmt::format("{:.4g} kg/m^3", in.rho_s),
          "> 0 kg/m^3");
  require(in.liner.mu_w >= 0.0 && std::isfinite(in.liner.mu_w), "design.liner",
          fmt::format("{:.4g}", in.liner.mu_w), "tan(phi_w) >= 0");
  require(in.liner.tau_wa >= 0.0, "design.liner", fmt::format("{:.4g} Pa", in.liner.tau_wa),
          ">= 0 Pa");
  require(in.liner.K_v >= 0.0, "design.side_wall_pressure_ratio",
          fmt::format("{:.4g}", in.liner.K_v), ">= 0");
  require(l.impingement > 0.0 && l.impingement < 30 * deg, "design.impingement_angle",
          degrees(l.impingement), "0 deg < angle < 30 deg");
  require(l.hood_entry_min >= 0.0 && l.hood_entry_max > l.hood_entry_min, "design.hood_entry",
          fmt::format("[{}, {}]", metres(l.hood_entry_min), metres(l.hood_entry_max)),
          "0 <= min < max");
  require(l.hood_radius_min > 0.0 && l.hood_radius_max >= l.hood_radius_min, "design.hood_radius",
          fmt::format("[{}, {}]", metres(l.hood_radius_min), metres(l.hood_radius_max)),
          "0 < min <= max");
  require(l.spoon_radius_min > 0.0 && l.spoon_radius_max >= l.spoon_radius_min,
          "design.spoon_radius",
          fmt::format("[{}, {}]", metres(l.spoon_radius_min), metres(l.spoon_radius_max)),
          "0 < min <= max");
  require(l.hood_exit_min > 0.0 && l.hood_exit_max >= l.hood_exit_min && l.hood_exit_max < 90 * deg,
          "design.hood_exit_angle",
          fmt::format("[{}, {}]", degrees(l.hood_exit_min), degrees(l.hood_exit_max)),
          "0 deg < min <= max < 90 deg");
  require(l.spoon_exit_max > 0.0 && l.spoon_exit_max < 90 * deg, "design.spoon_exit_max",
          degrees(l.spoon_exit_max), "0 deg < angle < 90 deg");
  require(l.grid >= 2 && l.grid <= 15, "design.search_grid", fmt::format("{}", l.grid), "2 ... 15");
  if (l.spoon_lead_in)
    require(*l.spoon_lead_in >= 0.05 && *l.spoon_lead_in <= 3.0, "design.spoon_lead_in",
            metres(*l.spoon_lead_in), "0.05 ... 3 m");
  require(l.hood_extension >= 0.0 && l.hood_extension <= 3.0, "design.hood_extension",
          metres(l.hood_extension), "0 ... 3 m");
  if (const auto& p = in.impact_plate) {
    require(p->entry_min >= 0.0 && p->entry_max > p->entry_min, "design.impact_plate.entry",
            fmt::format("[{}, {}]", metres(p->entry_min), metres(p->entry_max)), "0 <= min < max");
    require(p->slope_min > 0.0 && p->slope_max >= p->slope_min && p->slope_max < 90 * deg,
            "design.impact_plate.slope",
            fmt::format("[{}, {}]", degrees(p->slope_min), degrees(p->slope_max)),
            "0 deg < min <= max < 90 deg");
    require(p->max_impact_angle > 0.0 && p->max_impact_angle < 90 * deg,
            "design.impact_plate.max_impact_angle", degrees(p->max_impact_angle),
            "0 deg < angle < 90 deg");
    require(p->run_out >= 0.0 && p->run_out <= 3.0, "design.impact_plate.run_out",
            metres(p->run_out), "0 ... 3 m");
  }
}

namespace {

// Feasible candidates rank by the objective; infeasible ones by how far they miss.
double rank(const Candidate& k) {
  return k.feasible ? k.objective : 1e3 + k.miss();
}

// The design search (docs/models.md §4.8, steps 5-8) and its state across the stages: the grid
// over the free parameters, COBYLA from its best points, the CVODE verification of the chosen
// geometry, and the correction passes that feed the verification back into the closed forms.
class HeadChuteSearch {
public:
  HeadChuteSearch(const HeadChuteInput& in, HeadChuteDesign& d)
      : in_(in), d_(d), plate_(in.impact_plate), upper_(*d.envelopes.upper),
        centroid_(*d.envelopes.centroid), face_(d.discharge.R_s + d.discharge.burden.h_top),
        verification_(verification_options(in.g)) {
    // The deflector (hood or impact plate) meets the stream's upper boundary; the spoon lip sits
    // on the receiving belt's loading zone at the lip clearance. Nothing slides below phi_w: lip
    // slopes (and a flat plate's slope) start at phi_w plus the margin.
    const auto& l = in.limits;
    const double phi_w = std::atan(wall_strength(in).tan_phi_w);
    beta_lo_ = std::min(phi_w + l.spoon_exit_margin, l.spoon_exit_max);
    // The free parameters: entry distance, the deflector's (R_1 and psi_2 for the hood, psi_p for
    // the plate), then R_2 and beta_exit of the spoon.
    params_ = {{plate_ ? plate_->entry_min : l.hood_entry_min,
                plate_ ? plate_->entry_max : l.hood_entry_max}};
    if (plate_) {
      params_.push_back(
          {std::min(std::max(plate_->slope_min, beta_lo_), plate_->slope_max), plate_->slope_max});
    } else {
      params_.push_back({l.hood_radius_min, l.hood_radius_max});
      params_.push_back({l.hood_exit_min, l.hood_exit_max});
    }
    params_.push_back({l.spoon_radius_min, l.spoon_radius_max});
    params_.push_back({beta_lo_, l.spoon_exit_max});
    n_ = params_.size();
    n_deflector_ = n_ - 3;
    slack_.fill(search_slack);
    // The stream's width on hood and spoon (§3.4), as the verification's b_w: side-wall friction
    // only once it fills the chute.
    d.stream = stream_width(in.load, d.discharge.burden, in.chute_width, in.stream_width);
    b_stream_ = d.stream.b_s;
    d.receiving_burden_depth = receiving_burden_depth(in, b_stream_);
  }

  // The grid: each deflector is evaluated once for every spoon tried after it. The best few
  // grid points (by rank) start the local search.
  void grid() {
    std::vector<double> x(n_);
    std::vector<std::vector<double>> axes;
    for (const Param& q : params_)
      axes.push_back(chute::design::grid(q.lo, q.hi, in_.limits.grid));
    std::vector<std::size_t> at(n_, 0);
    const auto next = [&](std::size_t from, std::size_t to) { // odometer over axes [from, to)
      for (std::size_t k = to; k-- > from;) {
        if (++at[k] < axes[k].size())
          return true;
        at[k] = 0;
      }
      return false;
    };
    do {
      x[0] = axes[0][at[0]];
      const auto entry = at_x(upper_, face_ + x[0]);
      if (!entry)
        continue;
      do {
        for (std::size_t k = 1; k <= n_deflector_; ++k)
          x[k] = axes[k][at[k]];
        const Candidate c_deflector = deflector(*entry, x);
        do {
          for (std::size_t k = n_deflector_ + 1; k < n_; ++k)
            x[k] = axes[k][at[k]];
          ++evaluated_;
          keep_start(rank(with_spoon(c_deflector, x)), x);
        } while (next(n_deflector_ + 1, n_));
      } while (next(1, n_deflector_ + 1));
    } while (next(0, 1));
  }

  // COBYLA from each of the grid's best points.
  void refine_from_starts() {
    for (const auto& [r, x0] : starts_) {
      consider(evaluate(x0), x0);
      refine(x0, 150);
    }
  }

  // The chosen geometry, verified with CVODE; the verification's exit speed corrects the
  // search's closed forms (speed_factor), the local search runs again from the optimum, and the
  // new optimum is verified: the constraints the report shows are the verified ones.
  LipState verify_and_correct() {
    LipState lip = build_and_verify(best_);
    // Up to six correction passes, until the verification agrees with the corrected closed form
    // to 0.02 % in exit speed (the speed ratio's slack is 2e-4) and, with the ore's strengths, to
    // 0.1 mm in the thickest running layer (§4.8b), the closed-form margin then held the
    // verification's excess inside zero.
    const auto& l = in_.limits;
    for (int pass = 0; pass < 6 && verified_ && best_.v_exit > 0.0; ++pass) {
      // Where the search found no feasible candidate, the passes only bring the closed forms'
      // exit speed to the verification's (two at most, to 0.2 %): the margins it misses are
      // missed.
      const bool feasible = best_.feasible;
      const double excess = feasible ? coating_excess() : 0.0;
      // A landing or lip margin the closed form held and the verification misses: the search
      // keeps four times more of it in hand on the next pass.
      bool missed = false;
      const auto widen = [&](Margin k, double verified_margin) {
        if (feasible && verified_margin < 0.0) {
          slack_[k] *= 4.0;
          missed = true;
        }
      };
      widen(speed_ratio, std::min(lip.ratio - l.speed_ratio_min, l.speed_ratio_max - lip.ratio));
      widen(landing_normal, l.max_landing_normal_speed - lip.v_normal);
      widen(lip_sliding, d_.exit_angle - lip.required - l.spoon_exit_margin);
      const double agreement = feasible ? 2e-4 : 2e-3;
      if ((std::abs(d_.exit_speed / best_.v_exit - 1.0) <= agreement && excess <= 1e-4 &&
           !missed) ||
          (!feasible && pass >= 2))
        break;
      speed_factor_ *= d_.exit_speed / best_.v_exit;
      if (excess > 1e-4)
        coating_offset_ += excess + 2e-4;
      const std::vector<double> x0 = best_x_;
      best_x_.clear();
      consider(evaluate(x0), x0);
      refine(x0, 80); // from the optimum: a short run
      lip = build_and_verify(best_);
    }
    return lip;
  }

  // Constraints, each with its margin; `active` where the optimum sits on it (the regime): within
  // a few times the search's slack of zero (COBYLA ends at the slack, not on zero). Then the
  // parameters on a bound of their range, and whether the bound is physical.
  void finish(const LipState& lip) {
    d_.candidates = evaluated_;
    std::array<bool, n_margins> active{};
    for (std::size_t k = 0; k < n_margins; ++k)
      active[k] =
          best_.margin[k] && std::abs(*best_.margin[k] / margin_scale[k]) < 4.0 * search_slack;
    put_constraints(in_, best_, verified_, lip, active, d_);
    d_.on_bounds =
        parameters_on_bounds(params_, best_x_, plate_.has_value(), beta_lo_, n_deflector_);
    finish_constraints(in_, verified_, d_);
  }

private:
  Candidate deflector(const PathPoint& entry, const std::vector<double>& x) const {
    return plate_ ? evaluate_plate(in_, upper_,
                                   crossing(centroid_, plate_line({entry.x, entry.y}, x[1])), entry,
                                   x[1])
                  : evaluate_hood(in_, upper_, entry, x[1], x[2], b_stream_);
  }
  Candidate with_spoon(const Candidate& c, const std::vector<double>& x) const {
    return evaluate_spoon(in_, c, x[n_deflector_ + 1], x[n_deflector_ + 2], speed_factor_,
                          b_stream_, coating_offset_);
  }
  Candidate evaluate(const std::vector<double>& x) {
    ++evaluated_;
    const auto entry = at_x(upper_, face_ + x[0]);
    if (!entry) {
      Candidate none;
      none.entry_x = face_ + x[0];
      return none; // beyond the flown envelope: every margin unreached
    }
    return with_spoon(deflector(*entry, x), x);
  }
  void keep_start(double r, const std::vector<double>& xk) {
    if (starts_.size() == n_starts && r >= starts_.back().first)
      return;
    if (starts_.size() == n_starts)
      starts_.pop_back();
    starts_.insert(std::upper_bound(starts_.begin(), starts_.end(), r,
                                    [](double v, const auto& e) { return v < e.first; }),
                   {r, xk});
  }
  // The best candidate met on any run is kept, whatever the optimiser returns.
  void consider(const Candidate& c, const std::vector<double>& x) {
    if (best_x_.empty() || rank(c) < rank(best_)) {
      best_ = c;
      best_x_ = x;
    }
  }

  // The COBYLA problem's view of the search: the last point evaluated, scaled and in SI.
  struct Local {
    HeadChuteSearch* search = nullptr;
    const std::vector<std::size_t>* margins = nullptr; // those that apply: the hood's or plate's
    std::vector<double> u, x;
    Candidate c;
    const Candidate& at(const double* u_new) {
      const std::vector<Param>& params = search->params_;
      const std::size_t m = params.size();
      if (x.empty() || !std::equal(u.begin(), u.end(), u_new)) {
        u.assign(u_new, u_new + m);
        x.resize(m);
        for (std::size_t k = 0; k < m; ++k)
          x[k] = params[k].lo + u[k] * (params[k].hi - params[k].lo);
        c = search->evaluate(x);
        search->consider(c, x);
      }
      return c;
    }
  };

  // Continuous local refinement (docs/models.md §4.8, step 7): COBYLA (NLopt, derivative-free,
  // inequality constraints) in the parameters scaled to [0, 1], from x0; the margins are its
  // constraints, a stage never reached counts as violated by 10 (scaled).
  void refine(const std::vector<double>& x0, int max_evaluations) {
    // Constant margins (the plate's on a hood, the hood's contact and free fall on a plate) are
    // no constraints to COBYLA: its work grows with their number.
    const std::size_t first_margin = plate_ ? spoon_height : hood_contact;
    const std::size_t last_margin = plate_ ? n_margins : Margin::plate;
    std::vector<std::size_t> margins;
    for (std::size_t k = first_margin; k < last_margin; ++k)
      if (k != coating || in_.adhesion) // without the ore's strengths it is a constant
        margins.push_back(k);
    Local local{this, &margins, {}, {}, {}};
    nlopt::opt opt(nlopt::LN_COBYLA, static_cast<unsigned>(n_));
    opt.set_lower_bounds(std::vector<double>(n_, 0.0));
    opt.set_upper_bounds(std::vector<double>(n_, 1.0));
    opt.set_min_objective(
        [](unsigned, const double* u, double*, void* data) {
          const Candidate& c = static_cast<Local*>(data)->at(u);
          // The objective where the stream reaches the lip; beyond, the shortfall ranks.
          return std::isfinite(c.objective) ? c.objective : 10.0 + c.miss();
        },
        &local);
    opt.add_inequality_mconstraint(
        [](unsigned m, double* result, unsigned, const double* u, double*, void* data) {
          Local& local_data = *static_cast<Local*>(data);
          const Candidate& c = local_data.at(u);
          const std::vector<std::size_t>& used = *local_data.margins;
          for (std::size_t k = 0; k < m; ++k) {
            const auto& margin = c.margin[used[k]];
            result[k] = margin
                            ? local_data.search->slack_[used[k]] - *margin / margin_scale[used[k]]
                            : 10.0;
          }
        },
        &local, std::vector<double>(margins.size(), 1e-9));
    opt.set_xtol_abs(1e-7);
    opt.set_maxeval(max_evaluations);
    std::vector<double> u(n_);
    for (std::size_t k = 0; k < n_; ++k) {
      const double span = params_[k].hi - params_[k].lo;
      u[k] = span > 0.0 ? (x0[k] - params_[k].lo) / span : 0.0;
    }
    opt.set_initial_step(std::vector<double>(n_, 0.05));
    double f_min = 0.0;
    try {
      opt.optimize(u, f_min);
    } catch (const std::exception&) {
      // Round-off or a failed step: the best point met so far stands.
    }
  }

  LipState build_and_verify(const Candidate& c) {
    HeadChuteDesign& d = d_;
    clear_verification(d);
    const double lead_in = place_candidate(in_, c, d);
    if (c.entry.x != 0.0 || c.entry.y != 0.0)
      d.free_fall_to_deflector = c.free_fall_drop;
    // Verification with CVODE: side walls and adhesion drag, the real fall onto the spoon. The
    // stream leaves the deflector at the CVODE hood flow's lip, or at the impact point on the
    // plate (§4.8a: nothing holds it on a flat plate's underside, so it flies from there).
    verified_ = c.spoon_built && c.v_hood_in > 0.0 && c.v_hood_out > 0.0 &&
                c.margin[spoon_flow].value_or(-1.0) > 0.0;
    LaunchState leaving{c.lip.x, c.lip.y, c.lip.u, c.lip.w};
    if (verified_ && !plate_) {
      verified_ =
          c.psi_b > c.psi_a && verify_hood(in_, d,
                                           {"chute.hood",
                                            c.psi_a,
                                            c.entry.x,
                                            c.entry.y,
                                            {ChuteSegment::concave(c.R1, c.psi_b - c.psi_a)},
                                            true},
                                           c.v_hood_in, verification_.flow);
      if (verified_)
        leaving = d.hood_flow.launch();
    }
    verified_ = verified_ && verify_fall_and_spoon(in_, d, leaving, lead_in, verification_);
    LipState lip;
    if (verified_) {
      lip = verified_lip(in_, d);
    } else {
      d.exit_speed = c.v_exit;
      d.exit_thickness = c.v_exit > 0.0 ? in_.load.mdot / (in_.rho_s * b_stream_ * c.v_exit) : 0.0;
      lip = {c.lip_p, c.lip_required, c.v_normal, c.ratio};
    }
    record_lip(d, lip, d.exit_speed > 0.0 && c.margin[lip_sliding].has_value());
    return lip;
  }

  double coating_excess() const {
    if (!in_.adhesion || !verified_ || !best_.margin[coating])
      return 0.0;
    const SurfaceAdhesionResult a = surface_adhesion(d_, *in_.adhesion, in_.g);
    const double verified_margin =
        in_.adhesion->props.t_min -
        (a.building_stations > 0 ? coating_cap : std::min(a.thickest_bounded_layer, coating_cap));
    return *best_.margin[coating] - verified_margin;
  }

  static constexpr std::size_t n_starts = 2;
  const HeadChuteInput& in_;
  HeadChuteDesign& d_;
  const std::optional<ImpactPlateLimits>& plate_;
  const Trajectory& upper_;
  const Trajectory& centroid_;
  const double face_;
  const VerificationOptions verification_;
  double beta_lo_ = 0.0;
  std::vector<Param> params_;
  std::size_t n_ = 0, n_deflector_ = 0;
  double b_stream_ = 0.0;
  // The search's exit speed is the closed forms' times `speed_factor`, the verification's ratio
  // to them (side walls and adhesion drag, which the closed forms leave out); 1 on the first pass.
  double speed_factor_ = 1.0;
  // The closed-form coating margin less what the verification found thicker (the closed forms
  // leave out the adhesion drag that slows and thickens the stream) [m]; 0 on the first pass.
  double coating_offset_ = 0.0;
  // The scaled margin the local search keeps in hand, per margin: search_slack, widened where the
  // verification missed a margin the closed form held.
  std::array<double, n_margins> slack_{};
  int evaluated_ = 0;
  std::vector<std::pair<double, std::vector<double>>> starts_; // rank, x; sorted, best first
  Candidate best_;
  std::vector<double> best_x_;
  bool verified_ = false;
};

} // namespace

HeadChuteDesign design_head_chute(const HeadChuteInput& in) {
  validate(in);
  HeadChuteDesign d;
  d.discharge = head_pulley_discharge(in.load, in.pulley, in.g);
  if (d.discharge.status == PulleyDischargeStatus::carried_back ||
      d.discharge.status == PulleyDischargeStatus::no_transport)
    return d;
  // The envelopes are needed up to the hood: 1.5 s of flight covers the searched entry range.
  d.envelopes = stream_trajectories(d.discharge, in.drag, std::nullopt,
                                    verification_options(in.g).flight, in.rho_s);
  HeadChuteSearch search(in, d);
  search.grid();
  search.refine_from_starts();
  search.finish(search.verify_and_correct());
  return d;
}

double stream_normal_stress(double rho_s, double h, double psi, double v, double R, double g) {
  return rho_s * h * (g * std::cos(psi) + v * v / R);
}

} // namespace chute::design
