#include "core/errors.h"
#include "design/adhesion/liner_angle_study.h"
#include "design/material/regression.h"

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

// A vertical stream at v onto the liners, sliding on them 50 mm thick.
LinerAngleSettings settings_at(double v) {
  LinerAngleSettings s;
  s.impact_velocity = v;
  s.stream_thickness = 0.05;
  return s;
}

LinerAngleStudy study_of(const MaterialInput& material, LinerAngleSettings settings,
                         std::vector<std::vector<ResidualMassData>> residual = {}) {
  LinerAngleInput in;
  in.material = &material;
  in.settings = std::move(settings);
  in.residual_mass = std::move(residual);
  for (const auto& ore : material.ores)
    in.characterised.push_back(characterise(ore, material.liners));
  validate(in);
  return liner_angle_study(in);
}
} // namespace

TEST_SUITE("design.adhesion.liner_angle_study") {
  TEST_CASE("rows carry the characterised loci and the closed-form effective angle") {
    const MaterialInput m = two_moisture_ore(200.0, 600.0);
    const LinerAngleStudy st = study_of(m, settings_at(5.0));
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
    // Wetter ore, more adhesion: the running critical angle does not fall.
    REQUIRE(st.rows[1].running_critical_angle);
    CHECK(*st.rows[1].running_critical_angle >= *r.running_critical_angle);
  }

  TEST_CASE("the installed angle gets a verdict consistent with the window") {
    const MaterialInput m = two_moisture_ore(200.0, 600.0);
    LinerAngleSettings s = settings_at(5.0);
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
    // Agglomerates of 10 mm set t_min. At 60 deg the dry ore (tau_wa = 100 Pa) self-cleans and the
    // wet one (2500 Pa) does not. Of the three criteria the shut-down one fails first: the 10 mm
    // layer stays at 60 deg once tau_wa cos(phi_w) / (rho g t_min) > sin(60 - 25 deg), i.e. at
    // tau_wa = sin(35 deg) * 2000 * 9.81 * 0.010 / cos(25 deg) = 0.573576 * 196.2 / 0.906308 =
    // 124.169 Pa. (Sliding needs 620.9 Pa for 60 deg with h = 50 mm; the impact at 3 m/s strips
    // the liner far beyond that.) tau_wa is linear in MC between the samples, so the threshold is
    // MC = 0.06 + 0.06 (124.169 - 100) / 2400.
    LinerAngleSettings s = settings_at(3.0);
    s.installed_angle = 60 * deg;
    s.agglomerate_size = 0.010;
    const MaterialInput m = two_moisture_ore(100.0, 2500.0);
    const LinerAngleStudy st = study_of(m, s);
    REQUIRE(st.thresholds.size() == 1);
    const MoistureThreshold& t = st.thresholds[0];
    REQUIRE(st.rows[0].installed->verdict == Verdict::self_cleaning);
    REQUIRE(st.rows[1].installed->verdict != Verdict::self_cleaning);
    CHECK(t.status == MoistureThreshold::Status::found);
    REQUIRE(t.moisture_content);
    CHECK(*t.moisture_content ==
          doctest::Approx(0.06 + 0.06 * (124.1694029575 - 100.0) / 2400.0).epsilon(1e-9));
  }

  TEST_CASE("thresholds report the cases without a transition") {
    // t_min = 10 mm: beta*_ns = 52.5 deg (100 Pa) and 68.9 deg (150 Pa), both below 80 deg.
    LinerAngleSettings s = settings_at(5.0);
    s.agglomerate_size = 0.010;
    s.installed_angle = 80 * deg;
    CHECK(study_of(two_moisture_ore(100.0, 150.0), s).thresholds[0].status ==
          MoistureThreshold::Status::self_cleaning_at_all);
    s.installed_angle = 10 * deg;
    CHECK(study_of(two_moisture_ore(100.0, 150.0), s).thresholds[0].status ==
          MoistureThreshold::Status::never_self_cleaning);
  }

  TEST_CASE("three criteria against hand-computed values, the governing one and its margin") {
    // rho = rho_s = 2000 kg/m^3, phi_w = 25 deg, tau_wa = 50 Pa, mu_int = tan 35 deg, h = 50 mm,
    // v = 5 m/s, t_min = d50 = 4 mm.
    // (a) sliding: A = 50 cos 25 / (2000 * 9.81 * 0.05) = 45.3154 / 981 = 0.046193;
    //     beta*_sl = 25 + asin(0.046193) = 27.6476 deg.
    // (b) impact: Q = 50 / (2000 * 25) = 0.001; beta*_d = (25 + asin(sin 25 + 2 Q cos 25)) / 2 =
    //     (25 + asin(0.424431)) / 2 = 25.0573 deg.
    // (c) shut-down: mu_int > tan phi_w, so beta*_s(t_min): A = 45.3154 / (2000 * 9.81 * 0.004) =
    //     0.577413; 25 + 35.2688 = 60.2688 deg.
    // critical = 60.2688 deg (shut-down), margin over sliding 32.6212 deg.
    LinerAngleSettings s = settings_at(5.0);
    const LinerAngleStudy st = study_of(two_moisture_ore(50.0, 200.0), s);
    const LinerAngleRow& r = st.rows[0];
    REQUIRE(r.sliding.beta);
    CHECK(*r.sliding.beta / deg == doctest::Approx(27.64760938).epsilon(1e-9));
    REQUIRE(r.dynamic.edges);
    CHECK(r.dynamic.edges->beta_star_d / deg == doctest::Approx(25.05732256).epsilon(1e-9));
    REQUIRE(r.no_flow.beta);
    CHECK(*r.no_flow.beta / deg == doctest::Approx(60.26880709).epsilon(1e-9));
    REQUIRE(r.critical_angle);
    CHECK(*r.critical_angle == *r.no_flow.beta);
    CHECK(r.governs == Criterion::no_flow);
    CHECK(*r.margin_over_next / deg == doctest::Approx(60.26880709 - 27.64760938).epsilon(1e-9));
    CHECK(*r.running_critical_angle == *r.sliding.beta);
    CHECK(r.no_angle_reason.empty());
    // The wet sample: 200 Pa on a 4 mm floor never sheds (A = 2.31); 200 / 19620 = 10.19 mm stays
    // on a vertical liner. The running angle is still given: sliding 35.6479 deg.
    const LinerAngleRow& w = st.rows[1];
    CHECK_FALSE(w.critical_angle);
    CHECK(w.no_flow.status == StaticSheddingStatus::never_sheds_by_shear);
    CHECK(w.no_flow.t_holds_vertical == doctest::Approx(0.0101936799).epsilon(1e-9));
    CHECK(w.no_angle_reason.find("no angle sheds the shut-down layer") != std::string::npos);
    REQUIRE(w.running_critical_angle);
    CHECK(*w.running_critical_angle / deg == doctest::Approx(35.64785319).epsilon(1e-9));
    CHECK(w.governs == Criterion::sliding);
  }

  TEST_CASE("the stream thickness comes from the feed when not given") {
    // h = mdot / (rho_s v b_w) = 1000 / (2000 * 5 * (0.9 * 1.6 - 0.05)) = 0.0719424 m.
    LinerAngleSettings s;
    s.impact_velocity = 5.0;
    s.feed_throughput = 1000.0;
    s.feed_belt_width = 1.6;
    const LinerAngleStudy st = study_of(two_moisture_ore(50.0, 200.0), s);
    CHECK(st.rows[0].h == doctest::Approx(0.0719424460).epsilon(1e-9));
    CHECK_FALSE(st.rows[0].h_given);
    s.feed_throughput.reset();
    const MaterialInput m = two_moisture_ore(50.0, 200.0);
    LinerAngleInput in;
    in.material = &m;
    in.settings = s;
    std::string key;
    try {
      validate(in);
    } catch (const chute::InputError& e) {
      key = e.key();
    }
    CHECK(key == "liner_angle.stream_thickness");
  }

  TEST_CASE("a verdict never contradicts the critical angle printed beside it") {
    // Issue 20: a liner at 60 deg was called self-cleaning beside a critical angle of 60.29 deg.
    // Here the critical angle is 60.2688 deg (shut-down): 60 deg coats, 60.2688 deg + 1e-9 sheds.
    const LinerAngleStudy st = study_of(two_moisture_ore(50.0, 200.0), settings_at(5.0));
    for (const LinerAngleRow& r : st.rows) {
      for (double b = 0.0; b <= 90.0; b += 0.25) {
        const InstalledCheck c = check_liner_angle(r, b * deg, 9.81);
        if (c.verdict == Verdict::self_cleaning) {
          REQUIRE(r.critical_angle);
          CHECK(b * deg >= *r.critical_angle);
        }
      }
    }
    const LinerAngleRow& r = st.rows[0];
    CHECK(check_liner_angle(r, 60 * deg, 9.81).verdict == Verdict::coats);
    CHECK(check_liner_angle(r, *r.critical_angle - 1e-9, 9.81).verdict != Verdict::self_cleaning);
    CHECK(check_liner_angle(r, *r.critical_angle, 9.81).verdict == Verdict::self_cleaning);
    CHECK(check_liner_angle(r, 61 * deg, 9.81).verdict == Verdict::self_cleaning);
    // Below beta*_sl the stream stalls: builds up.
    CHECK(check_liner_angle(r, *r.sliding.beta - 1e-6, 9.81).verdict == Verdict::builds_up);
  }

  TEST_CASE("wetter and stickier never lowers a critical angle") {
    // All strengths up together: tau_wa, phi_w, the bulk cohesion; every criterion's angle rises
    // or its angle disappears (and never reappears).
    std::optional<double> last_sl, last_d, last_ns;
    bool ns_gone = false;
    for (int k = 0; k <= 20; ++k) {
      MaterialInput m = two_moisture_ore(20.0 + 20.0 * k, 20.0 + 20.0 * k);
      for (auto& sample : m.ores[0].samples) {
        sample.walls[0].given_phi_w = (20.0 + 0.5 * k) * deg;
        sample.given_locus->locus = YieldLocus::linear(500.0 + 50.0 * k, 35 * deg);
      }
      LinerAngleSettings s = settings_at(5.0);
      s.agglomerate_size = 0.010;
      const LinerAngleRow r = study_of(m, s).rows[0];
      REQUIRE(r.sliding.beta);
      if (last_sl)
        CHECK(*r.sliding.beta >= *last_sl);
      last_sl = r.sliding.beta;
      REQUIRE(r.dynamic.edges);
      if (last_d)
        CHECK(r.dynamic.edges->beta_star_d >= *last_d);
      last_d = r.dynamic.edges->beta_star_d;
      if (r.no_flow.beta) {
        CHECK_FALSE(ns_gone);
        if (last_ns)
          CHECK(*r.no_flow.beta >= *last_ns);
        last_ns = r.no_flow.beta;
      } else {
        ns_gone = true;
      }
    }
    CHECK(ns_gone); // 420 Pa on a 10 mm floor: nothing sheds
  }

  TEST_CASE("k_wa is used only when its 95 % interval excludes zero") {
    // Three levels, tau_wa = 200, 215, 205 Pa at 5, 10, 15 kPa: slope 0.0005, residuals -4.1667,
    // 8.3333, -4.1667, s^2 = 104.167 / 1, Sxx = 5e7, se = sqrt(104.167 / 5e7) = 0.00144338;
    // t(0.975, 1 dof) = 12.7062: interval 0.0005 -+ 0.0183399 includes 0 -> pooled.
    const std::vector<double> x{5000.0, 10000.0, 15000.0};
    const std::vector<double> noisy{200.0, 215.0, 205.0};
    const KwaTest n = test_k_wa(fit_line(x, noisy, "t"), 25 * deg);
    CHECK_FALSE(n.used);
    REQUIRE(n.lower);
    CHECK(*n.lower == doctest::Approx(0.0005 - 12.7062047 * 0.00144337567).epsilon(1e-6));
    CHECK(*n.upper == doctest::Approx(0.0005 + 12.7062047 * 0.00144337567).epsilon(1e-6));
    // tau_wa = 200, 300, 402 Pa: slope 0.0202, residuals 0.333, -0.667, 0.333, se = 1.1547e-4,
    // interval 0.0202 -+ 0.001467 excludes 0 -> used.
    const std::vector<double> rising{200.0, 300.0, 402.0};
    const KwaTest u = test_k_wa(fit_line(x, rising, "t"), 25 * deg);
    CHECK(u.used);
    CHECK(*u.lower > 0.0);
    // Two levels: no error estimate, never used (the issue's +-0.005 flip).
    const std::vector<double> x2{5000.0, 10000.0}, y2{200.0, 225.0};
    CHECK_FALSE(test_k_wa(fit_line(x2, y2, "t"), 25 * deg).used);
    CHECK_FALSE(test_k_wa(std::nullopt, 25 * deg).used);
  }

  TEST_CASE("the study applies the k_wa test to synthetic wall data") {
    // Wall tests at sigma_1c = 5, 10, 15 kPa, each an exact WYL tau = tau_wa + sigma tan 25 deg.
    // tau_wa = 100 + 0.02 sigma_1c (200, 300, 400 Pa): an exact line, se = 0, interval [0.02,
    // 0.02] excludes 0 -> tau_wa0 = 100 Pa with k_wa = 0.02. tau_wa = 200, 215, 205 Pa: the
    // interval 0.0005 -+ 0.0183 includes 0 -> the pooled intercept.
    auto ore_with = [](std::vector<double> tau_wa) {
      MaterialInput m = two_moisture_ore(50.0, 50.0);
      for (auto& sample : m.ores[0].samples) {
        WallData& w = sample.walls[0];
        w.given_phi_w.reset();
        w.given_tau_wa.reset();
        for (std::size_t i = 0; i < 3; ++i) {
          WallTest t;
          t.consolidation = 5000.0 * static_cast<double>(i + 1);
          for (const double sigma : {1000.0, 2000.0, 3000.0, 4000.0})
            t.points.push_back({sigma, tau_wa[i] + sigma * std::tan(25 * deg)});
          w.tests.push_back(t);
        }
      }
      return m;
    };
    const LinerAngleRow used = study_of(ore_with({200.0, 300.0, 400.0}), settings_at(5.0)).rows[0];
    CHECK(used.tau_wa_source == TauWaSource::consolidation);
    REQUIRE(used.k_wa);
    CHECK(*used.k_wa == doctest::Approx(0.02).epsilon(1e-9));
    CHECK(used.props.tau_wa == doctest::Approx(100.0).epsilon(1e-6));
    const LinerAngleRow pooled =
        study_of(ore_with({200.0, 215.0, 205.0}), settings_at(5.0)).rows[0];
    CHECK(pooled.tau_wa_source == TauWaSource::pooled);
    CHECK_FALSE(pooled.k_wa);
    CHECK(pooled.props.tau_wa == doctest::Approx((200.0 + 215.0 + 205.0) / 3.0).epsilon(1e-9));
    CHECK(pooled.k_wa_test.reason.find("includes 0") != std::string::npos);
  }

  TEST_CASE("a residual-mass calibration supersedes the Jenike tau_wa, with a CV warning") {
    // Tests without a stream on the 6 % sample: t_meas = m_1 / (rho A_ws) and tau_wa,eff = rho g
    // t_meas (sin b - cos b tan phi_w). With m_1 chosen for 300 Pa at 45 deg and 600 Pa at 60 deg
    // the mean is 450 Pa, sd 212.1 Pa, CV 0.471 > 0.3.
    const double A = 0.01, rho = 2000.0, tw = std::tan(25 * deg);
    auto m1 = [&](double tau, double b) {
      return tau / (9.81 * (std::sin(b) - std::cos(b) * tw)) * A; // rho t A = m_1, rho cancels
    };
    (void)rho;
    ResidualMassData d;
    d.sample = 0;
    d.liner = "ceramic";
    d.tests.sample_area = A;
    d.tests.tests = {{45 * deg, m1(300.0, 45 * deg)}, {60 * deg, m1(600.0, 60 * deg)}};
    const LinerAngleStudy st = study_of(two_moisture_ore(50.0, 200.0), settings_at(5.0), {{d}});
    const LinerAngleRow& r = st.rows[0];
    CHECK(r.tau_wa_source == TauWaSource::calibrated);
    CHECK(r.props.tau_wa == doctest::Approx(450.0).epsilon(1e-9));
    CHECK(r.tau_wa_jenike == doctest::Approx(50.0));
    REQUIRE(r.calibration_cv);
    CHECK(*r.calibration_cv == doctest::Approx(std::sqrt(2.0) * 150.0 / 450.0).epsilon(1e-9));
    bool warned = false;
    for (const auto& w : st.warnings)
      warned = warned || w.find("CV") != std::string::npos;
    CHECK(warned);
    CHECK(st.rows[1].tau_wa_source == TauWaSource::pooled); // no tests at 12 %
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
    LinerAngleSettings s = settings_at(5.0);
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
