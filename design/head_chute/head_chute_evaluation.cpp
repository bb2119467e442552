#include "design/head_chute/head_chute_evaluation.h"

#include "design/checks.h"
#include "design/head_chute/head_chute_stages.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace chute::design {
namespace {

using namespace head_chute_stages;

/// Spacing of the hood arc's outline the boundaries are flown against [m]: its chords lie at most
/// step^2 / (8 R_1) inside the arc (0.12 mm at R_1 = 2.5 m, 0.4 mm at 0.8 m), and a hit on one
/// is carried on to the circle (onto_circle). Every chord is an event the flight checks at each
/// step: 5 cm chords cost a third of 2 cm ones.
constexpr double outline_step = 0.05;

/// A hit closer than this to a segment's end is taken at that end [m] (as the spoon's lead-in).
constexpr double at_end = 1e-3;

double cross(double ax, double ay, double bx, double by) {
  return ax * by - ay * bx;
}

// The flight ends on segment `segment` of `polyline` coming from the stream's side (the side of
// `stream_side`), not onto its back after passing over its end.
bool from_stream_side(const TargetHit& hit, const std::vector<Point2>& polyline,
                      const Point2& stream_side) {
  const Point2 a = polyline[hit.segment], b = polyline[hit.segment + 1];
  const double tx = b.x - a.x, ty = b.y - a.y;
  // Moving away from the stream side is moving into the surface.
  return cross(tx, ty, hit.at.u, hit.at.w) *
             cross(tx, ty, stream_side.x - a.x, stream_side.y - a.y) <
         0.0;
}

// A flight's hit on a chord of the hood arc carried on to the circle |p - c| = R itself: Newton's
// method on the flight continued without drag (it lasts the chord's sagitta over the normal
// speed, a fraction of a millisecond). The stream comes from inside the circle (the stream side).
void onto_circle(TrajectoryStation& s, const Point2& c, double R, double g) {
  double t = 0.0;
  for (int it = 0; it < 6; ++it) {
    const double x = s.x + s.u * t - c.x, y = s.y + s.w * t - 0.5 * g * t * t - c.y;
    const double f = x * x + y * y - R * R, df = 2.0 * (x * s.u + y * (s.w - g * t));
    if (!(std::abs(df) > 0.0))
      return;
    t -= f / df;
  }
  if (!(std::abs(t) < 1e-2))
    return; // not converged near the hit: keep the chord's point
  const double speed = s.speed;
  s.x += s.u * t;
  s.y += s.w * t - 0.5 * g * t * t;
  s.w -= g * t;
  s.t += t;
  s.speed = std::hypot(s.u, s.w);
  s.L *= speed / s.speed; // L = mdot / (rho_s b |v|)
}

// Shortest distance between a flown path (its stations) and a polyline [m].
double distance_between(const Trajectory& t, const std::vector<Point2>& polyline) {
  const auto point_segment = [](const Point2& p, const Point2& a, const Point2& b) {
    const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
    const double f =
        len2 > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
    return std::hypot(p.x - a.x - f * dx, p.y - a.y - f * dy);
  };
  double d = std::numeric_limits<double>::infinity();
  const auto& s = t.stations;
  for (std::size_t k = 0; k < s.size(); ++k)
    for (std::size_t m = 1; m < polyline.size(); ++m) {
      d = std::min(d, point_segment({s[k].x, s[k].y}, polyline[m - 1], polyline[m]));
      if (k > 0)
        d = std::min(d, point_segment(polyline[m], {s[k - 1].x, s[k - 1].y}, {s[k].x, s[k].y}));
    }
  return d;
}

// How far a boundary flown against the deflector `outline` misses it (< 0) [m]: where it passes
// over the upstream end, its height above that end; else (below the lip, or short of the
// deflector) its shortest distance from the outline.
double miss_distance(const Trajectory& t, const std::vector<Point2>& outline) {
  const Point2 start = outline.front();
  for (std::size_t k = 1; k < t.stations.size(); ++k) {
    const TrajectoryStation &a = t.stations[k - 1], &b = t.stations[k];
    if ((a.x - start.x) * (b.x - start.x) <= 0.0 && a.x != b.x) {
      // Cubic Hermite in time from the stations' positions and velocities: exact on a parabola
      // (a flight without drag), where a chord between stations 50 ms apart sags 3 mm.
      const double h = b.t - a.t, f = (start.x - a.x) / (b.x - a.x);
      const double f2 = f * f, f3 = f2 * f;
      const double y = (2 * f3 - 3 * f2 + 1) * a.y + (f3 - 2 * f2 + f) * h * a.w +
                       (3 * f2 - 2 * f3) * b.y + (f3 - f2) * h * b.w;
      if (y > start.y)
        return -std::max(y - start.y, 1e-6);
      break;
    }
  }
  return -std::max(distance_between(t, outline), 1e-6);
}

// The design's constraints for a chute the stream never reaches, after the failed `misses`.
void constraints_unreached(const HeadChuteInput& in, std::vector<DesignConstraint> misses,
                           Candidate c, HeadChuteDesign& d) {
  put_constraints(in, c, false, LipState{}, {}, d);
  d.constraints.insert(d.constraints.begin(), misses.begin(), misses.end());
  finish_constraints(in, false, d);
}

// The geometry of `built`, and the values that go with it, into a fresh result.
HeadChuteDesign geometry_of(const HeadChuteInput& in, const HeadChuteDesign& built) {
  HeadChuteDesign d;
  d.hood = built.hood;
  d.spoon = built.spoon;
  d.spoon_lead_in_start = built.spoon_lead_in_start;
  d.spoon_lead_in_end = built.spoon_lead_in_end;
  d.hood_extension_start = built.hood_extension_start;
  if (built.impact_plate) {
    FlatImpactPlate fp;
    fp.entry = built.impact_plate->entry;
    fp.lip = built.impact_plate->lip;
    fp.slope = built.impact_plate->slope;
    d.impact_plate = fp;
  }
  d.hood_entry_x = built.hood_entry_x;
  d.exit_angle = built.exit_angle;
  d.spoon_built = built.spoon_built;
  d.deflector_built = built.deflector_built;
  d.on_bounds = built.on_bounds;
  d.liner_study_angle = in.liner.critical_angle;
  return d;
}

// The CVODE hood flow's contact margin: the least v^2/R - g cos psi over its stations; a stall
// is the design's -g, a separation at most -g times the share of the turn the stream did not
// make [m/s^2].
double hood_contact_margin(const ChuteFlowResult& f, double psi_lip, double g) {
  double contact = std::numeric_limits<double>::infinity();
  for (const FlowStation& st : f.stations)
    contact = std::min(contact, st.kappa * st.v * st.v - g * std::cos(st.psi));
  if (f.status == FlowStatus::exits)
    return contact;
  if (f.status == FlowStatus::stall)
    return std::min(contact, -g);
  const double psi_0 = f.stations.empty() ? f.end.psi : f.stations.front().psi;
  const double left = psi_lip > psi_0 ? (psi_lip - f.end.psi) / (psi_lip - psi_0) : 1.0;
  return std::min(contact, -g * std::max(left, 1e-3));
}

// The CVODE spoon flow's margin against a stall: the least v^2 over its stations; a stall gives
// -2 g R_2 times the turn left to the lip (the order of the v^2 the stream lacked) [m^2/s^2].
double spoon_flow_margin(const ChuteFlowResult& f, double R2, double beta, double g) {
  if (f.status == FlowStatus::exits) {
    double v2 = std::numeric_limits<double>::infinity();
    for (const FlowStation& st : f.stations)
      v2 = std::min(v2, st.v * st.v);
    return v2;
  }
  return -std::max(2.0 * g * R2 * std::max(0.0, f.end.psi - beta), 1e-3);
}

// The design's verification settings, coarser where that costs nothing measurable (the margins
// of examples 05 and 07 at their own input do not move in their sixth significant digit): a
// flight's station every 50 ms instead of 10 ms (CVODE's step is bounded by the output interval,
// and every step checks each segment of the outline the stream is flown against; the hits are roots
// located to the tolerance whatever the stations), 20 stations per flow segment instead of 40
// (every station is also a §4.8b bond-depth station). Together they halve the evaluation's cost.
VerificationOptions judging_options(double g) {
  VerificationOptions o = verification_options(g);
  o.flight.output_interval = 0.05;
  o.flow.stations_per_segment = 20;
  return o;
}

struct Entry {
  Candidate c;                            ///< entry, free fall; the plate's impact values
  std::optional<ChuteProfile> hood;       ///< the rest of the hood from the entry
  std::optional<LaunchState> leaving;     ///< the plate: where the stream leaves it
  std::optional<DesignConstraint> missed; ///< the stream misses the deflector
};

// The hood: where the upper boundary meets the built outline (the extension plate, then the arc),
// the impingement and the glancing loss there, the rest of the arc.
Entry hood_entry(const HeadChuteInput& in, HeadChuteDesign& d, const LayerDischarge& upper_layer,
                 const StreamCarried& carried, const TrajectoryOptions& topt) {
  Entry e;
  Candidate& c = e.c;
  c.margin[plate] = 1.0;
  const ChuteArc& arc = d.hood;
  const std::vector<Point2> arc_points = arc.points(outline_step);
  const Point2 start = d.hood_extension_start;
  const bool extension = std::hypot(start.x - arc.x_start, start.y - arc.y_start) > at_end;
  std::vector<Point2> outline;
  outline.reserve(arc_points.size() + 1);
  if (extension)
    outline.push_back(start);
  outline.insert(outline.end(), arc_points.begin(), arc_points.end());
  const Point2 centre{arc.centre_x, arc.centre_y};
  d.envelopes.upper =
      fly(upper_layer.launch, carried, in.drag, Target{"chute.hood", outline}, topt);
  const Trajectory& upper = *d.envelopes.upper;
  if (upper.status != TrajectoryStatus::hits || !from_stream_side(*upper.hit, outline, centre)) {
    e.missed = DesignConstraint{"stream meets the hood", miss_distance(upper, outline), "m"};
    return e;
  }
  const double mu = in.liner.mu_w, g = in.g;
  const bool on_extension = extension && upper.hit->segment == 0;
  if (!on_extension) {
    // On the arc itself: the hit (and the flight's last station, the same point) on the circle.
    onto_circle(d.envelopes.upper->hit->at, centre, arc.radius, g);
    d.envelopes.upper->stations.back() = d.envelopes.upper->hit->at;
  }
  const TargetHit& first = *upper.hit;
  c.entry = {first.at.x, first.at.y, first.at.u, first.at.w};
  c.entry_x = first.at.x;
  set_free_fall(in, upper, c);
  const auto glancing = [mu](double speed, double phi) {
    return speed * std::max(0.0, std::cos(phi) - mu * std::sin(phi));
  };
  // Where the stream meets the arc: the circle's slope there and the angle it meets it at.
  PathPoint at = c.entry;
  if (on_extension && std::hypot(at.x - arc.x_start, at.y - arc.y_start) > at_end) {
    // The stream glances off the straight extension (nothing holds it on a plate's underside)
    // along it at the glancing speed and flies on until the arc, curving down faster than its
    // path wherever v^2 / R_1 > g cos psi, catches it.
    const double v = glancing(first.at.speed, first.impingement);
    const LaunchState glance{at.x, at.y, v * std::cos(arc.psi_start), -v * std::sin(arc.psi_start)};
    Trajectory onto_arc =
        v > 0.0 ? fly(glance, carried, in.drag, Target{"chute.hood", arc_points}, topt)
                : Trajectory{};
    if (onto_arc.status != TrajectoryStatus::hits ||
        !from_stream_side(*onto_arc.hit, arc_points, centre)) {
      // The arc never catches it: the hood does not hold the stream from its entry on.
      c.margin[hood_contact] = std::min(v * v / arc.radius - g * std::cos(arc.psi_start), -1e-3);
      return e;
    }
    onto_circle(onto_arc.hit->at, centre, arc.radius, g);
    onto_arc.stations.back() = onto_arc.hit->at;
    const TrajectoryStation& h = onto_arc.hit->at;
    at = {h.x, h.y, h.u, h.w};
    // The upper boundary as flown: on along the extension to the arc, where the stream lands
    // (§4.8b judges that landing).
    d.envelopes.upper->stations.insert(d.envelopes.upper->stations.end(),
                                       onto_arc.stations.begin() + 1, onto_arc.stations.end());
  }
  const double psi_e =
      std::clamp(std::atan2(at.x - centre.x, at.y - centre.y), arc.psi_start, arc.psi_end);
  const double phi = std::max(0.0, psi_e - at.slope());
  c.psi_a = psi_e;
  c.psi_b = arc.psi_end;
  c.R1 = arc.radius;
  c.v_hood_in = glancing(at.speed(), phi);
  d.hood_entry_speed = c.v_hood_in;
  if (c.v_hood_in <= 0.0) {
    c.margin[hood_contact] = -g; // stalls where it meets the hood
    return e;
  }
  // The flow starts where the stream meets the arc, with the circle's slope there.
  e.hood = ChuteProfile{"chute.hood",
                        psi_e,
                        at.x,
                        at.y,
                        {ChuteSegment::concave(arc.radius, std::max(1e-6, arc.psi_end - psi_e))},
                        true};
  return e;
}

// The impact plate: where the upper boundary meets it (the free fall) and where the centroid
// strikes it (§4.8a), both on the plate as built.
Entry plate_entry(const HeadChuteInput& in, HeadChuteDesign& d, const StreamCarried& carried,
                  const TrajectoryOptions& topt) {
  Entry e;
  const FlatImpactPlate& fp = *d.impact_plate;
  std::vector<Point2> outline;
  if (std::hypot(d.hood_extension_start.x - fp.entry.x, d.hood_extension_start.y - fp.entry.y) >
      at_end)
    outline.push_back(d.hood_extension_start);
  outline.push_back(fp.entry);
  outline.push_back(fp.lip);
  const Point2 side = d.deflector_stream_side();
  const Target target{"chute.impact_plate", outline};
  const auto flown = [&](const LayerDischarge& layer) {
    return fly(layer.launch, carried, in.drag, target, topt);
  };
  d.envelopes.upper = flown(d.discharge.upper);
  const Trajectory& upper = *d.envelopes.upper;
  if (upper.status != TrajectoryStatus::hits || !from_stream_side(*upper.hit, outline, side)) {
    e.missed =
        DesignConstraint{"stream meets the impact plate", miss_distance(upper, outline), "m"};
    e.c.phi_imp = fp.slope - (upper.stations.empty()
                                  ? 0.0
                                  : std::atan2(-upper.stations.back().w, upper.stations.back().u));
    return e;
  }
  const TrajectoryStation& u = upper.hit->at;
  std::optional<PathPoint> impact;
  d.envelopes.centroid = flown(d.discharge.centroid);
  const Trajectory& centroid = *d.envelopes.centroid;
  if (centroid.status == TrajectoryStatus::hits && from_stream_side(*centroid.hit, outline, side)) {
    const TrajectoryStation& h = centroid.hit->at;
    impact = PathPoint{h.x, h.y, h.u, h.w};
  } else {
    e.missed =
        DesignConstraint{"stream meets the impact plate", miss_distance(centroid, outline), "m"};
  }
  e.c = evaluate_plate(in, upper, impact, {u.x, u.y, u.u, u.w}, fp.slope);
  e.c.entry_x = u.x;
  d.hood_entry_speed = e.c.v_hood_in;
  set_plate_stream(in, e.c, *d.impact_plate);
  if (e.c.v_hood_out > 0.0)
    e.leaving = LaunchState{e.c.lip.x, e.c.lip.y, e.c.lip.u, e.c.lip.w};
  return e;
}

} // namespace

HeadChuteDesign evaluate_head_chute(const HeadChuteInput& in, const HeadChuteDesign& built) {
  validate(in);
  const bool plate = built.impact_plate.has_value();
  checks::require(plate == in.impact_plate.has_value(), "design.impact_plate",
                  in.impact_plate ? "given" : "absent",
                  plate ? "given: the chute judged has an impact plate"
                        : "absent: the chute judged has a hood");
  HeadChuteDesign d = geometry_of(in, built);
  d.discharge = head_pulley_discharge(in.load, in.pulley, in.g);
  if (d.discharge.status == PulleyDischargeStatus::carried_back ||
      d.discharge.status == PulleyDischargeStatus::no_transport)
    return d;
  d.stream = stream_width(in.load, d.discharge.burden, in.chute_width, in.stream_width);
  d.receiving_burden_depth = receiving_burden_depth(in, d.stream.b_s);
  const double y_lip = lip_target_y(in, d.stream.b_s);
  const VerificationOptions options = judging_options(in.g);
  const TrajectoryOptions& topt = options.flight;
  const StreamCarried carried{d.discharge.mdot, in.rho_s, d.discharge.burden.b_w};
  const auto leaves = [](const LayerDischarge& l) {
    return l.status == PulleyDischargeStatus::tangent_point ||
           l.status == PulleyDischargeStatus::wrap;
  };
  const char* deflector = plate ? "stream meets the impact plate" : "stream meets the hood";
  if (!built.deflector_built || !built.spoon_built || !leaves(d.discharge.upper) ||
      !leaves(d.discharge.centroid)) {
    // No deflector or spoon was built, or a boundary of the stream does not leave the pulley:
    // nothing to meet.
    constraints_unreached(in, {{deflector, std::nullopt, "m"}}, {}, d);
    return d;
  }

  Entry e = plate ? plate_entry(in, d, carried, topt)
                  : hood_entry(in, d, d.discharge.upper, carried, topt);
  // The envelopes the entry did not fly, flown freely as the design's are: the verification's
  // free-flight stations, its hold-up estimate and the plots read the lower boundary and the
  // centroid (the entry flew the upper boundary, and on a plate the centroid, to the outline).
  if (leaves(d.discharge.lower))
    d.envelopes.lower = fly(d.discharge.lower.launch, carried, in.drag, std::nullopt, topt);
  if (!d.envelopes.centroid)
    d.envelopes.centroid = fly(d.discharge.centroid.launch, carried, in.drag, std::nullopt, topt);
  Candidate& c = e.c;
  std::vector<DesignConstraint> misses;
  if (e.missed)
    misses.push_back(*e.missed);
  if (c.margin[free_fall])
    d.free_fall_to_deflector = c.free_fall_drop;

  // The stream leaving the deflector: the CVODE hood flow's lip, or the impact point on the plate.
  std::optional<LaunchState> leaving = e.leaving;
  if (e.hood) {
    const bool exits = verify_hood(in, d, *e.hood, c.v_hood_in, options.flow);
    c.margin[hood_contact] = hood_contact_margin(d.hood_flow, d.hood.psi_end, in.g);
    if (exits)
      leaving = d.hood_flow.launch();
  }
  // The spoon as built: its room under the deflector's lip (its slope fixes the stream's
  // direction there; a plate's stream leaves from the impact) and its lip over the loading zone.
  if (plate) {
    if (leaving)
      c.margin[spoon_height] = spoon_room(in, c.lip, d.spoon.radius, d.spoon.psi_end, y_lip);
  } else {
    const double psi = d.hood.psi_end;
    c.margin[spoon_height] =
        spoon_room(in, {d.hood.x_end, d.hood.y_end, std::cos(psi), -std::sin(psi)}, d.spoon.radius,
                   d.spoon.psi_end, y_lip);
  }
  c.margin[zone] = std::min(d.spoon.x_end - in.receiving.x_min, in.receiving.x_max - d.spoon.x_end);

  bool verified = false;
  if (leaving) {
    const double lead_in = std::hypot(d.spoon_lead_in_end.x - d.spoon_lead_in_start.x,
                                      d.spoon_lead_in_end.y - d.spoon_lead_in_start.y);
    verified = verify_fall_and_spoon(in, d, *leaving, lead_in, options);
    if (d.fall.status != TrajectoryStatus::hits)
      misses.push_back({"stream falls onto the spoon",
                        -std::max(distance_between(d.fall, d.spoon_outline(0.01)), 1e-6), "m"});
    else if (!d.spoon_flow.stations.empty() || d.spoon_flow.status == FlowStatus::stall)
      c.margin[spoon_flow] = spoon_flow_margin(d.spoon_flow, d.spoon.radius, d.spoon.psi_end, in.g);
    else
      c.margin[spoon_flow] = -1e-3; // stopped where it lands
  }
  LipState lip;
  if (verified)
    lip = verified_lip(in, d);
  record_lip(d, lip, verified && d.exit_speed > 0.0);
  put_constraints(in, c, verified, lip, {}, d);
  d.constraints.insert(d.constraints.begin(), misses.begin(), misses.end());
  finish_constraints(in, verified, d);
  return d;
}

HeadChuteDesign without_side_wall_friction(const HeadChuteInput& in, const HeadChuteDesign& built) {
  HeadChuteInput frictionless = in;
  frictionless.liner.K_v = 0.0;
  return evaluate_head_chute(frictionless, built);
}

namespace {

/// `in` with the burden a periodic slice is fed: a rectangle as wide as the stream on the chute
/// (b_s) with the whole mass flow. A chute that carried no stream keeps its burden.
HeadChuteInput with_slice_burden(const HeadChuteInput& in, const HeadChuteDesign& built) {
  HeadChuteInput slice = in;
  if (!(built.stream.b_s > 0.0))
    return slice;
  slice.load.section = BeltSection::rectangular;
  slice.load.b_w = built.stream.b_s;
  slice.load.y_c.reset();
  return slice;
}

} // namespace

HeadChuteDesign as_periodic_slice(const HeadChuteInput& in, const HeadChuteDesign& built) {
  return without_side_wall_friction(with_slice_burden(in, built), built);
}

} // namespace chute::design
