// Coarse graining (docs/calibration.md §6): the scaling exponents of both rules, the scaled
// property table, and the rule's promise checked on the real SJKR law: the pull-off force of a
// sphere on a wall grows as s² under the cohesive-stress rule and as s³ under the Bond-number rule.

#include "core/errors.h"
#include "dem/contact/coarse_graining.h"
#include "dem/contact/cohesion/sjkr.h"

#include <doctest/doctest.h>

#include <cmath>

using namespace chute::dem;

namespace {

/// The largest net pull of a Hertz + SJKR sphere of radius R on a wall, max over δ of
/// k A(δ) − (4/3) E* √R δ^{3/2}, A = π (R² − (R − δ)²) as Sjkr::area gives it; found on a fine
/// logarithmic grid of δ (the maximum is smooth, so 4000 points give it to 1e-5).
double sjkr_wall_pull_off(double R, double k, double E_star) {
  double best = 0.0;
  for (int i = 0; i <= 4000; ++i) {
    const double delta = R * std::pow(10.0, -9.0 + 8.0 * i / 4000.0);
    ContactGeometry g;
    g.is_wall = true;
    g.R_i = R;
    g.r = R - delta;
    g.delta_n = delta;
    const double pull = k * Sjkr::area(g);
    const double push = 4.0 / 3.0 * E_star * std::sqrt(R) * std::pow(delta, 1.5);
    best = std::max(best, pull - push);
  }
  return best;
}

ContactProperties ore_on_liner() {
  ContactProperties p;
  p.species = {{"ore", 1e8, 0.3, 3500.0, 0.0, 0.0, false},
               {"liner", 1e9, 0.25, 0.0, 0.0, 0.0, true}};
  p.interactions.assign(4, Interaction{});
  p.interaction(0, 0).cohesion_energy_density = 2e5;
  p.interaction(0, 1).cohesion_energy_density = 3e5;
  p.interaction(1, 0).cohesion_energy_density = 3e5;
  p.interaction(0, 1).pull_off_force = -0.01;
  p.interaction(0, 1).surface_energy = 0.2;
  p.interaction(0, 1).friction = 0.45;
  p.interaction(1, 1).cohesion_energy_density = 7.0; // a wall-wall entry is never used
  return p;
}

} // namespace

TEST_CASE("coarse graining: exponents of the two rules") {
  const CoarseGrainExponents stress = coarse_grain_exponents(CoarseGrainRule::cohesive_stress);
  CHECK(stress.cohesion_energy_density == 0.0);
  CHECK(stress.pull_off_force == 2.0);
  CHECK(stress.surface_energy == 1.0);
  CHECK(stress.surface_tension == 1.0);
  const CoarseGrainExponents bond = coarse_grain_exponents(CoarseGrainRule::bond_number);
  CHECK(bond.cohesion_energy_density == doctest::Approx(1.0 / 3.0));
  CHECK(bond.pull_off_force == 3.0);
  CHECK(bond.surface_energy == 2.0);
  CHECK(bond.surface_tension == 2.0);
  CHECK(parse_coarse_grain_rule("bond_number", "k") == CoarseGrainRule::bond_number);
  CHECK_THROWS_AS(parse_coarse_grain_rule("bond", "calibration.coarse_graining"),
                  chute::InputError);
}

TEST_CASE("coarse graining: the scaled property table") {
  const ContactProperties p = ore_on_liner();
  const ContactModelSpec sjkr{NormalModel::hertz, CohesionModel::sjkr, RollingModel::epsd2};
  const ContactProperties stress = coarse_grained(p, sjkr, 8.0, CoarseGrainRule::cohesive_stress);
  // Cohesive stress: k kept, f_o x 64, Δγ x 8; friction, moduli and density untouched.
  CHECK(stress.interaction(0, 1).cohesion_energy_density == 3e5);
  CHECK(stress.interaction(0, 1).pull_off_force == doctest::Approx(-0.64));
  CHECK(stress.interaction(0, 1).surface_energy == doctest::Approx(1.6));
  CHECK(stress.interaction(0, 1).friction == 0.45);
  CHECK(stress.species[0].youngs_modulus == 1e8);
  CHECK(stress.interaction(1, 1).cohesion_energy_density == 7.0);
  const ContactProperties bond = coarse_grained(p, sjkr, 8.0, CoarseGrainRule::bond_number);
  // Bond number: k x 8^(1/3) = 2, f_o x 512, Δγ x 64.
  CHECK(bond.interaction(0, 0).cohesion_energy_density == doctest::Approx(4e5));
  CHECK(bond.interaction(1, 0).cohesion_energy_density == doctest::Approx(6e5));
  CHECK(bond.interaction(0, 1).pull_off_force == doctest::Approx(-5.12));
  CHECK(bond.interaction(0, 1).surface_energy == doctest::Approx(12.8));
  // The liquid bridge's surface tension scales only where the law has one, with a caveat.
  std::vector<std::string> caveats;
  const ContactModelSpec easo{NormalModel::hertz, CohesionModel::easo, RollingModel::none};
  const ContactProperties wet =
      coarse_grained(p, easo, 4.0, CoarseGrainRule::cohesive_stress, &caveats);
  CHECK(wet.liquid.surface_tension == doctest::Approx(4.0 * 0.072));
  REQUIRE(caveats.size() == 1);
  CHECK(caveats[0].find("Stokes") != std::string::npos);
  caveats.clear();
  CHECK(coarse_grained(p, sjkr, 4.0, CoarseGrainRule::cohesive_stress, &caveats)
            .liquid.surface_tension == 0.072);
  CHECK(caveats.empty());
  CHECK_THROWS_AS(coarse_grained(p, sjkr, 0.0, CoarseGrainRule::cohesive_stress),
                  chute::InputError);
  CHECK_THROWS_AS(coarse_grained(p, sjkr, std::nan(""), CoarseGrainRule::cohesive_stress),
                  chute::InputError);
}

TEST_CASE("coarse graining: SJKR pull-off grows as s^2 (cohesive stress) or s^3 (Bond number)") {
  // Closed form (docs/dem/contact-laws.md §3.4): the pull-off force of SJKR on Hertz is ∝ k³ R² /
  // E*², so at fixed E* it scales as s² with k kept, and as s³ with k x s^(1/3). The numerical
  // maximum of the real law's net force must show both to the grid's precision.
  const double R = 0.005, k = 3e5, E_star = 1e8;
  const double f1 = sjkr_wall_pull_off(R, k, E_star);
  REQUIRE(f1 > 0.0);
  for (const double s : {2.0, 4.0, 8.0}) {
    const CoarseGrainExponents stress = coarse_grain_exponents(CoarseGrainRule::cohesive_stress);
    const CoarseGrainExponents bond = coarse_grain_exponents(CoarseGrainRule::bond_number);
    const double f_stress =
        sjkr_wall_pull_off(s * R, k * std::pow(s, stress.cohesion_energy_density), E_star);
    const double f_bond =
        sjkr_wall_pull_off(s * R, k * std::pow(s, bond.cohesion_energy_density), E_star);
    CHECK(f_stress / f1 == doctest::Approx(s * s).epsilon(1e-3));
    CHECK(f_bond / f1 == doctest::Approx(s * s * s).epsilon(1e-3));
  }
}
