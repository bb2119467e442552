// The case's laboratory tests as calibration targets (docs/calibration.md §7) against hand
// calculations, and the coarse-graining rules on a loaded wall contact (§6).

#include "calibration/dem_rigs.h"
#include "calibration/lab_targets.h"
#include "calibration/wall_pair.h"
#include "tests/support/release_only.h"

#include "core/errors.h"
#include "dem/contact/coarse_graining.h"
#include "dem/rigs/residual_mass.h"
#include "dem/rigs/shear_cell.h"
#include "dem/rigs/tilting_coupon.h"
#include "dem/rigs/wall_shear.h"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

using namespace chute::calibration;
using namespace chute::dem;
using namespace chute::dem::rigs;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

RigMaterials lcid_on_ceramic() {
  RigMaterials m;
  m.particle = {"LCID", 1e8, 0.3, 3500.0, 0.0, 0.0, false};
  m.wall = {"ceramic", 1e9, 0.25, 0.0, 0.0, 0.0, true};
  m.particle_particle = {0.3, 0.6, 0.3, 2e4};
  m.particle_wall = {0.3, 0.45, 0.3, 2e4};
  m.model = {NormalModel::hertz, CohesionModel::sjkr, RollingModel::epsd2};
  return m;
}

/// A cohesionless ore (μ_pp 0.8, μ_r 0.6: the layer cannot shear) of 5 mm spheres on ceramic,
/// against a wall yield locus of φ_w = atan 0.3 with no τ_wa.
WallPairStage coulomb_wall_stage() {
  WallPairStage stage;
  stage.materials = lcid_on_ceramic();
  stage.materials.particle_particle = {0.3, 0.8, 0.6, 0.0};
  stage.particle_radius = 0.005;
  stage.lab.liner = "ceramic";
  stage.lab.phi_w = std::atan(0.3);
  stage.lab.tau_wa = 0.0;
  return stage;
}

ResidualMassLab ceramic_tests() {
  // examples/library/ores/lcid.yaml, 8 % on ceramic: 100 cm², 3.0 m/s.
  ResidualMassLab lab;
  lab.sample_area = 0.01;
  lab.impact_velocity = 3.0;
  lab.points = {{45 * deg, 0.062}, {65 * deg, 0.014}, {85 * deg, 0.0012}};
  return lab;
}

} // namespace

TEST_CASE("lab targets: the coupon's normal stress and the wall yield locus' slip angle") {
  TiltingCouponSetup light;
  light.materials = lcid_on_ceramic();
  light.particle_radius = 0.005;
  light.particle_count = 150;
  light.bed_half_length = 0.04;
  // m_p = 4/3 π (5 mm)³ 3500 kg/m³ = 1.8326 g; 150 of them weigh 2.6967 N over (2 x 40 mm)² =
  // 0.0064 m²: 421.4 Pa.
  CHECK(coupon_normal_stress(light) == doctest::Approx(421.36).epsilon(1e-4));
  TiltingCouponSetup heavy = light;
  heavy.particle_count = 600;
  CHECK(coupon_normal_stress(heavy) == doctest::Approx(4 * 421.36).epsilon(1e-4));
  // The stage's wall shear test: 300 spheres in a 16 R frame at the stage's stresses.
  WallPairStage stage;
  stage.materials = lcid_on_ceramic();
  stage.particle_radius = 0.005;
  const WallShearSetup shear = stage_wall_shear(stage);
  CHECK(shear.frame_half_length == doctest::Approx(0.04));
  CHECK(shear.normal_stresses == std::vector<double>{1000.0, 4000.0});
  // LCID 12 % on ceramic: φ_w = 25.11 deg, τ_wa = 339.3 Pa; at 421.4 Pa tan θ = 0.4687 + 0.8052
  // = 1.2739, θ = 51.87 deg (the secant angle of the locus).
  CHECK(wall_locus_slip_angle(25.11 * deg, 339.3, 421.36) / deg ==
        doctest::Approx(51.87).epsilon(1e-3));
  // Without adhesion the secant angle is φ_w at any stress; it falls towards φ_w as σ_n grows.
  CHECK(wall_locus_slip_angle(25.11 * deg, 0.0, 100.0) / deg == doctest::Approx(25.11));
  double last = 90.0;
  for (const double sigma : {200.0, 400.0, 800.0, 1600.0, 3200.0}) {
    const double theta = wall_locus_slip_angle(25.11 * deg, 339.3, sigma) / deg;
    CHECK(theta < last);
    CHECK(theta > 25.11);
    last = theta;
  }
  CHECK_THROWS_AS(wall_locus_slip_angle(0.4, 100.0, 0.0), chute::Error);
}

TEST_CASE("lab targets: the plate rig matched to a residual-mass test") {
  ResidualMassSetup base;
  base.materials = lcid_on_ceramic();
  base.particle_radius = 0.005;
  const ResidualMassSetup rig = matched_residual_mass_rig(base, ceramic_tests(), "lab");
  // v_0 = √(3² − 2 x 9.81 x 0.1) = 2.6529 m/s reaches the plate at 3 m/s; a 10 cm square plate.
  CHECK(rig.stream_speed == doctest::Approx(2.65292).epsilon(1e-5));
  CHECK(std::sqrt(rig.stream_speed * rig.stream_speed + 2 * rig.gravity * rig.drop_height) ==
        doctest::Approx(3.0));
  CHECK(rig.plate_half_length == doctest::Approx(0.05));
  CHECK(rig.stream_half_width <= 0.4 * rig.plate_half_length + 1e-12);
  REQUIRE(rig.plate_angles.size() == 3);
  CHECK(rig.plate_angles[1] == doctest::Approx(65 * deg));
  const std::vector<Target> t = residual_mass_targets(ceramic_tests(), rig, 0.3, "ceramic");
  REQUIRE(t.size() == 3);
  // 62 g on 100 cm²: 6.2 kg/m² ± 30 % = 1.86; 1.2 g: 0.12 kg/m², tolerance one 1.8326 g sphere
  // over the plate, 0.183 kg/m² (the rig cannot resolve less).
  CHECK(t[0].measured == doctest::Approx(6.2));
  CHECK(t[0].tolerance == doctest::Approx(1.86));
  CHECK(t[2].measured == doctest::Approx(0.12));
  CHECK(t[2].tolerance == doctest::Approx(0.18326).epsilon(1e-4));
  CHECK(t[1].response == "residual_mass.retained_per_area[65deg]");

  ResidualMassLab slow = ceramic_tests();
  slow.impact_velocity = 1.0; // slower than the 0.1 m drop alone (1.40 m/s)
  CHECK_THROWS_WITH_AS(matched_residual_mass_rig(base, slow, "lab"),
                       doctest::Contains("lab.impact_velocity"), chute::InputError);
  ResidualMassLab none = ceramic_tests();
  none.points.clear();
  CHECK_THROWS_WITH_AS(matched_residual_mass_rig(base, none, "lab"), doctest::Contains("lab.tests"),
                       chute::InputError);
}

TEST_CASE("coarse graining: a loaded wall contact holds to the same angle at both sizes") {
  // The wall contact of a bed under stress σ carries σ (2R)² (one sphere per (2R)² of the
  // coupon). The steepest plate it holds on, from dem/rigs' closed form with g chosen so that a
  // sphere weighs σ (2R)², must not change when R doubles and k follows the cohesive-stress rule
  // (k kept): adhesion k A and load both grow as s². Under the Bond-number rule with real
  // gravity (load ∝ s³) the angle is kept with k x s^(1/3), and is not without it.
  RigMaterials m = lcid_on_ceramic();
  m.particle_wall.cohesion_energy_density = 5e5;
  m.particle_wall.rolling_friction = 0.6;
  const auto loaded_g = [&m](double R, double sigma) {
    const double mass = m.particle.density * 4.0 / 3.0 * std::numbers::pi * R * R * R;
    return sigma * 4.0 * R * R / mass;
  };
  const double R = 0.005, sigma = 500.0;
  const auto fine = single_sphere_retention_limit(m, R, loaded_g(R, sigma));
  REQUIRE(fine);
  CHECK(*fine > std::atan(0.45)); // the adhesion holds it past the Coulomb angle
  CHECK(*fine < 0.5 * std::numbers::pi);
  for (const double s : {2.0, 4.0, 8.0}) {
    RigMaterials stress = m;
    stress.particle_wall =
        coarse_grained(m.properties(), m.model, s, CoarseGrainRule::cohesive_stress)
            .interaction(particle_species, wall_species);
    const auto coarse = single_sphere_retention_limit(stress, s * R, loaded_g(s * R, sigma));
    REQUIRE(coarse);
    CHECK(*coarse == doctest::Approx(*fine).epsilon(1e-6));

    RigMaterials bond = m;
    bond.particle_wall = coarse_grained(m.properties(), m.model, s, CoarseGrainRule::bond_number)
                             .interaction(particle_species, wall_species);
    const double g = 9.81;
    const auto one = single_sphere_retention_limit(m, R, g);
    const auto scaled = single_sphere_retention_limit(bond, s * R, g);
    const auto unscaled = single_sphere_retention_limit(m, s * R, g);
    REQUIRE(one);
    REQUIRE(scaled);
    REQUIRE(unscaled);
    CHECK(*scaled == doctest::Approx(*one).epsilon(1e-6));
    CHECK(*unscaled < *one - 1.0 * deg); // a heavier sphere with the same k slides sooner
  }
}

TEST_CASE("lab targets: the shear cell matched to a Jenike level, its targets and rig set") {
  // examples/02_lcid_characterisation, LCID 7.5 %, the 2 kPa level: pre-shear (1.99, 1.76) kPa,
  // shear points (0.392, 0.781), (0.795, 1.06), (1.19, 1.34), (1.56, 1.56) kPa.
  chute::design::ShearTest level;
  level.pre_shear = {1990.0, 1760.0};
  level.points = {{392.0, 781.0}, {795.0, 1060.0}, {1190.0, 1340.0}, {1560.0, 1560.0}};
  ShearCellSetup base;
  base.materials = lcid_on_ceramic();
  const ShearCellSetup rig = matched_shear_cell_rig(base, level, "ore.samples[0].shear_tests[0]");
  CHECK(rig.pre_shear_stress == 1990.0);
  REQUIRE(rig.shear_stresses.size() == 4);
  CHECK(rig.shear_stresses[0] == 392.0);
  CHECK(rig.shear_stresses[3] == 1560.0);
  CHECK_NOTHROW(rig.validate());
  // Hand: atan(1760/1990) = 41.49°, atan(781/392) = 63.35°, atan(1560/1560) = 45°.
  const std::vector<Target> targets = shear_cell_targets(level, 2120.0, "LCID 7.5 %");
  REQUIRE(targets.size() == 6);
  CHECK(targets[0].response == "shear_cell.pre_shear_angle");
  CHECK(targets[0].measured == doctest::Approx(41.49).epsilon(1e-3));
  CHECK(targets[1].response == "shear_cell.secant_angle[0.392kPa]");
  CHECK(targets[1].measured == doctest::Approx(63.35).epsilon(1e-3));
  CHECK(targets[4].measured == doctest::Approx(45.0).epsilon(1e-9));
  CHECK(targets[4].tolerance == 2.0);
  CHECK(targets[5].response == "shear_cell.bulk_density");
  CHECK(targets[5].tolerance == doctest::Approx(106.0));
  // The rig set names the same responses and refuses a point the rig would refuse, by its key.
  const RigSet set = shear_cell_rig_set(
      rig, {"particle_particle.friction", "particle_particle.cohesion_energy_density"});
  REQUIRE(set.responses.size() == 6);
  for (std::size_t i = 0; i < targets.size(); ++i)
    CHECK(set.responses[i] == targets[i].response);
  CHECK_NOTHROW(set.check({0.5, 2e4}));
  CHECK_THROWS_WITH_AS(set.check({-0.1, 2e4}),
                       doctest::Contains("shear_cell.materials.particle_particle.friction"),
                       chute::InputError);
  // A level without points, and a point not below the pre-shear, are refused by name.
  chute::design::ShearTest empty;
  empty.pre_shear = {1990.0, 1760.0};
  CHECK_THROWS_WITH_AS(matched_shear_cell_rig(base, empty, "ore.samples[0].shear_tests[1]"),
                       doctest::Contains("ore.samples[0].shear_tests[1].shear_points"),
                       chute::InputError);
  level.points.push_back({2500.0, 2000.0});
  CHECK_THROWS_WITH_AS(matched_shear_cell_rig(base, level, "t").validate(),
                       doctest::Contains("shear_cell.shear_stresses[4]"), chute::InputError);
}

TEST_CASE("lab targets: the calibrated pair in flow, a Coulomb wall read at its mu_pw on a slope "
          "of twice the locus" *
          chute::testing::release_only()) {
  // A cohesionless ore (μ_pp 0.8, μ_r 0.6: the layer cannot shear) on a wall of μ_pw 0.3 with no
  // adhesion, against a locus of φ_w = atan 0.3 and no τ_wa: the sliding layer runs at tan θ =
  // 0.6 (30.96°) and reads τ/p = μ_pw at every stress (docs/calibration.md §2c).
  WallPairStage stage = coulomb_wall_stage();
  CHECK(stage_sliding_layer(stage).particle_count == 2400);
  CHECK(stage_sliding_layer(stage).box_length == doctest::Approx(0.2));
  stage.flow_layer_length = 20.0; // the small layer: a Coulomb wall reads alike in both
  const SlidingLayerSetup rig = stage_sliding_layer(stage);
  CHECK(rig.particle_count == 600);
  CHECK(rig.box_length == doctest::Approx(0.1));
  CHECK(rig.box_width == doctest::Approx(0.05));
  const Interaction wall{0.3, 0.3, 0.6, 0.0};
  int runs = 0;
  const std::vector<WallFlowPoint> flow = wall_pair_in_flow(stage, wall, [&runs] { ++runs; });
  CHECK(runs == 2);
  REQUIRE(flow.size() == 2);
  for (const WallFlowPoint& f : flow) {
    CAPTURE(f.normal_stress);
    CHECK(f.slope == doctest::Approx(std::atan(0.6)));
    CHECK(f.locus_ratio == doctest::Approx(0.3));
    CHECK(f.slid);
    CHECK(f.speed_high > f.speed_low);
    CHECK(f.dem_ratio == doctest::Approx(0.3).epsilon(0.05));
  }
  CHECK(flow[0].normal_stress == 1000.0);
  CHECK(flow[1].normal_stress == 4000.0);
}

TEST_CASE("lab targets: a pair calibrated in flow, read in the slow wall shear test and cached" *
          chute::testing::release_only()) {
  // The cohesionless ore on a Coulomb wall (μ_pw 0.3, no adhesion) against the locus φ_w =
  // atan 0.3, τ_wa = 0 (16.70 deg at every stress): the wall shear test slides at tan θ = μ_pw
  // (docs/calibration.md §2a), so the check reads 16.7 deg at 1 and 4 kPa; run again on its cache
  // file it answers the same without a run, and another pair is run afresh.
  WallPairStage stage = coulomb_wall_stage();
  const Interaction wall{0.3, 0.3, 0.6, 0.0};
  const std::filesystem::path cache =
      std::filesystem::temp_directory_path() / "chute_test_wall_pair_shear_test.csv";
  std::filesystem::remove(cache);
  const std::vector<WallShearCheck> slow = wall_pair_in_shear_test(stage, wall, cache);
  REQUIRE(slow.size() == 2);
  CHECK(slow[0].normal_stress == 1000.0);
  CHECK(slow[1].normal_stress == 4000.0);
  for (const WallShearCheck& c : slow) {
    CAPTURE(c.normal_stress);
    CHECK(c.locus_angle == doctest::Approx(std::atan(0.3)));
    CHECK(c.dem_angle == doctest::Approx(std::atan(0.3)).epsilon(0.03));
  }
  const std::vector<WallShearCheck> again = wall_pair_in_shear_test(stage, wall, cache);
  REQUIRE(again.size() == 2);
  CHECK(again[0].dem_angle == doctest::Approx(slow[0].dem_angle).epsilon(1e-12));
  CHECK(again[1].dem_angle == doctest::Approx(slow[1].dem_angle).epsilon(1e-12));
  const std::vector<WallShearCheck> other =
      wall_pair_in_shear_test(stage, Interaction{0.3, 0.45, 0.6, 0.0}, cache);
  REQUIRE(other.size() == 2);
  CHECK(other[0].dem_angle == doctest::Approx(std::atan(0.45)).epsilon(0.03));
  std::filesystem::remove(cache);
}

TEST_CASE("lab targets: a Coulomb wall calibrated in flow recovers mu_pw = tan phi_w" *
          chute::testing::release_only()) {
  // The same cohesionless ore and adhesion-free wall, now calibrated in the sliding layer
  // (wall_rig: sliding_layer) against the locus φ_w = atan 0.3: with no τ_wa, the targets are
  // atan 0.3 = 16.70° at 1 and 4 kPa, and the one parameter, μ_pw over [0.1, 0.6], must come out
  // at 0.3 (docs/calibration.md §2c, §7).
  WallPairStage stage = coulomb_wall_stage();
  stage.materials.particle_wall = {0.3, 0.45, 0.6, 0.0};
  stage.rig = WallRig::sliding_layer;
  stage.flow_layer_length = 20.0;
  stage.fields = {"friction"};
  stage.parameters = {{"friction (ceramic)", "dem.interactions[LCID,ceramic].friction", 0.1, 0.6}};
  stage.design.levels = 3;
  stage.refinements = 0;
  // Two packings per point (calibration.wall_replicates, the sliding layer's default): each
  // point's two readings enter the fit, and their scatter is reported.
  stage.replicates = 2;
  const WallPairOutcome out = calibrate_wall_pair(stage, "calibration.pairs[0]");
  CHECK(out.result.experiments.size() == 2 * 3);
  CHECK(out.result.confirmations.size() == 2);
  REQUIRE(out.result.replicate_scatter.size() == 2);
  MESSAGE("packing scatter " << out.result.replicate_scatter[0] << ", "
                             << out.result.replicate_scatter[1] << " deg");
  CHECK(out.result.replicate_scatter[0] > 0.0);
  CHECK(out.result.replicate_scatter[0] < 2.0);
  REQUIRE(out.loads.size() == 2);
  CHECK(out.loads[0].response == "sliding_layer.secant_angle[1kPa]");
  CHECK(out.loads[1].response == "sliding_layer.secant_angle[4kPa]");
  CHECK(out.loads[0].target == doctest::Approx(std::atan(0.3)));
  REQUIRE(out.result.targets.size() == 2);
  CHECK(out.result.targets[0].name == "wall friction on ceramic at 1 kPa in flow");
  MESSAGE("mu_pw in flow " << out.calibrated.friction << "; achieved "
                           << out.result.targets[0].achieved << ", "
                           << out.result.targets[1].achieved << " deg");
  CHECK(out.calibrated.friction == doctest::Approx(0.3).epsilon(0.05));
  for (const ConfirmedTarget& t : out.result.targets)
    CHECK(t.achieved == doctest::Approx(std::atan(0.3) / deg).epsilon(0.05));
  // One slope per stress, twice the locus: tan θ = 0.6.
  CHECK(in_flow_slope(stage, 1000.0) == doctest::Approx(std::atan(0.6)));
  const SlidingLayerSetup layer = stage_sliding_layer(stage);
  CHECK_THROWS_WITH_AS(
      sliding_layer_rig_set(layer, {1000.0, 4000.0}, {0.5}, {"particle_wall.friction"}),
      doctest::Contains("sliding_layer.slopes"), chute::InputError);
}
