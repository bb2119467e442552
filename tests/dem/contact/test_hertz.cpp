// Hertz normal force (docs/dem/contact-laws.md §3.1) and the Chung & Ooi (2011) tests 1-3
// (docs/dem/solver.md, Verification).

#include "tests/dem/contact/contact_test_support.h"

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

/// Normal force component of the full law (Hertz + Mindlin) for a geometry.
double normal_force(const HertzLaw::Params& p, const ContactGeometry& g, double* h) {
  return dot(HertzLaw::evaluate(p, g, h).force, g.n);
}

Interaction elastic_pair(double e = 1.0) {
  Interaction in;
  in.restitution = e;
  in.friction = 0.0;
  return in;
}

struct Expected {
  double delta_max, force_max, duration;
};

/// Chung & Ooi test 1: two identical spheres, each at 10 m/s towards the other.
void check_test1(const Material& m, const Expected& ex) {
  const ContactProperties props = properties({m}, elastic_pair());
  const HertzLaw::Params p = HertzLaw::mix(props, 0, 0);
  const double R = 0.010;
  const double mass = sphere_mass(m.density, R);
  const ContactGeometry g = pair_contact(R, R, mass, mass, 0.0);
  std::vector<double> h(HertzLaw::history_size, 0.0);
  const Impact im = normal_impact(g, 20.0, 2e-9, h, [&](const ContactGeometry& s, double* hh) {
    return normal_force(p, s, hh);
  });
  // Table values carry 3-4 digits; 0.5 % covers their rounding.
  CHECK(im.delta_max == doctest::Approx(ex.delta_max).epsilon(5e-3));
  CHECK(im.force_max == doctest::Approx(ex.force_max).epsilon(5e-3));
  CHECK(im.duration == doctest::Approx(ex.duration).epsilon(5e-3));
  CHECK(HertzLaw::collision_time(p, g.m_star, g.R_star, 20.0) ==
        doctest::Approx(ex.duration).epsilon(5e-3));
  // Elastic: the rebound speed equals the approach speed.
  CHECK(im.v_out == doctest::Approx(20.0).epsilon(1e-6));
}

/// Chung & Ooi test 2: sphere on a rigid plane, emulated by a 1000x stiffer wall species.
void check_test2(const Material& m, const Expected& ex) {
  const Material w = wall("rigid", 1000.0 * m.youngs_modulus, m.poisson_ratio);
  const ContactProperties props = properties({m, w}, elastic_pair());
  const HertzLaw::Params p = HertzLaw::mix(props, 0, 1);
  // E* -> E/(1 − ν²) up to the wall's 0.1 %.
  CHECK(p.normal.E_star ==
        doctest::Approx(m.youngs_modulus / (1.0 - m.poisson_ratio * m.poisson_ratio))
            .epsilon(1.1e-3));
  const double R = 0.10;
  const double mass = sphere_mass(m.density, R);
  const ContactGeometry g = wall_contact(R, mass, 0.0);
  std::vector<double> h(HertzLaw::history_size, 0.0);
  const Impact im = normal_impact(g, 0.2, 2e-8, h, [&](const ContactGeometry& s, double* hh) {
    return normal_force(p, s, hh);
  });
  CHECK(im.delta_max == doctest::Approx(ex.delta_max).epsilon(5e-3));
  CHECK(im.force_max == doctest::Approx(ex.force_max).epsilon(5e-3));
  CHECK(im.duration == doctest::Approx(ex.duration).epsilon(5e-3));
  CHECK(HertzLaw::collision_time(p, g.m_star, g.R_star, 0.2) ==
        doctest::Approx(ex.duration).epsilon(5e-3));
}

/// Realised restitution of a 3.9 m/s impact of an Al-oxide sphere (R = 2.5 mm) on a stiff wall.
double realised_restitution(double e, bool limit_force) {
  const Material m = particle("alumina", 3.8e11, 0.23, 4000.0);
  ContactProperties props = properties({m, wall("rigid", 3.8e14, 0.23)}, elastic_pair(e));
  props.options.limit_force = limit_force;
  const HertzLaw::Params p = HertzLaw::mix(props, 0, 1);
  const double R = 2.5e-3;
  const ContactGeometry g = wall_contact(R, sphere_mass(m.density, R), 0.0);
  std::vector<double> h(HertzLaw::history_size, 0.0);
  const Impact im = normal_impact(g, 3.9, 1e-9, h, [&](const ContactGeometry& s, double* hh) {
    return normal_force(p, s, hh);
  });
  return im.v_out / 3.9;
}

} // namespace

TEST_SUITE("dem.contact.hertz") {
  TEST_CASE("effective moduli follow the LIGGGHTS mixing rules") {
    const Material a = particle("a", 2.0e7, 0.25, 3000.0);
    const Material b = particle("b", 6.0e7, 0.35, 3000.0);
    const ContactProperties props = properties({a, b}, elastic_pair(0.5));
    const Hertz::Params p = Hertz::mix(props, 0, 1);
    // 1/E* = Σ (1 − ν²)/E; 1/G* = Σ 2(2 − ν)(1 + ν)/E = Σ (2 − ν)/G with G = E/(2(1 + ν)).
    CHECK(p.E_star == doctest::Approx(1.0 / (0.9375 / 2.0e7 + 0.8775 / 6.0e7)).epsilon(1e-12));
    const double Ga = 2.0e7 / 2.5, Gb = 6.0e7 / 2.7;
    CHECK(p.G_star == doctest::Approx(1.0 / (1.75 / Ga + 1.65 / Gb)).epsilon(1e-12));
    CHECK(p.beta == doctest::Approx(std::log(0.5) / std::hypot(std::log(0.5), pi)).epsilon(1e-12));
  }

  TEST_CASE("force is 4/3 E* sqrt(R*) delta^3/2 plus the sqrt(S_n m*) dashpot") {
    const ContactProperties props =
        properties({particle("ore", 5.0e6, 0.3, 4000.0)}, elastic_pair(0.4));
    const Hertz::Params p = Hertz::mix(props, 0, 0);
    ContactGeometry g = pair_contact(5e-3, 5e-3, 2e-3, 2e-3, 1e-4);
    const double E = 5.0e6 / (2.0 * 0.91);
    const double R = 2.5e-3;
    const double elastic = 4.0 / 3.0 * E * std::sqrt(R) * std::pow(1e-4, 1.5);
    NormalResult r = Hertz::force(p, g, nullptr);
    CHECK(r.force == doctest::Approx(elastic).epsilon(1e-12));
    CHECK(r.elastic == doctest::Approx(elastic).epsilon(1e-12));
    CHECK(
        r.k_t ==
        doctest::Approx(8.0 * Hertz::mix(props, 0, 0).G_star * std::sqrt(R * 1e-4)).epsilon(1e-12));
    // Approaching at 0.5 m/s: F = k_n δ + γ_n |v_n|, γ_n = −2√(5/6) β √(2E*√(R*δ) m*).
    g.v_n = -0.5;
    const double beta = std::log(0.4) / std::hypot(std::log(0.4), pi);
    const double gamma_n =
        -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(2.0 * E * std::sqrt(R * 1e-4) * 1e-3);
    r = Hertz::force(p, g, nullptr);
    CHECK(r.force == doctest::Approx(elastic + 0.5 * gamma_n).epsilon(1e-12));
    // Separating fast: tensile unless limit_force clips it.
    g.v_n = 50.0;
    CHECK(Hertz::force(p, g, nullptr).force < 0.0);
    ContactProperties clipped = props;
    clipped.options.limit_force = true;
    CHECK(Hertz::force(Hertz::mix(clipped, 0, 0), g, nullptr).force == 0.0);
  }

  TEST_CASE("Chung & Ooi test 1: glass and limestone sphere pairs at 20 m/s") {
    SUBCASE("glass") {
      check_test1(particle("glass", 4.8e10, 0.20, 2800.0), {274e-6, 10.70e3, 40.3e-6});
    }
    SUBCASE("limestone") {
      check_test1(particle("limestone", 2.0e10, 0.25, 2500.0), {368e-6, 7.11e3, 54.2e-6});
    }
  }

  TEST_CASE("Chung & Ooi test 2: Al and Mg alloy spheres on a rigid plane at 0.2 m/s") {
    SUBCASE("aluminium alloy") {
      check_test2(particle("al", 7.0e10, 0.30, 2699.0), {49.7e-6, 11.37e3, 0.732e-3});
    }
    SUBCASE("magnesium alloy") {
      check_test2(particle("mg", 4.0e10, 0.35, 1800.0), {52.1e-6, 7.23e3, 0.767e-3});
    }
  }

  TEST_CASE("restitution is reproduced exactly with limit_force off") {
    for (const double e : {0.2, 0.4, 0.6, 0.8, 0.98}) {
      CAPTURE(e);
      CHECK(std::abs(realised_restitution(e, false) - e) < 1e-3);
    }
  }

  TEST_CASE("limit_force on raises the realised restitution to the contact-laws §3.1 values") {
    const std::array<double, 5> in{0.2, 0.4, 0.6, 0.8, 0.98};
    const std::array<double, 5> out{0.325, 0.472, 0.632, 0.808, 0.980};
    for (std::size_t k = 0; k < in.size(); ++k) {
      CAPTURE(in[k]);
      // The reference values are quoted to 3 digits.
      CHECK(realised_restitution(in[k], true) == doctest::Approx(out[k]).epsilon(1e-2));
    }
  }

  TEST_CASE("collision time is 2.868 (m*^2/(R* E*^2 v))^(1/5)") {
    Hertz::Params p;
    p.E_star = 3.0e7;
    const double m = 1.7e-3, R = 4e-3, v = 2.5;
    CHECK(Hertz::collision_time(p, m, R, v) ==
          doctest::Approx(2.868 * std::pow(m * m / (R * p.E_star * p.E_star * v), 0.2))
              .epsilon(1e-3));
    CHECK(std::isinf(Hertz::collision_time(p, m, R, 0.0)));
  }
}
