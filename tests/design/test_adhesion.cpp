#include "core/errors.h"
#include "design/adhesion/bond_depth.h"
#include "design/adhesion/calibration.h"
#include "design/adhesion/carry_back.h"
#include "design/adhesion/critical_angle.h"
#include "design/adhesion/verdict.h"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

using namespace chute::design;

namespace {
constexpr double deg = std::numbers::pi / 180.0;
constexpr double pi = std::numbers::pi;
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double g = 9.81;

// A wet ore on a ceramic liner: rho = 2000 kg/m^3, phi_w = 25 deg, tau_wa = 150 Pa, sigma_WA =
// 400 Pa (so sigma_cut,w = tau_wa / tan phi_w = 321.7 Pa governs), d50 = 5 mm.
AdhesionProperties ore() {
  AdhesionProperties p;
  p.rho = 2000.0;
  p.phi_w = 25 * deg;
  p.tau_wa = 150.0;
  p.sigma_cut_w = wall_tension_cutoff(400.0, p.tau_wa, p.phi_w);
  p.bulk = YieldLocus::linear(300.0, 35 * deg);
  p.sigma_cut_b = 600.0;
  p.t_min = 0.005;
  return p;
}

std::string key_of(auto&& f) {
  try {
    f();
  } catch (const chute::InputError& e) {
    return e.key();
  }
  return "no error";
}

// Brute-force window edges: first and last grid angle in [0, 90 deg] with Psi >= Q.
std::pair<double, double> scan_window(double Q, double mu, double phi_w, int n) {
  double lo = -1.0, hi = -1.0;
  for (int i = 0; i <= n; ++i) {
    const double phi = (pi / 2) * i / n;
    if (psi(phi, mu, phi_w) >= Q) {
      if (lo < 0.0)
        lo = phi;
      hi = phi;
    }
  }
  return {lo, hi};
}
} // namespace

TEST_SUITE("design.adhesion") {

  // ---- §2.2 tractions ----

  TEST_CASE("sliding stream traction: planar, concave, convex, lift-off and up-slope") {
    const double rho_s = 2100, h = 0.05, v = 6.0, th = 40 * deg, mu = 0.7;
    const auto flat = sliding_stream_traction(rho_s, h, v, inf, th, mu, 0.0, g);
    CHECK(flat.p_s == doctest::Approx(rho_s * h * g * std::cos(th)).epsilon(1e-14));
    CHECK(flat.tau_s == doctest::Approx(mu * flat.p_s).epsilon(1e-14));
    const auto concave = sliding_stream_traction(rho_s, h, v, 2.0, th, mu, 50.0, g);
    CHECK(concave.p_s == doctest::Approx(rho_s * h * (g * std::cos(th) + v * v / 2.0)));
    CHECK(concave.tau_s == doctest::Approx(50.0 + mu * concave.p_s));
    // A convex surface tighter than v^2 / (g cos theta) throws the stream off: no traction.
    const auto off = sliding_stream_traction(rho_s, h, v, -2.0, th, mu, 50.0, g);
    CHECK(off.p_s == 0.0);
    CHECK(off.tau_s == 0.0);
    // On an overhang a planar stream has left the surface too (p_s clipped at 0).
    CHECK(sliding_stream_traction(rho_s, h, v, inf, 120 * deg, mu, 0.0, g).p_s == 0.0);
    // A stream moving up the surface drags the deposit up-slope.
    const auto up = sliding_stream_traction(rho_s, h, -v, inf, th, mu, 0.0, g);
    CHECK(up.tau_s == doctest::Approx(-flat.tau_s));
  }

  TEST_CASE("impact traction: glancing and stall branches") {
    const double rho_s = 2000, v = 5, mu = 0.6;
    const auto glancing = impact_traction(rho_s, v, 20 * deg, mu); // mu sin < cos
    const double s = std::sin(20 * deg);
    CHECK(glancing.p_s == doctest::Approx(rho_s * v * v * s * s).epsilon(1e-14));
    CHECK(glancing.tau_s == doctest::Approx(rho_s * v * v * s * mu * s).epsilon(1e-14));
    const auto stall = impact_traction(rho_s, v, 80 * deg, mu); // all tangential momentum lost
    CHECK(stall.tau_s ==
          doctest::Approx(rho_s * v * v * std::sin(80 * deg) * std::cos(80 * deg)).epsilon(1e-14));
  }

  // ---- §2.3 geometry ----

  TEST_CASE("element geometry matches the §2.3 table") {
    const double R = 0.6, t = 0.05;
    const auto cx = element_geometry({Surface::Kind::convex, R, 0.0}, t);
    CHECK(cx.kappa == doctest::Approx(1 + t / (2 * R)));
    CHECK(cx.area_ratio == doctest::Approx(1 + t / R));
    // Literal table form (2/3)((R+t)^3 - R^3)/((R+t)^2 - R^2); cancellation-free form agrees to
    // rounding of the literal one (1e-12).
    const double lit_cx =
        (2.0 / 3.0) * (std::pow(R + t, 3) - R * R * R) / ((R + t) * (R + t) - R * R);
    CHECK(cx.R_t == doctest::Approx(lit_cx).epsilon(1e-12));
    const auto cc = element_geometry({Surface::Kind::concave, R, 0.0}, t);
    const double lit_cc =
        (2.0 / 3.0) * (R * R * R - std::pow(R - t, 3)) / (R * R - (R - t) * (R - t));
    CHECK(cc.kappa == doctest::Approx(1 - t / (2 * R)));
    CHECK(cc.area_ratio == doctest::Approx(1 - t / R));
    CHECK(cc.R_t == doctest::Approx(lit_cc).epsilon(1e-12));
    // Thin limit: the centroid sits on the surface (exact at t = 0).
    CHECK(element_geometry({Surface::Kind::convex, R, 0.0}, 0.0).R_t == doctest::Approx(R));
    CHECK(element_geometry({Surface::Kind::planar, inf, 0.0}, t).kappa == 1.0);
  }

  // ---- §2.4 bond depth ----

  TEST_CASE("planar bond depth: gravity-only closed form, bonded, governed by shear") {
    const AdhesionProperties p = ore();
    const auto r = bond_depth_planar(p, 60 * deg, {}, g);
    const double expected = p.tau_wa * std::cos(p.phi_w) / (p.rho * g * std::sin(35 * deg));
    CHECK(r.status == BondDepthStatus::bonded);
    CHECK(r.governs == BondCriterion::shear);
    CHECK(r.t_b == doctest::Approx(expected).epsilon(1e-13));
    CHECK(r.effective_t_b() == r.t_b);
  }

  TEST_CASE("planar bond depth reaches every status") {
    AdhesionProperties p = ore();
    SUBCASE("zero bond depth: the stream strips the interface") {
      const auto r = bond_depth_planar(p, 60 * deg, {100.0, 300.0}, g);
      CHECK(r.status == BondDepthStatus::zero_bond_depth);
      CHECK(r.governs == BondCriterion::shear);
      CHECK(r.t_b == 0.0);
      CHECK(r.effective_t_b() == 0.0);
    }
    SUBCASE("film below one particle") {
      p.tau_wa = 10.0;
      p.sigma_cut_w = wall_tension_cutoff(400.0, p.tau_wa, p.phi_w);
      const auto r = bond_depth_planar(p, 80 * deg, {}, g);
      CHECK(r.status == BondDepthStatus::film_below_one_particle);
      CHECK(r.t_b > 0.0);
      CHECK(r.t_b < p.t_min);
      CHECK(r.effective_t_b() == 0.0);
    }
    SUBCASE("accumulates on a liner flatter than phi_w, and exactly at phi_w (D = 0)") {
      for (const double th : {20 * deg, p.phi_w}) {
        const auto r = bond_depth_planar(p, th, {}, g);
        CHECK(r.status == BondDepthStatus::accumulates);
        CHECK(r.t_b == inf);
        CHECK(r.governs == BondCriterion::none);
      }
    }
    SUBCASE("strips thin, holds thick: N <= 0 with D < 0") {
      const StreamTraction tr{100.0, 300.0};
      const auto r = bond_depth_planar(p, 15 * deg, tr, g);
      CHECK(r.status == BondDepthStatus::strips_thin_holds_thick);
      CHECK(r.t_b == 0.0);
      const double N = p.tau_wa + tr.p_s * std::tan(p.phi_w) - tr.tau_s;
      const double D = p.rho * g * std::sin(15 * deg - p.phi_w) / std::cos(p.phi_w);
      CHECK(r.t_holds_above == doctest::Approx(N / D).epsilon(1e-13));
    }
    SUBCASE("up-slope stream: strips thin layers, governed by the up-slope criterion") {
      const auto r = bond_depth_planar(p, 60 * deg, {100.0, -400.0}, g);
      CHECK(r.status == BondDepthStatus::strips_thin_holds_thick);
      CHECK(r.governs == BondCriterion::up_slope);
    }
    SUBCASE("up-slope branch bounds t_b near a ceiling (theta_n > 180 deg - phi_w)") {
      const StreamTraction tr{0.0, -100.0};
      const auto r = bond_depth_planar(p, 170 * deg, tr, g);
      const double N_up = p.tau_wa + tr.tau_s;
      const double D_up = p.rho * g * std::sin(170 * deg + p.phi_w) / std::cos(p.phi_w);
      CHECK(r.status == BondDepthStatus::bonded);
      CHECK(r.governs == BondCriterion::up_slope);
      CHECK(r.t_b == doctest::Approx(N_up / -D_up).epsilon(1e-13));
    }
    SUBCASE("overhang tension branch") {
      p.sigma_cut_w = 200.0;
      const auto r = bond_depth_planar(p, 175 * deg, {}, g);
      CHECK(r.status == BondDepthStatus::bonded);
      CHECK(r.governs == BondCriterion::tension);
      CHECK(r.t_b ==
            doctest::Approx(200.0 / (p.rho * g * std::abs(std::cos(175 * deg)))).epsilon(1e-13));
    }
    SUBCASE("overhang with sigma_WA = 0 has a zero bond depth (§2.2)") {
      p.sigma_cut_w = 0.0;
      const auto r = bond_depth_planar(p, 150 * deg, {}, g);
      CHECK(r.status == BondDepthStatus::zero_bond_depth);
      CHECK(r.governs == BondCriterion::tension);
    }
  }

  TEST_CASE("planar closed form equals bond_depth_general on a flat surface") {
    // Every status and criterion, planar closed form against the scan + bisection search.
    struct Case {
      double theta_deg;
      StreamTraction tr;
      double sigma_cut_w;
      double tau_wa;
    };
    const std::vector<Case> cases = {
        {60, {}, 321.7, 150},          {80, {}, 321.7, 10},          {20, {}, 321.7, 150},
        {60, {100, 300}, 321.7, 150},  {15, {100, 300}, 321.7, 150}, {60, {100, -400}, 321.7, 150},
        {170, {0, -100}, 321.7, 150},  {175, {}, 200, 150},          {150, {}, 0, 150},
        {45, {800, 500}, 321.7, 150},  {120, {50, 20}, 100, 150},    {90, {}, 0, 150},
        {100, {300, -50}, 321.7, 150}, {0, {500, 0}, 321.7, 0},      {180, {}, 200, 150},
    };
    const Surface flat{};
    for (const Case& c : cases) {
      CAPTURE(c.theta_deg);
      CAPTURE(c.tr.p_s);
      CAPTURE(c.tr.tau_s);
      AdhesionProperties p = ore();
      p.sigma_cut_w = c.sigma_cut_w;
      p.tau_wa = c.tau_wa;
      const auto a = bond_depth_planar(p, c.theta_deg * deg, c.tr, g);
      const auto b = bond_depth_general(p, flat, c.theta_deg * deg, c.tr, g, 10.0);
      CHECK(name_of(a.status) == std::string(name_of(b.status)));
      CHECK(name_of(a.governs) == std::string(name_of(b.governs)));
      // Bisection stops at a relative width of 1e-15; 1e-12 leaves room for the margins'
      // rounding near the root.
      if (std::isfinite(a.t_b))
        CHECK(b.t_b == doctest::Approx(a.t_b).epsilon(1e-12));
      else
        CHECK(b.t_b == inf);
      CHECK(b.t_holds_above == doctest::Approx(a.t_holds_above).epsilon(1e-12));
    }
  }

  TEST_CASE("curved surfaces: large radius recovers planar, centrifugal force on a belt") {
    const AdhesionProperties p = ore();
    const StreamTraction tr{200.0, 100.0};
    const auto planar = bond_depth_planar(p, 60 * deg, tr, g);
    for (const auto kind : {Surface::Kind::convex, Surface::Kind::concave}) {
      const auto big = bond_depth_general(p, {kind, 1e7, 0.0}, 60 * deg, tr, g, 1.0);
      // Curvature corrections are O(t / R_s) = 1e-9 here.
      CHECK(big.t_b == doctest::Approx(planar.t_b).epsilon(1e-7));
    }
    // On a convex surface the stream pressure acts on the larger free face (ratio 1 + t/R) and
    // the element moving with the surface is lifted by omega^2 R_t: both shorten t_b here.
    const Surface still{Surface::Kind::convex, 0.5, 0.0}, spinning{Surface::Kind::convex, 0.5, 8.0};
    const auto a = bond_depth_general(p, still, 60 * deg, {}, g, 1.0);
    const auto b = bond_depth_general(p, spinning, 60 * deg, {}, g, 1.0);
    CHECK(b.t_b < a.t_b);
    // A concave hood presses a spinning element onto the wall: more friction, deeper bond.
    const auto c = bond_depth_general(p, {Surface::Kind::concave, 0.5, 8.0}, 60 * deg, {}, g, 1.0);
    CHECK(c.t_b > a.t_b);
  }

  TEST_CASE("failure location: sticky ore coats lightly loaded walls, scours loaded ones") {
    AdhesionProperties p = ore();
    p.tau_wa = 600.0; // > b = 300 Pa, with phi_t = 35 deg > phi_w = 25 deg
    p.sigma_cut_w = wall_tension_cutoff(2000.0, p.tau_wa, p.phi_w);
    const double sigma_x = (600.0 - 300.0) / (std::tan(35 * deg) - std::tan(25 * deg));
    const auto light = failure_location(p, 0.5 * sigma_x);
    CHECK(light.location == FailureLocation::cohesive);
    CHECK(light.tau_cap_b < light.tau_cap_w);
    const auto heavy = failure_location(p, 2.0 * sigma_x);
    CHECK(heavy.location == FailureLocation::adhesive);
    CHECK(heavy.tau_cap_w == doctest::Approx(600.0 + 2.0 * sigma_x * std::tan(25 * deg)));
    // In tension beyond both cut-offs, the plane with the lower cut-off parts.
    p.sigma_cut_w = 400.0;
    p.sigma_cut_b = 200.0;
    CHECK(failure_location(p, -1000.0).location == FailureLocation::cohesive);
    p.sigma_cut_b = 500.0;
    p.sigma_cut_w = 100.0;
    CHECK(failure_location(p, -1000.0).location == FailureLocation::adhesive);
  }

  // ---- §2.6 static shedding angle ----

  TEST_CASE("static shedding angle: closed form, statuses and consistency with t_b") {
    const AdhesionProperties p = ore();
    const double t_ref = 0.02;
    const auto s = static_shedding_angle(p, t_ref, g);
    REQUIRE(s.status == StaticSheddingStatus::sheds);
    const double expected = p.phi_w + std::asin(p.tau_wa * std::cos(p.phi_w) / (p.rho * g * t_ref));
    CHECK(*s.beta == doctest::Approx(expected).epsilon(1e-14));
    // At beta*_s the gravity-only bond depth is t_ref (the two are the same criterion).
    CHECK(bond_depth_planar(p, *s.beta, {}, g).t_b == doctest::Approx(t_ref).epsilon(1e-10));

    // arg between cos(phi_w) and 1: sheds only on an overhang.
    AdhesionProperties q = p;
    q.tau_wa = q.rho * g * t_ref * 0.95 / std::cos(q.phi_w); // arg = 0.95 > cos(25 deg) = 0.906
    const auto o = static_shedding_angle(q, t_ref, g);
    CHECK(o.status == StaticSheddingStatus::needs_overhang);
    CHECK(*o.beta > pi / 2);
    CHECK(*o.beta_upper <= pi);
    q.tau_wa = q.rho * g * t_ref * 1.05 / std::cos(q.phi_w); // arg > 1
    const auto n = static_shedding_angle(q, t_ref, g);
    CHECK(n.status == StaticSheddingStatus::never_sheds_by_shear);
    CHECK_FALSE(n.beta.has_value());
  }

  TEST_CASE("static shedding angle -> phi_w as tau_wa -> 0, and never falls with adhesion") {
    AdhesionProperties p = ore();
    p.sigma_cut_w = inf;
    double last = -1.0;
    for (double tau = 0.0; tau <= 400.0; tau += 5.0) {
      p.tau_wa = tau;
      const auto s = static_shedding_angle(p, 0.02, g);
      if (!s.beta)
        break;
      CHECK(*s.beta >= last);
      last = *s.beta;
    }
    p.tau_wa = 0.0;
    CHECK(*static_shedding_angle(p, 0.02, g).beta == doctest::Approx(p.phi_w).epsilon(1e-15));
  }

  // ---- §2.7 dynamic window ----

  TEST_CASE("dynamic window: beta*_d -> phi_w as tau_wa -> 0") {
    const double phi_w = 25 * deg, mu = std::tan(38 * deg);
    double last_gap = inf;
    for (const double tau : {100.0, 10.0, 1.0, 0.1, 0.01}) {
      const auto w = dynamic_window(2000, 5, phi_w, tau, mu);
      REQUIRE(w.status == DynamicWindowStatus::window);
      const double gap = w.edges->beta_star_d - phi_w;
      CHECK(gap > 0.0);
      CHECK(gap < last_gap);
      last_gap = gap;
    }
    CHECK(last_gap < 1e-5); // tau_wa = 0.01 Pa: Q = 2e-7, gap ~ Q cos(phi_w) / cos(..) ~ 2e-7 rad
    const auto w0 = dynamic_window(2000, 5, phi_w, 0.0, mu);
    // Q = 0: the cohesionless window is [phi_w, 90 deg] for vertical impact (§2.7).
    CHECK(w0.edges->beta_star_d == doctest::Approx(phi_w).epsilon(1e-14));
    CHECK(w0.edges->beta_hi == doctest::Approx(pi / 2).epsilon(1e-14));
    CHECK(w0.momentum_absorption_angle ==
          doctest::Approx(pi / 2 - std::atan(1 / mu)).epsilon(1e-14));
  }

  TEST_CASE("more adhesion never lowers a critical angle (dynamic window sweep)") {
    const double phi_w = 22 * deg, mu = 0.9;
    double last_star = -1.0, last_hi = inf;
    for (double tau = 0.0; tau <= 20000.0; tau += 250.0) {
      const auto w = dynamic_window(2000, 6, phi_w, tau, mu);
      if (w.status != DynamicWindowStatus::window)
        break;
      CHECK(w.edges->beta_star_d >= last_star);
      CHECK(w.edges->beta_hi <= last_hi); // the window shrinks from both ends
      CHECK(w.edges->beta_star_d <= w.momentum_absorption_angle + 1e-15);
      last_star = w.edges->beta_star_d;
      last_hi = w.edges->beta_hi;
    }
    CHECK(last_star > phi_w);
  }

  TEST_CASE("closed-form window edges agree with a brute-force scan of Psi") {
    struct Case {
      double mu, phi_w_deg, Q;
      EdgeMethod lo;
    };
    // mu > tan(45 + phi_w / 2) puts a strong enough lower edge on the stall branch.
    const std::vector<Case> cases = {
        {0.7, 25, 0.01, EdgeMethod::glancing_closed_form},
        {0.7, 25, 0.05, EdgeMethod::glancing_closed_form},
        {1.2, 10, 0.1, EdgeMethod::glancing_closed_form},
        {3.0, 10, 0.35, EdgeMethod::stall_closed_form},
        {5.0, 20, 0.25, EdgeMethod::stall_closed_form},
        {0.5, 5, 0.0, EdgeMethod::glancing_closed_form},
    };
    const int n = 400000;
    const double step = (pi / 2) / n;
    for (const Case& c : cases) {
      CAPTURE(c.mu);
      CAPTURE(c.phi_w_deg);
      CAPTURE(c.Q);
      const double rho_s = 1000, v = 10; // rho_s v^2 = 1e5 Pa, so tau_wa = Q * 1e5
      const auto w = dynamic_window(rho_s, v, c.phi_w_deg * deg, c.Q * rho_s * v * v, c.mu);
      REQUIRE(w.status == DynamicWindowStatus::window);
      CHECK(w.edges->lo_method == c.lo);
      CHECK(w.edges->hi_method == EdgeMethod::stall_closed_form);
      const auto [lo, hi] = scan_window(c.Q, c.mu, c.phi_w_deg * deg, n);
      // The scan brackets each edge to one grid step (2.2e-4 deg).
      CHECK(std::abs(w.edges->phi_lo - lo) <= step);
      CHECK(std::abs(w.edges->phi_hi - hi) <= step);
    }
  }

  TEST_CASE("dynamic window statuses: empty and never self-cleaning") {
    const auto never = dynamic_window(2000, 5, 30 * deg, 100, std::tan(30 * deg));
    CHECK(never.status == DynamicWindowStatus::never_self_cleaning);
    CHECK_FALSE(never.edges.has_value());
    const auto empty = dynamic_window(2000, 2, 25 * deg, 5000, 0.8);
    CHECK(empty.status == DynamicWindowStatus::empty);
    CHECK(empty.psi_max < empty.Q);
    CHECK_FALSE(empty.edges.has_value());
  }

  TEST_CASE("window with Q at max Psi shrinks to the peak") {
    const double mu = 3.0, phi_w = 10 * deg; // stall peak at 45 - phi_w/2 = 40 deg
    const double psi_max = (1 - std::sin(phi_w)) / (2 * std::cos(phi_w));
    const double rho_s = 1000, v = 10;
    const auto w = dynamic_window(rho_s, v, phi_w, psi_max * (1 - 1e-12) * rho_s * v * v, mu);
    REQUIRE(w.status == DynamicWindowStatus::window);
    // A width of 1e-12 in Psi is ~2e-6 rad in angle (Psi is quadratic at the peak).
    CHECK(w.edges->phi_lo == doctest::Approx(40 * deg).epsilon(1e-5));
    CHECK(w.edges->phi_hi == doctest::Approx(40 * deg).epsilon(1e-5));
    CHECK(w.edges->phi_lo <= w.edges->phi_hi);
    // Q = Psi at the glancing/stall junction phi_c = atan(1/mu) (mu = 0.9 < tan(45 + phi_w/2)):
    // the stall closed form lands a rounding error below phi_c, fails its validity test, and the
    // bisection fallback finds the edge.
    const double mu2 = 0.9, phi_w2 = 22 * deg, phi_c = std::atan(1 / mu2);
    const auto j = dynamic_window(rho_s, v, phi_w2, psi(phi_c, mu2, phi_w2) * rho_s * v * v, mu2);
    REQUIRE(j.status == DynamicWindowStatus::window);
    CHECK(j.edges->phi_lo == doctest::Approx(phi_c).epsilon(1e-12));
    CHECK(j.edges->phi_hi == doctest::Approx(phi_c).epsilon(1e-12));
    CHECK((j.edges->lo_method == EdgeMethod::numerical ||
           j.edges->hi_method == EdgeMethod::numerical));
  }

  TEST_CASE("k_wa linear law: phi_w' substitution, and N = 0 at the edges") {
    const double rho_s = 2000, v = 6, phi_w = 20 * deg, tau0 = 300, k = 0.05, mu = 1.1;
    const auto w = dynamic_window(rho_s, v, phi_w, tau0, mu, k);
    const double pw = std::atan(std::tan(phi_w) + k);
    CHECK(w.phi_w_eff == doctest::Approx(pw).epsilon(1e-15));
    const auto same = dynamic_window(rho_s, v, pw, tau0, mu);
    REQUIRE(w.status == DynamicWindowStatus::window);
    CHECK(w.edges->phi_lo == doctest::Approx(same.edges->phi_lo).epsilon(1e-14));
    CHECK(w.edges->phi_hi == doctest::Approx(same.edges->phi_hi).epsilon(1e-14));
    // At each edge N = tau_wa(sigma_1c = p_imp) + p tan(phi_w) - tau_imp vanishes.
    for (const double phi : {w.edges->phi_lo, w.edges->phi_hi}) {
      const auto tr = impact_traction(rho_s, v, phi, mu);
      const double N = tau0 + k * tr.p_s + tr.p_s * std::tan(phi_w) - tr.tau_s;
      CHECK(std::abs(N) < 1e-9 * rho_s * v * v); // relative to the dynamic pressure
    }
    // Inside the window the planar bond depth with the impact traction is zero (N <= 0).
    AdhesionProperties p = ore();
    p.phi_w = phi_w;
    const double phi_mid = 0.5 * (w.edges->phi_lo + w.edges->phi_hi);
    const auto tr = impact_traction(rho_s, v, phi_mid, mu);
    p.tau_wa = tau0 + k * tr.p_s;
    p.sigma_cut_w = inf;
    const auto b = bond_depth_planar(p, pi / 2 - phi_mid, tr, g);
    CHECK(b.effective_t_b() == 0.0);
  }

  // ---- §2.8 carry-back ----

  TEST_CASE("sliding with adhesion: closed form, k_wa, statuses, and the sigma_n form agrees") {
    // rho_s g h = 2000 * 9.81 * 0.03 = 588.6 Pa; A = tau_wa0 cos(phi_w) / (rho_s g h)
    // = 150 * 0.906308 / 588.6 = 0.230965; beta*_sl = 25 + asin(0.230965) = 25 + 13.354 =
    // 38.3539 deg.
    const SlidingAngle s = sliding_angle(2000.0, 0.03, 25 * deg, 150.0, g);
    CHECK(s.status == SlidingStatus::slides);
    REQUIRE(s.beta);
    CHECK(*s.beta / deg == doctest::Approx(38.35390889).epsilon(1e-9));
    // At beta*_sl the sliding condition tan(beta) = tan(phi_w) + tau_wa / sigma_n holds with
    // sigma_n = rho_s g h cos(beta): the sigma_n form returns the same angle.
    const SlidingAngle at = sliding_slope_at(588.6 * std::cos(*s.beta), 25 * deg, 150.0);
    REQUIRE(at.beta);
    CHECK(*at.beta == doctest::Approx(*s.beta).epsilon(1e-12));
    // k_wa = 0.1: phi_w' = atan(tan 25 deg + 0.1) = 29.5232 deg; A = 150 cos(29.5232 deg) / 588.6
    // = 0.221752; beta*_sl = 29.5232 + 12.8120 = 42.3352 deg.
    const SlidingAngle k = sliding_angle(2000.0, 0.03, 25 * deg, 150.0, g, 0.1);
    CHECK(k.phi_w_eff / deg == doctest::Approx(29.52320988).epsilon(1e-9));
    CHECK(*k.beta / deg == doctest::Approx(42.33518662).epsilon(1e-9));
    const SlidingAngle ka = sliding_slope_at(588.6 * std::cos(*k.beta), 25 * deg, 150.0, 0.1);
    CHECK(*ka.beta == doctest::Approx(*k.beta).epsilon(1e-12));
    // h = 7.3 mm: A = 135.946 / 143.226 = 0.94917 > cos(phi_w): 96.654 deg, an overhang.
    const SlidingAngle o = sliding_angle(2000.0, 0.0073, 25 * deg, 150.0, g);
    CHECK(o.status == SlidingStatus::needs_overhang);
    CHECK(*o.beta / deg == doctest::Approx(96.65387819).epsilon(1e-9));
    // h = 1 mm: A = 135.946 / 19.62 > 1.
    CHECK(sliding_angle(2000.0, 0.001, 25 * deg, 150.0, g).status == SlidingStatus::never_slides);
    CHECK_FALSE(sliding_angle(2000.0, 0.001, 25 * deg, 150.0, g).beta);
    CHECK(sliding_slope_at(0.0, 25 * deg, 150.0).status == SlidingStatus::not_pressed);
    // No adhesion: phi_w itself.
    CHECK(*sliding_angle(2000.0, 0.03, 25 * deg, 0.0, g).beta == doctest::Approx(25 * deg));
    CHECK(key_of([] { sliding_angle(2000.0, 0.0, 25 * deg, 150.0, g); }) == "h");
    CHECK(key_of([] { sliding_slope_at(100.0, 25 * deg, 150.0, -1.0); }) == "k_wa");
  }

  TEST_CASE("a thinner stream never slides at a lower angle, more adhesion never lowers it") {
    double last = 0.0;
    for (double h = 0.2; h >= 0.005; h *= 0.9) {
      const SlidingAngle s = sliding_angle(2000.0, h, 25 * deg, 150.0, g);
      if (!s.beta)
        break;
      CHECK(*s.beta >= last);
      last = *s.beta;
    }
    last = 0.0;
    for (double tau = 0.0; tau <= 2000.0; tau += 50.0) {
      const SlidingAngle s = sliding_angle(2000.0, 0.05, 25 * deg, tau, g);
      if (!s.beta)
        break;
      CHECK(*s.beta >= last);
      last = *s.beta;
    }
  }

  TEST_CASE("shut-down check: the layer left sheds only when thicker than gravity holds") {
    // ore(): t_min = 5 mm. At 60 deg gravity holds t = tau_wa cos(phi_w) / (rho g sin(35 deg)) =
    // 135.946 / 11254.1 = 12.080 mm > 5 mm: the shut-down layer stays.
    const BondDepthResult stripped; // zero bond depth under flow
    const ShutDownCheck c = shut_down_check(ore(), 60 * deg, stripped, g);
    CHECK(c.t_ref == doctest::Approx(0.005));
    CHECK(c.t_holds == doctest::Approx(0.012080270697).epsilon(1e-9));
    CHECK_FALSE(c.sheds);
    // Vertical: tau_wa / (rho g) = 150 / 19620 = 7.645 mm; a 10 mm floor sheds there.
    AdhesionProperties thick = ore();
    thick.t_min = 0.010;
    const ShutDownCheck v = shut_down_check(thick, 90 * deg, stripped, g);
    CHECK(v.t_holds == doctest::Approx(0.00764525994).epsilon(1e-9));
    CHECK(v.sheds);
    // A running layer thicker than the floor is the one left.
    BondDepthResult bonded;
    bonded.status = BondDepthStatus::bonded;
    bonded.t_b = 0.02;
    CHECK(shut_down_check(ore(), 90 * deg, bonded, g).t_ref == doctest::Approx(0.02));
    CHECK(shut_down_check(ore(), 90 * deg, bonded, g).sheds);
    // Flatter than phi_w nothing sheds.
    CHECK_FALSE(shut_down_check(thick, 20 * deg, stripped, g).sheds);
  }

  TEST_CASE("the shut-down layer thickness falls with steeper liners") {
    double last = inf;
    for (double beta = 26.0; beta <= 90.0; beta += 0.5) {
      const ShutDownCheck c = shut_down_check(ore(), beta * deg, BondDepthResult{}, g);
      CHECK(c.t_holds < last);
      last = c.t_holds;
    }
  }

  TEST_CASE("no-flow angle: closed form, the general walk agrees, never sheds is a status") {
    AdhesionProperties p = ore();
    p.tau_wa = 50.0;
    p.sigma_cut_w = wall_tension_cutoff(400.0, p.tau_wa, p.phi_w);
    const SlidingStream stream{2000.0, 0.05, std::tan(35 * deg)};
    // mu_int = 0.700 >= tan(phi_w) = 0.466: beta*_s(t_min) = 25 + asin(50 cos 25 / (2000 * 9.81
    // * 0.005)) = 25 + asin(0.461930) = 52.5118 deg.
    const NoFlowAngle a = no_flow_angle(p, stream, g);
    CHECK(a.closed_form);
    REQUIRE(a.beta);
    CHECK(*a.beta / deg == doctest::Approx(52.51175427).epsilon(1e-9));
    CHECK(a.t_holds_vertical == doctest::Approx(50.0 / (2000.0 * 9.81)));
    // k_wa = 0 given explicitly takes the walk: same angle.
    const NoFlowAngle w = no_flow_angle(p, stream, g, 0.0);
    CHECK_FALSE(w.closed_form);
    REQUIRE(w.beta);
    CHECK(*w.beta == doctest::Approx(*a.beta).epsilon(1e-9));
    // Consistency with the check: sheds just above, holds just below.
    CHECK(shut_down_check(p, *a.beta + 1e-6, BondDepthResult{}, g).sheds);
    CHECK_FALSE(shut_down_check(p, *a.beta - 1e-6, BondDepthResult{}, g).sheds);
    // A stream that adds more friction than shear (mu_int < tan phi_w) leaves a layer thicker
    // than gravity holds: any slope above phi_w sheds it.
    const NoFlowAngle h = no_flow_angle(p, SlidingStream{2000.0, 0.05, 0.3}, g);
    REQUIRE(h.beta);
    CHECK(*h.beta / deg == doctest::Approx(25.0).epsilon(1e-6));
    // ore(): 150 Pa on a 5 mm floor: A = 135.9 / 98.1 > 1, no angle; 7.6 mm stays on a vertical.
    const NoFlowAngle n = no_flow_angle(ore(), stream, g);
    CHECK(n.status == StaticSheddingStatus::never_sheds_by_shear);
    CHECK_FALSE(n.beta);
    CHECK(n.t_holds_vertical == doctest::Approx(0.00764525994).epsilon(1e-9));
  }

  TEST_CASE("more wall adhesion never lowers the no-flow angle") {
    const SlidingStream stream{2000.0, 0.05, std::tan(35 * deg)};
    double last = 0.0;
    for (double tau = 0.0; tau <= 120.0; tau += 5.0) {
      AdhesionProperties p = ore();
      p.tau_wa = tau;
      p.sigma_cut_w = wall_tension_cutoff(400.0, tau, p.phi_w);
      const NoFlowAngle a = no_flow_angle(p, stream, g);
      if (!a.beta)
        break;
      CHECK(*a.beta >= last);
      last = *a.beta;
    }
  }

  TEST_CASE("verdict classification: every branch") {
    SurfaceState s;
    s.shut_down.sheds = true;
    s.shut_down.t_ref = 0.005;
    s.shut_down.failure.location = FailureLocation::adhesive;
    s.failure.location = FailureLocation::adhesive;
    CHECK(classify(s).verdict == Verdict::self_cleaning);
    s.running.status = BondDepthStatus::film_below_one_particle;
    s.running.t_b = 0.001;
    CHECK(classify(s).verdict == Verdict::self_cleaning);
    SurfaceState c = s;
    c.failure.location = FailureLocation::cohesive;
    CHECK(classify(c).verdict == Verdict::coats);
    c = s;
    c.shut_down.sheds = false;
    CHECK(classify(c).verdict == Verdict::coats);
    CHECK(classify(c).detail.find("shut-down") != std::string::npos);
    c = s;
    c.shut_down.failure.location = FailureLocation::cohesive;
    CHECK(classify(c).verdict == Verdict::coats);
    c = s;
    c.running.status = BondDepthStatus::bonded;
    c.running.t_b = 0.02;
    CHECK(classify(c).verdict == Verdict::coats);
    c.running.status = BondDepthStatus::accumulates;
    c.running.t_b = inf;
    CHECK(classify(c).verdict == Verdict::builds_up);
    c.running.status = BondDepthStatus::strips_thin_holds_thick;
    CHECK(classify(c).verdict == Verdict::builds_up);
    c = s;
    c.stream_slides = false;
    CHECK(classify(c).verdict == Verdict::builds_up);
    CHECK(std::string(name_of(Verdict::coats)) == "coats");
    CHECK(std::string(name_of(Verdict::builds_up)) == "builds up");
  }

  TEST_CASE("carry-back thin-layer approximation converges to the exact element") {
    for (const auto kin : {BurdenKinematics::classical, BurdenKinematics::rigid_rotation}) {
      CAPTURE(name_of(kin));
      const BeltWrap wrap{0.5, 4.0, 0.0, pi, kin};
      double last_err = inf;
      for (const double hold : {100.0, 10.0, 1.0, 0.1}) {
        CAPTURE(hold);
        const BeltFilm film{"carry_back", 2000.0, 30 * deg, 500.0, hold};
        const auto exact = carry_back_exact(film, wrap, g, 0.2);
        const auto thin = carry_back_thin_layer(film, wrap, g);
        REQUIRE(exact.status == CarryBackStatus::film);
        CHECK(exact.governs == BondCriterion::tension);
        CHECK(exact.theta_governing == doctest::Approx(pi));
        REQUIRE(thin.t_bc.has_value());
        CHECK(*thin.t_bc == doctest::Approx(hold / (2000.0 * (16.0 / 0.5 + g))).epsilon(1e-14));
        const double err = std::abs(*thin.t_bc - exact.t_bc) / exact.t_bc;
        CHECK(err < last_err);
        last_err = err;
      }
      // t/R_s ~ 2.4e-6 at sigma_hold = 0.1 Pa: the O(t/R_s) error is far below 1e-3.
      CHECK(last_err < 1e-3);
    }
  }

  TEST_CASE("carry-back statuses: clean, shear-governed film, held to t_max") {
    const BeltWrap wrap{0.5, 4.0, -10 * deg, pi};
    SUBCASE("sigma_hold = 0 gives a clean belt") {
      const auto r = carry_back_exact({"cb", 2000.0, 30 * deg, 500.0, 0.0}, wrap, g, 0.1);
      CHECK(r.status == CarryBackStatus::clean);
      CHECK(r.t_bc == 0.0);
      CHECK(r.governs == BondCriterion::tension);
      CHECK(*carry_back_thin_layer({"cb", 2000.0, 30 * deg, 500.0, 0.0}, wrap, g).t_bc == 0.0);
    }
    SUBCASE("small tau_wa: shear governs at 90 deg + phi_w, below the tension limit") {
      const BeltFilm film{"cb", 2000.0, 30 * deg, 5.0, holding_strength(inf, inf, 5.0, 30 * deg)};
      const auto r = carry_back_exact(film, wrap, g, 0.1);
      CHECK(r.status == CarryBackStatus::film);
      CHECK(r.governs == BondCriterion::shear);
      CHECK(r.t_bc < *carry_back_thin_layer(film, wrap, g).t_bc);
      // The shear demand over capacity peaks where g sin(theta - phi_w) is largest: 90 deg + phi_w
      // (to the 0.25 deg sampling).
      CHECK(std::abs(r.theta_governing - 120 * deg) <= 0.25 * deg);
    }
    SUBCASE("stopped belt, short wrap: nothing sheds up to t_max; no tension demand") {
      const BeltWrap slow{0.5, 0.0, 0.0, 60 * deg};
      const BeltFilm film{"cb", 2000.0, 30 * deg, 500.0, 100.0};
      const auto r = carry_back_exact(film, slow, g, 0.01);
      CHECK(r.status == CarryBackStatus::held_to_t_max);
      CHECK(r.t_bc == 0.01);
      CHECK_FALSE(carry_back_thin_layer(film, slow, g).t_bc.has_value());
    }
    CHECK(carry_back_rate(2000.0, 1e-4, 0.8, 4.0) == doctest::Approx(0.64));
    CHECK(holding_strength(400.0, 250.0, 150.0, 25 * deg) == 250.0);
    CHECK(holding_strength(400.0, 900.0, 150.0, 25 * deg) ==
          doctest::Approx(150.0 / std::tan(25 * deg)));
  }

  TEST_CASE("adhesion-delayed discharge reaches every status") {
    const Burden burden{2000.0, 0.1, std::nullopt};
    const double R_s = 0.5, R_b = 0.55;
    SUBCASE("fast belt, no adhesion: tangent point") {
      const auto r = adhesion_delayed_discharge(burden, 0.0, {R_s, 5.0, 0.0, pi}, g);
      CHECK(r.status == DischargeStatus::tangent_point);
      CHECK(*r.theta_d == 0.0);
      CHECK(r.X == doctest::Approx(25.0 / (g * R_b)));
      CHECK_FALSE(r.delayed_by_adhesion);
    }
    SUBCASE("adhesion delays discharge into the wrap") {
      const double hold = 500.0;
      const auto r = adhesion_delayed_discharge(burden, hold, {R_s, 2.0, 0.0, pi}, g);
      const double X = 4.0 / (g * R_b);
      const double X_eff = X - hold / (2000.0 * g * 0.1 * (R_b / R_s));
      CHECK(r.status == DischargeStatus::wraps);
      CHECK(r.X_eff == doctest::Approx(X_eff).epsilon(1e-14));
      CHECK(*r.theta_d == doctest::Approx(std::acos(X_eff)).epsilon(1e-14));
      CHECK(*r.theta_d_free == doctest::Approx(std::acos(X)).epsilon(1e-14));
      CHECK(r.delayed_by_adhesion);
    }
    SUBCASE("strong adhesion: carried back, no discharge") {
      const auto r = adhesion_delayed_discharge(burden, 1e4, {R_s, 2.0, 0.0, pi}, g);
      CHECK(r.status == DischargeStatus::carried_back);
      CHECK(std::string(name_of(r.status)) == "carried back, no discharge");
      CHECK_FALSE(r.theta_d.has_value());
      CHECK(r.delayed_by_adhesion);
      // A short wrap also carries back a burden that would discharge after 90 deg.
      const auto short_wrap =
          adhesion_delayed_discharge(burden, 2500.0, {R_s, 2.0, 0.0, 90 * deg}, g);
      CHECK(short_wrap.X_eff < 0.0);
      CHECK(adhesion_delayed_discharge(burden, 2500.0, {R_s, 2.0, 0.0, pi}, g).status ==
            DischargeStatus::wraps);
      CHECK(short_wrap.status == DischargeStatus::carried_back);
    }
    SUBCASE("no burden: the model is skipped") {
      const auto r =
          adhesion_delayed_discharge({2000.0, 0.0, std::nullopt}, 500.0, {R_s, 2.0, 0.0, pi}, g);
      CHECK(r.status == DischargeStatus::no_burden);
      CHECK_FALSE(r.theta_d.has_value());
    }
    SUBCASE("rigid rotation raises the centroid speed") {
      const auto c = adhesion_delayed_discharge(burden, 0.0, {R_s, 2.0, 0.0, pi}, g);
      BeltWrap w{R_s, 2.0, 0.0, pi, BurdenKinematics::rigid_rotation};
      const auto r = adhesion_delayed_discharge(burden, 0.0, w, g);
      CHECK(r.X == doctest::Approx(c.X * (R_b / R_s) * (R_b / R_s)));
    }
  }

  // ---- §2.10 calibration ----

  TEST_CASE("residual-mass back-calculation recovers tau_wa from synthetic tests") {
    AdhesionProperties p = ore();
    p.sigma_cut_w = inf;
    p.t_min = 0.0;
    std::vector<ResidualMassTest> tests;
    const double A_ws = 0.01;
    for (const double beta_deg : {40.0, 50.0, 60.0, 70.0}) {
      const double beta = beta_deg * deg;
      const auto tr = impact_traction(2000, 3, 90 * deg - beta, 0.4); // vertical stream
      const auto b = bond_depth_planar(p, beta, tr, g);
      REQUIRE(b.status == BondDepthStatus::bonded);
      tests.push_back({beta, p.rho * b.t_b * A_ws, A_ws, tr});
    }
    tests.push_back({10 * deg, 0.05, A_ws, {}}); // flatter than phi_w: holds anyway
    tests.push_back({80 * deg, 0.0, A_ws, {}});  // clean
    const auto c = back_calculate_tau_wa(tests, p.rho, p.phi_w, g);
    CHECK(c.n_estimates == 4);
    for (std::size_t i = 0; i < 4; ++i)
      CHECK(c.tests[i].tau_wa_eff == doctest::Approx(p.tau_wa).epsilon(1e-12));
    CHECK(c.tests[4].bound == TauWaBound::lower_bound);
    CHECK(c.tests[5].bound == TauWaBound::upper_bound);
    CHECK(*c.mean == doctest::Approx(p.tau_wa).epsilon(1e-12));
    CHECK(*c.cv < 1e-12); // exact data: no spread
    // Scatter of +-10 % in m_1 shows up as a spread.
    tests[0].m_1 *= 1.1;
    tests[2].m_1 *= 0.9;
    const auto s = back_calculate_tau_wa(tests, p.rho, p.phi_w, g);
    CHECK(*s.cv > 0.01);
  }

  TEST_CASE("effective angle from tests: interpolated, bounds and scatter") {
    const double A = 0.01, rho = 2000, d50 = 0.005; // threshold 10 kg/m^2
    const auto make = [&](const std::vector<std::pair<double, double>>& pts) {
      std::vector<ResidualMassTest> t;
      t.reserve(pts.size());
      for (const auto& [b, am] : pts)
        t.push_back({b * deg, am * A, A, {}});
      return t;
    };
    const auto r =
        effective_angle_from_tests(make({{30, 30}, {50, 5}, {40, 20}, {60, 1}}), rho, d50);
    CHECK(r.status == EffectiveAngleStatus::interpolated);
    CHECK(r.beta == doctest::Approx((40.0 + 10.0 * 10.0 / 15.0) * deg).epsilon(1e-14));
    CHECK_FALSE(r.non_monotonic);
    // Repeats at one angle are averaged: (18 + 22) / 2 = 20 at 40 deg gives the same answer.
    const auto rep =
        effective_angle_from_tests(make({{30, 30}, {40, 18}, {40, 22}, {50, 5}}), rho, d50);
    CHECK(rep.beta == doctest::Approx(r.beta).epsilon(1e-14));
    const auto below = effective_angle_from_tests(make({{30, 5}, {40, 1}}), rho, d50);
    CHECK(below.status == EffectiveAngleStatus::below_at_every_angle);
    CHECK(below.beta == doctest::Approx(30 * deg));
    const auto above = effective_angle_from_tests(make({{30, 50}, {40, 20}}), rho, d50);
    CHECK(above.status == EffectiveAngleStatus::above_at_every_angle);
    CHECK(above.beta == doctest::Approx(40 * deg));
    const auto scatter = effective_angle_from_tests(make({{30, 30}, {40, 5}, {50, 12}}), rho, d50);
    CHECK(scatter.status == EffectiveAngleStatus::interpolated);
    CHECK(scatter.non_monotonic);
  }

  // ---- inputs ----

  TEST_CASE("bad input throws InputError naming the parameter") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    AdhesionProperties p = ore();
    p.phi_w = 90 * deg;
    CHECK(key_of([&] { bond_depth_planar(p, 1.0, {}, g); }) == "adhesion.phi_w");
    p = ore();
    p.tau_wa = -1.0;
    CHECK(key_of([&] { static_shedding_angle(p, 0.01, g); }) == "adhesion.tau_wa");
    p = ore();
    p.rho = -2000.0;
    p.key = "ores[1].adhesion";
    CHECK(key_of([&] { bond_depth_general(p, {}, 1.0, {}, g, 1.0); }) == "ores[1].adhesion.rho");
    p = ore();
    p.sigma_cut_w = nan;
    CHECK(key_of([&] { failure_location(p, 100.0); }) == "adhesion.sigma_cut_w");
    p = ore();
    CHECK(key_of([&] { bond_depth_planar(p, nan, {}, g); }) == "theta_n");
    CHECK(key_of([&] { bond_depth_planar(p, 200 * deg, {}, g); }) == "theta_n");
    CHECK(key_of([&] { bond_depth_planar(p, 1.0, {-5.0, 0.0}, g); }) == "traction.p_s");
    CHECK(key_of([&] { bond_depth_planar(p, 1.0, {}, 0.0); }) == "g");
    CHECK(key_of([&] {
            bond_depth_general(p, {Surface::Kind::convex, -1.0, 0.0}, 1.0, {}, g, 1.0);
          }) == "surface.R_s");
    CHECK(key_of([&] { bond_depth_general(p, {}, 1.0, {}, g, 0.0); }) == "t_max");
    CHECK(key_of([&] { sliding_stream_traction(2000, 0.1, 3, 0.0, 0.5, 0.6, 0, g); }) == "R");
    CHECK(key_of([&] { sliding_stream_traction(-2000, 0.1, 3, inf, 0.5, 0.6, 0, g); }) == "rho_s");
    CHECK(key_of([&] { impact_traction(2000, 3, 100 * deg, 0.6); }) == "phi_imp");
    CHECK(key_of([&] { dynamic_window(2000, 5, 95 * deg, 100, 0.8); }) == "phi_w");
    CHECK(key_of([&] { dynamic_window(2000, 5, 25 * deg, -1, 0.8); }) == "tau_wa");
    CHECK(key_of([&] { dynamic_window(2000, 0, 25 * deg, 100, 0.8); }) == "v");
    CHECK(key_of([&] { dynamic_window(2000, 5, 25 * deg, 100, 0.8, -1.0); }) == "k_wa");
    CHECK(key_of([&] { dynamic_window(2000, 5, 25 * deg, 100, nan); }) == "mu_int");
    CHECK(key_of([&] { static_shedding_angle(ore(), 0.0, g); }) == "t_ref");
    CHECK(key_of([&] { wall_tension_cutoff(-1.0, 100, 0.3); }) == "sigma_WA");
    const BeltWrap wrap{0.5, 4.0, 0.0, pi};
    CHECK(key_of([&] {
            carry_back_exact({"cb", 2000, 30 * deg, 5, -1}, wrap, g, 0.1);
          }) == "cb.sigma_hold");
    CHECK(key_of([&] {
            carry_back_exact({"cb", 2000, 30 * deg, 5, 1}, wrap, g, 0.1, 1 * deg);
          }) == "theta_step");
    CHECK(key_of([&] {
            carry_back_thin_layer({"cb", 2000, 30 * deg, 5, 1}, {0.5, 4, 0, -1}, g);
          }) == "wrap.theta_end");
    CHECK(key_of([&] {
            adhesion_delayed_discharge({2000, 0.1, {}}, 0, {0.5, 0, 0, pi}, g);
          }) == "wrap.V_b");
    CHECK(key_of([&] {
            adhesion_delayed_discharge({2000, 0.1, {}}, 0, {0.5, 2, 95 * deg, pi}, g);
          }) == "wrap.theta_0");
    CHECK(key_of([&] { holding_strength(inf, inf, 100, 0.0); }) == "sigma_WA");
    std::vector<ResidualMassTest> tests{{0.5, 0.01, 0.01, {}}, {0.7, 0.01, 0.0, {}}};
    CHECK(key_of([&] { back_calculate_tau_wa(tests, 2000, 0.4, g); }) ==
          "residual_mass_tests[1].A_ws");
    CHECK(key_of([&] { effective_angle_from_tests({}, 2000, 0.005, "wall.tests"); }) ==
          "wall.tests");
    CHECK(key_of([&] { effective_angle_from_tests(tests, 2000, -0.005); }) ==
          "residual_mass_tests[1].A_ws");
  }

  TEST_CASE("random valid inputs never produce NaN") {
    // Planar and curved bond depth, static angle, window and discharge on 300 random cases.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 300; ++i) {
      AdhesionProperties p;
      p.rho = 500 + 3000 * u(rng);
      p.phi_w = 89.9 * deg * u(rng);
      p.tau_wa = u(rng) < 0.2 ? 0.0 : 2000 * u(rng);
      p.sigma_cut_w = wall_tension_cutoff(u(rng) < 0.3 ? inf : 3000 * u(rng), p.tau_wa, p.phi_w);
      p.t_min = 0.01 * u(rng);
      const double theta = pi * u(rng);
      const StreamTraction tr{u(rng) < 0.3 ? 0.0 : 3000 * u(rng), 6000 * (u(rng) - 0.5)};
      const auto a = bond_depth_planar(p, theta, tr, g);
      CHECK_FALSE(std::isnan(a.t_b));
      CHECK((std::isfinite(a.t_b) || a.status == BondDepthStatus::accumulates));
      const Surface surf{u(rng) < 0.5 ? Surface::Kind::convex : Surface::Kind::concave,
                         0.1 + 2 * u(rng), 10 * u(rng)};
      const auto gen = bond_depth_general(p, surf, 2 * pi * (u(rng) - 0.25), tr, g, 0.5);
      CHECK_FALSE(std::isnan(gen.t_b));
      CHECK((std::isfinite(gen.t_b) || gen.status == BondDepthStatus::accumulates));
      CHECK_FALSE(std::isnan(gen.t_holds_above));
      const auto s = static_shedding_angle(p, 0.001 + 0.1 * u(rng), g);
      if (s.beta)
        CHECK_FALSE(std::isnan(*s.beta));
      const auto w = dynamic_window(
          500 + 3000 * u(rng), 0.1 + 10 * u(rng), p.phi_w, p.tau_wa, 2 * u(rng),
          u(rng) < 0.5 ? std::optional<double>{} : std::optional<double>{0.1 * u(rng)});
      CHECK_FALSE(std::isnan(w.Q));
      if (w.edges) {
        CHECK_FALSE(std::isnan(w.edges->phi_lo));
        CHECK_FALSE(std::isnan(w.edges->phi_hi));
        CHECK(w.edges->phi_lo <= w.edges->phi_hi);
      }
      const auto d = adhesion_delayed_discharge({p.rho, 0.2 * u(rng), {}}, 2000 * u(rng),
                                                {0.2 + u(rng), 0.1 + 6 * u(rng), 0.0, pi}, g);
      CHECK_FALSE(std::isnan(d.X_eff));
    }
  }
}
