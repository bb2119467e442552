// EEPA as LIGGGHTS `model edinburgh` (docs/dem/contact-laws.md §3.7): virgin loading, the k_2
// unloading line, the adhesive branch down to f_min = −1.5 π Δγ a, reloading, damping and walls.

#include "tests/dem/contact/contact_test_support.h"

#include "dem/contact/law.h"
#include "dem/contact/normal/eepa.h"
#include "dem/contact/normal/hertz.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace chute::dem;
using namespace chute::dem::testing;

namespace {

using EepaLaw = ContactLaw<Eepa>;

constexpr double R = 5e-3;
constexpr double E_star = 5.0e6 / (2.0 * 0.91); // equal pair, and the same-E wall
constexpr double ratio = 5.0;                   // k_2/k_1
constexpr double gamma_s = 5.0;                 // Δγ [J/m²]

ContactProperties eepa_props(double surface_energy, double pull_off, double e = 1.0,
                             double n = 1.5) {
  Interaction in;
  in.restitution = e;
  in.friction = 0.0;
  in.unloading_stiffness_ratio = ratio;
  in.surface_energy = surface_energy;
  in.pull_off_force = pull_off;
  ContactProperties p =
      properties({particle("ore", 5.0e6, 0.3, 4000.0), wall("liner", 5.0e6, 0.3)}, in);
  p.eepa.overlap = n;
  p.eepa.adhesion = 1.5;
  return p;
}

/// Drives one contact quasi-statically (v = 0) through the overlaps `path`; normal forces out.
std::vector<double> drive(const ContactProperties& props, bool is_wall,
                          const std::vector<double>& path) {
  const EepaLaw::Params p = EepaLaw::mix(props, 0, is_wall ? 1U : 0U);
  const double m = sphere_mass(4000.0, R);
  std::vector<double> h(EepaLaw::history_size, 0.0);
  std::vector<double> f;
  for (const double d : path) {
    const ContactGeometry g = is_wall ? wall_contact(R, m, d) : pair_contact(R, R, m, m, d);
    f.push_back(dot(EepaLaw::evaluate(p, g, h.data()).force, g.n));
  }
  return f;
}

std::vector<double> ramp(double from, double to, int steps) {
  std::vector<double> v;
  for (int k = 1; k <= steps; ++k)
    v.push_back(from + (to - from) * k / steps);
  return v;
}

} // namespace

TEST_SUITE("dem.contact.eepa") {
  TEST_CASE("a load-unload-reload loop traces the virgin, k_2, adhesive and reloading branches") {
    const ContactProperties props = eepa_props(gamma_s, 0.0);
    const double n = 1.5, x = 1.5;
    const double k1 = 4.0 / 3.0 * E_star * std::sqrt(0.5 * R);
    const double k2 = ratio * k1;
    const double d1 = 1e-4;
    // Plastic overlap after loading to d1: δ_p^n = (1 − k_1/k_2) δ_1^n.
    const double dp = std::pow(1.0 - 1.0 / ratio, 1.0 / n) * d1;
    // Contact radius of the two spheres at centre distance 2R − δ_p (equal spheres: a² = R² − x²).
    const double half = R - 0.5 * dp;
    const double a = std::sqrt(R * R - half * half);
    const double f_min = 1.5 * pi * gamma_s * a;
    REQUIRE(f_min < 0.5 * k2 * std::pow(dp, n)); // below the cap
    const double d_min = std::pow(std::pow(dp, n) - f_min / k2, 1.0 / n);
    const double k_adh = f_min / std::pow(d_min, x);
    const double d_r = 0.4 * d_min; // turning point on the adhesive branch

    std::vector<double> path = ramp(0.0, d1, 200);
    const std::size_t unload_begin = path.size();
    for (const double d : ramp(d1, d_min, 300))
      path.push_back(d);
    for (const double d : ramp(d_min, d_r, 100))
      path.push_back(d);
    const std::size_t reload_begin = path.size();
    for (const double d : ramp(d_r, 1.5 * d1, 600))
      path.push_back(d);
    const std::vector<double> f = drive(props, false, path);

    // Reloading line through the turning point: δ_p'^n = δ_r^n + (k_adh/k_2) δ_r^x.
    const double dpr = std::pow(std::pow(d_r, n) + k_adh / k2 * std::pow(d_r, x), 1.0 / n);
    bool met_virgin = false;
    for (std::size_t k = 0; k < path.size(); ++k) {
      const double d = path[k];
      CAPTURE(k);
      CAPTURE(d);
      double expected;
      if (k < unload_begin) {
        expected = k1 * std::pow(d, n); // virgin loading
      } else if (k < reload_begin) {
        expected = d >= d_min ? k2 * (std::pow(d, n) - std::pow(dp, n)) // unloading line
                              : -k_adh * std::pow(d, x);                // adhesive branch
      } else {
        const double line = k2 * (std::pow(d, n) - std::pow(dpr, n));
        met_virgin = met_virgin || line >= k1 * std::pow(d, n);
        expected = met_virgin ? k1 * std::pow(d, n) : line;
      }
      CHECK(f[k] == doctest::Approx(expected).epsilon(1e-9).scale(1e-6));
    }
    CHECK(met_virgin); // back on the virgin curve beyond the old maximum
    // The most tensile force is f_min, reached at δ_min.
    const double lowest = *std::min_element(f.begin(), f.end());
    CHECK(lowest == doctest::Approx(-f_min).epsilon(1e-9));
    CHECK(f[unload_begin + 299] == doctest::Approx(-f_min).epsilon(1e-9)); // path = δ_min
  }

  TEST_CASE("f_min is capped at k_2 delta_p^n / 2 with delta_min = delta_p / 2") {
    // Linear (n = 1) so that the cap lies on the k_2 line; a huge surface energy hits the cap.
    const ContactProperties props = eepa_props(1e4, 0.0, 1.0, 1.0);
    const double k1 = 2.0 * E_star * 0.5 * R; // k_1 = 2 E* R* for n = 1
    const double k2 = ratio * k1;
    const double d1 = 1e-4;
    const double dp = (1.0 - 1.0 / ratio) * d1;
    std::vector<double> path = ramp(0.0, d1, 100);
    for (const double d : ramp(d1, 1e-7, 2000))
      path.push_back(d);
    const std::vector<double> f = drive(props, false, path);
    CHECK(f[49] == doctest::Approx(k1 * 0.5e-4).epsilon(1e-9)); // path[49] = 0.5e-4
    CHECK(*std::min_element(f.begin(), f.end()) == doctest::Approx(-0.5 * k2 * dp).epsilon(2e-3));
  }

  TEST_CASE("walls get no surface-energy adhesion, only the constant pull-off force") {
    std::vector<double> path = ramp(0.0, 1e-4, 100);
    for (const double d : ramp(1e-4, 1e-7, 400))
      path.push_back(d);
    const std::vector<double> dry = drive(eepa_props(gamma_s, 0.0), true, path);
    CHECK(*std::min_element(dry.begin(), dry.end()) == 0.0);
    // The same loop between two spheres is adhesive.
    const std::vector<double> pair = drive(eepa_props(gamma_s, 0.0), false, path);
    CHECK(*std::min_element(pair.begin(), pair.end()) < -1e-3);
    // f_o is added as given on every branch.
    const std::vector<double> sticky = drive(eepa_props(gamma_s, -0.01), true, path);
    for (std::size_t k = 0; k < path.size(); ++k)
      CHECK(sticky[k] == doctest::Approx(dry[k] - 0.01).epsilon(1e-12));
  }

  TEST_CASE("damping uses k_1: gamma_n = sqrt(4 m* k_1 / (1 + (pi/ln e)^2)), gamma_t = gamma_n") {
    const ContactProperties props = eepa_props(0.0, 0.0, 0.4);
    const Eepa::Params p = Eepa::mix(props, 0, 0);
    const double m = sphere_mass(4000.0, R);
    ContactGeometry g = pair_contact(R, R, m, m, 5e-5);
    std::vector<double> h(2, 0.0);
    const NormalResult still = Eepa::force(p, g, h.data());
    g.v_n = -0.2;
    std::fill(h.begin(), h.end(), 0.0);
    const NormalResult moving = Eepa::force(p, g, h.data());
    const double k1 = 4.0 / 3.0 * E_star * std::sqrt(0.5 * R);
    const double q = pi / std::log(0.4);
    const double gamma = std::sqrt(4.0 * 0.5 * m * k1 / (1.0 + q * q));
    CHECK(moving.force - still.force == doctest::Approx(0.2 * gamma).epsilon(1e-9));
    CHECK(moving.gamma_t == doctest::Approx(gamma).epsilon(1e-12));
    CHECK(moving.k_t ==
          doctest::Approx(8.0 * Eepa::mix(props, 0, 0).G_star * std::sqrt(0.5 * R * 5e-5))
              .epsilon(1e-12));
  }

  TEST_CASE("limit_force clips only contacts without adhesion") {
    ContactProperties props = eepa_props(0.0, 0.0, 0.3);
    props.options.limit_force = true;
    const double m = sphere_mass(4000.0, R);
    ContactGeometry g = pair_contact(R, R, m, m, 1e-6);
    g.v_n = 10.0; // separating fast: the dashpot would pull
    std::vector<double> h(EepaLaw::history_size, 0.0);
    CHECK(EepaLaw::evaluate(EepaLaw::mix(props, 0, 0), g, h.data()).force.z == 0.0);
    props.interactions.assign(4, props.interactions[0]);
    for (auto& in : props.interactions)
      in.pull_off_force = -1e-3;
    std::fill(h.begin(), h.end(), 0.0);
    CHECK(EepaLaw::evaluate(EepaLaw::mix(props, 0, 0), g, h.data()).force.z < -1e-3);
  }

  TEST_CASE("collision time: Hertz for n = 3/2, pi sqrt(m*/k_1) for n = 1") {
    const ContactProperties props = eepa_props(0.0, 0.0);
    const double m = 1e-3, v = 2.0, Rs = 0.5 * R;
    Hertz::Params hz;
    hz.E_star = E_star;
    CHECK(Eepa::collision_time(Eepa::mix(props, 0, 0), m, Rs, v) ==
          doctest::Approx(Hertz::collision_time(hz, m, Rs, v)).epsilon(1e-12));
    const ContactProperties linear = eepa_props(0.0, 0.0, 1.0, 1.0);
    CHECK(Eepa::collision_time(Eepa::mix(linear, 0, 0), m, Rs, v) ==
          doctest::Approx(pi * std::sqrt(m / (2.0 * E_star * Rs))).epsilon(1e-12));
  }

  TEST_CASE("history is zeroed at separation") {
    const ContactProperties props = eepa_props(gamma_s, 0.0);
    const EepaLaw::Params p = EepaLaw::mix(props, 0, 0);
    std::vector<double> h(EepaLaw::history_size, 0.0);
    ContactGeometry g = pair_contact(R, R, 1e-3, 1e-3, 1e-4);
    EepaLaw::evaluate(p, g, h.data());
    CHECK(h[0] > 0.0);
    g.delta_n = -1e-9;
    const ContactForce c = EepaLaw::evaluate(p, g, h.data());
    CHECK_FALSE(c.active);
    CHECK(std::all_of(h.begin(), h.end(), [](double v) { return v == 0.0; }));
  }
}
