// A contact model is one header and one entry in a slot list (docs/ARCHITECTURE.md "Adding a
// contact model", dem/contact/law_table.h): the dummy ConstantPull (constant_pull_cohesion.h),
// appended to the production cohesion list in a LawTable of this test only, becomes a case-file
// word, three more laws, its own checks and a working force, while the production table is
// untouched.

#include "tests/dem/contact/constant_pull_cohesion.h"
#include "tests/dem/contact/contact_test_support.h"

#include "core/errors.h"
#include "dem/contact/law_table.h"
#include "dem/contact/registry.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <variant>
#include <vector>

using namespace chute::dem;
using namespace chute::dem::testing;
using chute::InputError;

namespace {

using ExtendedLaws = LawTable<NormalModels, AppendT<CohesionModels, ConstantPull>, RollingModels>;

constexpr CohesionModel constant_pull{ConstantPull::word};

// Production: Hertz takes each of the 7 cohesion terms with each of the 3 rolling models (21
// laws), EEPA no cohesion term (3 laws): 24. The new cohesion term adds one per rolling model
// with Hertz and none with EEPA (the `allowed` rule): 24 + 3 = 27.
static_assert(ContactLaws::count == 24);
static_assert(ExtendedLaws::count == ContactLaws::count + 3);
static_assert(ExtendedLaws::knows(constant_pull) && !ContactLaws::knows(constant_pull));
// List order, normal slowest: Hertz's 8 x 3 laws (the new ones at 21-23), then EEPA's 3.
static_assert(std::is_same_v<std::variant_alternative_t<21, ExtendedLaws::AnyLaw>,
                             ContactLaw<Hertz, ConstantPull, NoRolling>>);
static_assert(std::is_same_v<std::variant_alternative_t<24, ExtendedLaws::AnyLaw>,
                             ContactLaw<Eepa, NoCohesion, NoRolling>>);

InputError error_of(auto&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no InputError thrown");
  return {"", ""};
}

/// Two equal spheres (E = 10 MPa, ν = 0.25, ρ = 2500 kg/m³) and f_o = −0.1 N.
ContactProperties two_spheres() {
  Interaction in;
  in.restitution = 0.5;
  in.friction = 0.5;
  in.pull_off_force = -0.1;
  return properties({particle("ore", 1.0e7, 0.25, 2500.0)}, in);
}

} // namespace

TEST_SUITE("dem.contact.law_table") {
  TEST_CASE("the new word parses, is listed with the others and names its laws") {
    const ContactModelSpec spec = ExtendedLaws::parse("hertz", "constant", "epsd2", "dem.contact");
    CHECK(spec.normal == NormalModel::hertz);
    CHECK(spec.cohesion == constant_pull);
    CHECK(spec.rolling == RollingModel::epsd2);
    CHECK(ExtendedLaws::describe(spec) == "hertz + mindlin + constant + epsd2");

    // The production table does not know it; the extended one lists it after the others.
    InputError e =
        error_of([] { parse_contact_model("hertz", "constant", "none", "dem.contact"); });
    CHECK(e.key() == "dem.contact.cohesion");
    CHECK(e.detail() == "= 'constant' is not a known cohesion model (expected one of: none, sjkr, "
                        "sjkr2, easo, sjkr+easo, dmt, sjkr+dmt)");
    e = error_of([] { ExtendedLaws::parse("hertz", "glue", "none", "dem.contact"); });
    CHECK(e.detail() == "= 'glue' is not a known cohesion model (expected one of: none, sjkr, "
                        "sjkr2, easo, sjkr+easo, dmt, sjkr+dmt, constant)");
    // The rule holds for the new model too: EEPA takes no cohesion term.
    e = error_of([] { ExtendedLaws::parse("eepa", "constant", "none", "dem.contact"); });
    CHECK(e.key() == "dem.contact.cohesion");
    CHECK(e.detail() == "= 'constant' cannot be combined with normal model 'eepa' (EEPA carries "
                        "its own adhesion; expected 'none')");

    const std::vector<std::string> names = ExtendedLaws::supported();
    REQUIRE(names.size() == 27);
    // The production laws, in their order, with the three new ones among them.
    std::vector<std::string> without_new;
    for (const std::string& n : names)
      if (n.find("constant") == std::string::npos)
        without_new.push_back(n);
    CHECK(without_new == supported_contact_laws());
    CHECK(names[21] == "hertz + mindlin + constant");
    CHECK(names[22] == "hertz + mindlin + constant + cdt");
    CHECK(names[23] == "hertz + mindlin + constant + epsd2");
  }

  TEST_CASE("make picks the new laws and rejects what the rule excludes") {
    for (const RollingModel r : {RollingModel::none, RollingModel::cdt, RollingModel::epsd2}) {
      const ContactModelSpec spec{NormalModel::hertz, constant_pull, r};
      CAPTURE(ExtendedLaws::describe(spec));
      const ExtendedLaws::AnyLaw law = ExtendedLaws::make(spec);
      std::visit(
          [&](auto l) {
            using Law = decltype(l);
            CHECK(std::is_same_v<typename Law::Cohesion, ConstantPull>);
            CHECK(Law::spec().rolling == r);
          },
          law);
    }
    const InputError e = error_of([] {
      ExtendedLaws::make({NormalModel::eepa, constant_pull, RollingModel::none});
    });
    CHECK(e.key() == "dem.contact");
    CHECK(e.detail().find("hertz + mindlin + constant + epsd2") != std::string::npos);
    // Traits reach the queries: no liquid, and the export's note.
    CHECK_FALSE(
        ExtendedLaws::moves_liquid({NormalModel::hertz, constant_pull, RollingModel::none}));
    CHECK(ExtendedLaws::liggghts_keywords({NormalModel::hertz, constant_pull, RollingModel::none})
              .cohesion.pair_note.find("no LIGGGHTS model") != std::string_view::npos);
  }

  TEST_CASE("validate runs the new model's checks") {
    const ContactModelSpec spec{NormalModel::hertz, constant_pull, RollingModel::none};
    ContactProperties p = two_spheres();
    CHECK_NOTHROW(ExtendedLaws::validate(p, spec));
    p.interaction(0, 0).pull_off_force = 0.1;
    const InputError e = error_of([&] { ExtendedLaws::validate(p, spec); });
    CHECK(e.key() == "dem.interactions[ore,ore].pull_off_force");
    CHECK(e.detail() == "= 0.1 N is out of range (expected finite and f_o <= 0 N)");
  }

  TEST_CASE("the law from the table adds the constant pull to the Hertz force of two spheres") {
    // R = 5 mm each, δ = 0.1 mm, at rest (no dashpot, no shear):
    //   E* = E/(2(1 − ν²)) = 1e7/(2 · 0.9375) = 5.3333e6 Pa, R* = 2.5 mm,
    //   F_Hertz = 4/3 E* √(R* δ) δ = 4/3 · 5.3333e6 · 5e-4 · 1e-4 = 0.355556 N,
    //   F_n = F_Hertz + f_o = 0.355556 − 0.1 = 0.255556 N along n (+z, pushing i away from j).
    const ContactProperties p = two_spheres();
    const ExtendedLaws::AnyLaw any =
        ExtendedLaws::make({NormalModel::hertz, constant_pull, RollingModel::none});
    using Law = ContactLaw<Hertz, ConstantPull, NoRolling>;
    REQUIRE(std::holds_alternative<Law>(any));
    const Law::Params params = Law::mix(p, 0, 0);
    const double R = 0.005;
    const double m = sphere_mass(2500.0, R);
    std::vector<double> history(Law::history_size, 0.0);
    const ContactForce f = Law::evaluate(params, pair_contact(R, R, m, m, 1e-4), history.data());
    CHECK(f.active);
    CHECK(f.force.z == doctest::Approx(0.355556 - 0.1).epsilon(1e-5));
    CHECK(f.force.x == 0.0);
    CHECK(f.force.y == 0.0);
    CHECK(norm(f.torque_i) == 0.0);

    // The pull is the only difference from the production Hertz + Mindlin law.
    using Dry = ContactLaw<Hertz, NoCohesion, NoRolling>;
    std::vector<double> dry_history(Dry::history_size, 0.0);
    const ContactForce dry =
        Dry::evaluate(Dry::mix(p, 0, 0), pair_contact(R, R, m, m, 1e-4), dry_history.data());
    CHECK(f.force.z - dry.force.z == doctest::Approx(-0.1).epsilon(1e-12));

    // Across a gap it acts no more (no range): the reset rule.
    const ContactForce apart =
        Law::evaluate(params, pair_contact(R, R, m, m, -1e-5), history.data());
    CHECK_FALSE(apart.active);
    CHECK(norm(apart.force) == 0.0);
  }
}
