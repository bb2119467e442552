// A built head chute judged under another input (docs/models.md §4.8c).

#include "tests/support/typical_head_chute.h"

#include "core/errors.h"
#include "design/head_chute/head_chute.h"
#include "design/head_chute/head_chute_evaluation.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <thread>
#include <vector>

using namespace chute::design;

namespace {
constexpr double deg = std::numbers::pi / 180.0;

/// The typical transfer with the ore's strengths on its ceramic liner, so the design (and every
/// evaluation) checks the §4.8b bond depth along hood and spoon.
HeadChuteInput typical_with_adhesion() {
  HeadChuteInput in = chute::testing::typical_head_chute();
  SurfaceAdhesionInput a;
  a.props.key = "test";
  a.props.rho = a.rho_s = in.rho_s;
  a.props.phi_w = std::atan(in.liner.mu_w);
  a.props.tau_wa = in.liner.tau_wa;
  a.props.bulk = YieldLocus::linear(500.0, 35 * deg);
  a.props.t_min = 5e-3;
  a.mu_int = std::tan(35 * deg);
  in.adhesion = a;
  return in;
}

HeadChuteInput typical_plate() {
  HeadChuteInput in = typical_with_adhesion();
  in.impact_plate = ImpactPlateLimits{};
  return in;
}

const DesignConstraint* find(const HeadChuteDesign& d, const std::string& name) {
  for (const DesignConstraint& c : d.constraints)
    if (c.name == name)
      return &c;
  return nullptr;
}

/// The evaluation at the design's own input reproduces the design's verified constraints: the
/// same names, units and order, each margin within `tolerance(name)` of the design's.
void check_reproduces(const HeadChuteDesign& design, const HeadChuteDesign& self) {
  CHECK(self.status == design.status);
  REQUIRE(self.constraints.size() == design.constraints.size());
  for (std::size_t k = 0; k < design.constraints.size(); ++k) {
    const DesignConstraint &a = design.constraints[k], &b = self.constraints[k];
    CAPTURE(a.name);
    CHECK(b.name == a.name);
    CHECK(b.unit == a.unit);
    REQUIRE(a.margin.has_value() == b.margin.has_value());
    if (!a.margin)
      continue;
    // Two of the design's margins are the search's closed forms (no side walls, no adhesion
    // drag), where the evaluation's are the CVODE flows' (which include them, and slow the
    // stream): the hood contact, min v^2/R - g cos psi, within 0.02 m/s^2 (0.2 % of g) and no
    // higher; the spoon stall, min v^2, equal instead to the least v^2 on the design's own
    // verified spoon flow. Every other margin is the verification's own quantity or a geometric
    // one, the entry now found by intersection: 1 mm in the free fall (the design's entry is
    // interpolated linearly on 10 ms stations, whose chords sag g dt^2 / 8 = 0.12 mm, magnified
    // by 1 / sin(impingement) along the hood), 1e-3 relative (and 1e-3 absolute) elsewhere.
    double expected = *a.margin, tol = 1e-3 * std::abs(*a.margin) + 1e-3;
    if (a.name.find("stall on the spoon") != std::string::npos) {
      CHECK(*b.margin < *a.margin);
      expected = 1e300;
      for (const FlowStation& st : design.spoon_flow.stations)
        expected = std::min(expected, st.v * st.v);
    } else if (a.name.find("stays on the hood") != std::string::npos) {
      CHECK(*b.margin <= *a.margin + 1e-9);
      tol = 0.02;
    }
    CHECK(std::abs(*b.margin - expected) <= tol);
    CHECK(b.satisfied() == a.satisfied());
  }
}

bool all_finite(const HeadChuteDesign& d) {
  for (const DesignConstraint& c : d.constraints)
    if (c.margin && !std::isfinite(*c.margin))
      return false;
  return std::isfinite(d.exit_speed) && std::isfinite(d.hood_entry_speed);
}

} // namespace

TEST_SUITE("design.head_chute.evaluation") {
  TEST_CASE("without side-wall friction: a confined stream leaves faster, as K_v falls, a free "
            "one is unchanged") {
    // The typical transfer in a 1.2 m chute: the 1.39 m flattened burden is capped at the chute
    // width, so the stream bears on the side walls (confined) and Roberts' side-wall term raises
    // the friction on hood and spoon to mu_E = mu (1 + lambda_sw K_v h / b_s) (docs/models.md
    // §4.1). Removing it (K_v = 0, the design beside a periodic DEM slice) leaves the geometry
    // as built and raises the exit speed; the speed falls monotonically with K_v. The term is
    // small for this thin stream (h / b_s ~ 0.05, K_v h / b_s ~ 0.02 of mu): a gain below 5 %.
    HeadChuteInput in = chute::testing::typical_head_chute();
    in.chute_width = 1.2;
    const HeadChuteDesign design = design_head_chute(in);
    REQUIRE(design.status != HeadChuteDesign::Status::no_discharge);
    REQUIRE(design.stream.confined);
    const HeadChuteDesign with = evaluate_head_chute(in, design);
    const HeadChuteDesign without = without_side_wall_friction(in, design);
    CHECK(without.spoon.x_end == design.spoon.x_end); // the chute as built
    CHECK(without.hood.x_start == design.hood.x_start);
    CHECK(without.exit_speed > with.exit_speed);
    CHECK(without.exit_speed < 1.05 * with.exit_speed);
    CHECK(without.exit_thickness < with.exit_thickness); // faster: thinner, h = mdot / (rho b v)
    double previous = without.exit_speed;
    for (const double K_v : {0.2, 0.4, 0.6}) {
      CAPTURE(K_v);
      HeadChuteInput k = in;
      k.liner.K_v = K_v;
      const double v = evaluate_head_chute(k, design).exit_speed;
      CHECK(v < previous);
      previous = v;
    }
    // The typical 1.6 m chute: the 1.39 m stream has free flanks, no side-wall term to remove.
    const HeadChuteInput free_in = chute::testing::typical_head_chute();
    const HeadChuteDesign free_design = design_head_chute(free_in);
    REQUIRE_FALSE(free_design.stream.confined);
    CHECK(without_side_wall_friction(free_in, free_design).exit_speed ==
          evaluate_head_chute(free_in, free_design).exit_speed);
  }

  TEST_CASE("as a periodic slice runs it: the burden a uniform layer of the stream's width, the "
            "stream's top lower, the hood met farther on") {
    // A slice across the middle of the stream is fed the chute's mass flow per unit width of
    // b_s, a uniform layer ṁ / (ρ_b V_b b_s) deep on the belt, not the troughed section whose
    // crest the design's upper boundary leaves from. Judged from that burden, the stream's top
    // leaves lower, and since it meets the hood at a glancing angle it meets it farther on; the
    // stream on the chute keeps its width b_s, so every thickness there is still ṁ/(ρ_s b_s v).
    // The typical transfer on example 05's troughed belt (600 mm centre roll, 35 deg idlers,
    // 20 deg surcharge): the section's crest 170 mm, the flattened stream b_s = 0.925 m wide.
    HeadChuteInput in = chute::testing::typical_head_chute();
    in.load.section = BeltSection::cema_troughed;
    in.load.trough = {1.6, 0.6, 35 * deg, 20 * deg, std::nullopt};
    const HeadChuteDesign design = design_head_chute(in);
    REQUIRE(design.status != HeadChuteDesign::Status::no_discharge);
    const HeadChuteDesign slice = as_periodic_slice(in, design);
    const double b_s = design.stream.b_s;
    const double depth = in.load.mdot / (in.load.rho_bulk * in.load.V_b * b_s);
    CHECK(slice.stream.b_s == doctest::Approx(b_s).epsilon(1e-12));
    CHECK(slice.discharge.burden.h_b == doctest::Approx(depth).epsilon(1e-12));
    CHECK(slice.discharge.burden.h_top == doctest::Approx(depth).epsilon(1e-12));
    CHECK(slice.discharge.burden.y_c == doctest::Approx(0.5 * depth).epsilon(1e-12));
    CHECK(design.discharge.burden.h_top > depth); // the troughed crest stands above the layer
    CHECK(slice.discharge.upper.launch.y < design.discharge.upper.launch.y);
    REQUIRE(!slice.hood_flow.stations.empty());
    CHECK(slice.hood_flow.stations.front().x > design.hood_flow.stations.front().x);
    for (const FlowStation& st : slice.hood_flow.stations)
      CHECK(st.h == doctest::Approx(in.load.mdot / (in.rho_s * b_s * st.v)).epsilon(1e-9));
    // The chute is the one built.
    CHECK(slice.spoon.x_end == design.spoon.x_end);
    CHECK(slice.hood.x_start == design.hood.x_start);
    // A rectangular burden as wide as its stream is already the slice's: the judgement is the
    // one without side-wall friction, to the bit.
    const HeadChuteInput flat = chute::testing::typical_head_chute();
    const HeadChuteDesign flat_design = design_head_chute(flat);
    REQUIRE(flat_design.stream.b_s == doctest::Approx(flat.load.b_w));
    CHECK(as_periodic_slice(flat, flat_design).exit_speed ==
          without_side_wall_friction(flat, flat_design).exit_speed);
  }

  TEST_CASE("a hood design evaluated at its own input reproduces its verified constraints") {
    const HeadChuteInput in = typical_with_adhesion();
    const HeadChuteDesign design = design_head_chute(in);
    REQUIRE(design.status == HeadChuteDesign::Status::designed);
    REQUIRE(design.adhesion.has_value());
    const HeadChuteDesign self = evaluate_head_chute(in, design);
    check_reproduces(design, self);
    // The entry is the hood's, found again where the upper boundary meets the built outline.
    CHECK(std::abs(self.hood_flow.stations.front().x - design.hood.x_start) < 2e-3);
    CHECK(self.exit_speed == doctest::Approx(design.exit_speed).epsilon(1e-3));
    CHECK(self.candidates == 0);
    for (const DesignConstraint& c : self.constraints)
      CHECK_FALSE(c.active);
    // The evaluated design carries the free-flight envelopes the verification and the plots
    // read: the lower boundary and the centroid fly as the design's, so at 0.2 s of flight
    // (a station of both output intervals, 10 and 50 ms) they stand where the design's do.
    // The upper boundary ends on the hood.
    for (const auto layer : {&StreamTrajectories::lower, &StreamTrajectories::centroid}) {
      const auto& mine = self.envelopes.*layer;
      const auto& theirs = design.envelopes.*layer;
      REQUIRE(mine.has_value());
      REQUIRE(theirs.has_value());
      const auto at = [](const Trajectory& t, double time) {
        return *std::find_if(t.stations.begin(), t.stations.end(),
                             [&](const TrajectoryStation& s) { return s.t >= time - 1e-9; });
      };
      const TrajectoryStation a = at(*mine, 0.2), b = at(*theirs, 0.2);
      CHECK(a.t == doctest::Approx(0.2));
      CHECK(b.t == doctest::Approx(0.2));
      CHECK(a.x == doctest::Approx(b.x).epsilon(1e-6));
      CHECK(a.y == doctest::Approx(b.y).epsilon(1e-6));
    }
    REQUIRE(self.envelopes.upper.has_value());
    CHECK(self.envelopes.upper->status == TrajectoryStatus::hits);
  }

  TEST_CASE("an impact-plate design evaluated at its own input reproduces itself") {
    const HeadChuteInput in = typical_plate();
    const HeadChuteDesign design = design_head_chute(in);
    REQUIRE(design.impact_plate.has_value());
    const HeadChuteDesign self = evaluate_head_chute(in, design);
    check_reproduces(design, self);
    REQUIRE(self.impact_plate.has_value());
    CHECK(self.impact_plate->phi_imp ==
          doctest::Approx(design.impact_plate->phi_imp).epsilon(1e-3));
    CHECK(self.impact_plate->v_out == doctest::Approx(design.impact_plate->v_out).epsilon(1e-3));
    // The geometry is the built one, untouched.
    CHECK(self.impact_plate->lip.x == design.impact_plate->lip.x);
    CHECK(self.spoon.x_end == design.spoon.x_end);
  }

  TEST_CASE("a faster feed belt: the stream meets the extension higher up, as the parabola says, "
            "and leaves faster") {
    const HeadChuteInput in = typical_with_adhesion();
    const HeadChuteDesign design = design_head_chute(in);
    REQUIRE(design.status == HeadChuteDesign::Status::designed);
    HeadChuteInput faster = in;
    faster.load.V_b *= 1.03;
    const HeadChuteDesign d = evaluate_head_chute(faster, design);
    REQUIRE(d.envelopes.upper);
    REQUIRE(d.envelopes.upper->hit);
    // Hand: without drag the upper boundary from its launch (x0, y0, u0, w0) is
    // x = x0 + u0 t, y = y0 + w0 t - g t^2 / 2. The extension is the line through the hood entry E
    // at the entry slope psi (below horizontal): (x - E_x) sin psi + (y - E_y) cos psi = 0. So
    // a t^2 + b t + c = 0 with a = -g cos psi / 2, b = u0 sin psi + w0 cos psi,
    // c = (x0 - E_x) sin psi + (y0 - E_y) cos psi; the stream, coming from below, meets it at the
    // first root.
    const LaunchState l = d.discharge.upper.launch;
    const double psi = design.hood.psi_start, g = faster.g;
    const double a = -0.5 * g * std::cos(psi), b = l.u * std::sin(psi) + l.w * std::cos(psi);
    const double c =
        (l.x - design.hood.x_start) * std::sin(psi) + (l.y - design.hood.y_start) * std::cos(psi);
    const double t = (-b + std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a);
    const double x = l.x + l.u * t, y = l.y + l.w * t - 0.5 * g * t * t;
    const TrajectoryStation& hit = d.envelopes.upper->hit->at;
    CHECK(hit.x == doctest::Approx(x).epsilon(1e-6));
    CHECK(hit.y == doctest::Approx(y).epsilon(1e-6));
    // Upstream of the entry, on the extension: caught higher, a shorter free fall.
    CHECK(hit.x < design.hood.x_start);
    CHECK(hit.x > design.hood_extension_start.x);
    REQUIRE(d.free_fall_to_deflector);
    CHECK(*d.free_fall_to_deflector == doctest::Approx(l.y - y).epsilon(1e-6));
    CHECK(*d.free_fall_to_deflector < *design.free_fall_to_deflector);
    // The faster stream leaves the spoon faster.
    CHECK(d.exit_speed > design.exit_speed);
    CHECK(all_finite(d));
  }

  TEST_CASE("a slower feed belt falls farther before the hood and meets it down the arc") {
    const HeadChuteInput in = typical_with_adhesion();
    const HeadChuteDesign design = design_head_chute(in);
    double last_drop = *design.free_fall_to_deflector, last_x = design.hood.x_start;
    for (const double f : {0.97, 0.94, 0.91}) {
      CAPTURE(f);
      HeadChuteInput slower = in;
      slower.load.V_b *= f;
      const HeadChuteDesign d = evaluate_head_chute(slower, design);
      REQUIRE(d.free_fall_to_deflector);
      CHECK(*d.free_fall_to_deflector > last_drop);
      REQUIRE(d.envelopes.upper->hit);
      CHECK(d.envelopes.upper->hit->at.x > last_x); // on the arc, farther along it
      last_drop = *d.free_fall_to_deflector;
      last_x = d.envelopes.upper->hit->at.x;
      // Met on the arc at a steeper slope than the entry: the hood flow starts there.
      CHECK(d.hood_flow.stations.front().psi > design.hood.psi_start);
      CHECK(all_finite(d));
    }
  }

  TEST_CASE("a lower wall adhesion never makes a surface-adhesion margin worse") {
    const HeadChuteInput in = typical_with_adhesion();
    const HeadChuteDesign design = design_head_chute(in);
    const std::vector<std::string> names{
        "no station of the deflector or spoon builds up under flow (§4.8b)",
        "no station coats beyond t_min under flow (§4.8b)",
        "stream slides with adhesion at every spoon station (§4.8b)"};
    std::vector<double> last(names.size(), -1e300);
    for (const double tau : {1200.0, 800.0, 400.0, 200.0, 100.0, 0.0}) {
      CAPTURE(tau);
      HeadChuteInput k = in;
      k.liner.tau_wa = tau;           // the drag on the stream
      k.adhesion->props.tau_wa = tau; // the bond at the wall
      const HeadChuteDesign d = evaluate_head_chute(k, design);
      for (std::size_t i = 0; i < names.size(); ++i) {
        CAPTURE(names[i]);
        const DesignConstraint* c = find(d, names[i]);
        REQUIRE(c);
        REQUIRE(c->margin);
        CHECK(*c->margin >= last[i] - 1e-9);
        last[i] = *c->margin;
      }
    }
  }

  TEST_CASE("a belt speed far outside the design: named failed constraints, no exception, no NaN") {
    const HeadChuteInput in = typical_with_adhesion();
    const HeadChuteDesign design = design_head_chute(in);
    for (const double f : {0.5, 1.1, 1.5}) {
      CAPTURE(f);
      HeadChuteInput k = in;
      k.load.V_b *= f;
      HeadChuteDesign d;
      REQUIRE_NOTHROW(d = evaluate_head_chute(k, design));
      CHECK(d.status == HeadChuteDesign::Status::constrained);
      CHECK(all_finite(d));
      const DesignConstraint* meets = find(d, "stream meets the hood");
      REQUIRE(meets);
      CHECK(meets == &d.constraints.front());
      REQUIRE(meets->margin);
      CHECK(*meets->margin < 0.0);
      CHECK(*meets->margin > -5.0);
      // Every stage after the missed hood is reported as not reached (no margin), not as met.
      const DesignConstraint* stays = find(d, "stream stays on the hood (v^2/R - g cos psi >= 0)");
      REQUIRE(stays);
      CHECK_FALSE(stays->satisfied());
      if (f > 1.0) {
        // Flying over the hood: the miss is the upper boundary's height above the extension's
        // upstream end, at its x (hand: the parabola from the launch, no drag).
        const LaunchState l = d.discharge.upper.launch;
        const Point2 s = design.hood_extension_start;
        const double t = (s.x - l.x) / l.u, y = l.y + l.w * t - 0.5 * k.g * t * t;
        CHECK(*meets->margin == doctest::Approx(-(y - s.y)).epsilon(1e-6));
      }
    }
  }

  TEST_CASE("a wide sweep of operating and ore inputs: never an exception, never a NaN") {
    // Belt speed 0.4-2 times, throughput 0.3-1.5 times, mu_w 0.5-2 times, tau_wa 0-5 times the
    // design's, by golden-ratio sequences: hoods and plates met, missed and overflown, streams
    // that stall on the spoon or miss it.
    for (const bool plate : {false, true}) {
      CAPTURE(plate);
      const HeadChuteInput in = plate ? typical_plate() : typical_with_adhesion();
      const HeadChuteDesign design = design_head_chute(in);
      // The handled end: the design's own input. The design sits on active limits (the hood's
      // free fall, the along-belt speed ratio at 1.1), so the sweep's points, all some way off
      // it, fail one of them or another.
      int missed = 0;
      CHECK(evaluate_head_chute(in, design).status == HeadChuteDesign::Status::designed);
      for (int k = 0; k < 300; ++k) {
        const auto u = [k](double a) { return std::fmod(0.5 + a * k, 1.0); };
        HeadChuteInput s = in;
        s.load.V_b *= 0.4 + 1.6 * u(0.6180339887);
        s.load.mdot *= 0.3 + 1.2 * u(0.7548776662);
        s.liner.mu_w *= 0.5 + 1.5 * u(0.5698402910);
        s.liner.tau_wa *= 5.0 * u(0.8191725134);
        s.adhesion->props.tau_wa = s.liner.tau_wa;
        s.adhesion->props.phi_w = std::atan(s.liner.mu_w);
        CAPTURE(k);
        HeadChuteDesign d;
        REQUIRE_NOTHROW(d = evaluate_head_chute(s, design));
        REQUIRE(all_finite(d));
        missed +=
            !d.constraints.empty() && d.constraints.front().name.rfind("stream meets", 0) == 0;
      }
      // The sweep reaches the other end: some inputs it misses.
      CHECK(missed > 0);
    }
  }

  TEST_CASE("the evaluation is deterministic and safe on two threads") {
    const HeadChuteInput in = typical_with_adhesion();
    const HeadChuteDesign design = design_head_chute(in);
    HeadChuteInput k = in;
    k.load.V_b *= 0.95;
    k.load.mdot *= 1.05;
    const HeadChuteDesign a = evaluate_head_chute(k, design), b = evaluate_head_chute(k, design);
    const auto same = [](const HeadChuteDesign& x, const HeadChuteDesign& y) {
      if (x.constraints.size() != y.constraints.size() || x.status != y.status ||
          x.exit_speed != y.exit_speed || x.hood_entry_speed != y.hood_entry_speed ||
          x.spoon_entry_speed != y.spoon_entry_speed || x.max_pressure != y.max_pressure)
        return false;
      for (std::size_t i = 0; i < x.constraints.size(); ++i)
        if (x.constraints[i].name != y.constraints[i].name ||
            x.constraints[i].margin != y.constraints[i].margin)
          return false;
      return true;
    };
    CHECK(same(a, b));
    // Two threads, each evaluating the same chute under two inputs in turn: every result is the
    // serial one, bit for bit.
    HeadChuteInput other = in;
    other.load.V_b *= 1.02;
    const HeadChuteDesign serial_other = evaluate_head_chute(other, design);
    std::array<bool, 2> ok = {true, true};
    const auto work = [&](std::size_t t) {
      for (int i = 0; i < 20; ++i) {
        ok[t] = ok[t] && same(evaluate_head_chute(k, design), a) &&
                same(evaluate_head_chute(other, design), serial_other);
      }
    };
    std::thread t0(work, std::size_t{0}), t1(work, std::size_t{1});
    t0.join();
    t1.join();
    CHECK(ok[0]);
    CHECK(ok[1]);
  }

  TEST_CASE("a burden the pulley carries back: no discharge, as the design says") {
    const HeadChuteInput in = typical_with_adhesion();
    const HeadChuteDesign design = design_head_chute(in);
    HeadChuteInput glued = in;
    glued.pulley.sigma_hold = 1e6; // glued to the belt
    const HeadChuteDesign d = evaluate_head_chute(glued, design);
    CHECK(d.status == HeadChuteDesign::Status::no_discharge);
    CHECK(d.constraints.empty());
    CHECK(d.hood.radius == design.hood.radius); // the chute is still the built one
  }

  TEST_CASE("a chute and an input that disagree on the deflector are an input error") {
    const HeadChuteInput in = typical_with_adhesion();
    const HeadChuteDesign design = design_head_chute(in);
    try {
      (void)evaluate_head_chute(typical_plate(), design);
      FAIL("no InputError");
    } catch (const chute::InputError& e) {
      CHECK(e.key() == "design.impact_plate");
    }
    // And a sampled input the design itself would refuse is refused the same way.
    HeadChuteInput bad = in;
    bad.rho_s = -1.0;
    CHECK_THROWS_AS((void)evaluate_head_chute(bad, design), chute::InputError);
  }
}
