#include "design/rock_box/rock_box_design.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace chute::design {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

// Lower is better: suitable boxes first; among equals, the impact nearest the zone's middle.
int preference(RockBoxRecommendation r) {
  switch (r) {
  case RockBoxRecommendation::suitable:
    return 0;
  case RockBoxRecommendation::lip_chokes:
    return 1;
  case RockBoxRecommendation::not_self_draining:
    return 2;
  case RockBoxRecommendation::overfills_clearance:
    return 3;
  case RockBoxRecommendation::wrong_choice_for_wet_sticky:
    return 4;
  case RockBoxRecommendation::trajectory_misses_static_zone:
    return 5;
  }
  return 6;
}

std::string physics_in_words(const RockBoxDesign& d) {
  const RockBoxResult& r = d.result;
  using R = RockBoxRecommendation;
  switch (d.recommendation) {
  case R::suitable:
    return fmt::format("the stream lands on retained ore and drains over the lip (drain margin "
                       "gamma_s - atan(mu_eff) = {:.2f} deg)",
                       (r.zone.gamma_s - r.drain_angle) / deg);
  case R::not_self_draining:
    return r.layer.status == DynamicLayerStatus::no_consistent_solution
               ? "the flowing layer has no consistent depth and speed: it stops on the static "
                 "bed and feeds the static zone (build-up)"
               : "not self-draining: the flowing layer feeds the static zone (build-up)";
  case R::overfills_clearance:
    return fmt::format("overfills: the flowing layer reaches {:.3g} m above the floor, above the "
                       "{:.3g} m of room",
                       r.top_of_dynamic_layer.value_or(0.0), r.zone.H_avail);
  case R::lip_chokes:
    return fmt::format("the lip chokes: it passes {:.0f} t/h at most (a {:.3g} m layer under the "
                       "incoming stream), below the throughput",
                       r.lip_capacity * 3.6, r.lip_depth_max);
  case R::trajectory_misses_static_zone:
    return "no box in the searched range catches the stream on retained ore";
  case R::wrong_choice_for_wet_sticky:
    return "wet and sticky ore whose static zone grows";
  }
  return "?";
}

} // namespace

const char* name_of(RockBoxVerdict v) {
  switch (v) {
  case RockBoxVerdict::no_room:
    return "no_room";
  case RockBoxVerdict::not_recommended:
    return "not_recommended";
  case RockBoxVerdict::unsuitable:
    return "unsuitable";
  case RockBoxVerdict::indicative:
    return "indicative";
  case RockBoxVerdict::suitable:
    return "suitable";
  }
  return "?";
}

std::optional<RockBoxLanding> rock_box_landing(double v_lip, double gamma_s, double lip_x,
                                               double crest_y, double belt_y, double belt_speed,
                                               double g) {
  const double drop = crest_y - belt_y;
  if (!(drop > 0.0))
    return std::nullopt;
  RockBoxLanding l;
  const double vx = -v_lip * std::cos(gamma_s);
  const double vy = v_lip * std::sin(gamma_s); // downward
  l.drop = drop;
  l.v_normal = std::sqrt(vy * vy + 2.0 * g * drop);
  l.t_fall = (l.v_normal - vy) / g;
  l.v_along = vx;
  l.slip = belt_speed - vx;
  l.x = lip_x + vx * l.t_fall;
  return l;
}

CohesiveOreGate cohesive_ore_gate(const RockBoxDesignInput& in) {
  CohesiveOreGate g;
  g.overridden = in.allow_cohesive;
  if (in.ff_c < 4.0)
    g.reasons.push_back(
        fmt::format("ff_c = {:.2f} < 4 at the reference consolidation (cohesive)", in.ff_c));
  if (in.wet_sticky && in.tau_wa > 0.0)
    g.reasons.push_back(fmt::format("wet and sticky, with wall adhesion tau_wa = {:.3g} kPa > 0",
                                    in.tau_wa / 1000.0));
  if (in.liner_coats)
    g.reasons.emplace_back("the liner study says the ore coats or builds up on the liner");
  return g;
}

RockBoxDesign design_rock_box(const RockBoxDesignInput& in, const Trajectory& centroid) {
  RockBoxDesign best;
  best.gate = cohesive_ore_gate(in);
  best.static_angle_estimated = !in.static_angle_measured;
  if (!(in.ceiling_y > in.floor_y + in.lip_height)) {
    best.verdict = RockBoxVerdict::no_room;
    best.reason = fmt::format(
        "no room for a rock box: its floor at y = {:.3g} m{} leaves {:.3g} m up to the highest "
        "the retained ore may reach (y = {:.3g} m), no more than the {:.3g} m lip",
        in.floor_y, in.floor_note.empty() ? "" : " (" + in.floor_note + ")",
        in.ceiling_y - in.floor_y, in.ceiling_y, in.lip_height);
    return best;
  }
  best.sized = true;
  double best_offset = std::numeric_limits<double>::infinity();
  const int nx = 38, nw = 11;
  std::vector<TrajectoryPoint> path;
  path.reserve(centroid.stations.size());
  for (int i = 0; i <= nx; ++i) {
    const double lip_x = in.x_min + (in.x_max - in.x_min) * i / nx;
    // The trajectory in the box frame: x from the lip toward the back wall, y up from the floor.
    path.clear();
    for (const auto& s : centroid.stations)
      path.push_back({s.x - lip_x, s.y - in.floor_y, s.speed});
    for (int j = 0; j <= nw; ++j) {
      RockBoxInput box;
      box.key = "design.rock_box";
      box.W_rb = in.width_min + (in.width_max - in.width_min) * j / nw;
      box.h_s = in.lip_height;
      box.H_avail = in.ceiling_y - in.floor_y;
      box.H_clear = box.H_avail;
      box.gamma_s = in.static_angle;
      box.margin = in.margin;
      box.mdot = in.mdot;
      box.rho_s = in.rho_s;
      box.b_w = in.b_w;
      box.mu_int = in.mu_int;
      box.tau_a = in.tau_a;
      box.wet_sticky = false; // the physics alone: the cohesive ore is the gate's business
      box.g = in.g;
      const RockBoxResult r = rock_box(box, path);
      ++best.candidates;
      const double offset = r.impact_point.status == ImpactPointStatus::on_static_surface
                                ? std::abs(r.impact_point.x - 0.5 * r.zone.W_s)
                                : std::numeric_limits<double>::infinity();
      const bool better =
          preference(r.recommendation) < preference(best.recommendation) ||
          (preference(r.recommendation) == preference(best.recommendation) && offset < best_offset);
      if (best.candidates == 1 || better) {
        best.recommendation = r.recommendation;
        best.lip_x = lip_x;
        best.width = box.W_rb;
        best.result = r;
        best_offset = offset;
      }
    }
  }

  // The layer's fall from the lip crest onto the receiving belt.
  const RockBoxResult& r = best.result;
  if (in.belt_y && r.lip_status == LipFlowStatus::reaches_lip)
    best.landing = rock_box_landing(r.v_lip, r.zone.gamma_s, best.lip_x, in.floor_y + in.lip_height,
                                    *in.belt_y, in.belt_speed, in.g);

  const std::string physics = physics_in_words(best);
  if (best.gate.cohesive() && !best.gate.overridden) {
    best.verdict = RockBoxVerdict::not_recommended;
    std::string why;
    for (const auto& s : best.gate.reasons)
      why += (why.empty() ? "" : "; ") + s;
    best.reason = "not recommended: " + why +
                  ". Rock boxes with cohesive ore are among the top three chute mistakes "
                  "(Jenike & Johanson): use the self-cleaning hood and spoon (the sizing below is "
                  "for information; design.rock_box.allow_cohesive: true sizes it as a design)";
  } else if (best.recommendation != RockBoxRecommendation::suitable) {
    best.verdict = RockBoxVerdict::unsuitable;
    best.reason = "unsuitable: " + physics;
  } else if (best.static_angle_estimated) {
    best.verdict = RockBoxVerdict::indicative;
    best.reason = fmt::format("indicative (static angle estimated): {}, on gamma_s = {:.1f} deg "
                              "that is an estimate, not a measurement; measure it (shear box, "
                              "draw-down) and set design.rock_box.static_angle",
                              physics, r.zone.gamma_s / deg);
  } else {
    best.verdict = RockBoxVerdict::suitable;
    best.reason = "suitable: " + physics;
  }
  if (best.gate.cohesive() && best.gate.overridden && best.verdict != RockBoxVerdict::unsuitable)
    best.reason += " (cohesive-ore gate overridden by design.rock_box.allow_cohesive)";
  return best;
}

std::string describe(const RockBoxDesign& d) {
  return d.reason;
}

} // namespace chute::design
