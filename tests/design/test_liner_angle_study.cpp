#include "design/adhesion/liner_angle_study.h"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

using namespace chute::design;

namespace {
constexpr double deg = std::numbers::pi / 180.0;

// One ore on one liner, wall loci given directly, with wall adhesion rising with moisture content
// so the self-cleaning window closes as the ore gets wetter.
MaterialInput two_moisture_ore(double tau_wa_dry, double tau_wa_wet) {
  MaterialInput in;
  in.liners = {{"ceramic", "", std::nullopt}};
  Ore ore;
  ore.name = "ore";
  ore.d50 = 4e-3;
  for (const auto& [mc, tau_wa] : {std::pair{0.06, tau_wa_dry}, std::pair{0.12, tau_wa_wet}}) {
    OreSample s;
    s.moisture_content = mc;
    s.bulk_density = 2000.0;
    s.given_locus = GivenYieldLocus{YieldLocus::linear(800.0, 35 * deg), StressPoint{6000, 5000}};
    WallData w;
    w.liner = "ceramic";
    w.given_phi_w = 25 * deg;
    w.given_tau_wa = tau_wa;
    s.walls.push_back(w);
    ore.samples.push_back(s);
  }
  in.ores.push_back(ore);
  return in;
}

LinerAngleStudy study_of(const MaterialInput& material, LinerAngleSettings settings) {
  LinerAngleInput in;
  in.material = &material;
  in.settings = settings;
  for (const auto& ore : material.ores)
    in.characterised.push_back(characterise(ore, material.liners));
  validate(in);
  return liner_angle_study(in);
}
} // namespace

TEST_SUITE("design.adhesion.liner_angle_study") {
  TEST_CASE("rows carry the characterised loci and the closed-form effective angle") {
    const MaterialInput m = two_moisture_ore(200.0, 600.0);
    LinerAngleSettings s;
    s.impact_velocity = 5.0;
    const LinerAngleStudy st = study_of(m, s);
    REQUIRE(st.rows.size() == 2);
    const LinerAngleRow& r = st.rows[0];
    CHECK(r.props.phi_w == doctest::Approx(25 * deg));
    CHECK(r.mu_int == doctest::Approx(std::tan(35 * deg)));
    CHECK(r.props.t_min == doctest::Approx(4e-3));
    REQUIRE(r.dynamic.edges);
    // beta*_d = (phi_w + asin(sin phi_w + 2 Q cos phi_w)) / 2 with Q = tau_wa / (rho_s v^2).
    const double Q = 200.0 / (2000.0 * 25.0);
    const double expected =
        0.5 * (25 * deg + std::asin(std::sin(25 * deg) + 2 * Q * std::cos(25 * deg)));
    CHECK(r.dynamic.edges->beta_star_d == doctest::Approx(expected).epsilon(1e-9));
    // Wetter ore, more adhesion: the critical angle does not fall.
    REQUIRE(st.rows[1].critical_angle);
    CHECK(*st.rows[1].critical_angle >= *r.critical_angle);
  }

  TEST_CASE("the installed angle gets a verdict consistent with the window") {
    const MaterialInput m = two_moisture_ore(200.0, 600.0);
    LinerAngleSettings s;
    s.impact_velocity = 5.0;
    const LinerAngleStudy probe = study_of(m, s);
    const auto& e = *probe.rows[0].dynamic.edges;
    s.installed_angle = 0.5 * (e.beta_lo + e.beta_hi); // inside the window
    const LinerAngleStudy inside = study_of(m, s);
    REQUIRE(inside.rows[0].installed);
    CHECK(inside.rows[0].installed->bond.status == BondDepthStatus::zero_bond_depth);
    s.installed_angle = 20 * deg; // flatter than phi_w: the layer accumulates
    const LinerAngleStudy flat = study_of(m, s);
    CHECK(flat.rows[0].installed->verdict == Verdict::builds_up);
  }

  TEST_CASE("the moisture threshold is where interpolated properties stop self-cleaning") {
    // At 60 deg the dry ore self-cleans and the wet one does not (its window's upper edge drops
    // below 60 deg); the threshold lies between and is bracketed exactly by the interpolation.
    LinerAngleSettings s;
    s.impact_velocity = 3.0;
    s.installed_angle = 60 * deg;
    const MaterialInput m = two_moisture_ore(100.0, 2500.0);
    const LinerAngleStudy st = study_of(m, s);
    REQUIRE(st.thresholds.size() == 1);
    const MoistureThreshold& t = st.thresholds[0];
    REQUIRE(st.rows[0].installed->verdict == Verdict::self_cleaning);
    REQUIRE(st.rows[1].installed->verdict != Verdict::self_cleaning);
    CHECK(t.status == MoistureThreshold::Status::found);
    REQUIRE(t.moisture_content);
    CHECK(*t.moisture_content > 0.06);
    CHECK(*t.moisture_content < 0.12);
    // At the threshold the bond depth at 60 deg reaches the granular floor t_min = d50: the planar
    // closed form t_b = N / D with N = tau_wa + p tan(phi_w) - tau_s, D = rho g sin(beta - phi_w) /
    // cos(phi_w), and tau_wa linear in MC between the samples.
    const double f = (*t.moisture_content - 0.06) / 0.06;
    const double tau_wa = 100.0 + f * 2400.0;
    const double phi_imp = 30 * deg, rv2 = 2000.0 * 9.0, mu = std::tan(35 * deg);
    const double p = rv2 * std::sin(phi_imp) * std::sin(phi_imp);
    const double tau_s =
        rv2 * std::sin(phi_imp) * std::min(mu * std::sin(phi_imp), std::cos(phi_imp));
    const double N = tau_wa + p * std::tan(25 * deg) - tau_s;
    const double D = 2000.0 * 9.81 * std::sin(35 * deg) / std::cos(25 * deg);
    CHECK(N / D == doctest::Approx(4e-3).epsilon(1e-6));
  }

  TEST_CASE("thresholds report the cases without a transition") {
    LinerAngleSettings s;
    s.impact_velocity = 5.0;
    s.installed_angle = 50 * deg;
    CHECK(study_of(two_moisture_ore(100.0, 150.0), s).thresholds[0].status ==
          MoistureThreshold::Status::self_cleaning_at_all);
    s.installed_angle = 10 * deg;
    CHECK(study_of(two_moisture_ore(100.0, 150.0), s).thresholds[0].status ==
          MoistureThreshold::Status::never_self_cleaning);
  }

  TEST_CASE("carry-back rows use the belt liner and the thin-layer limit") {
    MaterialInput m = two_moisture_ore(200.0, 300.0);
    m.liners.push_back({"belt", "", std::nullopt});
    for (auto& sample : m.ores[0].samples) {
      WallData w;
      w.liner = "belt";
      w.given_phi_w = 33 * deg;
      w.given_tau_wa = 250.0;
      w.tensile_adhesion = PullOffTest{150.0, std::nullopt, std::nullopt, std::nullopt};
      sample.walls.push_back(w);
    }
    LinerAngleSettings s;
    s.impact_velocity = 5.0;
    BeltSettings b;
    b.belt_liner = "belt";
    b.belt_speed = 4.5;
    b.pulley_diameter = 1.25;
    b.belt_thickness = 0.02;
    b.belt_width = 1.6;
    b.wrap_end = std::numbers::pi;
    b.throughput = 6000.0 / 3.6;
    s.belt = b;
    const LinerAngleStudy st = study_of(m, s);
    CHECK(st.rows.size() == 2); // the belt is not a chute liner
    REQUIRE(st.belt.size() == 2);
    const BeltRow& r = st.belt[0];
    CHECK(r.sigma_hold == doctest::Approx(150.0));
    const double R_s = 0.645;
    CHECK(r.thin_layer.t_bc.value() ==
          doctest::Approx(150.0 / (2000.0 * (4.5 * 4.5 / R_s + 9.81))).epsilon(1e-9));
    CHECK(r.carry_back.t_bc == doctest::Approx(*r.thin_layer.t_bc).epsilon(5e-3));
    REQUIRE(r.discharge);
    CHECK(r.carry_back_rate ==
          doctest::Approx(2000.0 * r.carry_back.t_bc * (0.9 * 1.6 - 0.05) * 4.5));
  }
}
