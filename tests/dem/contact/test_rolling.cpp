// Rolling resistance: CDT and EPSD2 (docs/dem/contact-laws.md §3.3).

#include "tests/dem/contact/contact_test_support.h"

#include "dem/contact/law.h"
#include "dem/contact/normal/hertz.h"
#include "dem/contact/rolling/rolling.h"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace chute::dem;
using namespace chute::dem::testing;

namespace {

constexpr double R = 5e-3;
constexpr double m = 2e-3;
constexpr double delta = 1e-4;
constexpr double mu_r = 0.3;

ContactProperties props(double e = 1.0) {
  Interaction in;
  in.restitution = e;
  in.friction = 0.5;
  in.rolling_friction = mu_r;
  return properties({particle("ore", 5.0e6, 0.3, 4000.0), wall("liner", 5.0e6, 0.3)}, in);
}

double hertz_elastic(const ContactProperties& p, double R_star) {
  return 4.0 / 3.0 * Hertz::mix(p, 0, 0).E_star * std::sqrt(R_star) * std::pow(delta, 1.5);
}

} // namespace

TEST_SUITE("dem.contact.rolling") {
  TEST_CASE("CDT: |M_r| = mu_r R* k_n delta_n against the relative rotation, torsion removed") {
    using Law = ContactLaw<Hertz, NoCohesion, Cdt>;
    const ContactProperties pr = props(0.4);
    const Law::Params p = Law::mix(pr, 0, 0);
    ContactGeometry g = pair_contact(R, R, m, m, delta);
    g.omega_rel = {0.0, 3.0, 0.0};
    g.v_n = -0.3; // the dashpot does not enter CDT
    std::vector<double> h(Law::history_size, 0.0);
    const double M = mu_r * 0.5 * R * hertz_elastic(pr, 0.5 * R);
    ContactForce c = Law::evaluate(p, g, h.data());
    CHECK(c.torque_i.y == doctest::Approx(-M).epsilon(1e-12));
    CHECK(c.torque_j.y == doctest::Approx(M).epsilon(1e-12));
    // With a torsional part the full ω̂ is used, then the n-component is dropped.
    g.omega_rel = {0.0, 3.0, 4.0};
    c = Law::evaluate(p, g, h.data());
    CHECK(c.torque_i.y == doctest::Approx(-0.6 * M).epsilon(1e-12));
    CHECK(c.torque_i.z == doctest::Approx(0.0).scale(1e-20));
    // Walls: R* = R_i.
    ContactGeometry gw = wall_contact(R, m, delta);
    gw.omega_rel = {2.0, 0.0, 0.0};
    const ContactForce cw = Law::evaluate(Law::mix(pr, 0, 1), gw, h.data());
    const double Ew = Hertz::mix(pr, 0, 1).E_star;
    CHECK(cw.torque_i.x ==
          doctest::Approx(-mu_r * R * 4.0 / 3.0 * Ew * std::sqrt(R) * std::pow(delta, 1.5))
              .epsilon(1e-12));
    // No rotation, no torque.
    gw.omega_rel = {};
    CHECK(norm(Law::evaluate(Law::mix(pr, 0, 1), gw, h.data()).torque_i) == 0.0);
  }

  TEST_CASE("EPSD2: elastic with k_r = k_t R*^2, then held at mu_r R* |F_n|") {
    using Law = ContactLaw<Hertz, NoCohesion, Epsd2>;
    const ContactProperties pr = props(1.0);
    const Law::Params p = Law::mix(pr, 0, 0);
    ContactGeometry g = pair_contact(R, R, m, m, delta, 1e-5);
    g.omega_rel = {0.0, 5.0, 0.0};
    const double Rs = 0.5 * R;
    const double k_r = 8.0 * Hertz::mix(pr, 0, 0).G_star * std::sqrt(Rs * delta) * Rs * Rs;
    const double limit = mu_r * Rs * hertz_elastic(pr, Rs);
    std::vector<double> h(Law::history_size, 0.0);
    int elastic_steps = 0;
    for (int step = 1; step <= 400; ++step) {
      CAPTURE(step);
      const ContactForce c = Law::evaluate(p, g, h.data());
      const double elastic = k_r * 5.0 * 1e-5 * step;
      if (elastic < limit) {
        ++elastic_steps;
        CHECK(c.torque_i.y == doctest::Approx(-elastic).epsilon(1e-9));
      } else {
        CHECK(c.torque_i.y == doctest::Approx(-limit).epsilon(1e-12));
      }
      CHECK(c.torque_j.y == doctest::Approx(-c.torque_i.y).epsilon(1e-12));
    }
    CHECK(elastic_steps > 10);
    CHECK(elastic_steps < 400);
    // Rotation about n (torsion) loads nothing: the increment uses ω_rel,t only.
    std::vector<double> h2(Law::history_size, 0.0);
    g.omega_rel = {0.0, 0.0, 7.0};
    CHECK(norm(Law::evaluate(p, g, h2.data()).torque_i) == 0.0);
  }
}
