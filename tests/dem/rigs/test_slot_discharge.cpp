// The slot-discharge / draw-down rig (docs/calibration.md §4a): the surface profile and the
// drained-angle fit against stagnant wedges built by hand; the discharge of a cohesionless pack
// against Beverloo's slot form (Beverloo et al. 1961; Nedderman 1992 §10) and its (B − k d)^{3/2}
// trend between two slot widths; the drained angle rising with rolling resistance; a strongly
// cohesive pack arching where the cohesionless one flows; refused set-ups naming the field.

#include "calibration/dem_rigs.h"
#include "tests/support/release_only.h"

#include "core/errors.h"
#include "dem/rigs/slot_discharge.h"

#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

using namespace chute::dem;
using namespace chute::dem::rigs;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

/// About 1100 soft spheres, R = 3 mm (d = 6 mm), ρ_p = 2500 kg/m³, E = 5 MPa, e = 0.3,
/// μ_pp = 0.5, in a box 132 mm wide (22 d) and 18 mm (3 d) deep along the periodic slot, base and
/// walls μ_pw = 0.5, μ_r,pw = 0.1 (EPSD2 rolling model throughout).
SlotDischargeSetup rig_for(double slot_width, double mu_r, double ced) {
  SlotDischargeSetup rig;
  rig.materials.particle = {"ore", 5.0e6, 0.3, 2500.0, 0.0, 0.0, false};
  rig.materials.wall = {"box", 5.0e6, 0.3, 0.0, 0.0, 0.0, true};
  rig.materials.particle_particle = {0.3, 0.5, mu_r, ced};
  rig.materials.particle_wall = {0.3, 0.5, 0.1, 0.0};
  rig.materials.model = {NormalModel::hertz, CohesionModel::sjkr, RollingModel::epsd2};
  rig.slot_width = slot_width;
  return rig;
}

/// Each (B, μ_r, CED) runs once for the whole file.
const SlotDischargeResult& run(double slot_width, double mu_r, double ced) {
  static std::map<std::tuple<double, double, double>, SlotDischargeResult> runs;
  const auto key = std::make_tuple(slot_width, mu_r, ced);
  auto it = runs.find(key);
  if (it == runs.end()) {
    it = runs.emplace(key, run_slot_discharge(rig_for(slot_width, mu_r, ced))).first;
    const SlotDischargeResult& r = it->second;
    MESSAGE("B " << slot_width * 1e3 << " mm, mu_r " << mu_r << ", CED " << ced << " J/m3: fill "
                 << r.fill_particles << " spheres " << r.fill_mass << " kg, H "
                 << r.fill_height * 1e3 << " mm, rho_b " << r.bulk_density << " kg/m3, settled "
                 << r.settled << " at " << r.settle << " s; flowed " << r.flowed << " stopped "
                 << r.stopped << " arched " << r.arched << " end " << r.end_time << " s; W "
                 << r.mass_flow << " kg/s over [" << r.window_start << ", " << r.window_end
                 << "] s, scatter " << r.mass_flow_scatter << ", R2 " << r.mass_flow_r2 << ", head "
                 << r.head_at_window_end * 1e3 << " mm; retained " << r.retained_fraction
                 << "; drained " << r.slope.left.angle / deg << " / " << r.slope.right.angle / deg
                 << " deg (R2 " << r.slope.left.fit_r2 << ", " << r.slope.right.fit_r2 << "; bins "
                 << r.slope.left.fitted_bins << ", " << r.slope.right.fitted_bins << "); "
                 << r.steps << " steps, " << r.wall_seconds << " s; quarters "
                 << r.quarter_mass_flow[0] << " " << r.quarter_mass_flow[1] << " "
                 << r.quarter_mass_flow[2] << " " << r.quarter_mass_flow[3]);
  }
  return it->second;
}

} // namespace

TEST_CASE("slot discharge: the measurement on beds built by hand") {
  // Hand-built stagnant wedges either side of a 36 mm slot in a 132 mm box, 18 mm deep: columns
  // of spheres (R = 3 mm) on a 2 mm grid whose top touches h(|x|) = (|x| − B/2) tan θ (at
  // least one sphere), three layers deep; nothing over the slot.
  for (const double theta_deg : {25.0, 40.0}) {
    CAPTURE(theta_deg);
    const double R = 0.003, B = 0.036, half = 0.066;
    std::vector<Vec3> centres;
    std::vector<double> radii;
    for (double x = -half + R; x <= half - R; x += 0.002)
      for (double z = -0.009; z < 0.009; z += 0.002) {
        if (std::abs(x) < 0.5 * B)
          continue;
        const double top = std::max((std::abs(x) - 0.5 * B) * std::tan(theta_deg * deg), 2.0 * R);
        for (int layer = 0; layer < 3; ++layer) {
          const double y = top - R - 2.0 * R * layer;
          if (y < R)
            break;
          centres.push_back({x, y, z});
          radii.push_back(R);
        }
      }
    const SurfaceProfile p = surface_profile(centres, radii, -half, half, -0.009, 0.009, 0.006, 3);
    REQUIRE(p.bin_x.size() == 22);
    // Over the slot the base is bare.
    CHECK(p.bin_height[10] == 0.0);
    CHECK(p.bin_height[11] == 0.0);
    const DrainedSlope s = drained_slope(p, B, 2.5 * R);
    for (const DrainedFlank* f : {&s.left, &s.right}) {
      CHECK(f->fitted_bins >= 3);
      CHECK(f->fit_r2 > 0.98);
      CHECK(f->angle / deg == doctest::Approx(theta_deg).epsilon(0.03));
    }
    CHECK(s.angle == doctest::Approx(0.5 * (s.left.angle + s.right.angle)));
  }
  // A flank that kept its fill up to the slot edge (every bin at the top, none in the band
  // between 0.2 and 0.8 of it) stands as a cut, 90°; one drained bare, 0°. Left: a 60 mm block
  // from the wall to the slot edge; right: nothing.
  {
    const double R = 0.003, B = 0.036, half = 0.066;
    std::vector<Vec3> centres;
    std::vector<double> radii;
    for (double x = -half + R; x < -0.5 * B; x += 0.002)
      for (double z = -0.009; z < 0.009; z += 0.002)
        for (double y = R; y < 0.06; y += 2.0 * R) {
          centres.push_back({x, y, z});
          radii.push_back(R);
        }
    const SurfaceProfile p = surface_profile(centres, radii, -half, half, -0.009, 0.009, 0.006, 3);
    const DrainedSlope s = drained_slope(p, B, 2.5 * R);
    CHECK(s.left.fitted_bins < 2);
    CHECK(s.left.stands);
    CHECK(s.left.angle / deg == doctest::Approx(90.0));
    CHECK(s.right.fitted_bins == 0);
    CHECK_FALSE(s.right.stands);
    CHECK(s.right.angle == 0.0);
    CHECK(s.angle / deg == doctest::Approx(45.0));
  }
  // Beverloo's slot form by hand: ρ_b = 1500 kg/m³, g = 9.81, L = 0.018 m, B = 0.036 m,
  // d = 0.006 m, C = 1.03, k = 1.5: B − k d = 0.027 m, 0.027^1.5 = 4.4366e-3 m^1.5,
  // W = 1.03 × 1500 × 3.13209 × 0.018 × 4.43656e-3 = 0.38644 kg/s.
  CHECK(beverloo_slot_flow(1500.0, 9.81, 0.018, 0.036, 0.006, 1.03, 1.5) ==
        doctest::Approx(0.38644).epsilon(1e-4));
  CHECK(beverloo_slot_flow(1500.0, 9.81, 0.018, 0.006, 0.006, 1.03, 1.5) == 0.0);
}

// Beverloo's slot form, W = C ρ_b √g L (B − k d)^{3/2} (Beverloo et al. 1961; Nedderman 1992
// ch. 10 as usually quoted): C = 1.03 and k = 1.5 (published 1 to 2) for slots, unverified
// against the book (docs/calibration.md §4a). The tolerance on the DEM's C at
// k = 1.5 is ±25 %: k from 1 to 2 alone moves (B − k d)^{3/2} at B = 6 d by +17 % / −16 %
// ((30/27)^1.5, (24/27)^1.5), the published C scatters by about ±10 % between materials, and
// three packings put the DEM's W at 0.307 ± 0.016 kg/s (B = 6 d) and 0.533 ± 0.009 kg/s (8 d).
// Measured C = 0.845 (6 d) and 0.852 (8 d); seeds 2027 and 2028 gave 0.80–0.88.
TEST_CASE("slot discharge: a cohesionless pack flows at Beverloo's slot rate, rising as "
          "(B - k d)^1.5" *
          chute::testing::release_only()) {
  const double d = 0.006, L = 0.018, g = 9.81;
  const SlotDischargeResult& narrow = run(0.036, 0.1, 0.0);
  const SlotDischargeResult& wide = run(0.048, 0.1, 0.0);
  for (const auto& [B, r] : {std::pair{0.036, &narrow}, std::pair{0.048, &wide}}) {
    CAPTURE(B);
    CHECK(r->settled);
    CHECK(r->fill_particles == 1100); // nothing lost while settling
    // The settled pack: a random loose to dense packing of frictional spheres, φ 0.55 to 0.64.
    CHECK(r->bulk_density > 0.55 * 2500.0);
    CHECK(r->bulk_density < 0.64 * 2500.0);
    CHECK(r->flowed);
    CHECK(r->stopped);
    CHECK_FALSE(r->arched);
    // A steady window: after the start-up, before the end, the mass out on a straight line.
    CHECK(r->window_start > 0.0);
    CHECK(r->window_end > r->window_start + 0.2);
    CHECK(r->mass_flow_r2 > 0.99);
    CHECK(r->mass_flow_scatter < 0.15);
    const double C = r->mass_flow / beverloo_slot_flow(r->bulk_density, g, L, B, d, 1.0, 1.5);
    MESSAGE("B " << B * 1e3 << " mm: W " << r->mass_flow << " kg/s, C " << C);
    CHECK(C == doctest::Approx(1.03).epsilon(0.25));
    // Stagnant flanks are left either side, the rest of the fill is out.
    CHECK(r->retained_fraction > 0.03);
    CHECK(r->retained_fraction < 0.5);
  }
  // The trend: W(8 d) / W(6 d) = ((48 − 1.5 × 6) / (36 − 1.5 × 6))^1.5 = (39/27)^1.5 = 1.736
  // (k = 1 to 2: 1.657 to 1.837). Three packings gave 1.751, 1.795, 1.663, so ±10 % is about
  // twice the ratio's scatter, and excludes both W ∝ B^1.5 without k ((48/36)^1.5 = 1.540) and a
  // circular orifice's exponent 5/2 ((39/27)^2.5 = 2.507).
  const double ratio = wide.mass_flow / narrow.mass_flow;
  MESSAGE("W(48 mm) / W(36 mm) = " << ratio);
  CHECK(ratio == doctest::Approx(std::pow(39.0 / 27.0, 1.5)).epsilon(0.10));
}

TEST_CASE("slot discharge: the drained angle and the retained mass rise with rolling "
          "resistance" *
          chute::testing::release_only()) {
  const SlotDischargeResult& smooth = run(0.036, 0.1, 0.0);
  const SlotDischargeResult& resisting = run(0.036, 0.5, 0.0);
  for (const SlotDischargeResult* r : {&smooth, &resisting}) {
    CHECK(r->stopped);
    CHECK_FALSE(r->arched);
    // A flank is 4-6 bins of one sphere-rough surface: its line's R² was 0.84-0.96 at one time
    // step and 0.68-0.96 at the longer one of the fall along gravity (2026-12-25): above 0.6 is a
    // slope, not noise.
    for (const DrainedFlank* f : {&r->slope.left, &r->slope.right}) {
      CHECK(f->fitted_bins >= 3);
      CHECK(f->fit_r2 > 0.6);
    }
    CHECK(r->drained_angle > 15.0 * deg);
    CHECK(r->drained_angle < 55.0 * deg);
  }
  // Measured 24.1° and 39.6° (26.1° and 41.0° at the longer step); seeds 2027 and 2028 gave 23.9°
  // and 27.0° (μ_r 0.1) and 44.1° and 34.7° (μ_r 0.5): the smallest difference of a pair was 7.7°,
  // so a margin of 5°.
  CHECK(resisting.drained_angle > smooth.drained_angle + 5.0 * deg);
  // Steeper flanks keep more (measured 0.141 and 0.216; seeds: 0.129-0.132 and 0.180-0.205).
  CHECK(resisting.retained_fraction > smooth.retained_fraction + 0.03);
}

// Jenike's arching criterion for a slot, σ_c > ρ_b g B / H(θ), H = 1 + θ/180° in plane flow (1 to
// 1.5): 1450 kg/m³ × 9.81 × 0.036 m / (1 to 1.5) = 510 to 340 Pa. The shear cell (§2b) gives σ_c of
// several hundred pascals at CED 150-300 kJ/m³ at a few kPa, so 200 kJ/m³ on these softer spheres
// (E = 5 MPa: larger contacts) arches a 6 d slot; 100 kJ/m³ let 7 % out before arching.
TEST_CASE("slot discharge: a cohesive pack arches over the slot the cohesionless one drains "
          "through" *
          chute::testing::release_only()) {
  const SlotDischargeResult& dry = run(0.036, 0.1, 0.0);
  const SlotDischargeResult& sticky = run(0.036, 0.1, 2e5);
  CHECK(dry.flowed);
  CHECK_FALSE(dry.arched);
  CHECK_FALSE(sticky.flowed);
  CHECK(sticky.arched);
  CHECK(sticky.stopped);
  CHECK(sticky.mass_flow == 0.0);
  CHECK(sticky.discharged_mass < 0.02 * sticky.fill_mass);
  CHECK(sticky.retained_fraction > 0.98);
  // It stops as soon as nothing has come out for stop_time, well before flow_start_time's check.
  CHECK(sticky.end_time < 0.5);
}

TEST_CASE("slot discharge: bad input is refused naming the key") {
  const auto refused = [](const SlotDischargeSetup& rig, const std::string& key) {
    try {
      rig.validate();
    } catch (const chute::InputError& e) {
      CHECK(e.key() == key);
      return;
    }
    FAIL("accepted, expected an InputError on " << key);
  };
  const SlotDischargeSetup rig = rig_for(0.036, 0.1, 0.0);
  rig.validate();
  SlotDischargeSetup bad = rig;
  bad.slot_width = 0.01; // under 2 d = 12 mm
  refused(bad, "slot_discharge.slot_width");
  bad = rig;
  bad.box_width = 0.05; // under B + 4 d = 60 mm
  refused(bad, "slot_discharge.box_width");
  bad = rig;
  bad.box_depth = 0.012; // under 3 d = 18 mm
  refused(bad, "slot_discharge.box_depth");
  bad = rig;
  bad.window_to = 0.22; // under window_from + 0.05
  refused(bad, "slot_discharge.window_to");
  bad = rig;
  bad.flow_start_time = 5.0; // past discharge_time
  refused(bad, "slot_discharge.flow_start_time");
  bad = rig;
  bad.sample_interval = 0.05; // over stop_time / 4
  refused(bad, "slot_discharge.sample_interval");
  bad = rig;
  bad.particle_count = 0;
  refused(bad, "slot_discharge.particle_count");
  bad = rig;
  bad.materials.particle_particle.friction = -0.1;
  refused(bad, "slot_discharge.materials.particle_particle.friction");
  CHECK_THROWS_AS(run_slot_discharge(bad), chute::InputError);
  CHECK_THROWS_AS(slot_discharge_open_setup(bad), chute::InputError);
}

// The rig as a calibration rig set (docs/calibration.md §5.6): its two responses, the check that
// refuses a point before any run, and an arching point either refused naming the point or, with
// `censor`, returned as W = 0 and ε_D = 90°. Calibration parameter 0 sets the CED here.
TEST_CASE("slot discharge: the rig set names its responses and censors an arching point" *
          chute::testing::release_only()) {
  using chute::calibration::RigSet;
  using chute::calibration::slot_discharge_rig_set;
  const SlotDischargeSetup base = rig_for(0.036, 0.1, 0.0);
  const std::vector<std::string> fields{"particle_particle.cohesion_energy_density"};
  const RigSet strict = slot_discharge_rig_set(base, fields);
  const RigSet censored = slot_discharge_rig_set(base, fields, true);
  CHECK(strict.responses == std::vector<std::string>{"slot_discharge.mass_flow",
                                                     "slot_discharge.drained_angle",
                                                     "slot_discharge.bulk_density"});
  CHECK(strict.identity != censored.identity); // a cache never mixes the two
  CHECK_THROWS_WITH_AS(strict.check({-1.0}),
                       doctest::Contains("slot_discharge.materials.particle_particle."
                                         "cohesion_energy_density"),
                       chute::InputError);
  CHECK_THROWS_WITH_AS(slot_discharge_rig_set(base, {"particle_particle.cohesion"}),
                       doctest::Contains("calibration.rig_fields[0]"), chute::InputError);
  // 200 kJ/m³ arches (the case above): refused naming the point, or censored.
  CHECK_THROWS_WITH_AS(strict.evaluate({2e5}, 0),
                       doctest::Contains("particle_particle.cohesion_energy_density = 200000"),
                       chute::Error);
  const std::vector<double> arched = censored.evaluate({2e5}, 0);
  REQUIRE(arched.size() == 3);
  CHECK(arched[0] == 0.0);
  CHECK(arched[1] == 90.0);
  CHECK(arched[2] == doctest::Approx(1086.0).epsilon(0.1)); // the CED 200 kJ/m³ fill of §4a
  // A flowing point (the Beverloo case's pack): W in kg/s at Beverloo's rate as above, with
  // ρ_b ≈ 1458 kg/m³ (the settled pack of that case), and ε_D in degrees, not radians.
  const std::vector<double> y = strict.evaluate({0.0}, 0);
  REQUIRE(y.size() == 3);
  CHECK(y[2] == doctest::Approx(1458.0).epsilon(0.05)); // the settled fill's ρ_b
  CHECK(y[0] / beverloo_slot_flow(1458.0, 9.81, 0.018, 0.036, 0.006, 1.0, 1.5) ==
        doctest::Approx(1.03).epsilon(0.25));
  CHECK(y[1] > 15.0);
  CHECK(y[1] < 55.0);
}
