// The closed table of contact laws: parsing, validation, the pair table, and invariants every
// supported combination shares (docs/dem/contact-laws.md §4).

#include "tests/dem/contact/contact_test_support.h"

#include "core/errors.h"
#include "dem/contact/registry.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

using namespace chute::dem;
using namespace chute::dem::testing;
using chute::InputError;

namespace {

/// A valid ore / second ore / liner set that every law accepts.
ContactProperties valid() {
  Interaction in;
  in.restitution = 0.4;
  in.friction = 0.6;
  in.rolling_friction = 0.2;
  in.cohesion_energy_density = 5e4;
  in.unloading_stiffness_ratio = 4.0;
  in.pull_off_force = -1e-3;
  in.surface_energy = 2.0;
  ContactProperties p =
      properties({particle("ore", 5.0e6, 0.3, 4000.0), particle("fines", 8.0e6, 0.25, 3500.0),
                  wall("liner", 2.0e11, 0.3)},
                 in);
  p.species[0].contact_angle = 0.3;
  return p;
}

/// The InputError `f` throws (fails the test if it throws nothing).
InputError error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no InputError thrown");
  return {"", ""};
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

template <class F, std::size_t... I> void for_each_law_impl(F&& f, std::index_sequence<I...>) {
  (f(std::variant_alternative_t<I, AnyContactLaw>{}), ...);
}
template <class F> void for_each_law(F&& f) {
  for_each_law_impl(f, std::make_index_sequence<std::variant_size_v<AnyContactLaw>>{});
}

bool all_zero(const std::vector<double>& h) {
  return std::all_of(h.begin(), h.end(), [](double v) { return v == 0.0; });
}

} // namespace

TEST_SUITE("dem.contact.registry") {
  TEST_CASE("parse_contact_model reads the words and names the bad key") {
    const ContactModelSpec s = parse_contact_model("hertz", "sjkr+easo", "epsd2", "dem.contact");
    CHECK(s.normal == NormalModel::hertz);
    CHECK(s.cohesion == CohesionModel::sjkr_easo);
    CHECK(s.rolling == RollingModel::epsd2);
    CHECK(parse_contact_model("eepa", "none", "cdt", "x").normal == NormalModel::eepa);

    InputError e = error_of([] { parse_contact_model("hooke", "none", "none", "dem.contact"); });
    CHECK(e.key() == "dem.contact.normal");
    CHECK(e.detail() == "= 'hooke' is not a known normal model (expected one of: hertz, eepa)");
    e = error_of([] { parse_contact_model("hertz", "jkr", "none", "dem.contact"); });
    CHECK(e.key() == "dem.contact.cohesion");
    CHECK(contains(e.detail(), "none, sjkr, sjkr2, easo, sjkr+easo, dmt, sjkr+dmt"));
    e = error_of([] { parse_contact_model("hertz", "none", "epsd", "dem.contact"); });
    CHECK(e.key() == "dem.contact.rolling");
    CHECK(contains(e.detail(), "none, cdt, epsd2"));
    e = error_of([] { parse_contact_model("eepa", "sjkr", "none", "dem.contact"); });
    CHECK(e.key() == "dem.contact.cohesion");
    CHECK(contains(e.detail(), "'eepa'"));
  }

  TEST_CASE("make_contact_law covers the 24 supported combinations and rejects the rest") {
    const std::vector<std::string> names = supported_contact_laws();
    CHECK(names.size() == 24);
    int made = 0;
    for (const NormalModel n : {NormalModel::hertz, NormalModel::eepa})
      for (const CohesionModel c :
           {CohesionModel::none, CohesionModel::sjkr, CohesionModel::sjkr2, CohesionModel::easo,
            CohesionModel::sjkr_easo, CohesionModel::dmt, CohesionModel::sjkr_dmt})
        for (const RollingModel r : {RollingModel::none, RollingModel::cdt, RollingModel::epsd2}) {
          const ContactModelSpec spec{n, c, r};
          CAPTURE(describe(spec));
          if (n == NormalModel::eepa && c != CohesionModel::none) {
            const InputError e = error_of([&] { make_contact_law(spec); });
            CHECK(e.key() == "dem.contact");
            CHECK(contains(e.detail(), "supported: hertz + mindlin;"));
            CHECK(contains(e.detail(), "eepa + mindlin + epsd2"));
            continue;
          }
          const AnyContactLaw law = make_contact_law(spec);
          std::visit(
              [&](auto l) {
                using Law = decltype(l);
                CHECK(Law::spec().normal == n);
                CHECK(Law::spec().cohesion == c);
                CHECK(Law::spec().rolling == r);
                CHECK(std::string(Law::name) == describe(spec));
              },
              law);
          ++made;
        }
    CHECK(made == 24);
    CHECK(describe({NormalModel::hertz, CohesionModel::sjkr, RollingModel::epsd2}) ==
          "hertz + mindlin + sjkr + epsd2");
    CHECK(describe({NormalModel::hertz, CohesionModel::none, RollingModel::none}) ==
          "hertz + mindlin");
    CHECK(describe({NormalModel::hertz, CohesionModel::sjkr_easo, RollingModel::cdt}) ==
          "hertz + mindlin + sjkr + easo + cdt");
  }

  TEST_CASE("validate accepts a valid set for every law") {
    for_each_law([](auto l) {
      using Law = decltype(l);
      CAPTURE(Law::name);
      CHECK_NOTHROW(validate(valid(), Law::spec()));
    });
  }

  TEST_CASE("validate names the field and the allowed range") {
    const ContactModelSpec hertz{NormalModel::hertz, CohesionModel::none, RollingModel::none};
    const ContactModelSpec easo{NormalModel::hertz, CohesionModel::easo, RollingModel::cdt};
    const ContactModelSpec eepa{NormalModel::eepa, CohesionModel::none, RollingModel::none};
    ContactProperties p = valid();
    p.species[0].youngs_modulus = -5e6;
    InputError e = error_of([&] { validate(p, hertz); });
    CHECK(e.key() == "dem.species[ore].youngs_modulus");
    CHECK(e.detail() == "= -5e+06 Pa is out of range (expected 1e+03 Pa <= E <= 1e+15 Pa)");

    p = valid();
    p.species[1].poisson_ratio = 0.6;
    e = error_of([&] { validate(p, hertz); });
    CHECK(e.key() == "dem.species[fines].poisson_ratio");
    CHECK(e.detail() == "= 0.6 is out of range (expected 0 <= nu <= 0.5)");

    p = valid();
    p.interaction(0, 2).restitution = p.interaction(2, 0).restitution = 1.3;
    e = error_of([&] { validate(p, hertz); });
    CHECK(e.key() == "dem.interactions[ore,liner].restitution");
    CHECK(e.detail() == "= 1.3 is out of range (expected 0.05 < e <= 1)");

    p = valid();
    p.interaction(1, 1).friction = std::nan("");
    e = error_of([&] { validate(p, hertz); });
    CHECK(e.key() == "dem.interactions[fines,fines].friction");
    CHECK(contains(e.detail(), "expected 0 <= mu <= 10"));

    p = valid();
    p.species[1].density = 0.0;
    e = error_of([&] { validate(p, hertz); });
    CHECK(e.key() == "dem.species[fines].density");

    p = valid();
    p.interaction(1, 0).friction = 0.7;
    e = error_of([&] { validate(p, hertz); });
    CHECK(e.key() == "dem.interactions[fines,ore].friction");
    CHECK(contains(e.detail(), "expected a symmetric table"));

    p = valid();
    p.species[0].contact_angle = 200.0 * pi / 180.0;
    CHECK_NOTHROW(validate(p, hertz)); // Hertz does not read the angle
    e = error_of([&] { validate(p, easo); });
    CHECK(e.key() == "dem.species[ore].contact_angle");
    CHECK(e.detail() == "= 200 deg is out of range (expected 0 deg <= theta <= 180 deg)");

    p = valid();
    p.species[1].liquid_content = 1.5; // more liquid than solid: no pendular bridge
    CHECK_NOTHROW(validate(p, hertz));
    e = error_of([&] { validate(p, easo); });
    CHECK(e.key() == "dem.species[fines].liquid_content");
    CHECK(e.detail() == "= 1.5 is out of range (expected 0 <= s <= 1)");

    p = valid();
    p.interactions.pop_back();
    e = error_of([&] { validate(p, hertz); });
    CHECK(e.key() == "dem.interactions");
    CHECK(e.detail() == "holds 8 entries (expected 3 x 3 = 9)");

    p = valid();
    p.liquid.max_separation_ratio = 0.9;
    e = error_of([&] { validate(p, easo); });
    CHECK(e.key() == "dem.liquid_bridge.max_separation_ratio");
    CHECK(contains(e.detail(), "1 <= lambda_max <= 2"));

    p = valid();
    p.interaction(0, 1).unloading_stiffness_ratio = p.interaction(1, 0).unloading_stiffness_ratio =
        0.5;
    e = error_of([&] { validate(p, eepa); });
    CHECK(e.key() == "dem.interactions[ore,fines].unloading_stiffness_ratio");
    p = valid();
    for (auto& in : p.interactions)
      in.pull_off_force = 0.01;
    e = error_of([&] { validate(p, eepa); });
    CHECK(e.key() == "dem.interactions[ore,ore].pull_off_force");
    p = valid();
    p.eepa.overlap = 0.5;
    e = error_of([&] { validate(p, eepa); });
    CHECK(e.key() == "dem.eepa.overlap_exponent");

    // Wall-wall pairs never meet: their values are not read.
    p = valid();
    p.interaction(2, 2).restitution = 7.0;
    CHECK_NOTHROW(validate(p, hertz));

    p = valid();
    p.species = {wall("liner", 2e11, 0.3)};
    p.interactions.resize(1);
    e = error_of([&] { validate(p, hertz); });
    CHECK(e.key() == "dem.species");

    e = error_of([&] {
      validate(valid(), {NormalModel::eepa, CohesionModel::sjkr, RollingModel::none});
    });
    CHECK(e.key() == "dem.contact");
  }

  TEST_CASE("PairTable holds the mixed parameters of every pair") {
    using Law = ContactLaw<Hertz, Sjkr, Epsd2>;
    const ContactProperties p = valid();
    const PairTable<Law> table(p);
    CHECK(table.species_count() == 3);
    CHECK(table(0, 1).normal.E_star == doctest::Approx(Law::mix(p, 0, 1).normal.E_star));
    CHECK(table(0, 1).normal.E_star == table(1, 0).normal.E_star);
    CHECK(table(0, 2).normal.E_star == doctest::Approx(Law::mix(p, 0, 2).normal.E_star));
    CHECK(table(0, 2).cohesion.k == 5e4);
    CHECK(table(2, 2).normal.E_star == 0.0); // wall-wall: default
  }

  TEST_CASE("every law: nothing beyond its range, and the history is reset") {
    for_each_law([](auto l) {
      using Law = decltype(l);
      CAPTURE(Law::name);
      const ContactProperties p = valid();
      const typename Law::Params params = Law::mix(p, 0, 1);
      const double f_c = Law::contact_distance_factor(p);
      CHECK(f_c >= 1.0);
      // A gap of half the radius sum is beyond every law's range.
      ContactGeometry g = pair_contact(5e-3, 3e-3, 2e-3, 5e-4, -4e-3);
      g.liquid_i = g.liquid_j = 0.02;
      std::vector<double> h(Law::history_size, 0.3);
      const ContactForce c = Law::evaluate(params, g, h.data());
      CHECK_FALSE(c.active);
      CHECK(norm(c.force) == 0.0);
      CHECK(norm(c.torque_i) == 0.0);
      CHECK(all_zero(h));
      // The time-step estimate is finite and positive.
      const double t = Law::collision_time(params, 1e-3, 2e-3, 3.0);
      CHECK(std::isfinite(t));
      CHECK(t > 0.0);
    });
  }

  TEST_CASE("every law: swapping i and j reverses the force (Newton's third law)") {
    for_each_law([](auto l) {
      using Law = decltype(l);
      CAPTURE(Law::name);
      const ContactProperties p = valid();
      const typename Law::Params pij = Law::mix(p, 0, 1);
      const typename Law::Params pji = Law::mix(p, 1, 0);
      std::vector<double> hij(Law::history_size, 0.0), hji(Law::history_size, 0.0);
      ContactGeometry g = pair_contact(5e-3, 3e-3, 2e-3, 5e-4, 0.0, 2e-5);
      g.liquid_i = 0.02;
      g.liquid_j = 0.005;
      g.v_t = {0.04, -0.03, 0.0};
      g.omega_rel = {3.0, 1.0, 2.0};
      for (int step = 0; step < 40; ++step) {
        CAPTURE(step);
        const double d = step < 15 ? 4e-6 * step : 6e-5 - 5e-5 * (step - 15);
        g.delta_n = d;
        g.r = 8e-3 - d;
        g.c_i = 5e-3 - 0.5 * d;
        g.c_j = 3e-3 - 0.5 * d;
        g.v_n = step < 15 ? -0.2 : 0.4;
        const ContactForce a = Law::evaluate(pij, g, hij.data());
        const ContactForce b = Law::evaluate(pji, swapped(g), hji.data());
        CHECK(a.active == b.active);
        CHECK(b.force.x == doctest::Approx(-a.force.x).epsilon(1e-9).scale(1e-9));
        CHECK(b.force.y == doctest::Approx(-a.force.y).epsilon(1e-9).scale(1e-9));
        CHECK(b.force.z == doctest::Approx(-a.force.z).epsilon(1e-9).scale(1e-9));
        CHECK(b.torque_i.x == doctest::Approx(a.torque_j.x).epsilon(1e-9).scale(1e-12));
        CHECK(b.torque_i.y == doctest::Approx(a.torque_j.y).epsilon(1e-9).scale(1e-12));
        CHECK(b.torque_j.z == doctest::Approx(a.torque_i.z).epsilon(1e-9).scale(1e-12));
        CHECK(b.liquid_to_i == doctest::Approx(a.liquid_to_j).scale(1e-20));
      }
    });
  }

  TEST_CASE("wall contact distance treats the wall as a sphere of radius R_i") {
    CHECK(wall_contact_distance(1.0, 2e-3) == doctest::Approx(2e-3));
    // Easo, λ_max = 1.1: f_c = 1.21 reaches past the 2(λ_max − 1) R_i bridge cut-off.
    CHECK(wall_contact_distance(1.21, 2e-3) - 2e-3 > 2.0 * 0.1 * 2e-3);
  }
}
