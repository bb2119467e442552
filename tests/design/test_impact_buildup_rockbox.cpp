#include "tests/support/rock_box_base.h"

#include "core/errors.h"
#include "design/buildup/build_up.h"
#include "design/impact/flow_round.h"
#include "design/impact/impact_plate.h"
#include "design/rock_box/rock_box.h"

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <tuple>
#include <vector>

using namespace chute::design;

namespace {
constexpr double deg = std::numbers::pi / 180.0;
constexpr double pi = std::numbers::pi;
constexpr double g = 9.81;

std::string key_of(auto&& f) {
  try {
    f();
  } catch (const chute::InputError& e) {
    return e.key();
  }
  return "no error";
}

FlowRoundInput stream_in() {
  FlowRoundInput in;
  in.mdot = 500.0; // kg/s
  in.rho_s = 2000.0;
  in.b_w = 1.0;
  in.v_p = 6.0;
  in.mu_f = 0.5;
  return in;
}

// Vertical stream from 2 m onto a 50 deg plate; a wet ore that sticks to the liner.
BuildUpInput build_up_base() {
  BuildUpInput in;
  in.mdot = 500.0;
  in.v_0 = 0.0;
  in.h_o = 2.0;
  in.beta_p = 50 * deg;
  in.rho_s = 2000.0;
  in.rho_bulk = 2000.0;
  in.tau_wa = LinearStrength{20000.0, 0.01};
  in.phi_w = 25 * deg;
  in.C_h = LinearStrength{0.0, 0.0};
  in.phi_t = 35 * deg;
  in.mu_w = std::tan(25 * deg);
  in.mu_int = std::tan(35 * deg);
  in.t_min = 0.005;
  in.dt_max = 0.05;
  in.H_max = 1.0;
  return in;
}

using chute::testing::rock_box_base;

// A straight path from (x0, y0) to (x1, y1) with speeds v0, v1.
std::vector<TrajectoryPoint> line(double x0, double y0, double x1, double y1, double v0 = 5.0,
                                  double v1 = 7.0) {
  return {{x0, y0, v0}, {x1, y1, v1}};
}
} // namespace

TEST_SUITE("design.impact") {

  TEST_CASE("2-D impact angles equal the 3-D construction for the in-plane cases") {
    const std::array<double, 5> alphas = {5, 25, 50, 70, 85};
    const std::array<double, 5> betas = {0, 15, 35, 55, 75};
    const std::array<double, 4> azimuths = {0, 37, -120, 200};
    int turned_down = 0;
    for (const double a : alphas)
      for (const double b : betas)
        for (const double ai : azimuths)
          for (const PlateFacing f : {PlateFacing::sloping_away, PlateFacing::facing}) {
            CAPTURE(a);
            CAPTURE(b);
            CAPTURE(ai);
            CAPTURE(name_of(f));
            const PlateOrientation plate{b * deg, ai * deg};
            double theta_a = f == PlateFacing::facing ? ai + 180 : ai;
            if (theta_a > 360)
              theta_a -= 360;
            theta_a *= deg;
            const ImpactGeometry geo = impact_geometry({a * deg, theta_a}, plate);
            const PlanarImpact pl = planar_impact(a * deg, b * deg, f);
            CHECK(geo.status == pl.status);
            CHECK(geo.turn == pl.turn);
            CHECK(geo.phi_imp == doctest::Approx(pl.phi_imp).epsilon(1e-12));
            if (pl.status != ImpactGeometryStatus::hits)
              continue;
            // In the plane, t-hat is +- the down-slope direction.
            const Vec3 down = plate_down_slope(plate);
            const double sign = pl.turn == TurnDirection::down_slope ? 1.0 : -1.0;
            CHECK(dot(geo.t_hat, down) == doctest::Approx(sign).epsilon(1e-12));
            if (f == PlateFacing::facing && a + b > 90)
              ++turned_down;
          }
    CHECK(turned_down > 0);
    // The closed forms themselves (§4.4).
    CHECK(planar_impact(60 * deg, 20 * deg, PlateFacing::sloping_away).phi_imp ==
          doctest::Approx(40 * deg));
    CHECK(planar_impact(60 * deg, 20 * deg, PlateFacing::facing).phi_imp ==
          doctest::Approx(80 * deg));
    const PlanarImpact down = planar_impact(60 * deg, 50 * deg, PlateFacing::facing);
    CHECK(down.phi_imp == doctest::Approx(70 * deg));
    CHECK(down.turn == TurnDirection::down_slope);
    // Boundaries (exact in the x-z plane): parallel stream misses, alpha_p + beta_p = 90 deg is a
    // normal impact.
    CHECK(planar_impact(40 * deg, 40 * deg, PlateFacing::sloping_away).status ==
          ImpactGeometryStatus::misses_plate);
    CHECK(impact_geometry({40 * deg, 0.0}, {40 * deg, 0.0}).status ==
          ImpactGeometryStatus::misses_plate);
    CHECK(planar_impact(90 * deg, 90 * deg, PlateFacing::facing).status ==
          ImpactGeometryStatus::misses_plate);
    CHECK(planar_impact(30 * deg, 60 * deg, PlateFacing::facing).status ==
          ImpactGeometryStatus::normal_impact);
    CHECK(impact_geometry({30 * deg, pi}, {60 * deg, 0.0}).status ==
          ImpactGeometryStatus::normal_impact);
  }

  TEST_CASE("3-D impact: d = -sin(phi_imp) n + cos(phi_imp) t-hat, normal impact and a miss") {
    const StreamDirection s{55 * deg, 20 * deg};
    const PlateOrientation p{30 * deg, 75 * deg};
    const ImpactGeometry geo = impact_geometry(s, p);
    REQUIRE(geo.status == ImpactGeometryStatus::hits);
    CHECK(std::sin(geo.phi_imp) == doctest::Approx(-geo.d_dot_n).epsilon(1e-14));
    CHECK(norm(geo.t_hat) == doctest::Approx(1.0).epsilon(1e-14));
    CHECK(dot(geo.t_hat, geo.n) == doctest::Approx(0.0).epsilon(1e-14));
    const double c = std::cos(geo.phi_imp), sn = std::sin(geo.phi_imp);
    CHECK(c * geo.t_hat.x - sn * geo.n.x == doctest::Approx(geo.d.x).epsilon(1e-14));
    CHECK(c * geo.t_hat.y - sn * geo.n.y == doctest::Approx(geo.d.y).epsilon(1e-14));
    CHECK(c * geo.t_hat.z - sn * geo.n.z == doctest::Approx(geo.d.z).epsilon(1e-14));

    ImpactPlateInput in;
    in.stream = s;
    in.plate = p;
    in.v_in = 8.0;
    in.mdot_in = 400.0;
    in.mu = 0.4;
    in.C_R = 0.9;
    const ImpactPlateResult r = impact_plate(in);
    CHECK(r.status == ImpactPlateStatus::slides);
    const double v_out = 0.9 * 8.0 * (c - 0.4 * sn);
    CHECK(r.exit.v_out == doctest::Approx(v_out).epsilon(1e-14));
    CHECK(r.velocity_out.z == doctest::Approx(v_out * geo.t_hat.z).epsilon(1e-14));
    CHECK(r.exit.mdot_out == 400.0);

    // Vertical stream on a horizontal plate: phi_imp = 90 deg, stalls, t-hat = down-slope.
    in.stream = {90 * deg, 0.0};
    in.plate = {0.0, 0.0};
    const ImpactPlateResult n = impact_plate(in);
    CHECK(n.geometry.status == ImpactGeometryStatus::normal_impact);
    CHECK(n.geometry.phi_imp == doctest::Approx(90 * deg));
    CHECK(n.status == ImpactPlateStatus::stalls);
    CHECK(n.exit.v_out == 0.0);
    CHECK(n.geometry.t_hat.x == doctest::Approx(1.0));

    // A stream running away from the plate misses it and carries on.
    in.stream = {-10 * deg, 0.0};
    in.plate = {20 * deg, 0.0};
    const ImpactPlateResult m = impact_plate(in);
    CHECK(m.status == ImpactPlateStatus::misses_plate);
    CHECK(m.exit.v_out == 8.0);
    CHECK(m.geometry.phi_imp == 0.0);

    // Deposition above the inflow is clipped and flagged.
    const ImpactExit clipped = impact_exit(5.0, 30 * deg, 0.5, 1.0, 10.0, 12.0);
    CHECK(clipped.mdot_out == 0.0);
    CHECK(clipped.mdot_out_clipped);
    CHECK(impact_exit(5.0, 30 * deg, 0.5, 1.0, 10.0, 4.0).mdot_out == 6.0);
  }

  TEST_CASE("v_out = 0 exactly when phi_imp + atan(mu) = 90 deg (Processing Magazine 2024)") {
    for (const double mu : {0.05, 0.1, 0.3, 0.5, 0.577, 0.7, 1.0, 1.5, 3.0, 10.0}) {
      CAPTURE(mu);
      const double phi_prime = std::atan(mu);
      const ImpactExit at = impact_exit(7.0, pi / 2 - phi_prime, mu);
      CHECK(at.status == ImpactExitStatus::stalls);
      CHECK(at.v_out == 0.0);
      CHECK(at.phi_prime == doctest::Approx(phi_prime));
      // Just below the stall angle it slides, with V2 = V1 cos(phi + phi') / cos(phi').
      const double phi = pi / 2 - phi_prime - 1e-4;
      const ImpactExit below = impact_exit(7.0, phi, mu);
      CHECK(below.status == ImpactExitStatus::slides);
      CHECK(below.v_out > 0.0);
      CHECK(below.v_out ==
            doctest::Approx(7.0 * std::cos(phi + phi_prime) / std::cos(phi_prime)).epsilon(1e-9));
      // Beyond it the stream stalls.
      CHECK(impact_exit(7.0, pi / 2 - phi_prime + 1e-4, mu).v_out == 0.0);
      // The two forms agree at a generic angle.
      const double phi_g = 0.5 * (pi / 2 - phi_prime);
      CHECK(
          impact_exit(7.0, phi_g, mu).v_out ==
          doctest::Approx(7.0 * std::cos(phi_g + phi_prime) / std::cos(phi_prime)).epsilon(1e-13));
    }
    // Glancing impact keeps the speed; C_R scales it.
    CHECK(impact_exit(7.0, 0.0, 0.5).v_out == 7.0);
    CHECK(impact_exit(7.0, 0.0, 0.5, 0.8).v_out == doctest::Approx(5.6));
  }
}

TEST_SUITE("design.impact.flow_round") {

  TEST_CASE("concave closed form: energy at mu = 0, and it solves the ODE") {
    const double R = 0.4, v0 = 3.0;
    for (const double th0 : {-40 * deg, 0.0, 30 * deg}) {
      for (const double th : {th0 + 10 * deg, th0 + 60 * deg, th0 + 120 * deg}) {
        CHECK(concave_turn_v2(v0, th0, th, 0.0, R, g) ==
              doctest::Approx(v0 * v0 + 2 * g * R * (std::sin(th) - std::sin(th0))).epsilon(1e-13));
        // v dv/dtheta = g R (cos theta - mu sin theta) - mu v^2, central difference.
        const double mu = 0.45, d = 1e-5;
        const double w = concave_turn_v2(v0, th0, th, mu, R, g);
        const double dw = (concave_turn_v2(v0, th0, th + d, mu, R, g) -
                           concave_turn_v2(v0, th0, th - d, mu, R, g)) /
                          (2 * d);
        CHECK(0.5 * dw ==
              doctest::Approx(g * R * (std::cos(th) - mu * std::sin(th)) - mu * w).epsilon(1e-7));
      }
      CHECK(concave_turn_v2(v0, th0, th0, 0.7, R, g) == doctest::Approx(v0 * v0));
    }
  }

  TEST_CASE("flow-round at mu = 0 conserves energy, including the mirror image") {
    FlowRoundInput in = stream_in();
    in.mu_f = 0.0;
    in.R_OZ = 0.3;
    // Plate sloping away: theta from 90 - alpha_p to 90 - beta_p.
    const FlowRoundResult away = flow_round(in, 70 * deg, 20 * deg, PlateFacing::sloping_away);
    REQUIRE(away.status == FlowRoundStatus::exits);
    CHECK(!away.turned_down);
    CHECK(away.theta_0 == doctest::Approx(20 * deg));
    CHECK(away.theta_1 == doctest::Approx(70 * deg));
    CHECK(*away.v_a * *away.v_a ==
          doctest::Approx(36.0 + 2 * g * 0.3 * (std::sin(70 * deg) - std::sin(20 * deg))));
    // Facing, alpha_p + beta_p > 90 deg: turned down, theta_0 = alpha_p - 90 deg < 0.
    const FlowRoundResult down = flow_round(in, 70 * deg, 40 * deg, PlateFacing::facing);
    REQUIRE(down.status == FlowRoundStatus::exits);
    CHECK(down.turned_down);
    CHECK(down.phi_imp == doctest::Approx(70 * deg));
    CHECK(down.theta_0 == doctest::Approx(-20 * deg));
    CHECK(down.theta_1 == doctest::Approx(50 * deg));
    CHECK(*down.v_a * *down.v_a ==
          doctest::Approx(36.0 + 2 * g * 0.3 * (std::sin(50 * deg) - std::sin(-20 * deg))));
    // The literal theta_0 = 90 deg - alpha_p would give a different (wrong) exit speed.
    const double literal = concave_turn_v2(6.0, 20 * deg, 90 * deg, 0.0, 0.3, g);
    CHECK(std::abs(literal - *down.v_a * *down.v_a) > 0.1);
    // Facing, alpha_p + beta_p < 90 deg: turned up the plate, theta_1 = 90 deg + beta_p.
    const FlowRoundResult up = flow_round(in, 50 * deg, 20 * deg, PlateFacing::facing);
    CHECK(!up.turned_down);
    CHECK(up.theta_1 == doctest::Approx(110 * deg));
  }

  TEST_CASE("flow-round tends to the gravity-free limit for v_p^2 >> g R_OZ") {
    FlowRoundInput in = stream_in();
    double previous_error = 1.0;
    for (const double R : {1.0, 0.1, 0.01, 0.001, 1e-4, 1e-5, 1e-6}) {
      in.R_OZ = R;
      for (const auto& [a, b, f] : {std::tuple{70 * deg, 20 * deg, PlateFacing::sloping_away},
                                    std::tuple{70 * deg, 40 * deg, PlateFacing::facing}}) {
        const FlowRoundResult r = flow_round(in, a, b, f);
        REQUIRE(r.status == FlowRoundStatus::exits);
        CHECK(r.v_a_gravity_free == doctest::Approx(6.0 * std::exp(-0.5 * r.phi_imp)));
        const double err = std::abs(*r.v_a / r.v_a_gravity_free - 1.0);
        // |v^2 - v_gf^2| <= A (|F(theta)| + |F(theta_0)|) <= 3.2 g R at mu = 0.5.
        CHECK(err < 2.0 * g * R / (r.v_a_gravity_free * r.v_a_gravity_free));
        if (f == PlateFacing::sloping_away) {
          CHECK(err < previous_error);
          previous_error = err;
        }
      }
    }
    CHECK(previous_error < 1e-5);
    // 3-D: gravity-free model with phi_imp from the 3-D construction.
    const FlowRoundResult r3 =
        flow_round(in, StreamDirection{60 * deg, 10 * deg}, PlateOrientation{25 * deg, 80 * deg});
    REQUIRE(r3.status == FlowRoundStatus::exits);
    CHECK(r3.model == FlowRoundModel::gravity_free);
    CHECK(*r3.v_a == doctest::Approx(6.0 * std::exp(-0.5 * r3.phi_imp)).epsilon(1e-14));
    const ImpactGeometry geo = impact_geometry({60 * deg, 10 * deg}, {25 * deg, 80 * deg});
    CHECK(r3.phi_imp == geo.phi_imp);
  }

  TEST_CASE("flow-round entry and exit sections, default R_OZ = h_p, pressure along the turn") {
    FlowRoundInput in = stream_in();
    in.stations = 11;
    const FlowRoundResult r = flow_round(in, 80 * deg, 30 * deg, PlateFacing::sloping_away);
    REQUIRE(r.status == FlowRoundStatus::exits);
    CHECK(r.A_p == doctest::Approx(500.0 / (2000.0 * 6.0)));
    CHECK(r.h_p == doctest::Approx(r.A_p / 1.0));
    CHECK(r.R_OZ == r.h_p);
    CHECK(*r.A_a == doctest::Approx(500.0 / (2000.0 * *r.v_a)));
    CHECK(*r.h_a == doctest::Approx(*r.A_a));
    REQUIRE(r.profile.size() == 11);
    CHECK(r.profile.front().v == doctest::Approx(6.0));
    CHECK(r.profile.back().phi_f == doctest::Approx(50 * deg));
    CHECK(r.profile.back().v == doctest::Approx(*r.v_a));
    for (const FlowRoundStation& s : r.profile)
      CHECK(s.p == doctest::Approx(2000.0 * s.h * (g * std::sin(s.theta) + s.v * s.v / r.R_OZ)));
  }

  TEST_CASE("flow-round and impact models are both reported: flow-round exits faster") {
    FlowRoundInput in = stream_in();
    for (const double mu : {0.0, 0.2, 0.5, 0.9})
      for (const double phi : {10.0, 30.0, 50.0, 70.0, 89.0}) {
        in.mu_f = mu;
        const FlowRoundResult r =
            flow_round(in, StreamDirection{phi * deg, 0.0}, PlateOrientation{0.0, 0.0});
        REQUIRE(r.status == FlowRoundStatus::exits);
        const ImpactExit ref = impact_exit(6.0, r.phi_imp, mu);
        CHECK(r.impact.v_out == doctest::Approx(ref.v_out));
        CHECK(r.impact.status == ref.status);
        CHECK(*r.v_a > r.impact.v_out);
      }
  }

  TEST_CASE("flow-round statuses: stall, separation, misses, no stream") {
    FlowRoundInput in = stream_in();
    in.R_OZ = 1.0;
    in.v_p = 0.5;
    in.mu_f = 1.5;
    const FlowRoundResult stall = flow_round(in, 60 * deg, 0.0, PlateFacing::sloping_away);
    CHECK(stall.status == FlowRoundStatus::stalls);
    CHECK(*stall.v_a == 0.0);
    REQUIRE(stall.phi_f_end);
    CHECK(*stall.phi_f_end > 0.0);
    CHECK(*stall.phi_f_end < 60 * deg);
    CHECK(concave_turn_v2(0.5, stall.theta_0, stall.theta_0 + *stall.phi_f_end, 1.5, 1.0, g) ==
          doctest::Approx(0.0).epsilon(1e-9));
    CHECK(!stall.A_a);
    for (const FlowRoundStation& s : stall.profile)
      CHECK(std::isfinite(s.h));

    // Mirror image: gravity pulls a slow stream off the turn at entry (g sin theta_0 < 0).
    in.v_p = 1.0;
    in.mu_f = 0.3;
    const FlowRoundResult off = flow_round(in, 80 * deg, 40 * deg, PlateFacing::facing);
    CHECK(off.status == FlowRoundStatus::separates);
    CHECK(*off.phi_f_end == 0.0);
    CHECK(!off.v_a);

    CHECK(flow_round(in, 30 * deg, 40 * deg, PlateFacing::sloping_away).status ==
          FlowRoundStatus::misses_plate);
    in.mdot = 0.0;
    const FlowRoundResult none = flow_round(in, 60 * deg, 10 * deg, PlateFacing::sloping_away);
    CHECK(none.status == FlowRoundStatus::no_stream);
    CHECK(!none.v_a);
  }
}

TEST_SUITE("design.buildup") {

  TEST_CASE("cohesionless material on material stops after the first layer") {
    const BuildUpInput in = build_up_base();
    const BuildUpResult r = build_up(in);
    CHECK(r.status == BuildUpStatus::stops_at_h_crit);
    REQUIRE(r.history.size() == 1);
    const BuildUpIncrement& first = r.history.front();
    // The liner layer: v = sqrt(2 g h_o), p = rho_s v^2 sin^2(40 deg), dh = dt_max / cos(50 deg).
    CHECK(first.v == doctest::Approx(std::sqrt(2 * g * 2.0)));
    CHECK(first.phi_imp == doctest::Approx(40 * deg));
    CHECK(first.p == doctest::Approx(2000.0 * 2 * g * 2.0 * std::pow(std::sin(40 * deg), 2)));
    CHECK(first.strength == doctest::Approx(20000.0 + 0.01 * first.p));
    CHECK(first.bond.status == BondDepthStatus::bonded);
    CHECK(first.dh == doctest::Approx(0.05 / std::cos(50 * deg)));
    CHECK(first.v_out ==
          doctest::Approx(first.v * (std::cos(40 * deg) - in.mu_w * std::sin(40 * deg))));
    REQUIRE(r.h_crit);
    CHECK(*r.h_crit == doctest::Approx(first.dh));
    CHECK(r.H_b == *r.h_crit);
    REQUIRE(r.final_layer);
    CHECK(r.final_layer->i == 1);
    CHECK(r.final_layer->t_b <= in.t_min);
    CHECK(
        r.final_layer->v_out ==
        doctest::Approx(r.final_layer->v * (std::cos(40 * deg) - in.mu_int * std::sin(40 * deg))));
    CHECK(r.mdot_out == 500.0);

    // A clean liner that sheds the first layer never builds up: h_crit = 0.
    BuildUpInput clean = build_up_base();
    clean.tau_wa = LinearStrength{200.0, 0.0};
    const BuildUpResult c = build_up(clean);
    CHECK(c.status == BuildUpStatus::stops_at_h_crit);
    CHECK(c.history.empty());
    CHECK(*c.h_crit == 0.0);
  }

  TEST_CASE("high cohesion blocks: by the clearance, or at zero drop height") {
    BuildUpInput in = build_up_base();
    in.C_h = LinearStrength{20000.0, 0.0};
    const BuildUpResult r = build_up(in);
    CHECK(r.status == BuildUpStatus::blocked_by_clearance);
    const double dh = 0.05 / std::cos(50 * deg);
    CHECK(r.history.size() == static_cast<std::size_t>(std::ceil(1.0 / dh)));
    CHECK(r.H_b >= in.H_max);
    CHECK(!r.h_crit);
    double H = 0.0;
    for (const BuildUpIncrement& inc : r.history) {
      CHECK(inc.h == doctest::Approx(in.h_o - H));
      H += inc.dh;
      CHECK(inc.h_i == doctest::Approx(H));
    }
    in.H_max = 5.0; // more than the drop height
    const BuildUpResult z = build_up(in);
    CHECK(z.status == BuildUpStatus::blocked_drop_height_zero);
    CHECK(z.H_b >= in.h_o);
    CHECK(!z.final_layer);
  }

  TEST_CASE("consolidation-dependent cohesion stops where t_b(h) falls to t_min") {
    BuildUpInput in = build_up_base();
    const double k = 0.05;
    in.C_h = LinearStrength{0.0, k};
    in.H_max = 3.0;
    const BuildUpResult r = build_up(in);
    REQUIRE(r.status == BuildUpStatus::stops_at_h_crit);
    // Material on material with mu_int = tan(phi_t): N = C_h = k p, t_b = k p / D, p = rho_s 2 g
    // h sin^2(phi_imp), D = rho g sin(theta - phi_t) / cos(phi_t): t_b = t_min at h*.
    const double D = 2000.0 * g * std::sin(15 * deg) / std::cos(35 * deg);
    const double h_star = in.t_min * D / (k * 2000.0 * 2 * g * std::pow(std::sin(40 * deg), 2));
    REQUIRE(r.final_layer);
    CHECK(r.final_layer->h <= h_star * (1 + 1e-9));
    CHECK(r.history.back().h > h_star);
    for (std::size_t i = 1; i < r.history.size(); ++i)
      CHECK(r.history[i].t_b == doctest::Approx(k * r.history[i].p / D).epsilon(1e-10));
    // t_min = 0: the deposit creeps toward h_crit in ever smaller steps.
    in.t_min = 0.0;
    in.max_increments = 200;
    const BuildUpResult creep = build_up(in);
    CHECK(creep.status == BuildUpStatus::increment_limit);
    CHECK(creep.history.size() == 200);
  }

  TEST_CASE("build-up: unlimited on a flat surface, misses, up-slope shear on a facing plate") {
    BuildUpInput in = build_up_base();
    in.beta_p = 10 * deg; // flatter than phi_w and phi_t: t_b = infinity
    const BuildUpResult r = build_up(in);
    CHECK(r.status == BuildUpStatus::unlimited);
    for (const BuildUpIncrement& inc : r.history) {
      CHECK(inc.bond.status == BondDepthStatus::accumulates);
      CHECK(inc.dh == doctest::Approx(0.05 / std::cos(10 * deg)));
    }
    CHECK(r.H_b >= 1.0);

    in = build_up_base();
    in.alpha_p = 30 * deg; // a stream falling at 30 deg cannot reach a 50 deg plate sloping away
    CHECK(build_up(in).status == BuildUpStatus::misses_surface);

    in.alpha_p = 20 * deg;
    in.facing = PlateFacing::facing; // turned up the plate: the shear acts up-slope
    const BuildUpResult up = build_up(in);
    REQUIRE(up.final_layer);
    CHECK(up.final_layer->tau_s < 0.0);
    CHECK((up.history.empty() || up.history.front().tau_s < 0.0));
  }

  TEST_CASE("build-up rejects theta >= 90 deg and bad strengths") {
    BuildUpInput in = build_up_base();
    in.beta_p = 90 * deg;
    CHECK(key_of([&] { build_up(in); }) == "build_up.beta_p");
    in.beta_p = 60 * deg;
    in.beta_o = 35 * deg;
    CHECK(key_of([&] { build_up(in); }) == "build_up.beta_o");
    in = build_up_base();
    in.tau_wa = LinearStrength{-100.0, 0.0};
    CHECK(key_of([&] { build_up(in); }) == "build_up.tau_wa");
    in = build_up_base();
    in.C_h = nullptr;
    CHECK(key_of([&] { build_up(in); }) == "build_up.C_h");
    in = build_up_base();
    in.dt_max = 0.0;
    CHECK(key_of([&] { build_up(in); }) == "build_up.dt_max");
    try {
      in = build_up_base();
      in.beta_p = 95 * deg;
      build_up(in);
      FAIL("no error");
    } catch (const chute::InputError& e) {
      CHECK(std::string(e.detail()).find("= 95 deg is out of range (expected") == 0);
    }
  }
}

TEST_SUITE("design.rock_box") {

  TEST_CASE("static zone width closed form") {
    const double t = std::tan(35 * deg);
    const StaticZone h = static_zone(1.0, 0.3, 1.0, 35 * deg);
    CHECK(h.limit == StaticZoneLimit::height);
    CHECK(h.W_s == doctest::Approx(0.7 / t));
    CHECK(h.y_back() == doctest::Approx(1.0));
    const StaticZone w = static_zone(1.0, 0.3, 2.0, 35 * deg);
    CHECK(w.limit == StaticZoneLimit::back_wall);
    CHECK(w.W_s == 1.0);
    CHECK(w.y(0.5) == doctest::Approx(0.3 + 0.5 * t));
    CHECK(static_zone(1.0, 0.3, 0.3, 35 * deg).limit == StaticZoneLimit::no_room);
    CHECK(static_zone(0.0, 0.3, 2.0, 35 * deg).W_s == 0.0);
  }

  TEST_CASE("impact point on a straight-line trajectory by hand calculation") {
    const StaticZone z = static_zone(1.0, 0.3, 2.0, 35 * deg);
    const double t = std::tan(35 * deg);
    // y = 1.5 - x from (-0.5, 2) to (1.5, 0): 1.5 - x = 0.3 + x tan(gamma_s).
    const double x_hand = 1.2 / (1.0 + t);
    const auto path = line(-0.5, 2.0, 1.5, 0.0, 5.0, 7.0);
    const RockBoxImpactPoint p = find_impact_point(z, path, 0.05);
    CHECK(p.status == ImpactPointStatus::on_static_surface);
    CHECK(p.x == doctest::Approx(x_hand).epsilon(1e-14));
    CHECK(p.y == doctest::Approx(0.3 + x_hand * t).epsilon(1e-14));
    CHECK(p.alpha_p == doctest::Approx(45 * deg));
    CHECK(p.toward_back_wall);
    CHECK(p.v == doctest::Approx(5.0 + 2.0 * (x_hand + 0.5) / 2.0));
    // The same path as y(x), speed by energy conservation.
    ExplicitTrajectory e;
    e.y = [](double x) { return 1.5 - x; };
    e.x_start = -0.5;
    e.x_end = 1.5;
    e.v_start = 5.0;
    const RockBoxImpactPoint q = find_impact_point(z, e, 0.05);
    CHECK(q.status == ImpactPointStatus::on_static_surface);
    CHECK(q.x == doctest::Approx(x_hand).epsilon(1e-12));
    CHECK(q.alpha_p == doctest::Approx(45 * deg).epsilon(1e-9));
    CHECK(q.v == doctest::Approx(std::sqrt(25.0 + 2 * g * (2.0 - q.y))));
    // Close to the back wall: beyond the margin; over the box: misses; in front of the lip, below
    // the crest: misses.
    CHECK(find_impact_point(z, line(0.0, 1.95, 2.0, -0.05), 0.05).status ==
          ImpactPointStatus::beyond_margin);
    CHECK(find_impact_point(z, line(0.0, 3.0, 3.0, 2.0), 0.05).status == ImpactPointStatus::misses);
    CHECK(find_impact_point(z, line(-1.0, 0.5, 0.5, -1.0), 0.05).status ==
          ImpactPointStatus::misses);
  }

  TEST_CASE("rock box sizing: impact with mu_int, flow to the lip, self-draining flag") {
    RockBoxInput in = rock_box_base();
    // A vertical stream onto the static surface: facing, 90 + 35 > 90 deg, turned down toward the
    // lip at phi_imp = 55 deg.
    const double t = std::tan(35 * deg);
    const double y_imp = 0.3 + 0.2 * t;
    const std::vector<TrajectoryPoint> path{{0.2, y_imp + 1.0, 6.0}, {0.2, y_imp - 0.5, 6.0}};
    const RockBoxResult r = rock_box(in, path);
    REQUIRE(r.impact_point.status == ImpactPointStatus::on_static_surface);
    CHECK(r.impact_point.x == doctest::Approx(0.2).epsilon(1e-12));
    CHECK(r.impact_point.alpha_p == doctest::Approx(90 * deg));
    CHECK(r.impact.phi_imp == doctest::Approx(55 * deg));
    CHECK(r.impact.turn == TurnDirection::down_slope);
    const double v_out = 6.0 * (std::cos(55 * deg) - 0.6 * std::sin(55 * deg));
    REQUIRE(v_out > 0.0);
    CHECK(r.exit.v_out == doctest::Approx(v_out));
    const double L = 0.2 / std::cos(35 * deg);
    CHECK(r.flow_length == doctest::Approx(L));
    const double v_lip =
        std::sqrt(v_out * v_out + 2 * g * L * (std::sin(35 * deg) - 0.6 * std::cos(35 * deg)));
    CHECK(r.v_lip == doctest::Approx(v_lip));
    // The layer accelerates, so its consistent depth is the one at the lip.
    const double h_d = 500.0 / (2000.0 * 1.0 * v_lip);
    CHECK(*r.h_d == doctest::Approx(h_d));
    CHECK(r.self_draining); // 35 deg > atan(0.6) = 31 deg
    CHECK(r.drain_angle == doctest::Approx(std::atan(0.6)));
    CHECK(r.gamma_d == doctest::Approx(std::atan(0.6)));
    CHECK(r.W_d == doctest::Approx(0.2));
    // Highest where the layer starts (the impact): y_s(0.2) + h_d / cos gamma_s.
    CHECK(*r.top_of_dynamic_layer == doctest::Approx(0.3 + 0.2 * t + h_d / std::cos(35 * deg)));
    CHECK(r.recommendation == RockBoxRecommendation::suitable);

    // More friction than the static surface carries: not self-draining (run build_up). For a
    // stream turned down the surface the impact then stalls too (phi_imp >= 90 deg - gamma_s).
    in.mu_int = 0.8;
    const RockBoxResult nd = rock_box(in, path);
    CHECK(!nd.self_draining);
    CHECK(nd.exit.status == ImpactExitStatus::stalls);
    CHECK(!nd.h_d);
    CHECK(nd.recommendation == RockBoxRecommendation::not_self_draining);
    in.wet_sticky = true;
    CHECK(rock_box(in, path).recommendation == RockBoxRecommendation::wrong_choice_for_wet_sticky);

    // Adhesion between the zones adds tau_a / (rho_s g h_d cos gamma_s) to mu_int.
    in = rock_box_base();
    in.tau_a = 200.0;
    const RockBoxResult ad = rock_box(in, path);
    CHECK(ad.mu_eff == doctest::Approx(0.6 + 200.0 / (2000.0 * g * *ad.h_d * std::cos(35 * deg))));
    CHECK(ad.self_draining == (35 * deg > std::atan(ad.mu_eff)));

    // Clearance.
    in = rock_box_base();
    in.H_clear = 0.3 + 0.2 * t + 0.5 * h_d / std::cos(35 * deg);
    CHECK(rock_box(in, path).recommendation == RockBoxRecommendation::overfills_clearance);
    in.wet_sticky = true;
    CHECK(rock_box(in, path).recommendation == RockBoxRecommendation::wrong_choice_for_wet_sticky);

    // A trajectory that flies over the box.
    in = rock_box_base();
    CHECK(rock_box(in, line(0.0, 3.0, 3.0, 2.0)).recommendation ==
          RockBoxRecommendation::trajectory_misses_static_zone);
    in.margin = 0.9;
    CHECK(rock_box(in, path).recommendation ==
          RockBoxRecommendation::trajectory_misses_static_zone);
  }

  TEST_CASE("rock box: a shallow stream is turned up the static surface and returns") {
    RockBoxInput in = rock_box_base();
    in.gamma_s = 20 * deg;
    in.mu_int = 0.3;
    const double ta = std::tan(30 * deg), t = std::tan(20 * deg);
    const auto path = line(-0.5, 1.0 + 0.5 * ta, 2.0, 1.0 - 2.0 * ta, 6.0, 6.0); // 30 deg
    const RockBoxResult r = rock_box(in, path);
    CHECK(r.impact_point.x == doctest::Approx(0.7 / (ta + t)).epsilon(1e-13));
    CHECK(r.impact.turn == TurnDirection::up_slope); // 30 + 20 < 90 deg
    CHECK(r.impact.phi_imp == doctest::Approx(50 * deg));
    const double v_out = 6.0 * (std::cos(50 * deg) - 0.3 * std::sin(50 * deg));
    CHECK(r.exit.v_out == doctest::Approx(v_out));
    // The climb s_up = v_out^2 / (2 g (sin + mu cos)) overshoots the static zone: it returns
    // from the back wall, from rest.
    const double s_up = v_out * v_out / (2 * g * (std::sin(20 * deg) + 0.3 * std::cos(20 * deg)));
    REQUIRE(r.impact_point.x + s_up * std::cos(20 * deg) > 1.0);
    CHECK(r.climbs_to_back_wall);
    CHECK(r.flow_start_x == 1.0);
    const double L = 1.0 / std::cos(20 * deg);
    CHECK(r.v_lip ==
          doctest::Approx(std::sqrt(2 * g * L * (std::sin(20 * deg) - 0.3 * std::cos(20 * deg)))));
    CHECK(r.recommendation == RockBoxRecommendation::suitable);

    // mu_int = 0.5 > tan(20 deg): the impact still slides (50 + 26.6 < 90 deg), but the layer
    // stops on the static surface.
    in.mu_int = 0.5;
    const RockBoxResult nd = rock_box(in, path);
    CHECK(nd.exit.v_out > 0.0);
    CHECK(!nd.climbs_to_back_wall);
    const double v2 = nd.exit.v_out;
    const double s2 = v2 * v2 / (2 * g * (std::sin(20 * deg) + 0.5 * std::cos(20 * deg)));
    CHECK(nd.flow_start_x == doctest::Approx(nd.impact_point.x + s2 * std::cos(20 * deg)));
    CHECK(nd.lip_status == LipFlowStatus::stalls);
    CHECK(*nd.s_stop == 0.0);
    CHECK(!nd.self_draining);
    CHECK(nd.recommendation == RockBoxRecommendation::not_self_draining);
  }

  TEST_CASE("bad input throws InputError naming the key") {
    FlowRoundInput f = stream_in();
    f.R_OZ = 0.0;
    CHECK(key_of([&] { flow_round(f, 60 * deg, 10 * deg, PlateFacing::sloping_away); }) ==
          "flow_round.R_OZ");
    f.R_OZ = -1.0;
    CHECK(key_of([&] {
            flow_round(f, StreamDirection{60 * deg, 0.0}, PlateOrientation{});
          }) == "flow_round.R_OZ");
    f = stream_in();
    f.b_w = -1.0;
    CHECK(key_of([&] { flow_round(f, 60 * deg, 10 * deg, PlateFacing::sloping_away); }) ==
          "flow_round.b_w");
    CHECK(key_of([] { concave_turn_v2(1.0, 0.0, 1.0, 0.2, 0.0, g); }) == "R");

    RockBoxInput r = rock_box_base();
    const auto path = line(-0.5, 2.0, 1.5, 0.0);
    r.gamma_s = 90 * deg;
    CHECK(key_of([&] { rock_box(r, path); }) == "rock_box.gamma_s");
    r.gamma_s = 0.0;
    CHECK(key_of([&] { rock_box(r, path); }) == "rock_box.gamma_s");
    r.gamma_s = -5 * deg;
    CHECK(key_of([&] { static_zone(1.0, 0.3, 2.0, r.gamma_s); }) == "rock_box.gamma_s");
    r = rock_box_base();
    r.W_rb = -0.1;
    CHECK(key_of([&] { rock_box(r, path); }) == "rock_box.W_rb");
    r = rock_box_base();
    r.b_w = -1.0;
    CHECK(key_of([&] { rock_box(r, path); }) == "rock_box.b_w");
    r = rock_box_base();
    r.W_d = -0.2;
    CHECK(key_of([&] { rock_box(r, path); }) == "rock_box.W_d");
    r = rock_box_base();
    r.margin = -0.01;
    CHECK(key_of([&] { rock_box(r, path); }) == "rock_box.margin");
    r = rock_box_base();
    r.h_s = -0.3;
    CHECK(key_of([&] { rock_box(r, path); }) == "rock_box.h_s");
    r = rock_box_base();
    const std::vector<TrajectoryPoint> one{{0.0, 1.0, 3.0}};
    CHECK(key_of([&] { rock_box(r, one); }) == "rock_box.trajectory");
    const std::vector<TrajectoryPoint> neg{{0.0, 1.0, 3.0}, {1.0, 0.0, -3.0}};
    CHECK(key_of([&] { rock_box(r, neg); }) == "rock_box.trajectory[1].v");

    ImpactPlateInput ip;
    ip.v_in = 3.0;
    ip.plate.beta_p = 95 * deg;
    CHECK(key_of([&] { impact_plate(ip); }) == "impact.beta_p");
    ip.plate.beta_p = 30 * deg;
    ip.C_R = 1.2;
    CHECK(key_of([&] { impact_plate(ip); }) == "impact.C_R");
    CHECK(key_of([] { impact_exit(3.0, 95 * deg, 0.3); }) == "phi_imp");
    CHECK(key_of([] { impact_exit(3.0, 45 * deg, -0.3); }) == "mu");
    try {
      r = rock_box_base();
      r.gamma_s = 90 * deg;
      rock_box(r, path);
    } catch (const chute::InputError& e) {
      CHECK(e.detail() == "= 90 deg is out of range (expected 0 deg < angle < 90 deg)");
    }
  }

  TEST_CASE("random valid inputs never produce NaN") {
    std::mt19937 rng(20240611);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    for (int n = 0; n < 300; ++n) {
      const double a = (-60 + 150 * U(rng)) * deg, b = 90 * U(rng) * deg;
      const PlateFacing f = U(rng) < 0.5 ? PlateFacing::facing : PlateFacing::sloping_away;
      FlowRoundInput in = stream_in();
      in.v_p = 0.2 + 10 * U(rng);
      in.mu_f = 2 * U(rng);
      if (U(rng) < 0.5)
        in.R_OZ = 0.01 + 2 * U(rng);
      const FlowRoundResult r = flow_round(in, a, b, f);
      CHECK(std::isfinite(r.phi_imp));
      if (r.v_a)
        CHECK(std::isfinite(*r.v_a));
      for (const FlowRoundStation& s : r.profile)
        CHECK((std::isfinite(s.p) && std::isfinite(s.h) && std::isfinite(s.v)));
      ImpactPlateInput ip;
      ip.stream = {a, 360 * U(rng) * deg};
      ip.plate = {b, 360 * U(rng) * deg};
      ip.v_in = 10 * U(rng);
      ip.mu = 2 * U(rng);
      const ImpactPlateResult pr = impact_plate(ip);
      CHECK((std::isfinite(pr.exit.v_out) && std::isfinite(pr.velocity_out.x) &&
             std::isfinite(pr.geometry.phi_imp)));

      BuildUpInput bu = build_up_base();
      bu.beta_p = 85 * U(rng) * deg;
      bu.tau_wa = LinearStrength{30000 * U(rng), 0.05 * U(rng)};
      bu.C_h = LinearStrength{5000 * U(rng), 0.05 * U(rng)};
      bu.v_0 = 3 * U(rng);
      const BuildUpResult br = build_up(bu);
      CHECK(std::isfinite(br.H_b));
      for (const BuildUpIncrement& inc : br.history)
        CHECK((std::isfinite(inc.dh) && std::isfinite(inc.p) && std::isfinite(inc.v_out)));

      RockBoxInput rb = rock_box_base();
      rb.gamma_s = (5 + 80 * U(rng)) * deg;
      rb.mu_int = 1.5 * U(rng);
      rb.tau_a = 500 * U(rng);
      const double slope = std::tan((10 + 79 * U(rng)) * deg);
      const RockBoxResult rr = rock_box(rb, line(-0.5, 2.0, 2.0, 2.0 - 2.5 * slope));
      CHECK((std::isfinite(rr.v_lip) && std::isfinite(rr.mu_eff) && std::isfinite(rr.flow_length)));
      CHECK((std::isfinite(rr.lip_capacity) && std::isfinite(rr.lip_room)));
      if (rr.h_d)
        CHECK((std::isfinite(*rr.h_d) && *rr.h_d > 0.0 && std::isfinite(*rr.top_of_dynamic_layer)));
      // A consistent layer satisfies its flow relation at the solution.
      if (rr.layer.status == DynamicLayerStatus::consistent)
        CHECK(rr.layer.residual <= 1e-9 * (1.0 + rr.v_lip * rr.v_lip));
    }
  }
}
