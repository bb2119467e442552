// Mindlin tangential history model (docs/dem/contact-laws.md §3.2) and Chung & Ooi test 4
// (docs/dem/solver.md, Verification).

#include "tests/dem/contact/contact_test_support.h"

#include "dem/contact/cohesion/sjkr.h"
#include "dem/contact/law.h"
#include "dem/contact/normal/hertz.h"

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <vector>

using namespace chute::dem;
using namespace chute::dem::testing;

namespace {

using HertzLaw = ContactLaw<Hertz>;

constexpr double R = 5e-3;
constexpr double m = 2e-3;
constexpr double delta = 1e-4;

ContactProperties ore(double e, double mu) {
  Interaction in;
  in.restitution = e;
  in.friction = mu;
  return properties({particle("ore", 5.0e6, 0.3, 4000.0)}, in);
}

/// Hertz k_n δ and k_t = 8 G* √(R* δ) of the test contact (equal spheres R, overlap delta).
double hertz_normal(const ContactProperties& p) {
  const Hertz::Params h = Hertz::mix(p, 0, 0);
  return 4.0 / 3.0 * h.E_star * std::sqrt(0.5 * R) * std::pow(delta, 1.5);
}
double k_t(const ContactProperties& p) {
  return 8.0 * Hertz::mix(p, 0, 0).G_star * std::sqrt(0.5 * R * delta);
}

/// Oblique impact of an Al-oxide sphere (R = 2.5 mm) at 3.9 m/s on a rigid plane (1000x stiffer
/// wall species); returns {V_t'/V_t, |ω'|}. Velocity Verlet with the force evaluated from the
/// half-step velocities, as the solver does.
std::array<double, 2> oblique_impact(double theta_deg) {
  const Material ball = particle("alumina", 3.8e11, 0.23, 4000.0);
  Interaction in;
  in.restitution = 0.98;
  in.friction = 0.092;
  const ContactProperties props = properties({ball, wall("rigid", 3.8e14, 0.23)}, in);
  const HertzLaw::Params p = HertzLaw::mix(props, 0, 1);
  const double Rb = 2.5e-3;
  const double mass = sphere_mass(ball.density, Rb);
  const double inertia = 0.4 * mass * Rb * Rb;
  const double th = theta_deg * pi / 180.0;
  Vec3 x{0.0, 0.0, Rb};
  Vec3 v{3.9 * std::sin(th), 0.0, -3.9 * std::cos(th)};
  Vec3 w;
  Vec3 f, t;
  std::vector<double> h(HertzLaw::history_size, 0.0);
  const double dt = 1e-9;
  bool touched = false;
  for (int step = 0; step < 1000000; ++step) {
    v += (0.5 * dt / mass) * f;
    w += (0.5 * dt / inertia) * t;
    x += dt * v;
    ContactGeometry g = wall_contact(Rb, mass, Rb - x.z, dt);
    f = {};
    t = {};
    if (g.touching()) {
      touched = true;
      g.v_n = v.z;
      g.v_t = Vec3{v.x, v.y, 0.0} + g.c_i * cross(g.n, w);
      g.omega_rel = w;
      const ContactForce c = HertzLaw::evaluate(p, g, h.data());
      f = c.force;
      t = c.torque_i;
    } else if (touched) {
      break;
    }
    v += (0.5 * dt / mass) * f;
    w += (0.5 * dt / inertia) * t;
  }
  return {v.x / (3.9 * std::sin(th)), norm(w)};
}

} // namespace

TEST_SUITE("dem.contact.mindlin") {
  TEST_CASE("below the Coulomb limit the spring force is -k_t xi, plus the dashpot") {
    SUBCASE("e = 1: no dashpot") {
      const ContactProperties props = ore(1.0, 0.5);
      const HertzLaw::Params p = HertzLaw::mix(props, 0, 0);
      ContactGeometry g = pair_contact(R, R, m, m, delta, 1e-6);
      g.v_t = {0.01, -0.02, 0.0};
      std::vector<double> h(HertzLaw::history_size, 0.0);
      const ContactForce c = HertzLaw::evaluate(p, g, h.data());
      const Vec3 xi = g.v_t * g.dt;
      const double kt = k_t(props);
      CHECK(c.force.x == doctest::Approx(-kt * xi.x).epsilon(1e-12));
      CHECK(c.force.y == doctest::Approx(-kt * xi.y).epsilon(1e-12));
      CHECK(c.force.z == doctest::Approx(hertz_normal(props)).epsilon(1e-12));
      CHECK(h[HertzLaw::tangential_offset] == doctest::Approx(xi.x).epsilon(1e-12));
      CHECK(h[HertzLaw::tangential_offset + 1] == doctest::Approx(xi.y).epsilon(1e-12));
      // A second step accumulates the displacement.
      const ContactForce c2 = HertzLaw::evaluate(p, g, h.data());
      CHECK(c2.force.x == doctest::Approx(-2.0 * kt * xi.x).epsilon(1e-12));
    }
    SUBCASE(
        "e = 0.5: gamma_t = -2 sqrt(5/6) beta sqrt(k_t m*), switched off by tangential_damping") {
      ContactProperties props = ore(0.5, 0.5);
      ContactGeometry g = pair_contact(R, R, m, m, delta, 1e-6);
      g.v_t = {0.01, 0.0, 0.0};
      std::vector<double> h(HertzLaw::history_size, 0.0);
      const ContactForce c = HertzLaw::evaluate(HertzLaw::mix(props, 0, 0), g, h.data());
      const double kt = k_t(props);
      const double beta = std::log(0.5) / std::hypot(std::log(0.5), pi);
      const double gamma_t = -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(kt * 0.5 * m);
      CHECK(c.force.x == doctest::Approx(-kt * 0.01e-6 - gamma_t * 0.01).epsilon(1e-12));
      props.options.tangential_damping = false;
      std::vector<double> h2(HertzLaw::history_size, 0.0);
      const ContactForce c2 = HertzLaw::evaluate(HertzLaw::mix(props, 0, 0), g, h2.data());
      CHECK(c2.force.x == doctest::Approx(-kt * 0.01e-6).epsilon(1e-12));
    }
  }

  TEST_CASE("beyond the Coulomb limit the force is mu F_n and xi is truncated onto the limit") {
    const ContactProperties props = ore(0.5, 0.3);
    const HertzLaw::Params p = HertzLaw::mix(props, 0, 0);
    ContactGeometry g = pair_contact(R, R, m, m, delta, 1e-5);
    g.v_t = {3.0, 4.0, 0.0}; // |v_t| Δt = 5e-5 m, far beyond μ F_n/k_t
    std::vector<double> h(HertzLaw::history_size, 0.0);
    const double limit = 0.3 * hertz_normal(props); // v_n = 0: F_n is the Hertz force
    const double kt = k_t(props);
    for (int step = 0; step < 3; ++step) {
      CAPTURE(step);
      const ContactForce c = HertzLaw::evaluate(p, g, h.data());
      const Vec3 ft{c.force.x, c.force.y, 0.0};
      CHECK(norm(ft) == doctest::Approx(limit).epsilon(1e-12));
      CHECK(ft.x / norm(ft) == doctest::Approx(-0.6).epsilon(1e-12)); // opposes the slip
      const Vec3 xi{h[0], h[1], h[2]};
      CHECK(kt * norm(xi) == doctest::Approx(limit).epsilon(1e-12));
      CHECK(xi.x / norm(xi) == doctest::Approx(0.6).epsilon(1e-12));
    }
  }

  TEST_CASE("xi is projected (not rotated) onto the tangent plane of a turned normal") {
    const ContactProperties props = ore(1.0, 0.5);
    const HertzLaw::Params p = HertzLaw::mix(props, 0, 0);
    std::vector<double> h(HertzLaw::history_size, 0.0);
    h[0] = 2e-7; // ξ along x, tangent to n = z
    const double a = 0.3;
    ContactGeometry g = pair_contact(R, R, m, m, delta);
    g.n = {std::sin(a), 0.0, std::cos(a)};
    const ContactForce c = HertzLaw::evaluate(p, g, h.data());
    const Vec3 xi{h[0], h[1], h[2]};
    CHECK(dot(xi, g.n) == doctest::Approx(0.0).epsilon(1e-20));
    CHECK(norm(xi) == doctest::Approx(2e-7 * std::cos(a)).epsilon(1e-12));
    const Vec3 ft = c.force - dot(c.force, g.n) * g.n;
    CHECK(ft.x == doctest::Approx(-k_t(props) * xi.x).epsilon(1e-12));
    CHECK(ft.z == doctest::Approx(-k_t(props) * xi.z).epsilon(1e-12));
  }

  TEST_CASE("torques are -c n x F_t with the lever arms of the geometry") {
    const ContactProperties props = ore(0.5, 0.5);
    const HertzLaw::Params p = HertzLaw::mix(props, 0, 0);
    ContactGeometry g = pair_contact(4e-3, 6e-3, m, 3.0 * m, delta);
    g.v_t = {0.0, 0.02, 0.0};
    std::vector<double> h(HertzLaw::history_size, 0.0);
    const ContactForce c = HertzLaw::evaluate(p, g, h.data());
    const Vec3 ft = c.force - dot(c.force, g.n) * g.n;
    REQUIRE(norm(ft) > 0.0);
    const Vec3 ti = -(4e-3 - 0.5 * delta) * cross(g.n, ft);
    const Vec3 tj = -(6e-3 - 0.5 * delta) * cross(g.n, ft);
    CHECK(c.torque_i.x == doctest::Approx(ti.x).epsilon(1e-12));
    CHECK(c.torque_j.x == doctest::Approx(tj.x).epsilon(1e-12));
    CHECK(c.torque_i.y == doctest::Approx(0.0));
    CHECK(c.torque_i.z == doctest::Approx(0.0));

    ContactGeometry gw = wall_contact(R, m, delta);
    gw.v_t = {0.02, 0.0, 0.0};
    std::vector<double> hw(HertzLaw::history_size, 0.0);
    const ContactForce cw = HertzLaw::evaluate(p, gw, hw.data());
    const Vec3 fw = cw.force - dot(cw.force, gw.n) * gw.n;
    CHECK(cw.torque_i.y == doctest::Approx(-gw.c_i * cross(gw.n, fw).y).epsilon(1e-12));
    CHECK(norm(cw.torque_j) == 0.0); // c_j = 0 for a wall
  }

  TEST_CASE("tangential_reduce lets the cohesion force into the Coulomb limit") {
    using Law = ContactLaw<Hertz, Sjkr>;
    Interaction in;
    in.restitution = 1.0;
    in.friction = 0.5;
    in.cohesion_energy_density = 2e5;
    ContactProperties props = properties({particle("ore", 5.0e6, 0.3, 4000.0)}, in);
    ContactGeometry g = pair_contact(R, R, m, m, delta, 1e-3);
    g.v_t = {1.0, 0.0, 0.0}; // gross slip
    const double fh = hertz_normal(props);
    const double a2 = R * delta - 0.25 * delta * delta; // intersection circle, equal spheres
    const double fc = -2e5 * pi * a2;
    for (const bool reduce : {false, true}) {
      CAPTURE(reduce);
      props.options.tangential_reduce = reduce;
      std::vector<double> h(Law::history_size, 0.0);
      const ContactForce c = Law::evaluate(Law::mix(props, 0, 0), g, h.data());
      CHECK(c.force.z == doctest::Approx(fh + fc).epsilon(1e-9));
      CHECK(std::abs(c.force.x) ==
            doctest::Approx(0.5 * std::abs(reduce ? fh + fc : fh)).epsilon(1e-9));
    }
  }

  TEST_CASE("Chung & Ooi test 4: oblique impact on a rigid plane") {
    // Gross sliding (θ > 32.5°): rigid-body e_t = 1 − μ(1+e)/tan θ, ω' = 2.5 μ (1+e) V_n/R;
    // Hertz-Mindlin stays within 0.2 % of it (the lever arm is R − δ/2, not R).
    for (const double theta : {45.0, 60.0}) {
      CAPTURE(theta);
      const double th = theta * pi / 180.0;
      const auto [et, w] = oblique_impact(theta);
      CHECK(et == doctest::Approx(1.0 - 0.092 * 1.98 / std::tan(th)).epsilon(2e-3));
      CHECK(w == doctest::Approx(2.5 * 0.092 * 1.98 * 3.9 * std::cos(th) / 2.5e-3).epsilon(2e-3));
    }
    // LIGGGHTS 3.8.0 reference runs (docs/dem/solver.md, Verification, test 4): 35° and 60° to 4
    // digits.
    const auto [et35, w35] = oblique_impact(35.0);
    CHECK(et35 == doctest::Approx(0.7398).epsilon(2e-4));
    CHECK(w35 == doctest::Approx(581.4).epsilon(2e-4));
    const auto [et60, w60] = oblique_impact(60.0);
    CHECK(et60 == doctest::Approx(0.8948).epsilon(2e-4));
    CHECK(w60 == doctest::Approx(355.0).epsilon(2e-4));
    // Micro-slip regime (rigid body would give 5/7): the same runs, 3 digits.
    const std::array<double, 4> angles{5.0, 10.0, 20.0, 30.0};
    const std::array<double, 4> liggghts{0.950, 0.701, 0.622, 0.685};
    for (std::size_t k = 0; k < angles.size(); ++k) {
      CAPTURE(angles[k]);
      CHECK(oblique_impact(angles[k])[0] == doctest::Approx(liggghts[k]).epsilon(1.5e-3));
    }
  }
}
