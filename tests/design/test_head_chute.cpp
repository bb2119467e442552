#include "tests/support/typical_head_chute.h"

#include "core/errors.h"
#include "design/adhesion/critical_angle.h"
#include "design/head_chute/head_chute.h"
#include "design/head_chute/head_chute_evaluation.h"
#include "design/rock_box/rock_box_design.h"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

using namespace chute::design;

namespace {
constexpr double deg = std::numbers::pi / 180.0;

HeadChuteInput typical() {
  return chute::testing::typical_head_chute();
}

/// The build-up strengths of a wet ore on the typical input's ceramic liner (phi_w 25 deg).
BuildUpProperties ceramic_wet_ore() {
  BuildUpProperties b;
  b.tau_wa0 = 150.0;
  b.phi_w = 25 * deg;
  b.C_h = 800.0;
  b.phi_t = 35 * deg;
  b.mu_int = std::tan(35 * deg);
  b.t_min = 4e-3;
  b.rho_bulk = 2200.0;
  return b;
}
} // namespace

TEST_SUITE("design.head_chute") {
  TEST_CASE("hood closed form: energy at mu = 0 and agreement with the integrated underside flow") {
    const double R = 1.5, v0 = 5.0, psi0 = 20 * deg;
    // mu = 0: v^2 = v0^2 + 2 g R (cos psi0 - cos psi), the drop of the arc.
    CHECK(hood_v2(v0, psi0, 70 * deg, 0.0, R) ==
          doctest::Approx(v0 * v0 + 2 * 9.81 * R * (std::cos(psi0) - std::cos(70 * deg)))
              .epsilon(1e-12));
    for (const double mu : {0.2, 0.5, 0.8}) {
      CAPTURE(mu);
      ChuteProfile hood{"hood", psi0, 0.0, 0.0, {ChuteSegment::concave(R, 60 * deg)}, true};
      const auto r = chute_flow(hood, {"in", 100.0, 2000.0, 1.0, v0}, {"f", mu, 0.0, 1.0, 0.0});
      REQUIRE(r.status == FlowStatus::exits);
      // The integrator against the closed form, 1e-6 relative (the CVODE tolerance is 1e-10).
      CHECK(r.end.v * r.end.v == doctest::Approx(hood_v2(v0, psi0, 80 * deg, mu, R)).epsilon(1e-6));
      CHECK(r.end.psi == doctest::Approx(80 * deg).epsilon(1e-9)); // the hood turns it downward
    }
  }

  TEST_CASE("slip check: a slow belt's burden slips where gravity beats friction and adhesion") {
    BeltLoad load;
    load.mdot = 300.0;
    load.rho_bulk = 2000.0;
    load.V_b = 1.0; // slow: the burden wraps the pulley
    load.b_w = 1.0;
    HeadPulley pulley;
    pulley.R_h = 0.5;
    pulley.belt_mu_static = 0.5;
    const PulleyDischarge d = head_pulley_discharge(load, pulley);
    REQUIRE(d.status == PulleyDischargeStatus::wrap);
    REQUIRE(d.slip_angle);
    // Without adhesion the closed form: g sin t = mu (g cos t - V^2/R_b).
    const double th = *d.slip_angle, V2R = 1.0 / d.R_b;
    CHECK(9.81 * std::sin(th) >= 0.5 * (9.81 * std::cos(th) - V2R));
    CHECK(9.81 * std::sin(th - 0.2 * deg) < 0.5 * (9.81 * std::cos(th - 0.2 * deg) - V2R));
    pulley.belt_tau_wa = 1e5; // glued: no slip before discharge
    CHECK_FALSE(head_pulley_discharge(load, pulley).slip_angle.has_value());
  }

  TEST_CASE("a slow stream leaves the hood: separation is an event, not a NaN") {
    ChuteProfile hood{"hood", 0.0, 0.0, 0.0, {ChuteSegment::concave(2.0, 60 * deg)}, true};
    // v^2 / R < g at psi = 0: gravity pulls it off the underside at once.
    const auto r = chute_flow(hood, {"in", 100.0, 2000.0, 1.0, 3.0}, {"f", 0.5, 0.0, 1.0, 0.0});
    CHECK(r.status == FlowStatus::separation);
  }

  TEST_CASE("a typical transfer gets a design that meets every constraint") {
    const HeadChuteDesign d = design_head_chute(typical());
    CAPTURE(d.objective);
    for (const auto& c : d.constraints) {
      CAPTURE(c.name);
      CHECK(c.satisfied());
    }
    REQUIRE(d.status == HeadChuteDesign::Status::designed);
    CHECK(d.exit_angle >= 30 * deg - 1e-12); // critical angle + 2 deg margin
    CHECK(d.spoon.x_end >= 0.5);
    CHECK(d.spoon.x_end <= 4.5);
    // The lip the 0.1 m clearance above the 80.74 mm burden it lays on the belt (by hand below).
    CHECK(d.spoon.y_end == doctest::Approx(-5.0 + 0.080743 + 0.1).epsilon(1e-6));
    // The stream delivered along the belt within 30 % of belt speed.
    CHECK(std::abs(d.exit_speed_along_belt - 4.5) / 4.5 < 0.3);
    CHECK(d.exit_thickness > 0.0);
    CHECK(std::isfinite(d.max_pressure));
    // Energy bound: no faster than a frictionless drop from the discharge.
    const double drop = d.discharge.centroid.launch.y - d.spoon.y_end;
    CHECK(d.exit_speed <= std::sqrt(4.5 * 4.5 + 2 * 9.81 * drop));
  }

  TEST_CASE("the spoon's lead-in runs half-way up the fall from the hood, or as asked") {
    // The lead-in reaches half the fall from the hood lip to the spoon's start along the spoon's
    // entry tangent (docs/models.md §4.8, "Lead-in"), or the length asked for, at most that.
    for (const double hood_exit_max : {90.0, 75.0, 65.0, 55.0, 45.0}) {
      CAPTURE(hood_exit_max);
      HeadChuteInput in = typical();
      in.limits.hood_exit_max = std::min(in.limits.hood_exit_max, hood_exit_max * deg);
      in.limits.hood_exit_min = std::min(in.limits.hood_exit_min, in.limits.hood_exit_max);
      const HeadChuteDesign d = design_head_chute(in);
      REQUIRE(d.spoon_built);
      const Point2 a = d.spoon_lead_in_start, b = d.spoon_lead_in_end;
      const double length = std::hypot(b.x - a.x, b.y - a.y);
      const double half_fall = 0.5 * std::hypot(b.x - d.hood.x_end, b.y - d.hood.y_end);
      CHECK(length == doctest::Approx(half_fall).epsilon(1e-9));
      CHECK(std::atan2(a.y - b.y, b.x - a.x) == doctest::Approx(d.spoon.psi_start).epsilon(1e-9));
      CHECK(b.x == doctest::Approx(d.spoon.x_start).epsilon(1e-12));
      CHECK(b.y == doctest::Approx(d.spoon.y_start).epsilon(1e-12));
      // Below an impact plate the default is 0.5 m, capped the same way.
      HeadChuteInput plate = in;
      plate.impact_plate = ImpactPlateLimits{};
      const HeadChuteDesign with_plate = design_head_chute(plate);
      if (with_plate.spoon_built && with_plate.impact_plate) {
        const Point2 s = with_plate.spoon_lead_in_start, e = with_plate.spoon_lead_in_end;
        const Point2 from = with_plate.impact_plate->impact;
        CHECK(std::hypot(e.x - s.x, e.y - s.y) ==
              doctest::Approx(std::min(0.5, 0.5 * std::hypot(e.x - from.x, e.y - from.y)))
                  .epsilon(1e-9));
      }
      for (const double asked : {0.05, 0.3, 10.0}) {
        CAPTURE(asked);
        in.limits.spoon_lead_in = std::min(asked, 3.0);
        const HeadChuteDesign k = design_head_chute(in);
        REQUIRE(k.spoon_built);
        const Point2 p = k.spoon_lead_in_start, q = k.spoon_lead_in_end;
        const double fall = 0.5 * std::hypot(q.x - k.hood.x_end, q.y - k.hood.y_end);
        CHECK(std::hypot(q.x - p.x, q.y - p.y) ==
              doctest::Approx(std::min(std::min(asked, 3.0), fall)).epsilon(1e-9));
      }
    }
  }

  TEST_CASE("the build-up check runs where the stream lands on the spoon") {
    HeadChuteInput in = typical();
    in.build_up = ceramic_wet_ore();
    const HeadChuteDesign d = design_head_chute(in);
    REQUIRE(d.spoon_build_up);
    // A 5 deg glancing landing at several m/s scours a thin film: no layer thicker than one
    // particle bonds, so the build-up stops at once.
    CHECK(d.spoon_build_up->status == BuildUpStatus::stops_at_h_crit);
    CHECK(d.spoon_build_up->H_b == doctest::Approx(0.0));
    // Much stickier ore on a much flatter spoon entry builds up.
    in.build_up->tau_wa0 = 2e4;
    in.build_up->C_h = 2e4;
    in.limits.impingement = 25 * deg;
    const HeadChuteDesign sticky = design_head_chute(in);
    REQUIRE(sticky.spoon_build_up);
    CHECK(sticky.spoon_build_up->H_b > 0.0);
  }

  TEST_CASE(
      "rock-box alternative: suitable for free-draining ore, not recommended for cohesive ore") {
    const HeadChuteDesign d = design_head_chute(typical());
    REQUIRE(d.envelopes.centroid);
    RockBoxDesignInput rb;
    rb.floor_y = -4.0;
    rb.ceiling_y = -1.0;
    rb.lip_height = 0.3;
    rb.static_angle = 45 * deg; // steeper than atan(mu_int) = 35 deg: the layer drains
    rb.x_min = 0.5;
    rb.x_max = 4.5;
    rb.mdot = 4000.0 / 3.6;
    rb.rho_s = 2200.0;
    rb.b_w = 1.6;
    rb.mu_int = std::tan(35 * deg);
    rb.static_angle_measured = true;
    const RockBoxDesign dry = design_rock_box(rb, *d.envelopes.centroid);
    CHECK(dry.recommendation == RockBoxRecommendation::suitable);
    CHECK(dry.verdict == RockBoxVerdict::suitable);
    REQUIRE(dry.result.impact_point.status == ImpactPointStatus::on_static_surface);
    // The stream lands on retained ore inside the static zone, which W_s bounds by its width.
    CHECK(dry.result.impact_point.x > 0.0);
    CHECK(dry.result.impact_point.x <= dry.result.zone.W_s - rb.margin + 1e-12);
    CHECK(dry.result.v_lip > 0.0);
    // The same box for wet and sticky ore whose static angle is flatter than its drain angle.
    // It does not drain (unsuitable) and, cohesive (ff_c < 4), is not recommended anyway.
    rb.static_angle = 30 * deg;
    CHECK(design_rock_box(rb, *d.envelopes.centroid).verdict == RockBoxVerdict::unsuitable);
    rb.ff_c = 2.5;
    const RockBoxDesign wet = design_rock_box(rb, *d.envelopes.centroid);
    CHECK(wet.verdict == RockBoxVerdict::not_recommended);
    CHECK(wet.recommendation == RockBoxRecommendation::not_self_draining);
    rb.ceiling_y = rb.floor_y + 0.1; // no room above the lip: a status, not an error
    CHECK(design_rock_box(rb, *d.envelopes.centroid).verdict == RockBoxVerdict::no_room);
  }

  TEST_CASE("the liner study's angle no longer governs the lip, an adhesion the lip cannot shed "
            "is reported by constraint") {
    HeadChuteInput in = typical();
    // The liner study's 65 deg (a vertical stream at a fixed speed) is reported, not used.
    in.liner.critical_angle = 65 * deg;
    const HeadChuteDesign screened = design_head_chute(in);
    CHECK(screened.status == HeadChuteDesign::Status::designed);
    CHECK(screened.liner_study_angle == doctest::Approx(65 * deg));
    CHECK(screened.exit_angle < 60 * deg);
    // tau_wa = 20 kPa at the lip's few kPa: tan beta >= tan 25 deg + 20000 / p needs more than
    // the steepest lip (60 deg, tan 1.73) at any p below 15.8 kPa.
    in.liner.tau_wa = 2e4;
    const HeadChuteDesign d = design_head_chute(in);
    CHECK(d.status == HeadChuteDesign::Status::constrained);
    bool named = false;
    for (const auto& c : d.constraints)
      if (c.name.find("steepest allowed lip") != std::string::npos) {
        named = true;
        REQUIRE(c.margin);
        REQUIRE(d.lip_required_angle);
        CHECK(*c.margin < 0.0);
        // 60 deg - (required + 2 deg), the required angle at the lip's own stress.
        CHECK(*c.margin == doctest::Approx(60.0 - *d.lip_required_angle / deg - 2.0));
        CHECK(*d.lip_required_angle ==
              doctest::Approx(std::atan(std::tan(25 * deg) + 2e4 / *d.lip_normal_stress)));
      }
    CHECK(named);
  }

  TEST_CASE("a burden the pulley carries back has no design") {
    HeadChuteInput in = typical();
    in.pulley.sigma_hold = 1e6; // glued to the belt
    CHECK(design_head_chute(in).status == HeadChuteDesign::Status::no_discharge);
  }

  TEST_CASE("impossible geometry is an input error naming the key") {
    HeadChuteInput in = typical();
    in.receiving.surface_y = 0.5; // above the discharge
    try {
      design_head_chute(in);
      FAIL("no error");
    } catch (const chute::InputError& e) {
      CHECK(e.key() == "receiving_belt.elevation");
    }
    in = typical();
    in.chute_width = -1.0;
    CHECK_THROWS_AS(design_head_chute(in), chute::InputError);
    in = typical();
    in.receiving.x_min = 5.0;
    in.receiving.x_max = 4.0;
    CHECK_THROWS_AS(design_head_chute(in), chute::InputError);
  }

  TEST_CASE("the hood extension runs back along the entry tangent and clears the upper envelope") {
    const HeadChuteInput in = typical();
    const HeadChuteDesign d = design_head_chute(in);
    REQUIRE(d.status == HeadChuteDesign::Status::designed);
    const ChuteArc& h = d.hood;
    const double dx = h.x_start - d.hood_extension_start.x;
    const double dy = d.hood_extension_start.y - h.y_start;
    const double L = std::hypot(dx, dy);
    CHECK(L > 0.05);
    CHECK(L <= in.limits.hood_extension + 1e-12);
    // Along the tangent: rising upstream at the hood's entry slope psi_start.
    CHECK(std::atan2(dy, dx) == doctest::Approx(h.psi_start).epsilon(1e-12));
    // The predicted stream passes below the plate wherever the plate is above it.
    const double slope = std::tan(h.psi_start);
    for (const auto& st : d.envelopes.upper->stations)
      if (st.x > d.hood_extension_start.x && st.x < h.x_start)
        CHECK(st.y < h.y_start + (h.x_start - st.x) * slope);
    // The built outline starts with the plate, then follows the arc.
    const auto outline = d.hood_outline(0.05);
    CHECK(outline.front().x == d.hood_extension_start.x);
    CHECK(outline[1].x == doctest::Approx(h.x_start).epsilon(1e-12));

    HeadChuteInput none = typical();
    none.limits.hood_extension = 0.0;
    const HeadChuteDesign d0 = design_head_chute(none);
    CHECK(d0.hood_extension_start.x == h.x_start);
    CHECK(d0.hood_extension_start.y == h.y_start);

    HeadChuteInput bad = typical();
    bad.limits.hood_extension = -0.1;
    try {
      design_head_chute(bad);
      FAIL("no error");
    } catch (const chute::InputError& e) {
      CHECK(e.key() == "design.hood_extension");
    }
  }
}

namespace {
// The free parabola of a drag-free launch: where it first crosses the line through `on` at slope
// psi below horizontal (X from the launch along x), its height, slope and speed there.
struct ParabolaCrossing {
  double x = 0, y = 0, slope = 0, speed = 0;
};
ParabolaCrossing parabola_meets_line(const LaunchState& l, const Point2& on, double psi,
                                     double g = 9.81) {
  const double a = l.w / l.u, b = g / (2.0 * l.u * l.u), T = std::tan(psi);
  // y0 + aX - bX^2 = y_on - T (x0 + X - x_on)  ->  -b X^2 + (a + T) X + c0 = 0
  const double c0 = l.y - on.y + T * (l.x - on.x);
  // The launch lies below the line (c0 < 0): both roots are ahead, the first is the nearer.
  const double X = ((a + T) - std::sqrt((a + T) * (a + T) + 4.0 * b * c0)) / (2.0 * b);
  const double t = X / l.u, w = l.w - g * t;
  return {l.x + X, l.y + a * X - b * X * X, std::atan2(-w, l.u), std::hypot(l.u, w)};
}

HeadChuteInput with_plate() {
  HeadChuteInput in = typical();
  in.impact_plate = ImpactPlateLimits{};
  return in;
}
} // namespace

TEST_SUITE("design.head_chute.impact_plate") {
  TEST_CASE("the plate meets the stream at psi_p - alpha_p and the stream leaves it at the 4.4 "
            "exit speed") {
    const HeadChuteInput in = with_plate();
    REQUIRE(in.drag.model == DragModel::none);
    const HeadChuteDesign d = design_head_chute(in);
    REQUIRE(d.status == HeadChuteDesign::Status::designed);
    REQUIRE(d.impact_plate);
    const FlatImpactPlate& p = *d.impact_plate;
    CHECK(std::string(d.deflector_part()) == "impact_plate");
    CHECK(d.hood_flow.stations.empty());
    CHECK(p.slope >= in.impact_plate->slope_min - 1e-12);
    CHECK(p.slope <= in.impact_plate->slope_max + 1e-12);
    CHECK(p.slope >= in.liner.critical_angle + in.limits.spoon_exit_margin - 1e-12);

    // The entry lies on the upper boundary: the drag-free parabola from its launch (stations
    // every 10 ms, linearly interpolated: g dt^2 / 8 ~ 1e-4 m).
    const LaunchState& up = d.discharge.upper.launch;
    const double X = p.entry.x - up.x;
    CHECK(
        p.entry.y ==
        doctest::Approx(up.y + up.w / up.u * X - 9.81 * X * X / (2.0 * up.u * up.u)).epsilon(3e-4));

    // The centroid's impact, found here in closed form: the parabola against the plate's line.
    const ParabolaCrossing P = parabola_meets_line(d.discharge.centroid.launch, p.entry, p.slope);
    CHECK(p.impact.x == doctest::Approx(P.x).epsilon(1e-3));
    CHECK(p.impact.y == doctest::Approx(P.y).epsilon(1e-3));
    CHECK(p.stream_slope == doctest::Approx(P.slope).epsilon(2e-3));
    CHECK(p.phi_imp == doctest::Approx(p.slope - P.slope).epsilon(5e-3));
    CHECK(p.phi_imp == doctest::Approx(p.slope - p.stream_slope).epsilon(1e-12));
    CHECK(p.phi_imp > 0.0);
    CHECK(p.phi_imp <= in.impact_plate->max_impact_angle + 1e-12);
    CHECK(p.v_in == doctest::Approx(P.speed).epsilon(1e-3));
    const double mu = in.liner.mu_w;
    CHECK(
        p.v_out ==
        doctest::Approx(p.v_in * (std::cos(p.phi_imp) - mu * std::sin(p.phi_imp))).epsilon(1e-12));
    // The flow-round alternative (§4.5, gravity-free) gives the higher exit speed.
    CHECK(p.v_out_flow_round == doctest::Approx(p.v_in * std::exp(-mu * p.phi_imp)).epsilon(1e-12));
    CHECK(p.v_out_flow_round > p.v_out);
    CHECK(p.pressure ==
          doctest::Approx(in.rho_s * std::pow(p.v_in * std::sin(p.phi_imp), 2)).epsilon(1e-12));
    CHECK(d.hood_entry_speed == doctest::Approx(p.v_in).epsilon(1e-12));
    CHECK(d.hood_exit_speed == doctest::Approx(p.v_out).epsilon(1e-12));
    CHECK(d.max_pressure >= p.pressure);

    // The plate covers the stream: from above the upper boundary's crossing to run_out past the
    // centroid's (and the lower boundary's) impact, all on one line.
    const double c = std::cos(p.slope), s = std::sin(p.slope);
    const auto along = [&](const Point2& q) {
      return (q.x - p.entry.x) * c - (q.y - p.entry.y) * s;
    };
    const auto off = [&](const Point2& q) { return (q.x - p.entry.x) * s + (q.y - p.entry.y) * c; };
    CHECK(along(p.lip) >= along(p.impact) + in.impact_plate->run_out - 1e-12);
    CHECK(std::abs(off(p.lip)) < 1e-12);
    CHECK(std::abs(off(p.impact)) < 1e-6);
    const ParabolaCrossing L = parabola_meets_line(d.discharge.lower.launch, p.entry, p.slope);
    CHECK(along(p.lip) >= along({L.x, L.y}) + in.impact_plate->run_out - 1e-3);
    const auto outline = d.hood_outline();
    REQUIRE(outline.size() == 3);
    CHECK(outline.front().x == d.hood_extension_start.x);
    CHECK(std::abs(off(outline.front())) < 1e-12);
    CHECK(along(outline.front()) < 0.0);
    for (const auto& st : d.envelopes.upper->stations) // the extension clears the upper boundary
      if (st.x > d.hood_extension_start.x && st.x < p.entry.x)
        CHECK(off({st.x, st.y}) < 0.0);

    // The fall from the plate, drag-free: the parabola from P along the plate at v_out, which
    // stays below the plate's line (the stream cannot touch the plate again).
    REQUIRE(d.fall.stations.size() > 10);
    const double u0 = p.v_out * c, w0 = -p.v_out * s;
    for (const auto& st : d.fall.stations) {
      CHECK(st.x == doctest::Approx(p.impact.x + u0 * st.t).epsilon(1e-6));
      CHECK(st.y ==
            doctest::Approx(p.impact.y + w0 * st.t - 0.5 * 9.81 * st.t * st.t).epsilon(1e-6));
      if (st.t > 0.0)
        CHECK(off({st.x, st.y}) < 0.0);
    }
    REQUIRE(d.fall.hit);
    for (const auto& k : d.constraints) {
      CAPTURE(k.name);
      CHECK(k.satisfied());
    }
  }

  TEST_CASE("an impact angle beyond the allowed maximum and a stalling impact are reported by "
            "constraint") {
    const auto margin = [](const HeadChuteDesign& d, const std::string& name) {
      for (const auto& k : d.constraints)
        if (k.name.rfind(name, 0) == 0)
          return k.margin.value_or(-1e9);
      FAIL("no constraint " << name);
      return 0.0;
    };
    // Every plate in [55, 85] deg meets a stream sloping at 30-60 deg at well over 1 deg.
    HeadChuteInput narrow = with_plate();
    narrow.impact_plate->max_impact_angle = 1.0 * deg;
    const HeadChuteDesign dn = design_head_chute(narrow);
    CHECK(dn.status == HeadChuteDesign::Status::constrained);
    CHECK(margin(dn, "impact angle no larger than the allowed maximum") < 0.0);

    // A near-vertical plate close to the pulley meets the stream at about 55 deg; with
    // mu_w = tan 45 deg, phi_imp + phi' > 90 deg: the stream stalls on the plate.
    HeadChuteInput sticky = with_plate();
    sticky.liner.mu_w = 1.0;
    sticky.impact_plate->slope_min = 84.0 * deg;
    sticky.impact_plate->slope_max = 85.0 * deg;
    sticky.impact_plate->entry_max = 0.4;
    sticky.impact_plate->max_impact_angle = 89.0 * deg;
    const HeadChuteDesign ds = design_head_chute(sticky);
    CHECK(ds.status == HeadChuteDesign::Status::constrained);
    CHECK(margin(ds, "stream does not stall at the impact plate") < 0.0);
  }

  TEST_CASE("the plate is struck inside the dynamic self-cleaning window, or the design says not") {
    HeadChuteInput in = with_plate();
    const BuildUpProperties b = ceramic_wet_ore();
    in.build_up = b;
    const auto find = [](const HeadChuteDesign& d) -> const DesignConstraint* {
      for (const auto& k : d.constraints)
        if (k.name.rfind("impact angle inside the dynamic self-cleaning window", 0) == 0)
          return &k;
      return nullptr;
    };
    const HeadChuteDesign d = design_head_chute(in);
    REQUIRE(d.impact_plate);
    const DesignConstraint* k = find(d);
    REQUIRE(k != nullptr);
    // The window at the plate's own impact speed, computed here: the margin is the distance of
    // phi_imp inside it.
    const FlatImpactPlate& p = *d.impact_plate;
    const DynamicWindow w = dynamic_window(in.rho_s, p.v_in, b.phi_w, b.tau_wa0, b.mu_int);
    REQUIRE(w.edges);
    CHECK(k->margin ==
          doctest::Approx(std::min(p.phi_imp - w.edges->phi_lo, w.edges->phi_hi - p.phi_imp) / deg)
              .epsilon(1e-12));
    CHECK(d.status == HeadChuteDesign::Status::designed);
    // Adhesion of the order of the stream's momentum flux (Q = tau_wa / (rho_s v^2) near 1): no
    // impact angle strips the plate.
    in.build_up->tau_wa0 = 1e5;
    const HeadChuteDesign sticky = design_head_chute(in);
    const DesignConstraint* ks = find(sticky);
    REQUIRE(ks != nullptr);
    CHECK(ks->margin == doctest::Approx(-90.0));
    CHECK(sticky.status == HeadChuteDesign::Status::constrained);
    // Without the ore's strengths there is nothing to check.
    CHECK(find(design_head_chute(with_plate())) == nullptr);
  }

  TEST_CASE("impossible impact-plate limits are input errors naming the key") {
    const auto key_of = [](const HeadChuteInput& in) {
      try {
        design_head_chute(in);
      } catch (const chute::InputError& e) {
        return e.key();
      }
      return std::string("no error");
    };
    HeadChuteInput a = with_plate();
    a.impact_plate->entry_min = 1.0;
    a.impact_plate->entry_max = 0.5;
    CHECK(key_of(a) == "design.impact_plate.entry");
    HeadChuteInput b = with_plate();
    b.impact_plate->slope_max = 90.0 * deg;
    CHECK(key_of(b) == "design.impact_plate.slope");
    HeadChuteInput c = with_plate();
    c.impact_plate->max_impact_angle = 0.0;
    CHECK(key_of(c) == "design.impact_plate.max_impact_angle");
    HeadChuteInput e = with_plate();
    e.impact_plate->run_out = -0.1;
    CHECK(key_of(e) == "design.impact_plate.run_out");
  }
}

TEST_SUITE("design.head_chute.search") {
  // The regime of a design: its status, the constraints the optimum sits on (or misses) and the
  // parameters on a bound. A jump between neighbouring inputs must come with a change in it.
  std::string regime(const HeadChuteDesign& d) {
    std::string r = name_of(d.status);
    for (const auto& c : d.constraints)
      if (c.active || !c.satisfied())
        r += " | " + c.name + (c.satisfied() ? "" : " (not met)");
    for (const auto& b : d.on_bounds)
      r += " | " + b.parameter + (b.at_max ? " at max" : " at min");
    return r;
  }

  TEST_CASE("sweeps over drop, belt speed and throughput: no jump without a change of regime") {
    struct Sweep {
      const char* what;
      std::vector<double> values;
      void (*apply)(HeadChuteInput&, double);
    };
    std::vector<double> drops, speeds, rates;
    for (double e = 3.0; e <= 10.0 + 1e-9; e += 0.25)
      drops.push_back(e);
    for (double v = 3.0; v <= 6.0 + 1e-9; v += 0.25)
      speeds.push_back(v);
    for (double q = 500.0; q <= 6000.0 + 1e-9; q += 500.0)
      rates.push_back(q);
    const std::vector<Sweep> sweeps{
        {"receiving_belt.elevation", drops,
         [](HeadChuteInput& in, double e) { in.receiving.surface_y = -e; }},
        {"conveyor.belt_speed", speeds,
         [](HeadChuteInput& in, double v) {
           in.load.V_b = v;
           in.receiving.speed = v;
         }},
        {"conveyor.throughput", rates,
         [](HeadChuteInput& in, double q) { in.load.mdot = q / 3.6; }},
    };
    for (const Sweep& sw : sweeps) {
      CAPTURE(std::string(sw.what));
      std::optional<HeadChuteDesign> prev;
      double prev_value = 0.0;
      for (const double value : sw.values) {
        HeadChuteInput in = typical();
        in.build_up = ceramic_wet_ore();
        sw.apply(in, value);
        const HeadChuteDesign d = design_head_chute(in);
        if (std::getenv("CHUTE_SWEEP_PRINT"))
          MESSAGE(sw.what << " " << value << ": " << regime(d) << " | R1 " << d.hood.radius
                          << " psi2 " << d.hood.psi_end / deg << " x1 " << d.hood.x_start << " R2 "
                          << d.spoon.radius << " beta " << d.exit_angle / deg << " v "
                          << d.exit_speed << " vn " << d.landing_normal_speed.value_or(-1) << " r "
                          << d.landing_speed_ratio.value_or(-1));
        // Neighbouring designs of one regime change by steps of the trend's own size (the
        // largest seen: 8 deg of lip, 0.75 m/s of exit speed per 0.25 m of drop or 500 t/h),
        // not by the jumps of issue 20 (hood radius 4.0 -> 0.8 m, lip 28 -> 53.5 deg, v_n 3.6
        // -> 7.9 m/s).
        if (prev && regime(*prev) == regime(d)) {
          CAPTURE(prev_value);
          CAPTURE(value);
          CAPTURE(regime(d));
          CHECK(std::abs(d.exit_angle - prev->exit_angle) < 8.5 * deg);
          CHECK(std::abs(d.hood.psi_end - prev->hood.psi_end) < 5 * deg);
          CHECK(std::abs(d.hood.radius - prev->hood.radius) < 1.0);
          CHECK(std::abs(d.spoon.radius - prev->spoon.radius) < 0.5);
          CHECK(std::abs(d.hood.x_start - prev->hood.x_start) < 0.5);
          CHECK(std::abs(d.exit_speed - prev->exit_speed) < 0.75);
          CHECK(std::abs(d.landing_normal_speed.value_or(0.0) -
                         prev->landing_normal_speed.value_or(0.0)) < 1.1);
        }
        prev = d;
        prev_value = value;
      }
    }
  }
}

TEST_SUITE("design.head_chute.constraints") {
  std::optional<DesignConstraint> find(const HeadChuteDesign& d, const std::string& part) {
    for (const auto& c : d.constraints)
      if (c.name.find(part) != std::string::npos)
        return c;
    return std::nullopt;
  }

  TEST_CASE("sliding with adhesion and the stream's normal stress: hand numbers") {
    // tan 25 deg + 0.05 + 300 Pa / 2000 Pa = 0.466308 + 0.05 + 0.15 = 0.666308: 33.676 deg.
    CHECK(*sliding_slope_at(2000.0, 25 * deg, 300.0, 0.05).beta / deg ==
          doctest::Approx(33.676).epsilon(1e-4));
    // No adhesion: phi_w itself; more adhesion never flattens it.
    CHECK(*sliding_slope_at(2000.0, 25 * deg, 0.0, 0.0).beta ==
          doctest::Approx(25 * deg).epsilon(1e-12));
    CHECK(*sliding_slope_at(2000.0, std::atan(0.46), 400.0).beta >
          *sliding_slope_at(2000.0, std::atan(0.46), 300.0).beta);
    // 2200 kg/m^3 x 0.05 m x (9.81 cos 30 deg + 5^2 / 2) = 110 x 20.9957 = 2309.5 Pa.
    CHECK(stream_normal_stress(2200.0, 0.05, 30 * deg, 5.0, 2.0) ==
          doctest::Approx(2309.53).epsilon(1e-5));
  }

  TEST_CASE("the spoon lip: its own stress sets the flattest lip, from the CVODE flow at the lip") {
    HeadChuteInput in = typical();
    in.build_up = ceramic_wet_ore(); // tau_wa0 150 Pa, k_wa 0, phi_w 25 deg
    const HeadChuteDesign d = design_head_chute(in);
    REQUIRE(d.status == HeadChuteDesign::Status::designed);
    REQUIRE(d.lip_normal_stress);
    REQUIRE(d.lip_required_angle);
    // p_lip = rho_s g h cos beta (the stream's weight: quasi-static sliding) at the verified lip,
    // h = mdot / (rho_s b_s v) with b_s the stream width of §3.4.
    const double v = d.exit_speed, beta = d.exit_angle;
    const double h = (4000.0 / 3.6) / (2200.0 * d.stream.b_s * v);
    CHECK(d.exit_thickness == doctest::Approx(h).epsilon(1e-9));
    const double p = 2200.0 * h * 9.81 * std::cos(beta);
    CHECK(*d.lip_normal_stress == doctest::Approx(p).epsilon(1e-9));
    CHECK(*d.lip_required_angle == doctest::Approx(std::atan(std::tan(25 * deg) + 150.0 / p)));
    const auto lip = find(d, "sliding with adhesion needs at the lip");
    REQUIRE(lip);
    REQUIRE(lip->margin);
    CHECK(*lip->margin == doctest::Approx((beta - *d.lip_required_angle) / deg - 2.0));
    // Nothing slides below phi_w: the flattest lip searched is phi_w + 2 deg.
    CHECK(beta >= 27 * deg - 1e-9);
  }

  TEST_CASE("free fall before the hood: the upper boundary's drop to the entry, hand numbers") {
    HeadChuteInput in = typical();
    const HeadChuteDesign d = design_head_chute(in);
    REQUIRE(d.status == HeadChuteDesign::Status::designed);
    REQUIRE(d.free_fall_to_deflector);
    CHECK(*d.free_fall_to_deflector ==
          doctest::Approx(d.envelopes.upper->stations.front().y - d.hood.y_start).epsilon(1e-12));
    CHECK(*d.free_fall_to_deflector <= 1.0 + 1e-9);
    // The hood held at 0.3 m beyond the face, against a 0.1 m limit. By hand: the upper layer
    // leaves the top of the pulley (V_b^2 / (g R_s) = 3.2 > 1, h_b = 1111 / (2200 x 4.5 x 1.39) =
    // 0.0807 m) horizontally at u_0 and reaches x = R_s + h_b + 0.3 = 1.0257 m after 1.0257 / u_0,
    // having fallen 0.5 g t^2: 0.2548 m at u_0 = V_b = 4.5 m/s, 0.2013 m at the rigid-rotation
    // V_b (R_s + h_b) / R_s = 5.063 m/s (the per-layer speed of issue 20 item 8). Drag-free.
    in.limits.max_free_fall_to_hood = 0.1;
    in.limits.hood_entry_min = 0.3; // the entry held at 0.3 m beyond the face
    in.limits.hood_entry_max = 0.3001;
    const HeadChuteDesign tight = design_head_chute(in);
    CHECK(tight.status == HeadChuteDesign::Status::constrained);
    const auto ff = find(tight, "free fall before the hood");
    REQUIRE(ff);
    REQUIRE(ff->margin);
    const double u_0 = tight.envelopes.upper->stations.front().u;
    CHECK(
        (u_0 == doctest::Approx(4.5).epsilon(1e-6) || u_0 == doctest::Approx(5.063).epsilon(1e-3)));
    const double t = 1.0257 / u_0;
    CHECK(*ff->margin == doctest::Approx(0.1 - 0.5 * 9.81 * t * t).epsilon(2e-3));
  }

  TEST_CASE("the spoon lip clears the burden it lays on the receiving belt, by the clearance") {
    // By hand: b_s = the flattened burden, 1.39 m (under the 1.6 m chute); h_rb = mdot / (rho_b
    // V_b2 b_s) = 1111.1 / (2200 x 4.5 x 1.39) = 0.080743 m; the lip goes the 0.1 m clearance above
    // its top: y_lip = -5 + 0.080743 + 0.1 = -4.819257 m.
    HeadChuteInput in = typical();
    const HeadChuteDesign d = design_head_chute(in);
    REQUIRE(d.status == HeadChuteDesign::Status::designed);
    CHECK(d.stream.b_s == doctest::Approx(1.39));
    CHECK(d.receiving_burden_depth == doctest::Approx(0.080743).epsilon(1e-5));
    CHECK(d.spoon.y_end == doctest::Approx(-4.819257).epsilon(1e-6));
    const auto clears = find(d, "spoon lip clears the burden");
    REQUIRE(clears);
    REQUIRE(clears->margin);
    CHECK(*clears->margin == doctest::Approx(0.1).epsilon(1e-6));
    // Sweep: the burden grows as the flow over the belt speed, and the lip rises with it exactly.
    double previous = -1.0;
    for (const double scale : {0.7, 1.0, 1.3}) {
      CAPTURE(scale);
      HeadChuteInput k = typical();
      k.load.mdot *= scale;
      const HeadChuteDesign ds = design_head_chute(k);
      REQUIRE(ds.spoon_built);
      const double h_rb = k.load.mdot / (2200.0 * 4.5 * ds.stream.b_s);
      CHECK(ds.receiving_burden_depth == doctest::Approx(h_rb).epsilon(1e-12));
      CHECK(ds.spoon.y_end - (-5.0) == doctest::Approx(h_rb + 0.1).epsilon(1e-6));
      CHECK(ds.receiving_burden_depth > previous);
      previous = ds.receiving_burden_depth;
    }
    // The chute as built, judged under 2.5 times the flow: h_rb = 2.5 x 0.080743 = 0.201857 m,
    // above the built lip's 0.180743 m: the lip is buried by 21.1 mm and the constraint says so.
    HeadChuteInput more = typical();
    more.load.mdot *= 2.5;
    const HeadChuteDesign judged = evaluate_head_chute(more, d);
    CHECK(judged.receiving_burden_depth == doctest::Approx(0.201857).epsilon(1e-5));
    const auto buried = find(judged, "spoon lip clears the burden");
    REQUIRE(buried);
    REQUIRE(buried->margin);
    CHECK(*buried->margin == doctest::Approx(0.180743 - 0.201857).epsilon(1e-4));
    CHECK_FALSE(buried->satisfied());
    CHECK(judged.status == HeadChuteDesign::Status::constrained);
  }

  TEST_CASE("landing on the receiving belt: v_n with the fall to the burden and the speed ratio") {
    HeadChuteInput in = typical();
    const HeadChuteDesign d = design_head_chute(in);
    REQUIRE(d.status == HeadChuteDesign::Status::designed);
    REQUIRE(d.landing_normal_speed);
    REQUIRE(d.landing_speed_ratio);
    const double v = d.exit_speed, beta = d.exit_angle;
    CHECK(*d.landing_normal_speed ==
          doctest::Approx(std::sqrt(std::pow(v * std::sin(beta), 2) + 2 * 9.81 * 0.1)));
    CHECK(*d.landing_speed_ratio == doctest::Approx(v * std::cos(beta) / 4.5));
    CHECK(*d.landing_speed_ratio >= 0.9 - 1e-9);
    CHECK(*d.landing_speed_ratio <= 1.1 + 1e-9);
    // The 0.1 m fall from the lip alone lands at sqrt(2 g 0.1) = 1.4007 m/s: a 1 m/s limit
    // fails by at least 0.4007 m/s whatever the lip.
    in.limits.max_landing_normal_speed = 1.0;
    const HeadChuteDesign soft = design_head_chute(in);
    CHECK(soft.status == HeadChuteDesign::Status::constrained);
    const auto vn = find(soft, "normal landing speed");
    REQUIRE(vn);
    REQUIRE(vn->margin);
    CHECK(*vn->margin <= -0.4007 + 1e-4);
    // A band no spoon reaches (1.5-1.6 x the belt speed from a 5 m drop) is named.
    in = typical();
    in.limits.speed_ratio_min = 1.5;
    in.limits.speed_ratio_max = 1.6;
    const HeadChuteDesign fast = design_head_chute(in);
    CHECK(fast.status == HeadChuteDesign::Status::constrained);
    const auto r = find(fast, "along-belt speed");
    REQUIRE(r);
    CHECK_FALSE(r->satisfied());
  }

  TEST_CASE("a failed design keeps its failure: unreached stages have no margin, no spoon") {
    HeadChuteInput in = typical();
    // A hood 20 m beyond the pulley: past the flown envelope, so no hood and no spoon exist.
    in.limits.hood_entry_min = 20.0;
    in.limits.hood_entry_max = 21.0;
    const HeadChuteDesign d = design_head_chute(in);
    CHECK(d.status == HeadChuteDesign::Status::constrained);
    CHECK_FALSE(d.spoon_built);
    CHECK_FALSE(d.lip_required_angle);
    CHECK_FALSE(d.landing_normal_speed);
    const auto lip = find(d, "sliding with adhesion needs at the lip");
    REQUIRE(lip);
    CHECK_FALSE(lip->margin); // "-", never -inf
    CHECK_FALSE(lip->satisfied());
    for (const auto& c : d.constraints)
      if (c.margin) {
        CAPTURE(c.name);
        CHECK(std::isfinite(*c.margin));
      }
  }
}

TEST_SUITE("design.head_chute.impact_plate") {
  TEST_CASE("the plate's slope slides with adhesion at the impact pressure") {
    HeadChuteInput in = typical();
    in.impact_plate = ImpactPlateLimits{};
    const HeadChuteDesign d = design_head_chute(in);
    REQUIRE(d.impact_plate);
    const FlatImpactPlate& p = *d.impact_plate;
    // p_imp = rho_s v_in^2 sin^2 phi_imp; no build-up strengths: tan phi_w = 0.4663 (25 deg),
    // k_wa = 0, tau_wa0 = the liner's 150 Pa; margin psi_p - 2 deg - atan(0.4663 + 150 / p_imp).
    CHECK(p.pressure == doctest::Approx(2200.0 * std::pow(p.v_in * std::sin(p.phi_imp), 2)));
    const double required = std::atan(std::tan(25 * deg) + 150.0 / p.pressure);
    bool named = false;
    for (const auto& c : d.constraints)
      if (c.name.find("sliding with adhesion needs at the impact pressure") != std::string::npos) {
        named = true;
        REQUIRE(c.margin);
        CHECK(*c.margin == doctest::Approx((p.slope - required) / deg - 2.0).epsilon(1e-9));
      }
    CHECK(named);
    // Adhesion that no plate up to 85 deg sheds: with tau_wa = 1 MPa, tan 85 deg = 11.43 >=
    // 0.4663 + 1e6 / p_imp needs p_imp >= 91.2 kPa, far above rho_s v_in^2 sin^2 phi_imp of a
    // head chute (about 20 kPa here).
    in.liner.tau_wa = 1e6;
    const HeadChuteDesign sticky = design_head_chute(in);
    CHECK(sticky.status == HeadChuteDesign::Status::constrained);
  }
}
