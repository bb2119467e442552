// Belt cleaning and carry-back levels (docs/models.md §2.8a): hand-computed oracles.

#include "core/errors.h"
#include "design/adhesion/belt_cleaning.h"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

using namespace chute::design;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double deg = std::numbers::pi / 180.0;
constexpr double t_per_h = 1000.0 / 3600.0; // kg/s in one t/h

bool close(double a, double b, double rel) {
  return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b));
}

std::string key_of(auto&& f) {
  try {
    f();
  } catch (const chute::InputError& e) {
    return e.key();
  }
  return "(no error)";
}

// Example 05's film: rho = 2200 kg/m^3, t_bc = 5.094 mm on b_cb = 0.9 B - 0.05 = 1.39 m of a
// 1.6 m belt at 4.5 m/s carrying 4000 t/h.
CarryBackFilm example_05_film() {
  CarryBackFilm f;
  f.rho = 2200.0;
  f.t_bc = 5.094e-3;
  f.b_cb = 1.39;
  f.V_b = 4.5;
  f.throughput = 4000.0 * t_per_h;
  return f;
}

BeltCleaning system(CleaningSystem s, std::optional<double> eta_1 = std::nullopt,
                    std::optional<double> eta_2 = std::nullopt) {
  BeltCleaning c;
  c.system = s;
  c.primary_efficiency = eta_1;
  c.secondary_efficiency = eta_2;
  return c;
}

} // namespace

TEST_SUITE("design.adhesion") {
  TEST_CASE("carry-back through the cleaners: example 05's film by hand") {
    // q_0 = rho t_bc = 2200 * 5.094e-3 = 11.2068 kg/m^2 (11 207 g/m^2);
    // m_cb,0 = q_0 b_cb V_b = 11.2068 * 1.39 * 4.5 = 70.0985 kg/s = 252.35 t/h;
    // of 4000 t/h = 1111.11 kg/s: 6.3089 %.
    const CleanedCarryBack none = clean_carry_back(example_05_film(), {});
    CHECK(none.system == CleaningSystem::none);
    CHECK(close(none.uncleaned.q, 11.2068, 1e-12));
    CHECK(close(none.uncleaned.rate, 70.098534, 1e-9));
    CHECK(close(none.uncleaned.rate / t_per_h, 252.3547, 1e-6));
    REQUIRE(none.uncleaned.fraction);
    CHECK(close(*none.uncleaned.fraction, 0.063088681, 1e-7));
    CHECK(none.uncleaned.level == CarryBackLevel::above_C1);
    // No cleaner: the reported figure is the uncleaned one, labelled so, and it is implausible.
    CHECK(none.removed == 0.0);
    CHECK(none.cleaned.q == none.uncleaned.q);
    CHECK(none.implausible);
    REQUIRE(none.warnings.size() == 2);
    CHECK(none.warnings[0].find("uncleaned film, model-derived [DER]") != std::string::npos);

    // A primary cleaner at the default eta = 0.6 [ME-blog21]: q = 0.4 q_0 = 4.48272 kg/m^2,
    // 28.0394 kg/s = 100.94 t/h, 2.5235 % of the throughput: still 18x the C1 bound.
    const CleanedCarryBack primary =
        clean_carry_back(example_05_film(), system(CleaningSystem::primary));
    REQUIRE(primary.efficiencies.size() == 1);
    CHECK(primary.efficiencies[0] == 0.6);
    CHECK(close(primary.removed, 0.6, 1e-15));
    CHECK(close(primary.cleaned.q, 4.48272, 1e-12));
    CHECK(close(primary.cleaned.rate / t_per_h, 100.94189, 1e-7));
    CHECK(close(*primary.cleaned.fraction, 0.025235472, 1e-7));
    CHECK(primary.cleaned.level == CarryBackLevel::above_C1);
    CHECK(primary.implausible);
    REQUIRE(primary.warnings.size() == 1);
    CHECK(primary.warnings[0].find("implausible for a cleaned belt: check sigma_hold, or the "
                                   "film is not a carry-back film") != std::string::npos);
    // The uncleaned figure is reported beside it, unchanged.
    CHECK(primary.uncleaned.q == none.uncleaned.q);

    // Primary 0.6 then secondary 0.5: q = q_0 (0.4)(0.5) = 2.24136 kg/m^2, 80 % removed.
    const CleanedCarryBack both =
        clean_carry_back(example_05_film(), system(CleaningSystem::primary_secondary, 0.6, 0.5));
    CHECK(close(both.cleaned.q, 2.24136, 1e-12));
    CHECK(close(both.removed, 0.8, 1e-15));
  }

  TEST_CASE("carry-back through the cleaners: a plausible film reaches C1, then C2") {
    // rho = 2000 kg/m^3, t_bc = 0.25 mm: q_0 = 0.5 kg/m^2 = 500 g/m^2 (above C1).
    // b_cb = 1.2 m, V_b = 5 m/s, 10 000 t/h = 2777.78 kg/s.
    CarryBackFilm f;
    f.rho = 2000.0;
    f.t_bc = 0.25e-3;
    f.b_cb = 1.2;
    f.V_b = 5.0;
    f.throughput = 10000.0 * t_per_h;
    // Primary 0.6: 200 g/m^2, C1, plausible; 0.2 * 1.2 * 5 = 1.2 kg/s = 4.32 t/h = 0.0432 %.
    const CleanedCarryBack p = clean_carry_back(f, system(CleaningSystem::primary));
    CHECK(p.uncleaned.level == CarryBackLevel::above_C1);
    CHECK(close(p.cleaned.q, 0.2, 1e-12));
    CHECK(p.cleaned.level == CarryBackLevel::C1);
    CHECK_FALSE(p.implausible);
    CHECK(p.warnings.empty());
    CHECK(close(p.cleaned.rate / t_per_h, 4.32, 1e-12));
    CHECK(close(*p.cleaned.fraction, 0.000432, 1e-10));
    // + secondary 0.7: 0.5 * 0.4 * 0.3 = 0.06 kg/m^2 = 60 g/m^2, C2; 0.36 kg/s = 1.296 t/h.
    const CleanedCarryBack ps =
        clean_carry_back(f, system(CleaningSystem::primary_secondary, std::nullopt, 0.7));
    CHECK(close(ps.cleaned.q, 0.06, 1e-12));
    CHECK(ps.cleaned.level == CarryBackLevel::C2);
    CHECK(close(ps.cleaned.rate / t_per_h, 1.296, 1e-12));
    // The published conversion (docs/models.md §2.8a): 250 g/m^2 on b_cb = 1.2 m at 5 m/s is
    // 1.5 kg/s = 5.4 t/h = 0.054 % of 10 000 t/h.
    f.t_bc = 0.250 / f.rho;
    const CleanedCarryBack c1 = clean_carry_back(f, {});
    CHECK(close(c1.uncleaned.rate / t_per_h, 5.4, 1e-12));
    CHECK(close(*c1.uncleaned.fraction, 0.00054, 1e-12));
    CHECK(c1.uncleaned.level == CarryBackLevel::C1);
    CHECK_FALSE(c1.implausible); // exactly on the limit is not above it
    // A tighter user limit flags it; without a throughput there is no % figure.
    BeltCleaning strict;
    strict.plausibility_limit = 0.1;
    f.throughput.reset();
    const CleanedCarryBack s = clean_carry_back(f, strict);
    CHECK(s.implausible);
    CHECK_FALSE(s.uncleaned.fraction);
  }

  TEST_CASE("carry-back levels: Martin Engineering C3 / C2 / C1 / above C1 boundaries") {
    CHECK(carry_back_level(0.0) == CarryBackLevel::C3);
    CHECK(carry_back_level(0.010) == CarryBackLevel::C3);
    CHECK(carry_back_level(0.0101) == CarryBackLevel::C2);
    CHECK(carry_back_level(0.100) == CarryBackLevel::C2);
    CHECK(carry_back_level(0.1001) == CarryBackLevel::C1);
    CHECK(carry_back_level(0.250) == CarryBackLevel::C1);
    CHECK(carry_back_level(0.2501) == CarryBackLevel::above_C1);
  }

  TEST_CASE("failure mode at the belt: adhesive when the belt interface is the weakest") {
    // Example 05's belt: sigma_WA = 459 Pa < sigma_IPA = 620 Pa; tau_wa / tan phi_w =
    // 150 / tan 33 deg = 231 Pa, lower still: the film parts at the belt surface.
    CHECK(belt_failure_mode(459.0, 620.0, 150.0, 33 * deg) == BeltFailureMode::adhesive);
    // sigma_IPA = 200 Pa below both belt cut-offs: the layer splits inside the ore.
    CHECK(belt_failure_mode(459.0, 200.0, 150.0, 33 * deg) == BeltFailureMode::cohesive);
    // Without sigma_WA the wall locus' intercept stands for it: 231 Pa > 200 Pa, cohesive;
    // 231 Pa < 300 Pa, adhesive.
    CHECK(belt_failure_mode(inf, 200.0, 150.0, 33 * deg) == BeltFailureMode::cohesive);
    CHECK(belt_failure_mode(inf, 300.0, 150.0, 33 * deg) == BeltFailureMode::adhesive);
    // sigma_IPA not measured: the belt interface is the only finite one.
    CHECK(belt_failure_mode(459.0, inf, 150.0, 33 * deg) == BeltFailureMode::adhesive);
    // phi_w = 0 and no sigma_WA: the belt never parts in tension; sigma_IPA governs.
    CHECK(belt_failure_mode(inf, 620.0, 150.0, 0.0) == BeltFailureMode::cohesive);
    CHECK(key_of([] { belt_failure_mode(inf, inf, 150.0, 0.0); }) == "sigma_WA");
  }

  TEST_CASE("carry-back sweep: better cleaners and thinner films never raise the carry-back") {
    CarryBackFilm f = example_05_film();
    double last = inf;
    for (double eta = 0.05; eta < 0.99; eta += 0.05) {
      const double q = clean_carry_back(f, system(CleaningSystem::primary, eta)).cleaned.q;
      CHECK(q < last);
      CHECK(close(q, f.rho * f.t_bc * (1.0 - eta), 1e-12));
      last = q;
    }
    last = -1.0;
    for (double t = 0.0; t <= 10e-3; t += 0.5e-3) {
      f.t_bc = t;
      const CleanedCarryBack r = clean_carry_back(f, system(CleaningSystem::primary));
      CHECK(r.cleaned.q > last);
      CHECK(r.cleaned.q <= r.uncleaned.q);
      last = r.cleaned.q;
    }
  }

  TEST_CASE("bad cleaning input throws InputError with the key") {
    const CarryBackFilm f = example_05_film();
    CHECK(key_of([&] { clean_carry_back(f, system(CleaningSystem::primary_secondary, 0.6)); }) ==
          "conveyor.cleaning.secondary_efficiency");
    CHECK(key_of([&] { clean_carry_back(f, system(CleaningSystem::primary, 1.2)); }) ==
          "conveyor.cleaning.primary_efficiency");
    CHECK(key_of([&] { clean_carry_back(f, system(CleaningSystem::primary, 0.0)); }) ==
          "conveyor.cleaning.primary_efficiency");
    CHECK(key_of([&] { clean_carry_back(f, system(CleaningSystem::none, 0.6)); }) ==
          "conveyor.cleaning.primary_efficiency");
    CHECK(key_of([&] { clean_carry_back(f, system(CleaningSystem::primary, 0.6, 0.5)); }) ==
          "conveyor.cleaning.secondary_efficiency");
    CHECK(key_of([&] {
            clean_carry_back(f, system(CleaningSystem::primary_secondary, 0.6, -0.1));
          }) == "conveyor.cleaning.secondary_efficiency");
    BeltCleaning c;
    c.plausibility_limit = 0.0;
    CHECK(key_of([&] { clean_carry_back(f, c); }) == "conveyor.cleaning.plausibility_limit");
    CarryBackFilm bad = f;
    bad.t_bc = -1e-3;
    CHECK(key_of([&] { clean_carry_back(bad, {}); }) == "carry_back.t_bc");
    bad = f;
    bad.throughput = 0.0;
    CHECK(key_of([&] { clean_carry_back(bad, {}); }) == "conveyor.throughput");
  }
}
