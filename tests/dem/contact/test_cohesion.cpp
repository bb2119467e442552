// SJKR / SJKR2 (docs/dem/contact-laws.md §3.4), the Easo liquid bridge (§3.5), their sum (§3.6)
// and DMT with SJKR + DMT (§3.8).

#include "tests/dem/contact/contact_test_support.h"

#include "dem/contact/cohesion/dmt.h"
#include "dem/contact/cohesion/easo.h"
#include "dem/contact/cohesion/sjkr.h"
#include "dem/contact/cohesion/sum.h"
#include "dem/contact/law.h"
#include "dem/contact/normal/hertz.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace chute::dem;
using namespace chute::dem::testing;

namespace {

constexpr double R = 5e-3;

/// Most tensile normal force of a quasi-static (v = 0, e = 1) overlap scan: the pull-off force.
template <class Law> double pull_off(const ContactProperties& props, bool is_wall) {
  const typename Law::Params p = Law::mix(props, 0, is_wall ? 1U : 0U);
  const double m = sphere_mass(4000.0, R);
  double lowest = 0.0;
  for (int k = 1; k <= 40000; ++k) {
    const double delta = 4e-4 * k / 40000.0;
    const ContactGeometry g = is_wall ? wall_contact(R, m, delta) : pair_contact(R, R, m, m, delta);
    std::vector<double> h(Law::history_size, 0.0);
    lowest = std::min(lowest, dot(Law::evaluate(p, g, h.data()).force, g.n));
  }
  return -lowest;
}

ContactProperties sjkr_props(double k) {
  Interaction in;
  in.restitution = 1.0;
  in.cohesion_energy_density = k;
  // A same-material wall, as in the LIGGGHTS 3.8.0 pull-off runs of docs/dem/contact-laws.md §3.4.
  return properties({particle("ore", 5.0e6, 0.3, 4000.0), wall("liner", 5.0e6, 0.3)}, in);
}

ContactProperties easo_props(double viscosity = 0.0) {
  Interaction in;
  in.restitution = 0.5;
  in.friction = 0.5;
  ContactProperties p =
      properties({particle("ore", 5.0e6, 0.3, 4000.0), wall("liner", 5.0e6, 0.3)}, in);
  p.liquid.surface_tension = 0.072;
  p.liquid.viscosity = viscosity;
  return p;
}

/// Shi-McCarthy bridge volume of two spheres (docs/dem/contact-laws.md §3.5), written out
/// independently.
double bridge_volume(double Ri, double Rj, double si, double sj) {
  const double VLi = 4.0 / 3.0 * pi * Ri * Ri * Ri * si;
  const double VLj = 4.0 / 3.0 * pi * Rj * Rj * Rj * sj;
  const double s2 = (Ri + Rj) * (Ri + Rj);
  return 0.5 * VLi * (1.0 - std::sqrt(1.0 - Rj * Rj / s2)) +
         0.5 * VLj * (1.0 - std::sqrt(1.0 - Ri * Ri / s2));
}

/// Touches once, then opens the gap in 1 µm steps; returns the last gap with a live bridge.
template <class Law>
double rupture_gap(const ContactProperties& props, ContactGeometry g, std::vector<double>& h,
                   ContactForce* at_rupture = nullptr) {
  const typename Law::Params p = Law::mix(props, 0, g.is_wall ? 1U : 0U);
  g.delta_n = 1e-7;
  REQUIRE(Law::evaluate(p, g, h.data()).active);
  double last = 0.0;
  for (int k = 0; k < 5000; ++k) {
    const double D = 1e-6 * k;
    g.delta_n = -D;
    g.r = g.is_wall ? g.R_i + D : g.R_i + g.R_j + D;
    const ContactForce c = Law::evaluate(p, g, h.data());
    if (!c.active) {
      if (at_rupture)
        *at_rupture = c;
      return last;
    }
    last = D;
  }
  return last;
}

using EasoLaw = ContactLaw<Hertz, Easo>;
using SjkrLaw = ContactLaw<Hertz, Sjkr>;
using SumLaw = ContactLaw<Hertz, SjkrEaso>;
using PlainLaw = ContactLaw<Hertz>;
using DmtLaw = ContactLaw<Hertz, Dmt>;
using SjkrDmtLaw = ContactLaw<Hertz, SjkrDmt>;

} // namespace

TEST_SUITE("dem.contact.sjkr") {
  TEST_CASE("SJKR force is -k times the exact intersection area") {
    const ContactProperties props = sjkr_props(1e5);
    ContactGeometry g = pair_contact(4e-3, 7e-3, 1e-3, 2e-3, 2e-4);
    const double r = g.r;
    // Intersection circle: a² = R_i² − x², x = (r² + R_i² − R_j²)/(2r) (plane of the circle).
    const double x = (r * r + 4e-3 * 4e-3 - 7e-3 * 7e-3) / (2.0 * r);
    const double area = pi * (4e-3 * 4e-3 - x * x);
    CHECK(Sjkr::touching(Sjkr::mix(props, 0, 0), g, nullptr).normal ==
          doctest::Approx(-1e5 * area).epsilon(1e-10));
    CHECK(Sjkr2::touching(Sjkr2::mix(props, 0, 0), g, nullptr).normal ==
          doctest::Approx(-1e5 * 4.0 * pi * g.R_star * 2e-4).epsilon(1e-12));
    // No force at a gap, and nothing to keep.
    g.delta_n = -1e-6;
    g.r = 11e-3 + 1e-6;
    std::vector<double> h(SjkrLaw::history_size, 1.0);
    const ContactForce c = SjkrLaw::evaluate(SjkrLaw::mix(props, 0, 0), g, h.data());
    CHECK_FALSE(c.active);
    CHECK(norm(c.force) == 0.0);
    CHECK(std::all_of(h.begin(), h.end(), [](double v) { return v == 0.0; }));
    CHECK(SjkrLaw::contact_distance_factor(props) == 1.0);
  }

  TEST_CASE("pull-off forces match the closed forms of contact-laws §3.4") {
    const ContactProperties props = sjkr_props(1e5);
    const double E = 5.0e6 / (2.0 * 0.91); // E* of the equal pair and of the same-E wall
    const double k3 = 1e15;
    // F_po = (2/3) π³ k³ R*²/E*² (SJKR pair, R* = R/2; walls R* = R for SJKR and SJKR2);
    // SJKR2 pairs 8x. 2 % covers the exact-area correction at δ_min/R* ≈ 1.3 %.
    const double pair = 2.0 / 3.0 * std::pow(pi, 3) * k3 * (0.25 * R * R) / (E * E);
    const double wall = 2.0 / 3.0 * std::pow(pi, 3) * k3 * R * R / (E * E);
    const double sjkr_pair = pull_off<SjkrLaw>(props, false);
    CHECK(pair == doctest::Approx(1.71e-2).epsilon(3e-3)); // the contact-laws §3.4 example
    CHECK(sjkr_pair == doctest::Approx(pair).epsilon(2e-2));
    CHECK(sjkr_pair == doctest::Approx(1.703e-2).epsilon(5e-3)); // LIGGGHTS 3.8.0 run
    using Sjkr2Law = ContactLaw<Hertz, Sjkr2>;
    const double sjkr2_pair = pull_off<Sjkr2Law>(props, false);
    CHECK(sjkr2_pair == doctest::Approx(8.0 * pair).epsilon(2e-3)); // linear area: exact form
    CHECK(sjkr2_pair == doctest::Approx(0.1369).epsilon(5e-3));     // LIGGGHTS
    const double sjkr2_wall = pull_off<Sjkr2Law>(props, true);
    CHECK(sjkr2_wall == doctest::Approx(wall).epsilon(2e-3));
    CHECK(sjkr2_wall == doctest::Approx(6.85e-2).epsilon(5e-3));
    const double sjkr_wall = pull_off<SjkrLaw>(props, true);
    CHECK(sjkr_wall == doctest::Approx(wall).epsilon(2.5e-2));  // exact wall area π(R² − d²)
    CHECK(sjkr_wall == doctest::Approx(6.72e-2).epsilon(5e-3)); // LIGGGHTS
  }
}

TEST_SUITE("dem.contact.easo") {
  TEST_CASE("capillary force at contact is 1.98e-3 N for the contact-laws §3.5 example") {
    const ContactProperties props = easo_props();
    ContactGeometry g = pair_contact(R, R, 2e-3, 2e-3, 1e-9);
    g.liquid_i = g.liquid_j = 0.01;
    const Easo::Params p = Easo::mix(props, 0, 0);
    std::vector<double> h(1, 0.0);
    const CohesionResult c = Easo::touching(p, g, h.data());
    CHECK(c.normal == doctest::Approx(-1.98e-3).epsilon(3e-3));
    CHECK(h[0] == 1.0); // the bridge formed
    // V* = 5.6e-3 and V_b = 7.0e-10 m³ (docs/dem/contact-laws.md §3.5).
    CHECK(Easo::bridge(g).V == doctest::Approx(7.0e-10).epsilon(3e-3));
    CHECK(Easo::bridge(g).V / (R * R * R) == doctest::Approx(5.6e-3).epsilon(3e-3));
    // 0.88 of the Derjaguin limit 2πRγ.
    CHECK(-c.normal / (2.0 * pi * R * 0.072) == doctest::Approx(0.88).epsilon(5e-3));
    // The full law adds the Hertz force.
    std::vector<double> hl(EasoLaw::history_size, 0.0);
    const ContactForce f = EasoLaw::evaluate(EasoLaw::mix(props, 0, 0), g, hl.data());
    const double hertz = 4.0 / 3.0 * (5.0e6 / 1.82) * std::sqrt(0.5 * R) * std::pow(1e-9, 1.5);
    CHECK(f.force.z == doctest::Approx(hertz + c.normal).epsilon(1e-12));
    CHECK(EasoLaw::contact_distance_factor(props) == doctest::Approx(1.21).epsilon(1e-12));
  }

  TEST_CASE("a bridge forms only on contact") {
    const ContactProperties props = easo_props();
    const EasoLaw::Params p = EasoLaw::mix(props, 0, 0);
    ContactGeometry g = pair_contact(R, R, 2e-3, 2e-3, -1e-4);
    g.liquid_i = g.liquid_j = 0.01;
    std::vector<double> h(EasoLaw::history_size, 0.0);
    const ContactForce before = EasoLaw::evaluate(p, g, h.data());
    CHECK_FALSE(before.active);
    CHECK(norm(before.force) == 0.0);
    g.delta_n = 1e-7;
    CHECK(EasoLaw::evaluate(p, g, h.data()).active);
    g.delta_n = -1e-4;
    const ContactForce after = EasoLaw::evaluate(p, g, h.data());
    CHECK(after.active);
    CHECK(after.force.z < 0.0);
    // Separated: the capillary force at D follows Soulié's regression.
    const Easo::Bridge b = Easo::bridge(g);
    const double v = b.V / (R * R * R);
    const double F = -pi * 0.072 * R *
                     (std::exp(-1.1 * std::pow(v, -0.53) * 1e-4 / R - 0.0082 * std::log(v) + 0.48) +
                      0.0018 * std::log(v) + 0.078);
    CHECK(after.force.z == doctest::Approx(F).epsilon(1e-12));
    // Shear history restarts while separated (LIGGGHTS surfacesClose).
    CHECK(h[EasoLaw::tangential_offset] == 0.0);
  }

  TEST_CASE("rupture at d_o = 0.89 mm for s = 0.01 and at the cut-off for s = 0.05") {
    const ContactProperties props = easo_props();
    SUBCASE("s = 0.01: d_o = V_b^(1/3)") {
      ContactGeometry g = pair_contact(R, R, 2e-3, 2e-3, 0.0);
      g.liquid_i = g.liquid_j = 0.01;
      std::vector<double> h(EasoLaw::history_size, 0.0);
      ContactForce last;
      const double gap = rupture_gap<EasoLaw>(props, g, h, &last);
      CHECK(gap == doctest::Approx(0.89e-3).epsilon(6e-3));
      const double d_o = std::cbrt(bridge_volume(R, R, 0.01, 0.01));
      CHECK(gap <= d_o);
      CHECK(gap + 1e-6 >= d_o);                                     // within the 1 µm scan step
      CHECK(last.liquid_to_i == doctest::Approx(0.0).scale(1e-20)); // equal spheres: no transfer
      CHECK(std::all_of(h.begin(), h.end(), [](double v) { return v == 0.0; }));
    }
    SUBCASE("s = 0.05: d_o = 0.30 R exceeds the cut-off (lambda_max - 1) 2R = 1 mm") {
      ContactGeometry g = pair_contact(R, R, 2e-3, 2e-3, 0.0);
      g.liquid_i = g.liquid_j = 0.05;
      CHECK(std::cbrt(bridge_volume(R, R, 0.05, 0.05)) / R == doctest::Approx(0.30).epsilon(1e-2));
      std::vector<double> h(EasoLaw::history_size, 0.0);
      const double gap = rupture_gap<EasoLaw>(props, g, h);
      CHECK(std::abs(gap - 1.0e-3) <= 1.0e-6 * (1.0 + 1e-9)); // within the scan step
    }
    SUBCASE("theta: d_o = (1 + theta_eff/2) V_b^(1/3) with the mean of the two angles") {
      ContactProperties wet = easo_props();
      wet.species[0].contact_angle = 0.4;
      wet.species.push_back(wet.species[0]);
      wet.species[2].name = "ore2";
      wet.species[2].contact_angle = 0.0;
      wet.interactions.assign(9, wet.interactions[0]);
      CHECK(Easo::mix(wet, 0, 2).contact_angle == doctest::Approx(0.2));
      ContactGeometry g = pair_contact(R, R, 2e-3, 2e-3, 0.0);
      g.liquid_i = g.liquid_j = 0.002;
      const double d_o = 1.1 * std::cbrt(bridge_volume(R, R, 0.002, 0.002));
      std::vector<double> h(EasoLaw::history_size, 0.0);
      const EasoLaw::Params p = EasoLaw::mix(wet, 0, 2);
      g.delta_n = 1e-7;
      EasoLaw::evaluate(p, g, h.data());
      g.delta_n = -(d_o - 1e-7);
      CHECK(EasoLaw::evaluate(p, g, h.data()).active);
      g.delta_n = -(d_o + 1e-7);
      CHECK_FALSE(EasoLaw::evaluate(p, g, h.data()).active);
    }
  }

  TEST_CASE("liquid moves at rupture in proportion to particle volume and sums to zero") {
    const ContactProperties props = easo_props();
    const double Ri = 5e-3, Rj = 2.5e-3;
    ContactGeometry g = pair_contact(Ri, Rj, 2e-3, 2.5e-4, 0.0);
    g.liquid_i = 0.01;
    g.liquid_j = 0.03;
    std::vector<double> h(EasoLaw::history_size, 0.0);
    ContactForce c;
    rupture_gap<EasoLaw>(props, g, h, &c);
    // docs/dem/contact-laws.md §3.5: ΔV_i = V_b R_i³/(R_i³ + R_j³) − V_Li,b with V_Li,b the part i
    // gave to the bridge.
    const double Vb = bridge_volume(Ri, Rj, 0.01, 0.03);
    const double Vib = bridge_volume(Ri, Rj, 0.01, 0.0);
    const double expected = Vb * Ri * Ri * Ri / (Ri * Ri * Ri + Rj * Rj * Rj) - Vib;
    CHECK(c.liquid_to_i == doctest::Approx(expected).epsilon(1e-12));
    CHECK(c.liquid_to_i + c.liquid_to_j == doctest::Approx(0.0).scale(1e-24));
    CHECK(c.liquid_to_i > 0.0); // the bigger, drier sphere gains
  }

  TEST_CASE("walls: V_b = V_L/2, R_j := R_i, cut-off 2(lambda_max - 1) R_i, no transfer") {
    const ContactProperties props = easo_props();
    const double m = 2e-3;
    SUBCASE("s = 0.002: d_o = 0.81 mm (pair: 0.52 mm)") {
      ContactGeometry g = wall_contact(R, m, 0.0);
      g.liquid_i = 0.002;
      CHECK(Easo::bridge(g).V == doctest::Approx(0.5 * 4.0 / 3.0 * pi * R * R * R * 0.002));
      std::vector<double> h(EasoLaw::history_size, 0.0);
      CHECK(rupture_gap<EasoLaw>(props, g, h) == doctest::Approx(0.81e-3).epsilon(1e-2));
      CHECK(std::cbrt(bridge_volume(R, R, 0.002, 0.002)) == doctest::Approx(0.52e-3).epsilon(1e-2));
    }
    SUBCASE("s = 0.01: the 1.0 mm cut-off controls; F_cap(0) = 1.96e-3 N; nothing moves") {
      ContactGeometry g = wall_contact(R, m, 1e-9);
      g.liquid_i = 0.01;
      const CohesionResult c =
          Easo::touching(Easo::mix(props, 0, 1), g, std::vector<double>(1).data());
      CHECK(c.normal == doctest::Approx(-1.96e-3).epsilon(5e-3)); // LIGGGHTS 3.8.0, 3 digits
      CHECK(-c.normal / (pi * 0.072 * R) == doctest::Approx(1.74).epsilon(5e-3));
      std::vector<double> h(EasoLaw::history_size, 0.0);
      ContactForce last;
      CHECK(std::abs(rupture_gap<EasoLaw>(props, g, h, &last) - 1.0e-3) <= 1.0e-6 * (1.0 + 1e-9));
      CHECK(last.liquid_to_i == 0.0);
      CHECK(last.liquid_to_j == 0.0);
    }
  }

  TEST_CASE("viscous forces follow Nase et al. with h = max(lambda_min, D/R*)") {
    ContactProperties props = easo_props(1e-3);
    props.liquid.max_separation_ratio = 2.0;
    const double Ri = 10e-3, Rj = 1e-3;
    const double Rs = Ri * Rj / (Ri + Rj);
    const EasoLaw::Params p = EasoLaw::mix(props, 0, 0);
    ContactGeometry g = pair_contact(Ri, Rj, 2e-3, 2e-5, 1e-7);
    g.liquid_i = g.liquid_j = 0.2;
    g.v_n = -0.3;
    g.v_t = {0.2, 0.0, 0.0};
    // Touching: h = λ_min.
    const CohesionResult touching =
        Easo::touching(Easo::mix(props, 0, 0), g, std::vector<double>(1).data());
    const double cap0 = Easo::capillary_force(p.cohesion, g, Easo::bridge(g), 0.0);
    CHECK(touching.normal ==
          doctest::Approx(cap0 + 6.0 * pi * 1e-3 * Rs * 0.3 / 1.01).epsilon(1e-12));
    CHECK(
        touching.tangential.x ==
        doctest::Approx(-6.0 * pi * 1e-3 * Rs * (8.0 / 15.0 * std::log(1.0 / 1.01) + 0.9588) * 0.2)
            .epsilon(1e-12));
    // Separated by D = 1.2 R* > λ_min R*: h = D/R*; torques use the full radii.
    std::vector<double> h(EasoLaw::history_size, 0.0);
    EasoLaw::evaluate(p, g, h.data());
    const double D = 1.2 * Rs;
    REQUIRE(D < (1.0 + 0.0) * std::cbrt(bridge_volume(Ri, Rj, 0.2, 0.2)));
    g.delta_n = -D;
    g.r = Ri + Rj + D;
    const ContactForce c = EasoLaw::evaluate(p, g, h.data());
    REQUIRE(c.active);
    const double cap = Easo::capillary_force(p.cohesion, g, Easo::bridge(g), D);
    CHECK(c.force.z == doctest::Approx(cap + 6.0 * pi * 1e-3 * Rs * 0.3 / 1.2).epsilon(1e-12));
    const double ft = -6.0 * pi * 1e-3 * Rs * (8.0 / 15.0 * std::log(1.0 / 1.2) + 0.9588) * 0.2;
    CHECK(c.force.x == doctest::Approx(ft).epsilon(1e-12));
    CHECK(c.torque_i.y == doctest::Approx(-Ri * ft).epsilon(1e-12)); // −R_i (n × F_t)
    CHECK(c.torque_j.y == doctest::Approx(-Rj * ft).epsilon(1e-12));
  }
}

TEST_SUITE("dem.contact.sjkr_easo") {
  TEST_CASE("SJKR + Easo is the sum of the two single laws on the same geometry") {
    ContactProperties props = easo_props(1e-3);
    props.interactions.assign(4, [] {
      Interaction in;
      in.restitution = 0.5;
      in.friction = 0.5;
      in.cohesion_energy_density = 2e5;
      return in;
    }());
    std::vector<double> hs(SumLaw::history_size, 0.0), h1(SjkrLaw::history_size, 0.0),
        h2(EasoLaw::history_size, 0.0), h0(PlainLaw::history_size, 0.0);
    ContactGeometry g = pair_contact(R, 3e-3, 2e-3, 4e-4, 0.0, 1e-5);
    g.liquid_i = 0.02;
    g.liquid_j = 0.01;
    g.v_t = {0.05, -0.02, 0.0};
    g.omega_rel = {1.0, 2.0, 0.0};
    for (int step = 0; step < 60; ++step) {
      CAPTURE(step);
      // In for 20 steps, out to a 1.2 mm gap (past rupture) over the next 40.
      const double delta = step < 20 ? 5e-6 * step : 1e-4 - 3e-5 * (step - 20);
      g.delta_n = delta;
      g.r = R + 3e-3 - delta;
      g.c_i = R - 0.5 * delta;
      g.c_j = 3e-3 - 0.5 * delta;
      g.v_n = step < 20 ? -0.5 : 1.5;
      const ContactForce s = SumLaw::evaluate(SumLaw::mix(props, 0, 0), g, hs.data());
      const ContactForce a = SjkrLaw::evaluate(SjkrLaw::mix(props, 0, 0), g, h1.data());
      const ContactForce b = EasoLaw::evaluate(EasoLaw::mix(props, 0, 0), g, h2.data());
      const ContactForce o = PlainLaw::evaluate(PlainLaw::mix(props, 0, 0), g, h0.data());
      const Vec3 f = a.force + b.force - o.force;
      const Vec3 t = a.torque_i + b.torque_i - o.torque_i;
      CHECK(s.force.x == doctest::Approx(f.x).epsilon(1e-9));
      CHECK(s.force.y == doctest::Approx(f.y).epsilon(1e-9));
      CHECK(s.force.z == doctest::Approx(f.z).epsilon(1e-9));
      CHECK(s.torque_i.x == doctest::Approx(t.x).epsilon(1e-9));
      CHECK(s.torque_i.y == doctest::Approx(t.y).epsilon(1e-9));
      CHECK(s.active == b.active);
      CHECK(s.liquid_to_i == b.liquid_to_i);
    }
    CHECK(SumLaw::contact_distance_factor(props) == EasoLaw::contact_distance_factor(props));
  }
}

TEST_SUITE("dem.contact.dmt") {
  TEST_CASE("DMT pulls with 2 pi dgamma R* at every overlap, the wall with R* = R_i") {
    Interaction in;
    in.restitution = 1.0;
    in.surface_energy = 0.05; // J/m^2
    const ContactProperties props =
        properties({particle("ore", 5.0e6, 0.3, 4000.0), wall("liner", 5.0e6, 0.3)}, in);
    const double m = sphere_mass(4000.0, R);
    const double Rj = 3e-3;
    const double Rs = R * Rj / (R + Rj);
    const double pair_pull = 2.0 * pi * 0.05 * Rs; // 1.178e-3 N
    const double wall_pull = 2.0 * pi * 0.05 * R;  // 1.571e-3 N
    std::vector<double> h0(PlainLaw::history_size, 0.0), h(DmtLaw::history_size, 0.0);
    for (const double delta : {1e-7, 1e-5, 1e-4}) {
      CAPTURE(delta);
      // The pull does not change with the overlap: the difference from plain Hertz is constant.
      const ContactGeometry g = pair_contact(R, Rj, m, sphere_mass(4000.0, Rj), delta);
      const double with = dot(DmtLaw::evaluate(DmtLaw::mix(props, 0, 0), g, h.data()).force, g.n);
      const double without =
          dot(PlainLaw::evaluate(PlainLaw::mix(props, 0, 0), g, h0.data()).force, g.n);
      CHECK(without - with == doctest::Approx(pair_pull).epsilon(1e-12));
      const ContactGeometry w = wall_contact(R, m, delta);
      const double wall_with =
          dot(DmtLaw::evaluate(DmtLaw::mix(props, 0, 1), w, h.data()).force, w.n);
      const double wall_without =
          dot(PlainLaw::evaluate(PlainLaw::mix(props, 0, 1), w, h0.data()).force, w.n);
      CHECK(wall_without - wall_with == doctest::Approx(wall_pull).epsilon(1e-12));
    }
    // Quasi-static pull-off: the most tensile force of an overlap scan is the DMT pull itself.
    ContactProperties equal = props;
    CHECK(pull_off<DmtLaw>(equal, true) == doctest::Approx(wall_pull).epsilon(1e-6));
    CHECK(pull_off<DmtLaw>(equal, false) == doctest::Approx(2.0 * pi * 0.05 * R / 2).epsilon(1e-6));
    // Nothing across a gap.
    ContactGeometry gap = wall_contact(R, m, -1e-6);
    CHECK(!DmtLaw::evaluate(DmtLaw::mix(props, 0, 1), gap, h.data()).active);
  }

  TEST_CASE("SJKR + DMT is the sum of the two single laws, each pair taking its own term") {
    Interaction in;
    in.restitution = 0.5;
    in.friction = 0.5;
    in.cohesion_energy_density = 2e5;
    in.surface_energy = 0.08;
    const ContactProperties props =
        properties({particle("ore", 5.0e6, 0.3, 4000.0), wall("liner", 5.0e6, 0.3)}, in);
    const double m = sphere_mass(4000.0, R);
    std::vector<double> hs(SjkrDmtLaw::history_size, 0.0), h1(SjkrLaw::history_size, 0.0),
        h2(DmtLaw::history_size, 0.0), h0(PlainLaw::history_size, 0.0);
    for (const bool is_wall : {false, true})
      for (const double delta : {1e-6, 5e-5, 2e-4}) {
        CAPTURE(is_wall);
        CAPTURE(delta);
        const ContactGeometry g =
            is_wall ? wall_contact(R, m, delta) : pair_contact(R, R, m, m, delta);
        const std::uint32_t b = is_wall ? 1U : 0U;
        const double s =
            dot(SjkrDmtLaw::evaluate(SjkrDmtLaw::mix(props, 0, b), g, hs.data()).force, g.n);
        const double a1 =
            dot(SjkrLaw::evaluate(SjkrLaw::mix(props, 0, b), g, h1.data()).force, g.n);
        const double a2 = dot(DmtLaw::evaluate(DmtLaw::mix(props, 0, b), g, h2.data()).force, g.n);
        const double a0 =
            dot(PlainLaw::evaluate(PlainLaw::mix(props, 0, b), g, h0.data()).force, g.n);
        CHECK(s == doctest::Approx(a1 + a2 - a0).epsilon(1e-12));
      }
  }

  TEST_CASE("a negative surface energy is refused naming the pair") {
    Interaction in;
    in.restitution = 0.5;
    in.surface_energy = -0.01;
    const ContactProperties props =
        properties({particle("ore", 5.0e6, 0.3, 4000.0), wall("liner", 5.0e6, 0.3)}, in);
    try {
      (void)Dmt::mix(props, 0, 1);
      FAIL("expected an InputError");
    } catch (const chute::InputError& e) {
      CHECK(e.key() == "dem.interactions[ore,liner].surface_energy");
      CHECK(std::string(e.detail()).find("-0.01") != std::string::npos);
    }
  }
}
