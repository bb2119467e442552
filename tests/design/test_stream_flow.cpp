// Issue 4, first half: the CVODE wrapper, head-pulley discharge, trajectories and chute flow,
// each checked against its closed form (docs/models.md §3-4 and its CVODE-wrapper numerics).

#include "tests/support/typical_head_chute.h"

#include "core/errors.h"
#include "design/flow/chute_flow.h"
#include "design/ode/cvode_solver.h"
#include "design/stream/discharge.h"
#include "design/stream/stream_width.h"
#include "design/stream/trajectory.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

using namespace chute::design;

namespace {
constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;
constexpr double g = 9.81;

/// |a - b| <= tol * max(|b|, floor): relative, with a floor for values that pass through 0.
bool close(double a, double b, double tol = 1e-6, double floor = 1e-3) {
  return std::abs(a - b) <= tol * std::max(std::abs(b), floor);
}

std::string key_of(auto&& f) {
  try {
    f();
  } catch (const chute::InputError& e) {
    return e.key();
  }
  return "<no InputError>";
}

// A rectangular burden on a horizontal belt: 1 m wide, rho 1000 kg/m^3.
BeltLoad rectangular_load(double V_b, double mdot = 100.0) {
  BeltLoad l;
  l.mdot = mdot;
  l.rho_bulk = 1000.0;
  l.V_b = V_b;
  l.b_w = 1.0;
  return l;
}

HeadPulley pulley(double alpha_b = 0.0) {
  HeadPulley p;
  p.R_h = 0.5;
  p.t_belt = 0.01;
  p.alpha_b = alpha_b;
  return p;
}

TroughedBelt cema_1200() {
  TroughedBelt t;
  t.belt_width = 1.2;
  t.centre_roll = 0.45;
  t.trough_angle = 35 * deg;
  t.surcharge_angle = 20 * deg;
  return t;
}

ChuteInflow inflow(double v_0, double mdot = 200.0) {
  ChuteInflow in;
  in.mdot = mdot;
  in.rho_s = 2000.0;
  in.b_w = 0.4;
  in.v_0 = v_0;
  return in;
}

ChuteFriction friction(double mu, double K_v = 0.0, double tau_wa = 0.0) {
  ChuteFriction f;
  f.mu = mu;
  f.K_v = K_v;
  f.tau_wa = tau_wa;
  return f;
}

} // namespace

// ================================================================================================
TEST_SUITE("design.ode") {

  TEST_CASE("CVODE integrates exponential decay to its closed form (Adams and BDF)") {
    for (auto method : {CvodeSolver::Method::adams, CvodeSolver::Method::bdf}) {
      CvodeSolver::Options o;
      o.method = method;
      CvodeSolver solver(
          1, [](double, std::span<const double> y, std::span<double> dy) { dy[0] = -y[0]; }, o);
      std::array<double, 1> y{1.0};
      const auto out = solver.integrate(0.0, y, 3.0);
      CHECK(out.status == CvodeSolver::Outcome::Status::end_reached);
      CHECK(out.t == 3.0);
      INFO("method ", static_cast<int>(method), " rel err ", y[0] / std::exp(-3.0) - 1.0);
      CHECK(close(y[0], std::exp(-3.0), 1e-7)); // global error of BDF at rtol 1e-10: ~2e-8
      CHECK(out.steps > 0);
      // The solver is reusable: a second run from a new state.
      y[0] = 2.0;
      solver.integrate(1.0, y, 2.0);
      CHECK(close(y[0], 2.0 * std::exp(-1.0), 1e-7));
    }
  }

  TEST_CASE("an event time known exactly: free fall reaches the floor at sqrt(2h/g)") {
    const double h = 3.0;
    CvodeSolver solver(2, [](double, std::span<const double> y, std::span<double> dy) {
      dy[0] = y[1];
      dy[1] = -g;
    });
    std::array<double, 2> y{h, 0.0};
    std::vector<CvodeSolver::Event> events(1);
    events[0].g = [](double, std::span<const double> q) { return q[0]; };
    events[0].direction = CvodeSolver::Event::Direction::decreasing;
    const auto out = solver.integrate(0.0, y, 10.0, events);
    REQUIRE(out.status == CvodeSolver::Outcome::Status::event);
    CHECK(*out.event == 0);
    CHECK(close(out.t, std::sqrt(2.0 * h / g), 1e-9));
    CHECK(std::abs(y[0]) < 1e-9);
    CHECK(close(y[1], -std::sqrt(2.0 * g * h), 1e-9));
  }

  TEST_CASE("event directions and simultaneous events") {
    // y = sin t: crosses 0 decreasing at pi, increasing at 2 pi.
    CvodeSolver solver(2, [](double, std::span<const double> y, std::span<double> dy) {
      dy[0] = y[1];
      dy[1] = -y[0];
    });
    std::vector<CvodeSolver::Event> events(2);
    events[0].g = [](double, std::span<const double> q) { return q[0]; };
    events[0].direction = CvodeSolver::Event::Direction::increasing;
    events[1].g = [](double t, std::span<const double>) { return t - 5.0; };
    const auto first = std::span<const CvodeSolver::Event>(events).first(1);
    std::array<double, 2> y{0.0, 1.0};
    auto out = solver.integrate(0.0, y, 10.0, first);
    CHECK(close(out.t, 2.0 * pi, 1e-8));
    CHECK(*out.event == 0);
    events[0].direction = CvodeSolver::Event::Direction::decreasing;
    y = {0.0, 1.0};
    out = solver.integrate(0.0, y, 10.0, first);
    CHECK(close(out.t, pi, 1e-8));
    // Both fire at t = 5 when the first is also zero there.
    events[0].g = [](double t, std::span<const double>) { return 5.0 - t; };
    events[0].direction = CvodeSolver::Event::Direction::any;
    y = {0.0, 1.0};
    out = solver.integrate(0.0, y, 10.0, events);
    CHECK(close(out.t, 5.0, 1e-12));
    CHECK(out.fired.size() == 2);
    CHECK(*out.event == 0);
  }

  TEST_CASE("a non-terminal root (stop_if false) is passed through") {
    CvodeSolver::Options o;
    o.max_step = 0.1; // y = t is exact for any step: bound it so no root is stepped over
    CvodeSolver solver(
        1, [](double, std::span<const double>, std::span<double> dy) { dy[0] = 1.0; }, o);
    std::vector<CvodeSolver::Event> events(1);
    // Zero at y = 0.5, 1.5, 2.5, ... ; only the third root stops.
    events[0].g = [](double, std::span<const double> q) { return std::cos(pi * q[0]); };
    events[0].stop_if = [](double, std::span<const double> q) { return q[0] > 2.0; };
    std::array<double, 1> y{0.0};
    const auto out = solver.integrate(0.0, y, 10.0, events);
    REQUIRE(out.status == CvodeSolver::Outcome::Status::event);
    CHECK(close(out.t, 2.5, 1e-9));
  }

  TEST_CASE("a non-terminal root whose function stays zero past it is passed through") {
    // g = max(0, 1 - y) reaches zero at y = 1 and stays there: CVODE alone stops with
    // CV_ILL_INPUT ("root found at and very near t"); the solver restarts there and runs on to
    // the terminal event at y = 2, with y = t exact.
    CvodeSolver::Options o;
    o.max_step = 0.1;
    CvodeSolver solver(
        1, [](double, std::span<const double>, std::span<double> dy) { dy[0] = 1.0; }, o);
    std::vector<CvodeSolver::Event> events(2);
    events[0].g = [](double, std::span<const double> q) { return std::max(0.0, 1.0 - q[0]); };
    events[0].stop_if = [](double, std::span<const double>) { return false; };
    events[1].g = [](double, std::span<const double> q) { return q[0] - 2.0; };
    std::array<double, 1> y{0.0};
    const auto out = solver.integrate(0.0, y, 10.0, events);
    REQUIRE(out.status == CvodeSolver::Outcome::Status::event);
    CHECK(out.event == 1);
    CHECK(close(out.t, 2.0, 1e-9));
    CHECK(close(y[0], 2.0, 1e-9));
  }

  TEST_CASE("the observer sees t0, every output interval and the end") {
    CvodeSolver solver(
        1, [](double, std::span<const double> y, std::span<double> dy) { dy[0] = y[0]; });
    std::vector<double> ts, ys;
    std::array<double, 1> y{1.0};
    solver.integrate(
        0.0, y, 1.0, {},
        [&](double t, std::span<const double> q) {
          ts.push_back(t);
          ys.push_back(q[0]);
        },
        0.1);
    REQUIRE(ts.size() == 11);
    for (std::size_t k = 0; k < ts.size(); ++k) {
      CHECK(close(ts[k], 0.1 * static_cast<double>(k), 1e-12));
      CHECK(close(ys[k], std::exp(ts[k]), 1e-8));
    }
    // output_interval = 0: every internal step, in increasing t.
    ts.clear();
    y[0] = 1.0;
    const auto out = solver.integrate(0.0, y, 1.0, {},
                                      [&](double t, std::span<const double>) { ts.push_back(t); });
    CHECK(ts.size() >= 3);
    CHECK(ts.front() == 0.0);
    CHECK(ts.back() == 1.0);
    CHECK(std::is_sorted(ts.begin(), ts.end()));
    CHECK(static_cast<long>(ts.size()) <= out.steps + 2);
  }

  TEST_CASE("t_max caps the integration") {
    CvodeSolver::Options o;
    o.t_max = 0.25;
    CvodeSolver solver(
        1, [](double, std::span<const double>, std::span<double> dy) { dy[0] = 1.0; }, o);
    std::array<double, 1> y{0.0};
    const auto out = solver.integrate(0.0, y, std::numeric_limits<double>::infinity());
    CHECK(out.status == CvodeSolver::Outcome::Status::t_max_reached);
    CHECK(out.t == 0.25);
    CHECK(close(y[0], 0.25, 1e-12));
  }

  TEST_CASE("an exception thrown by the rhs or an event crosses CVODE and is rethrown") {
    CvodeSolver solver(1, [](double t, std::span<const double>, std::span<double> dy) {
      if (t > 0.3)
        throw std::domain_error("rhs broke at t > 0.3");
      dy[0] = 1.0;
    });
    std::array<double, 1> y{0.0};
    CHECK_THROWS_WITH_AS(solver.integrate(0.0, y, 1.0), "rhs broke at t > 0.3", std::domain_error);
    // Still usable afterwards (below the failing time).
    y[0] = 0.0;
    CHECK_NOTHROW(solver.integrate(0.0, y, 0.2));
    CHECK(close(y[0], 0.2, 1e-10));

    std::vector<CvodeSolver::Event> events(1);
    events[0].g = [](double t, std::span<const double>) -> double {
      if (t > 0.1)
        throw chute::InputError("event.key", "bad event");
      return 1.0;
    };
    y[0] = 0.0;
    CHECK_THROWS_AS(solver.integrate(0.0, y, 0.25, events), chute::InputError);
  }

  TEST_CASE("a RecoverableError makes CVODE retry and a persistent one is rethrown") {
    int calls = 0;
    CvodeSolver solver(1, [&](double, std::span<const double> y, std::span<double> dy) {
      if (++calls == 10)
        throw RecoverableError("try a smaller step");
      dy[0] = -y[0];
    });
    std::array<double, 1> y{1.0};
    CHECK_NOTHROW(solver.integrate(0.0, y, 2.0));
    CHECK(calls > 10);
    CHECK(close(y[0], std::exp(-2.0), 1e-8));

    CvodeSolver stuck(1, [](double t, std::span<const double>, std::span<double> dy) {
      if (t > 0.5)
        throw RecoverableError("cannot evaluate past t = 0.5");
      dy[0] = 1.0;
    });
    y[0] = 0.0;
    CHECK_THROWS_AS(stuck.integrate(0.0, y, 1.0), RecoverableError);
  }

  TEST_CASE("a CVODE failure throws InternalError naming the function and the flag") {
    CvodeSolver::Options o;
    o.max_steps = 3;
    CvodeSolver solver(
        1,
        [](double t, std::span<const double>, std::span<double> dy) { dy[0] = std::cos(50 * t); },
        o);
    std::array<double, 1> y{0.0};
    try {
      solver.integrate(0.0, y, 100.0);
      FAIL("expected InternalError");
    } catch (const chute::InternalError& e) {
      const std::string what = e.what();
      CHECK(what.find("CVode") != std::string::npos);
      CHECK(what.find("CV_TOO_MUCH_WORK") != std::string::npos);
    }
  }

  TEST_CASE("misuse is an InternalError") {
    CvodeSolver solver(
        2, [](double, std::span<const double>, std::span<double> dy) { dy[0] = dy[1] = 0.0; });
    std::array<double, 1> wrong{0.0};
    CHECK_THROWS_AS(solver.integrate(0.0, wrong, 1.0), chute::InternalError);
    std::array<double, 2> y{0.0, 0.0};
    CHECK_THROWS_AS(solver.integrate(1.0, y, 0.5), chute::InternalError);
  }
}

// ================================================================================================
TEST_SUITE("design.stream") {

  TEST_CASE("rectangular burden: A_b = mdot / (rho V_b), h_b = A_b / b_w, y_c = h_b / 2") {
    const BurdenSection b = burden_section(rectangular_load(2.0, 300.0));
    CHECK(close(b.A_b, 0.15, 1e-15));
    CHECK(close(b.h_b, 0.15, 1e-15));
    CHECK(close(b.y_c, 0.075, 1e-15));
    CHECK(b.h_top == b.h_b);
  }

  TEST_CASE("CEMA troughed section: a vanishing surcharge angle leaves the trapezoid, finite") {
    TroughedBelt t = cema_1200();
    const double s = 0.55, half_l = 0.5 * t.centre_roll;
    const double x_c = half_l + (s - half_l) * std::cos(t.trough_angle);
    const double z = (s - half_l) * std::sin(t.trough_angle);
    // Parabolic segment (2/3) x_c^2 a: continuous with the exact circular segment at a = 1e-3
    // (their difference is O(a^3) relative).
    t.surcharge_angle = 1e-3 * (1 + 1e-12);
    const double exact = troughed_fill(t, s).area;
    t.surcharge_angle = 1e-3;
    CHECK(close(troughed_fill(t, s).area, exact, 1e-6));
    // At 1e-300 rad (1e-300 deg in a case file) r = x_c / sin a overflows; the trapezoid remains.
    for (double a : {1e-300, 1e-200, 1e-12}) {
      t.surcharge_angle = a;
      const TroughFill f = troughed_fill(t, s);
      CHECK(std::isfinite(f.centroid));
      CHECK(close(f.area, (half_l + x_c) * z, 1e-9));
      CHECK(close(f.crest, z, 1e-9));
    }
  }

  TEST_CASE("CEMA troughed section: area and centroid agree with a polygon of the shape") {
    const TroughedBelt t = cema_1200();
    for (double s : {0.1, 0.3, 0.45, 0.55}) {
      const TroughFill f = troughed_fill(t, s);
      // The section as a polygon: belt from the left contact via the rolls to the right contact,
      // then the surcharge arc back over the top.
      const double half_l = 0.5 * t.centre_roll;
      double x_c = s, z = 0.0;
      if (s > half_l) {
        x_c = half_l + (s - half_l) * std::cos(t.trough_angle);
        z = (s - half_l) * std::sin(t.trough_angle);
      }
      std::vector<std::array<double, 2>> poly;
      poly.push_back({-x_c, z});
      if (s > half_l) {
        poly.push_back({-half_l, 0.0});
        poly.push_back({half_l, 0.0});
      }
      const double a = t.surcharge_angle, r = x_c / std::sin(a), yc0 = z - r * std::cos(a);
      constexpr int n = 20000;
      for (int k = 0; k <= n; ++k) {
        const double phi = pi / 2 - a + 2 * a * k / n;
        poly.push_back({r * std::cos(phi), yc0 + r * std::sin(phi)});
      }
      double A = 0.0, Cy = 0.0;
      for (std::size_t i = 0; i < poly.size(); ++i) {
        const auto& p = poly[i];
        const auto& q = poly[(i + 1) % poly.size()];
        const double cr = p[0] * q[1] - q[0] * p[1];
        A += 0.5 * cr;
        Cy += (p[1] + q[1]) * cr;
      }
      Cy /= 6.0 * A;
      CHECK(close(f.area, std::abs(A), 1e-7));
      CHECK(close(f.centroid, Cy, 1e-7));
      CHECK(close(f.crest, z + r * (1 - std::cos(a)), 1e-12));
      CHECK(close(f.half_chord, x_c, 1e-15));
    }
  }

  TEST_CASE("CEMA troughed burden: the fill carries A_b and over capacity is an input error") {
    BeltLoad l = rectangular_load(3.0, 0.0);
    l.section = BeltSection::cema_troughed;
    l.trough = cema_1200();
    l.rho_bulk = 2000.0;
    const BurdenSection empty = burden_section(l);
    CHECK(empty.capacity > 0.05);
    CHECK(empty.A_b == 0.0);
    l.mdot = 0.6 * empty.capacity * l.rho_bulk * l.V_b; // 60 % of CEMA's capacity
    const BurdenSection b = burden_section(l);
    CHECK(close(b.fill, 0.6, 1e-9));
    CHECK(close(troughed_fill(l.trough, b.contact).area, b.A_b, 1e-9));
    CHECK(close(b.h_b * b.b_w, b.A_b, 1e-12));
    CHECK(b.y_c > 0.0);
    CHECK(b.y_c < b.h_top);
    CHECK_FALSE(b.beyond_edge_distance);
    l.mdot = 1.05 * empty.capacity * l.rho_bulk * l.V_b;
    CHECK(burden_section(l).beyond_edge_distance);
    l.mdot = 10.0 * empty.capacity * l.rho_bulk * l.V_b;
    CHECK(key_of([&] { burden_section(l); }) == "belt.throughput");
  }

  TEST_CASE("stream width: example 05's flattened burden, capped at the chute width") {
    // Example 05: B = 1.6 m, l_c = 0.6 m, lambda = 35 deg, alpha_s = 20 deg; 4000 t/h of
    // 2190 kg/m^3 at 4.5 m/s: A_b = 1111.11 / (2190 * 4.5) = 0.112746 m^2. Bisection of A(s) by
    // hand (python, §3.1's formulas): s = 0.462561 m, so w = 0.162561 m on each wing, chord
    // 2 (0.3 + w cos 35 deg) = 0.866324 m, and the flattened belt carries the burden on its
    // wetted width 2 s = 0.925121 m (rectangular-equivalent depth A_b / 2 s = 0.121872 m).
    BeltLoad l;
    l.key = "conveyor";
    l.mdot = 4000.0 / 3.6;
    l.rho_bulk = 2190.0;
    l.V_b = 4.5;
    l.section = BeltSection::cema_troughed;
    l.trough.belt_width = 1.6;
    l.trough.centre_roll = 0.6;
    l.trough.trough_angle = 35 * deg;
    l.trough.surcharge_angle = 20 * deg;
    const BurdenSection b = burden_section(l);
    CHECK(close(b.A_b, 0.1127459, 1e-6));
    CHECK(close(b.b_w, 0.866324, 1e-5));
    CHECK(close(flattened_burden_width(l, b), 0.925121, 1e-5));
    // The 1.6 m chute is wider: the stream keeps 0.925 m and has free flanks (no side walls).
    const StreamWidth w = stream_width(l, b, 1.6);
    CHECK(close(w.b_s, 0.925121, 1e-5));
    CHECK(w.source == StreamWidthSource::flattened_burden);
    CHECK_FALSE(w.confined);
    // Its thickness at 7.273 m/s (the hood entry of example 05): 1111.11 / (2190 * 0.925121 *
    // 7.273) = 75.41 mm, against 43.60 mm if it spread at once to the 1.6 m chute.
    CHECK(close(l.mdot / (l.rho_bulk * w.b_s * 7.273), 0.075407, 1e-4));
    // A 0.8 m chute confines it: b_s = 0.8 m, on the side walls.
    const StreamWidth narrow = stream_width(l, b, 0.8);
    CHECK(narrow.b_s == 0.8);
    CHECK(narrow.source == StreamWidthSource::chute_width);
    CHECK(narrow.confined);
    // Given widths: up to the chute width; the chute width itself is confined.
    CHECK(stream_width(l, b, 1.6, 1.2).b_s == 1.2);
    CHECK_FALSE(stream_width(l, b, 1.6, 1.2).confined);
    CHECK(stream_width(l, b, 1.6, 1.6).confined);
    CHECK(key_of([&] { stream_width(l, b, 1.6, 1.7); }) == "design.stream_width");
    CHECK(key_of([&] { stream_width(l, b, 1.6, 0.0); }) == "design.stream_width");
    CHECK(key_of([&] { stream_width(l, b, 0.0); }) == "design.chute_width");
    // At 100 % of CEMA's load the wetted width is B - 2 c, c = 0.055 * 1.6 + 0.02286 = 0.11086 m:
    // 1.37828 m.
    l.mdot = b.capacity * l.rho_bulk * l.V_b;
    CHECK(close(flattened_burden_width(l, burden_section(l)), 1.37828, 1e-6));
    // A rectangular section keeps its width.
    const BeltLoad r = rectangular_load(2.0);
    CHECK(flattened_burden_width(r, burden_section(r)) == 1.0);
  }

  TEST_CASE("stream width sweep: more throughput never narrows the stream, chord <= 2 s <= B") {
    BeltLoad l;
    l.rho_bulk = 2000.0;
    l.V_b = 4.0;
    l.section = BeltSection::cema_troughed;
    l.trough = cema_1200();
    double last = 0.0;
    for (double mdot = 50.0; mdot <= 900.0; mdot += 50.0) {
      l.mdot = mdot;
      const BurdenSection b = burden_section(l);
      const double w = flattened_burden_width(l, b);
      CHECK(w > last);
      CHECK(w >= b.b_w);
      CHECK(w <= l.trough.belt_width);
      const StreamWidth s = stream_width(l, b, 1.0);
      CHECK(s.b_s == std::min(w, 1.0));
      last = w;
    }
  }

  TEST_CASE("head chute: hood and spoon carry the stream at its own width") {
    // The typical input: a 1.39 m rectangular burden (4000 t/h, 2200 kg/m^3) in a 1.6 m chute.
    HeadChuteInput in = chute::testing::typical_head_chute();
    const HeadChuteDesign free = design_head_chute(in);
    REQUIRE(free.status == HeadChuteDesign::Status::designed);
    CHECK(close(free.stream.b_s, 1.39, 1e-12)); // the flattened burden, narrower than the chute
    CHECK_FALSE(free.stream.confined);
    // Every station's thickness is mdot / (rho_s b_s v): 1111.1 / (2200 * 1.39 v).
    for (const auto* f : {&free.hood_flow, &free.spoon_flow})
      for (const auto& st : f->stations)
        CHECK(close(st.h, in.load.mdot / (in.rho_s * 1.39 * st.v), 1e-9));
    // Confined at the chute width: thinner (1.39 / 1.6 of the thickness at the same speed) and
    // slowed by the side walls (K_v = 0.4 now applies).
    in.stream_width = 1.6;
    const HeadChuteDesign walls = design_head_chute(in);
    REQUIRE(walls.status == HeadChuteDesign::Status::designed);
    CHECK(walls.stream.confined);
    CHECK(walls.stream.source == StreamWidthSource::given);
    for (const auto& st : walls.spoon_flow.stations)
      CHECK(close(st.h, in.load.mdot / (in.rho_s * 1.6 * st.v), 1e-9));
    CHECK(walls.exit_speed < free.exit_speed);
    CHECK(walls.max_pressure < free.max_pressure);
    in.stream_width = 1.7;
    CHECK(key_of([&] { design_head_chute(in); }) == "design.stream_width");
  }

  TEST_CASE("horizontal belt: tangent point iff X >= 1, else wrap at acos X") {
    const PulleyDischarge slow = head_pulley_discharge(rectangular_load(1.5), pulley());
    CHECK(slow.status == PulleyDischargeStatus::wrap);
    CHECK(close(slow.R_b, 0.51 + 0.5 * 100.0 / 1500.0, 1e-14));
    CHECK(close(slow.centroid.X, 1.5 * 1.5 / (g * slow.R_b), 1e-14));
    CHECK(close(slow.centroid.theta_d, std::acos(slow.centroid.X), 1e-14));
    const auto& c = slow.centroid;
    CHECK(close(c.launch.x, c.R * std::sin(c.theta_d), 1e-14));
    CHECK(close(c.launch.w, -c.V_d * std::sin(c.theta_d), 1e-14));
    CHECK(c.psi_0 == -c.theta_d);
    // Each layer has its own radius and X; under classical kinematics the burden leaves as a
    // block at the centroid's angle (§3.2, test_stream_layers.cpp).
    CHECK(slow.lower.R < slow.centroid.R);
    CHECK(slow.centroid.R < slow.upper.R);
    CHECK(slow.lower.X > slow.upper.X);
    CHECK(slow.lower.theta_d == slow.centroid.theta_d);
    CHECK(slow.upper.theta_d == slow.centroid.theta_d);

    const PulleyDischarge fast = head_pulley_discharge(rectangular_load(4.0), pulley());
    CHECK(fast.status == PulleyDischargeStatus::tangent_point);
    CHECK(fast.centroid.theta_d == 0.0);
    CHECK(fast.centroid.launch.u == 4.0);
    CHECK(fast.provenance == chute::Provenance::standard);
  }

  TEST_CASE("X = cos theta_0 exactly discharges at the tangent point") {
    double theta_d = -1.0;
    CHECK(discharge_condition(1.0, 0.0, pi, theta_d) == PulleyDischargeStatus::tangent_point);
    CHECK(theta_d == 0.0);
    CHECK(discharge_condition(std::cos(0.2), 0.2, pi, theta_d) ==
          PulleyDischargeStatus::tangent_point);
    CHECK(theta_d == 0.2);
    CHECK(discharge_condition(-1.5, 0.0, pi, theta_d) == PulleyDischargeStatus::carried_back);
    CHECK(discharge_condition(-0.5, 0.0, 100 * deg, theta_d) ==
          PulleyDischargeStatus::carried_back);
  }

  TEST_CASE("declined and inclined belts: tangent point needs X >= cos alpha_b (CKIT)") {
    // V_b with X about 0.9 at the centroid: wraps on a horizontal belt ...
    const BeltLoad l = rectangular_load(std::sqrt(0.9 * g * 0.5433), 100.0);
    const PulleyDischarge flat = head_pulley_discharge(l, pulley());
    REQUIRE(flat.centroid.X > std::cos(30 * deg));
    REQUIRE(flat.centroid.X < 1.0);
    CHECK(flat.status == PulleyDischargeStatus::wrap);
    // ... and leaves at the tangent point theta_0 = 30 deg of a belt declined by 30 deg,
    const PulleyDischarge down = head_pulley_discharge(l, pulley(-30 * deg));
    CHECK(down.status == PulleyDischargeStatus::tangent_point);
    CHECK(close(down.centroid.theta_d, 30 * deg, 1e-14));
    // ... or at theta_0 = -30 deg (before TDC) of a belt inclined by 30 deg.
    const PulleyDischarge up = head_pulley_discharge(l, pulley(30 * deg));
    CHECK(up.status == PulleyDischargeStatus::tangent_point);
    CHECK(close(up.centroid.theta_d, -30 * deg, 1e-14));
    CHECK(up.centroid.launch.w > 0.0); // launched upwards
    // A belt declined by 10 deg with X below cos 10 deg wraps to acos X > theta_0.
    const BeltLoad slow = rectangular_load(1.5);
    const PulleyDischarge d10 = head_pulley_discharge(slow, pulley(-10 * deg));
    CHECK(d10.status == PulleyDischargeStatus::wrap);
    CHECK(close(d10.centroid.theta_d, std::acos(d10.centroid.X), 1e-14));
  }

  TEST_CASE("rigid rotation: layer speeds V_b R / R_s") {
    HeadPulley p = pulley();
    p.kinematics = BurdenKinematics::rigid_rotation;
    const PulleyDischarge d = head_pulley_discharge(rectangular_load(1.5), p);
    CHECK(d.lower.V_d == 1.5);
    CHECK(close(d.centroid.V_d, 1.5 * d.R_b / d.R_s, 1e-14));
    CHECK(close(d.upper.V_d, 1.5 * (d.R_s + d.burden.h_top) / d.R_s, 1e-14));
  }

  TEST_CASE(
      "adhesion: X_eff = X - sigma_hold / (rho g h_b kappa_b) and strong adhesion carries back") {
    HeadPulley p = pulley();
    p.sigma_hold = 50.0;
    const PulleyDischarge d = head_pulley_discharge(rectangular_load(2.0), p);
    const double shift = 50.0 / (1000.0 * g * d.burden.h_b * d.kappa_b);
    CHECK(close(d.centroid.X_eff, d.centroid.X - shift, 1e-14));
    CHECK(close(d.lower.X_eff, d.lower.X - shift, 1e-14));
    CHECK(d.status == PulleyDischargeStatus::wrap);
    CHECK(close(d.centroid.theta_d, std::acos(d.centroid.X_eff), 1e-14));
    CHECK(d.delayed_by_adhesion);
    CHECK(d.provenance == chute::Provenance::derived);
    p.sigma_hold = 5000.0;
    const PulleyDischarge stuck = head_pulley_discharge(rectangular_load(2.0), p);
    CHECK(stuck.status == PulleyDischargeStatus::carried_back);
    CHECK(stuck.delayed_by_adhesion);
    p.sigma_hold = 0.0;
    CHECK_FALSE(head_pulley_discharge(rectangular_load(2.0), p).delayed_by_adhesion);
  }

  TEST_CASE("no burden: mdot = 0 is no_transport") {
    const PulleyDischarge d = head_pulley_discharge(rectangular_load(2.0, 0.0), pulley());
    CHECK(d.status == PulleyDischargeStatus::no_transport);
    CHECK_FALSE(stream_trajectories(d, AirDrag{}, std::nullopt).centroid);
  }

  TEST_CASE("bad discharge input throws InputError with the key") {
    CHECK(key_of([] { head_pulley_discharge(rectangular_load(0.0), pulley()); }) == "belt.V_b");
    CHECK(key_of([] { head_pulley_discharge(rectangular_load(2.0), pulley(90 * deg)); }) ==
          "head_pulley.alpha_b");
    CHECK(key_of([] { head_pulley_discharge(rectangular_load(2.0), pulley(-95 * deg)); }) ==
          "head_pulley.alpha_b");
    BeltLoad l = rectangular_load(2.0);
    l.b_w = -1.0;
    CHECK(key_of([&] { head_pulley_discharge(l, pulley()); }) == "belt.b_w");
    HeadPulley p = pulley();
    p.R_h = 0.0;
    CHECK(key_of([&] { head_pulley_discharge(rectangular_load(2.0), p); }) == "head_pulley.R_h");
    p = pulley();
    p.sigma_hold = -1.0;
    CHECK(key_of([&] { head_pulley_discharge(rectangular_load(2.0), p); }) ==
          "head_pulley.sigma_hold");
    l = rectangular_load(2.0);
    l.section = BeltSection::cema_troughed;
    l.trough = cema_1200();
    l.trough.trough_angle = 90 * deg;
    CHECK(key_of([&] { burden_section(l); }) == "belt.trough.trough_angle");
  }

  TEST_CASE("ballistic trajectory: CVODE agrees with the closed form and with y(x)") {
    const LaunchState s{0.3, 0.55, 3.2, -1.1};
    StreamCarried stream{400.0, 1000.0, 1.0};
    TrajectoryOptions o;
    o.t_max = 1.5;
    const Trajectory tr = fly(s, stream, AirDrag{}, std::nullopt, o);
    CHECK(tr.status == TrajectoryStatus::free_flight);
    CHECK(tr.stations.size() == 301);
    for (const auto& st : tr.stations) {
      const FlightState f = ballistic(s, st.t);
      CHECK(close(st.x, f.x));
      CHECK(close(st.y, f.y));
      CHECK(close(st.u, f.u));
      CHECK(close(st.w, f.w));
      CHECK(close(st.y, ballistic_height(s, st.x)));
      CHECK(close(st.L, 400.0 / (1000.0 * 1.0 * std::hypot(f.u, f.w)), 1e-6));
    }
  }

  TEST_CASE("linear drag: CVODE agrees with the closed form, and the small k_l series") {
    const LaunchState s{0.0, 0.5, 4.0, 1.0};
    for (double k_l : {0.8, 1e-5}) {
      AirDrag d;
      d.model = DragModel::linear;
      d.k_l = k_l;
      TrajectoryOptions o;
      o.t_max = 2.0;
      const Trajectory tr = fly(s, {100.0, 1000.0, 1.0}, d, std::nullopt, o);
      for (const auto& st : tr.stations) {
        const FlightState f = linear_drag(s, k_l, st.t);
        CHECK(close(st.x, f.x));
        CHECK(close(st.y, f.y));
        CHECK(close(st.u, f.u));
        CHECK(close(st.w, f.w));
      }
    }
    // The series (k_l t < 1e-3) joins the closed form; k_l = 0 is the ballistic case.
    const double t = 1.0;
    const FlightState below = linear_drag(s, 0.999999e-3, t),
                      above = linear_drag(s, 1.000001e-3, t);
    CHECK(close(below.x, above.x, 1e-6));
    CHECK(close(below.y, above.y, 1e-6));
    const FlightState zero = linear_drag(s, 0.0, t), none = ballistic(s, t);
    CHECK(zero.x == none.x);
    CHECK(close(zero.y, none.y, 1e-15));
  }

  TEST_CASE("quadratic drag: C_D branches, finite at rest, terminal velocity") {
    CHECK(close(drag_coefficient(1.0), 24.0 * 1.15, 1e-14));
    CHECK(drag_coefficient(5000.0) == 0.44);
    AirDrag d;
    d.model = DragModel::quadratic;
    d.rho_p = 4000.0;
    d.d_p = 0.005;
    CHECK(std::isfinite(drag_rate(d, 0.0)));
    CHECK(drag_rate(d, 0.0) > 0.0);
    // Falling from rest for 30 s: w -> -v_t with 3 rho_air C_D v_t^2 / (4 rho_p d_p) = g.
    TrajectoryOptions o;
    o.t_max = 30.0;
    o.output_interval = 0.05;
    const Trajectory newton = fly({0.0, 0.0, 0.0, 0.0}, {1.0, 1000.0, 1.0}, d, std::nullopt, o);
    const double v_t = std::sqrt(4.0 * d.rho_p * d.d_p * g / (3.0 * d.rho_air * 0.44));
    REQUIRE(d.rho_air * v_t * d.d_p / d.mu_air > 1000.0); // Newton regime
    CHECK(close(newton.stations.back().w, -v_t, 1e-6));
    CHECK(newton.provenance == chute::Provenance::published_rederived);
    CHECK_FALSE(newton.reynolds_beyond_range);
    // Stokes branch (d_p = 0.2 mm): v_t where drag_rate(v) v = g, by bisection.
    d.d_p = 2e-4;
    double lo = 0.0, hi = 100.0;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (drag_rate(d, mid) * mid < g ? lo : hi) = mid;
    }
    o.t_max = 10.0;
    const Trajectory stokes = fly({0.0, 0.0, 0.0, 0.0}, {1.0, 1000.0, 1.0}, d, std::nullopt, o);
    REQUIRE(d.rho_air * lo * d.d_p / d.mu_air < 1000.0);
    CHECK(close(stokes.stations.back().w, -lo, 1e-6));
  }

  TEST_CASE("hits a target: the intersection with a plane at an exactly known time") {
    const PulleyDischarge d = head_pulley_discharge(rectangular_load(4.0, 500.0), pulley());
    REQUIRE(d.status == PulleyDischargeStatus::tangent_point);
    Target floor;
    floor.polyline = {{-1.0, -2.0}, {10.0, -2.0}};
    const Trajectory tr = fly(d.centroid.launch, {500.0, 1000.0, 1.0}, AirDrag{}, floor);
    REQUIRE(tr.status == TrajectoryStatus::hits);
    const double t_hit = std::sqrt(2.0 * (d.R_b + 2.0) / g); // w_0 = 0 at the tangent point
    CHECK(close(tr.hit->at.t, t_hit, 1e-9));
    CHECK(close(tr.hit->at.x, 4.0 * t_hit, 1e-9));
    CHECK(std::abs(tr.hit->at.y + 2.0) < 1e-9);
    CHECK(tr.hit->segment == 0);
    CHECK(close(tr.hit->along, 4.0 * t_hit + 1.0, 1e-9));
    CHECK(close(tr.hit->impingement, std::atan2(g * t_hit, 4.0), 1e-9));
    CHECK(tr.stations.back().t == tr.hit->at.t);

    // An inclined plate: the parabola meets the line y = 0.5 - 1.5 (x - 1) where a quadratic in t
    // vanishes.
    const LaunchState s = d.centroid.launch;
    Target plate;
    plate.polyline = {{1.0, 0.5}, {3.0, -2.5}};
    const Trajectory tp = fly(s, {500.0, 1000.0, 1.0}, AirDrag{}, plate);
    REQUIRE(tp.status == TrajectoryStatus::hits);
    // y0 + w0 t - g t^2 / 2 = 0.5 - 1.5 (x0 + u0 t - 1)
    const double A = -0.5 * g, B = s.w + 1.5 * s.u, C = s.y - 0.5 + 1.5 * (s.x - 1.0);
    const double r1 = (-B + std::sqrt(B * B - 4 * A * C)) / (2 * A);
    const double r2 = (-B - std::sqrt(B * B - 4 * A * C)) / (2 * A);
    const double t_p = std::min(r1 > 0 ? r1 : r2, r2 > 0 ? r2 : r1); // first crossing
    REQUIRE(t_p > 0.0);
    CHECK(close(tp.hit->at.t, t_p, 1e-9));
  }

  TEST_CASE(
      "hits the second segment of a polyline after crossing the first one's line outside it") {
    const LaunchState s{0.0, 0.57, 4.0, 0.0};
    Target t;
    // A shelf at y = -0.2 for x in [3, 5] (its line is crossed at x = 1.6, outside it), then a
    // wall x = 5 down to y = -10, reached at t = 5 / 4 exactly.
    t.polyline = {{3.0, -0.2}, {5.0, -0.2}, {5.0, -10.0}};
    const Trajectory tr = fly(s, {100.0, 1000.0, 1.0}, AirDrag{}, t);
    REQUIRE(tr.status == TrajectoryStatus::hits);
    CHECK(tr.hit->segment == 1);
    CHECK(close(tr.hit->at.t, 1.25, 1e-9));
    CHECK(close(tr.hit->at.y, 0.57 - 0.5 * g * 1.25 * 1.25, 1e-9));
    CHECK(close(tr.hit->along, -0.2 - tr.hit->at.y, 1e-9));
  }

  TEST_CASE("misses the target: passes below it, or it is out of reach") {
    const LaunchState s{0.0, 0.57, 4.0, 0.0};
    Target far;
    far.polyline = {{10.0, 0.0}, {11.0, 0.0}};
    const Trajectory below = fly(s, {100.0, 1000.0, 1.0}, AirDrag{}, far);
    CHECK(below.status == TrajectoryStatus::misses_target);
    CHECK_FALSE(below.hit);
    CHECK(close(below.stations.back().y, 0.0, 1e-6, 1.0)); // stopped at the target's lowest level
    Target high;
    high.polyline = {{1.0, 5.0}, {2.0, 5.0}};
    const Trajectory beyond = fly(s, {100.0, 1000.0, 1.0}, AirDrag{}, high);
    CHECK(beyond.status == TrajectoryStatus::misses_target);
    CHECK(close(beyond.stations.back().x, 2.0, 1e-6));
    Target bad;
    bad.polyline = {{1.0, 5.0}};
    CHECK(key_of([&] { fly(s, {100.0, 1000.0, 1.0}, AirDrag{}, bad); }) == "target");
  }

  TEST_CASE("upper and lower stream boundaries fly from their own discharge points") {
    const PulleyDischarge d = head_pulley_discharge(rectangular_load(1.8, 300.0), pulley());
    Target floor;
    floor.polyline = {{-1.0, -2.0}, {10.0, -2.0}};
    const StreamTrajectories st = stream_trajectories(d, AirDrag{}, floor);
    REQUIRE(st.lower);
    REQUIRE(st.centroid);
    REQUIRE(st.upper);
    CHECK(st.lower->status == TrajectoryStatus::hits);
    CHECK(st.upper->status == TrajectoryStatus::hits);
    CHECK(close(std::hypot(st.lower->stations.front().x, st.lower->stations.front().y), d.R_s,
                1e-12));
    CHECK(close(std::hypot(st.upper->stations.front().x, st.upper->stations.front().y),
                d.R_s + d.burden.h_top, 1e-12));
    for (const auto& s : st.centroid->stations)
      CHECK(close(s.L, 300.0 / (1000.0 * 1.0 * s.speed), 1e-12));
    CHECK(close(st.centroid->stations.front().L, d.burden.h_b, 1e-12)); // L_o = h_b at V_b
  }

  TEST_CASE("bad trajectory input throws InputError") {
    AirDrag d;
    d.model = DragModel::quadratic;
    d.rho_p = 4000.0;
    d.d_p = -0.01;
    CHECK(key_of([&] { fly({}, {1.0, 1000.0, 1.0}, d, std::nullopt); }) == "drag.d_p");
    CHECK(key_of([&] { fly({}, {1.0, 1000.0, -1.0}, AirDrag{}, std::nullopt); }) == "stream.b_w");
  }
}

// ================================================================================================
TEST_SUITE("design.flow") {

  TEST_CASE("straight chute, constant mu: v^2 = v_0^2 + 2 g s (sin - mu cos) at every station") {
    const double theta = 35 * deg, mu = 0.4;
    const ChuteFlowResult r = chute_flow(straight_chute(theta, 4.0), inflow(1.5), friction(mu));
    CHECK(r.status == FlowStatus::exits);
    CHECK(r.provenance == chute::Provenance::standard);
    CHECK(r.stations.size() == 51);
    for (const auto& st : r.stations) {
      CHECK(close(st.v * st.v, straight_chute_v2(1.5, theta, mu, st.s)));
      CHECK(close(st.x, st.s * std::cos(theta), 1e-9));
      CHECK(close(st.y, -st.s * std::sin(theta), 1e-9));
      CHECK(close(st.h, 200.0 / (2000.0 * 0.4 * st.v), 1e-12));
      CHECK(close(st.p, 2000.0 * st.h * g * std::cos(theta), 1e-9));
    }
    CHECK(close(r.end.s, 4.0, 1e-15));
    const LaunchState l = r.launch();
    CHECK(close(l.u, r.end.v * std::cos(theta), 1e-12));
    CHECK(close(l.w, -r.end.v * std::sin(theta), 1e-12));
  }

  TEST_CASE("straight chute shallower than atan mu stalls where the closed form says") {
    const double theta = 20 * deg, mu = 0.6, v_0 = 2.0;
    FlowOptions o;
    const ChuteFlowResult r = chute_flow(straight_chute(theta, 10.0), inflow(v_0), friction(mu), o);
    REQUIRE(r.status == FlowStatus::stall);
    const double decel = 2 * g * (mu * std::cos(theta) - std::sin(theta));
    CHECK(close(r.end.s, (v_0 * v_0 - o.v_stall * o.v_stall) / decel, 1e-6));
    CHECK(close(r.end.v, o.v_stall, 1e-6));
    REQUIRE(r.s_stall_closed_form);
    CHECK(close(*r.s_stall_closed_form, *straight_chute_stall_distance(v_0, theta, mu), 1e-15));
    CHECK(close(*r.s_stall_closed_form, v_0 * v_0 / decel, 1e-14));
    CHECK_FALSE(straight_chute_stall_distance(v_0, 40 * deg, mu));
  }

  TEST_CASE("side walls: integrator agrees with the closed form above and below v*") {
    ChuteFriction f = friction(0.5, 0.5);
    // Accelerating (v_0 > v* at 40 deg) and decelerating (a < 0 at 25 deg).
    for (const auto& [theta, v_0, L] :
         {std::array<double, 3>{40 * deg, 2.0, 5.0}, std::array<double, 3>{25 * deg, 3.0, 3.0}}) {
      const ChuteFlowResult r = chute_flow(straight_chute(theta, L), inflow(v_0), f);
      REQUIRE(r.status == FlowStatus::exits);
      CHECK(r.provenance == chute::Provenance::published_rederived);
      const SideWallCoefficients c = side_wall_coefficients(theta, f, 200.0, 2000.0, 0.4);
      for (const auto& st : r.stations) {
        if (st.s == 0.0)
          continue;
        const auto s_cf = side_wall_distance(c, v_0, st.v);
        REQUIRE(s_cf);
        CHECK(close(*s_cf, st.s, 1e-6));
        CHECK(close(st.mu_E, 0.5 * (1 + 0.5 * 200.0 / (2000.0 * 0.16 * st.v)), 1e-12));
      }
    }
  }

  TEST_CASE("side walls at theta_c = atan mu: the series branch, and the stall") {
    const double mu = 0.5, theta = std::atan(mu), v_0 = 2.0;
    ChuteFriction f = friction(mu, 0.5);
    const SideWallCoefficients c = side_wall_coefficients(theta, f, 200.0, 2000.0, 0.4);
    REQUIRE(std::abs(c.a * v_0 / c.b) < 1e-3);
    FlowOptions o;
    const ChuteFlowResult r = chute_flow(straight_chute(theta, 10.0), inflow(v_0), f, o);
    REQUIRE(r.status == FlowStatus::stall);
    CHECK(close(r.end.s, *side_wall_distance(c, v_0, o.v_stall), 1e-6));
    REQUIRE(r.s_stall_closed_form);
    CHECK(close(*r.s_stall_closed_form, *side_wall_distance(c, v_0, 0.0), 1e-14));
    CHECK(close(*r.s_stall_closed_form, v_0 * v_0 * v_0 / (3 * c.b), 1e-9)); // a = 0
    // Series and exact form agree on either side of the switch |a v_0 / b| = 1e-3.
    const auto exact = [](SideWallCoefficients k, double u0, double u) {
      const double w0 = k.a * u0 - k.b, w = k.a * u - k.b;
      return (0.5 * (w * w - w0 * w0) + 2 * k.b * (w - w0) + k.b * k.b * std::log(w / w0)) /
             (k.a * k.a * k.a);
    };
    const auto series = [](SideWallCoefficients k, double u0, double u) {
      return ((u0 * u0 * u0 - u * u * u) / 3 +
              k.a * (std::pow(u0, 4) - std::pow(u, 4)) / (4 * k.b) +
              k.a * k.a * (std::pow(u0, 5) - std::pow(u, 5)) / (5 * k.b * k.b)) /
             k.b;
    };
    for (double ratio : {0.99e-3, -0.99e-3, 1.01e-3, -1.01e-3}) {
      const SideWallCoefficients k{ratio * c.b / v_0, c.b};
      const double s_lib = *side_wall_distance(k, v_0, 0.5);
      CHECK(close(s_lib, exact(k, v_0, 0.5), 1e-6));
      CHECK(close(s_lib, series(k, v_0, 0.5), 1e-6));
    }
    // b = 0 falls back to the constant-mu form; unreachable speeds are empty.
    CHECK(close(*side_wall_distance({-2.0, 0.0}, 3.0, 1.0), 2.0, 1e-15));
    CHECK_FALSE(side_wall_distance({-2.0, 0.0}, 3.0, 4.0));
    CHECK_FALSE(side_wall_distance({2.0, 1.0}, 0.5, 0.6)); // w_0 = 0: stays at v*
    CHECK(*SideWallCoefficients{2.0, 1.0}.v_star() == 0.5);
  }

  TEST_CASE("concave curve: integrator agrees with the closed form and the pressure rho h (g sin + "
            "v^2/R)") {
    const double R = 2.0, mu = 0.3, th0 = 10 * deg, th1 = 80 * deg, v_0 = 3.0;
    const ChuteFlowResult r = chute_flow(concave_chute(R, th0, th1), inflow(v_0), friction(mu));
    REQUIRE(r.status == FlowStatus::exits);
    CHECK(r.provenance == chute::Provenance::published_rederived);
    for (const auto& st : r.stations) {
      const double th = th0 + st.s / R;
      const double v2 = concave_v2(v_0, th0, th, mu, R);
      CHECK(close(st.v * st.v, v2));
      CHECK(close(st.psi, pi / 2 - th, 1e-9));
      CHECK(close(st.p, 2000.0 * st.h * (g * std::sin(th) + v2 / R), 1e-6));
    }
    CHECK(close(r.end.psi, 10 * deg, 1e-9));
  }

  TEST_CASE("convex curve: integrator agrees with the closed form and the pressure rho h (g cos - "
            "v^2/R)") {
    const double R = 3.0, mu = 0.3, th0 = 20 * deg, th1 = 40 * deg, v_0 = 2.5;
    const ChuteFlowResult r = chute_flow(convex_chute(R, th0, th1), inflow(v_0), friction(mu));
    REQUIRE(r.status == FlowStatus::exits);
    for (const auto& st : r.stations) {
      const double th = th0 + st.s / R;
      const double v2 = convex_v2(v_0, th0, th, mu, R);
      CHECK(close(st.v * st.v, v2));
      CHECK(close(st.p, 2000.0 * st.h * (g * std::cos(th) - v2 / R), 1e-6));
    }
  }

  TEST_CASE("mu = 0 conserves energy on concave, convex and general profiles") {
    const ChuteFlowResult cc =
        chute_flow(concave_chute(1.5, 0.0, 90 * deg), inflow(2.0), friction(0.0));
    CHECK(close(cc.end.v * cc.end.v, 4.0 + 2 * g * 1.5 * (1.0 - 0.0)));
    CHECK(close(concave_v2(2.0, 0.0, 90 * deg, 0.0, 1.5), 4.0 + 2 * g * 1.5));
    const ChuteFlowResult cv = chute_flow(convex_chute(4.0, 0.0, 0.3), inflow(1.0), friction(0.0));
    REQUIRE(cv.status == FlowStatus::exits);
    CHECK(close(cv.end.v * cv.end.v, 1.0 + 2 * g * 4.0 * (1.0 - std::cos(0.3))));
    CHECK(close(convex_v2(1.0, 0.0, 0.3, 0.0, 4.0), 1.0 + 2 * g * 4.0 * (1.0 - std::cos(0.3))));

    ChuteProfile p;
    p.psi_0 = 60 * deg;
    p.x_0 = 1.0;
    p.y_0 = 2.0;
    p.segments = {ChuteSegment::straight(1.0), ChuteSegment::transition(2.0, 0.0, 0.8),
                  ChuteSegment::concave(1.25, 0.5), ChuteSegment::straight(0.5)};
    const ChuteFlowResult r = chute_flow(p, inflow(2.0), friction(0.0));
    REQUIRE(r.status == FlowStatus::exits);
    CHECK(r.segment == 3);
    CHECK(close(r.end.s, 3.5 + 1.25 * 0.5, 1e-14));
    // psi after the transition and arc: 60 deg - (0.8 * 2 / 2) - 0.5.
    CHECK(close(r.end.psi, 60 * deg - 0.8 - 0.5, 1e-9));
    std::size_t last_segment = 0;
    for (const auto& st : r.stations) {
      CHECK(close(st.v * st.v, 4.0 + 2 * g * (2.0 - st.y)));
      CHECK(st.segment >= last_segment);
      last_segment = st.segment;
    }
    CHECK(r.stations.size() ==
          4 * (50 + 1)); // each segment: its entry (both sides of a joint), 50 steps
  }

  TEST_CASE("the joint of a straight lead-in and an arc is sampled on both sides: the pressure "
            "jumps to rho_s h (g cos psi + v^2 / R) at the arc entry") {
    // A spoon's lead-in: 0.5 m straight at 60 deg, then a concave arc R = 1 m turning 0.5 rad;
    // mu = 0, v_0 = 3 m/s, mdot 200 kg/s, rho_s 2000 kg/m^3, b_w 0.4 m. By hand at the joint:
    // v^2 = 9 + 2 g 0.5 sin 60 = 17.4957 m^2/s^2, v = 4.18279 m/s, h = 200 / (2000 0.4 v) =
    // 0.0597688 m; the straight side p = rho_s h g cos 60 = 586.33 Pa, the arc side
    // p = rho_s h (g cos 60 + v^2 / R) = 2000 0.0597688 (4.905 + 17.4957) = 2677.7 Pa.
    ChuteProfile p;
    p.psi_0 = 60 * deg;
    p.segments = {ChuteSegment::straight(0.5), ChuteSegment::concave(1.0, 0.5)};
    const ChuteFlowResult r = chute_flow(p, inflow(3.0), friction(0.0));
    REQUIRE(r.status == FlowStatus::exits);
    std::optional<FlowStation> before, after;
    for (const auto& st : r.stations)
      if (std::abs(st.s - 0.5) < 1e-12)
        (st.segment == 0 ? before : after) = st;
    REQUIRE(before);
    REQUIRE(after); // the arc's entry station, dropped before issue 20
    CHECK(close(before->v, 4.18279, 1e-5));
    CHECK(close(after->v, 4.18279, 1e-5));
    CHECK(close(before->h, 0.0597688, 1e-5));
    CHECK(close(before->p, 586.33, 1e-5));
    CHECK(close(after->p, 2677.7, 1e-4));
    double p_max = 0.0;
    for (const auto& st : r.stations)
      p_max = std::max(p_max, st.p);
    CHECK(p_max >= after->p);
  }

  TEST_CASE("a profile of segments equals the segments run one after another") {
    ChuteProfile p;
    p.psi_0 = 50 * deg;
    p.segments = {ChuteSegment::straight(2.0), ChuteSegment::concave(3.0, 0.4)};
    const ChuteFlowResult whole = chute_flow(p, inflow(1.0), friction(0.35, 0.4));
    const ChuteFlowResult first =
        chute_flow(straight_chute(50 * deg, 2.0), inflow(1.0), friction(0.35, 0.4));
    ChuteProfile second;
    second.psi_0 = first.end.psi;
    second.segments = {ChuteSegment::concave(3.0, 0.4)};
    const ChuteFlowResult rest = chute_flow(second, inflow(first.end.v), friction(0.35, 0.4));
    CHECK(close(whole.end.v, rest.end.v, 1e-8));
    CHECK(close(whole.end.psi, rest.end.psi, 1e-9));
  }

  TEST_CASE("convex separation where v^2 = g R cos theta, as the closed form says") {
    const double R = 1.0, mu = 0.2, th0 = 0.1, v_0 = 1.5;
    const ChuteFlowResult r = chute_flow(convex_chute(R, th0, 1.2), inflow(v_0), friction(mu));
    REQUIRE(r.status == FlowStatus::separation);
    const auto th_sep = convex_separation_angle(v_0, th0, 1.2, mu, R);
    REQUIRE(th_sep);
    CHECK(close(r.end.psi, *th_sep, 1e-6));
    CHECK(close(r.end.v * r.end.v, g * R * std::cos(r.end.psi), 1e-6));
    CHECK(std::abs(r.end.p) < 1e-6 * 2000.0 * r.end.h * g);
    // The separation point launches a trajectory tangent to the surface.
    const LaunchState l = r.launch();
    CHECK(close(std::atan2(-l.w, l.u), r.end.psi, 1e-12));
    // A stream too fast for the curve leaves at its entry.
    const ChuteFlowResult off = chute_flow(convex_chute(R, th0, 1.2), inflow(5.0), friction(mu));
    CHECK(off.status == FlowStatus::separation);
    CHECK(off.end.s == 0.0);
  }

  TEST_CASE("stall on a concave kicker: closed-form stall angle") {
    // A spoon turning the stream from 60 deg to 170 deg from vertical: it climbs and stalls.
    const double R = 1.0, mu = 0.4, th0 = 60 * deg, th1 = 170 * deg, v_0 = 2.0;
    const ChuteFlowResult r = chute_flow(concave_chute(R, th0, th1), inflow(v_0), friction(mu));
    REQUIRE(r.status == FlowStatus::stall);
    const auto th_stall = concave_stall_angle(v_0, th0, th1, mu, R);
    REQUIRE(th_stall);
    REQUIRE(r.s_stall_closed_form);
    CHECK(close(*r.s_stall_closed_form, R * (*th_stall - th0), 1e-12));
    CHECK(close(r.end.s, *r.s_stall_closed_form, 1e-6));
  }

  TEST_CASE("adhesion drag: v dv/ds = a - e v matches its integral") {
    // s(v) - s(v_0) = -(v - v_0)/e - (a/e^2) ln((a - e v)/(a - e v_0)), e = tau_wa b_w / mdot.
    const double theta = 45 * deg, mu = 0.3, tau_wa = 100.0, v_0 = 1.0;
    const ChuteFlowResult r =
        chute_flow(straight_chute(theta, 3.0), inflow(v_0), friction(mu, 0.0, tau_wa));
    REQUIRE(r.status == FlowStatus::exits);
    CHECK(r.provenance == chute::Provenance::derived);
    const double a = g * (std::sin(theta) - mu * std::cos(theta)), e = tau_wa * 0.4 / 200.0;
    const double v = r.end.v;
    CHECK(close(-(v - v_0) / e - a / (e * e) * std::log((a - e * v) / (a - e * v_0)), 3.0, 1e-6));
  }

  TEST_CASE("no stream: mdot = 0 skips the model") {
    const ChuteFlowResult r =
        chute_flow(straight_chute(30 * deg, 1.0), inflow(2.0, 0.0), friction(0.3, 0.5, 100.0));
    CHECK(r.status == FlowStatus::no_stream);
    CHECK(r.stations.empty());
  }

  TEST_CASE("bad flow input throws InputError with the key") {
    ChuteInflow in = inflow(2.0);
    in.b_w = -0.4;
    CHECK(key_of([&] { chute_flow(straight_chute(30 * deg, 1.0), in, friction(0.3)); }) ==
          "inflow.b_w");
    CHECK(key_of([&] { chute_flow(straight_chute(30 * deg, 1.0), inflow(0.0), friction(0.3)); }) ==
          "inflow.v_0");
    CHECK(key_of([&] { chute_flow(straight_chute(30 * deg, 1.0), inflow(2.0), friction(-0.1)); }) ==
          "friction.mu");
    CHECK(key_of([&] { chute_flow(straight_chute(30 * deg, -1.0), inflow(2.0), friction(0.3)); }) ==
          "chute.segments[0].length");
    ChuteProfile empty;
    CHECK(key_of([&] { chute_flow(empty, inflow(2.0), friction(0.3)); }) == "chute.segments");
    CHECK(key_of([&] { chute_flow(concave_chute(0.0, 0.0, 1.0), inflow(2.0), friction(0.3)); }) ==
          "chute.segments[0].R");
  }
}

TEST_CASE("first_crossing: where a flight's station polyline first crosses an outline") {
  using namespace chute::design;
  Trajectory t;
  for (int k = 0; k <= 10; ++k) {
    TrajectoryStation st;
    st.x = k;
    st.y = 0.5 * k; // a straight line y = x / 2
    t.stations.push_back(st);
  }
  // A vertical outline at x = 3.5 from y = 0 to 5: crossed between stations 3 and 4 at y = 1.75.
  const auto hit = first_crossing(t, {{3.5, 0.0}, {3.5, 5.0}});
  REQUIRE(hit.has_value());
  CHECK(hit->station == 4);
  CHECK(hit->at.x == doctest::Approx(3.5));
  CHECK(hit->at.y == doctest::Approx(1.75));
  // The first of two crossings; none for an outline the line passes by, or a parallel one.
  CHECK(first_crossing(t, {{6.5, 0.0}, {6.5, 9.0}, {2.5, 9.0}, {2.5, 0.0}})->at.x ==
        doctest::Approx(2.5));
  CHECK_FALSE(first_crossing(t, {{3.5, 5.0}, {3.5, 9.0}}).has_value());
  CHECK_FALSE(first_crossing(t, {{0.0, 1.0}, {10.0, 6.0}}).has_value());
}
