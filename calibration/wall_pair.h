#pragma once
// One ore on one liner, calibrated (docs/calibration.md §7): the particle-wall parameters a case
// varies, the wall shear test against the wall yield locus and, where the case has residual-mass
// tests on that liner, the plate rig against them, through the calibration of calibration.h. The
// caller (app/) maps case-file keys and lab fits to these plain inputs.

#include "calibration/calibration.h"
#include "calibration/lab_targets.h"

#include "dem/rigs/rig_common.h"
#include "dem/rigs/sliding_layer.h"
#include "dem/rigs/wall_shear.h"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace chute::calibration {

/// The laboratory's word on the ore sample against the liner.
struct WallLab {
  std::string liner;
  double phi_w = 0.0;  ///< pooled WYL slope angle [rad]
  double tau_wa = 0.0; ///< its intercept [Pa]
  std::optional<ResidualMassLab> residual_mass;
};

/// The rig a wall pair is calibrated in (docs/calibration.md §7): the Jenike-type wall shear test
/// (§2a, the laboratory's own procedure, a bed sheared slowly on a coupon) or the sliding layer
/// (§2c, the bed sliding over the liner at metres per second, as a chute's stream does).
enum class WallRig { wall_shear, sliding_layer };

struct WallPairStage {
  /// Species 0 the ore's DEM species, species 1 the liner's, at the values before calibration.
  dem::rigs::RigMaterials materials;
  /// The varied particle-wall properties: `fields[j]` is an Interaction field name (friction,
  /// cohesion_energy_density, rolling_friction, restitution, pull_off_force, surface_energy,
  /// unloading_stiffness_ratio) and parameters[j] its box; parameters[j].key the case-file key.
  std::vector<std::string> fields;
  std::vector<Parameter> parameters;
  WallLab lab;
  double particle_radius = 0.005;          ///< the rigs' spheres [m]
  double slip_angle_tolerance = 0.0174533; ///< on each secant wall friction angle [rad] (1 deg)
  /// σ_w of the wall shear test, in the order applied [Pa]: the low end of a Jenike wall test's
  /// range, where adhesion weighs most, and four times it.
  std::vector<double> normal_stresses = {1000.0, 4000.0};
  WallRig rig = WallRig::wall_shear; ///< where the locus is matched
  /// The sliding layer's period along the slope, in sphere radii (across it: half). A pair with
  /// strong adhesion reads ±25 % between packings of a 20 R period and ±8 % of a 40 R one
  /// (docs/calibration.md §2c): the default is 40 R, 2400 spheres.
  double flow_layer_length = 40.0;
  double retained_mass_tolerance = 0.3; ///< relative, on each residual-mass target [-]
  DesignPlan design;
  /// Packings per design point (1 to 10): each enters the response surfaces as a repeated point,
  /// so the fit averages them and the report gives their scatter. The sliding layer's reading at
  /// 1 kPa scatters by 4-9 deg between packings (docs/calibration.md §2c).
  std::size_t replicates = 1;
  std::size_t confirmations = 1; ///< runs at the solution (at least `replicates`)
  /// Designs in narrowed boxes after the first while a target is missed (0 to 3): each a quarter
  /// of the previous width per side around the previous solution, inside the first box.
  std::size_t refinements = 1;
  unsigned threads = 1;             ///< rig runs at once (0: one per core)
  std::filesystem::path cache_file; ///< empty: in memory
};

/// One normal load of the stage's rig: the stress, the slip angle the wall yield locus predicts
/// there and the rig's response name.
struct WallShearLoad {
  double normal_stress = 0.0; ///< σ_w [Pa]
  double target = 0.0;        ///< atan(tan φ_w + τ_wa / σ_w) [rad]
  std::string response; ///< wall_shear.secant_angle[<σ>kPa] or sliding_layer.secant_angle[...]
};

/// The calibrated pair in flow (docs/calibration.md §2c): the sliding layer at one of the stage's
/// normal stresses.
struct WallFlowPoint {
  double normal_stress = 0.0; ///< p [Pa]
  double slope = 0.0;         ///< θ, tan θ twice the locus's τ_w / p there [rad]
  bool slid = false;          ///< false: the layer held, τ/p ≥ tan θ (dem_ratio is tan θ)
  double dem_ratio = 0.0;     ///< the sliding layer's τ/p (sliding_wall_friction)
  double locus_ratio = 0.0;   ///< the wall yield locus's τ_w / p = tan φ_w + τ_wa / p
  double speed_low = 0.0, speed_high = 0.0; ///< the layer's speeds over the windows read [m/s]
};

/// Outside ±10 % of the locus in flow a calibrated pair is reported: about what it moves a
/// stream's speed on a chute (the verification's agreement band).
inline constexpr double wall_flow_band = 0.10;

struct WallPairOutcome {
  CalibrationResult result;
  dem::Interaction calibrated; ///< the particle-wall interaction at the solution
  /// The wall shear test at the stage's normal stresses: the locus's intercept (adhesion) and
  /// slope (friction) part as in a laboratory wall test at several normal loads.
  dem::rigs::WallShearSetup wall_shear_rig;
  std::vector<WallShearLoad> loads;
  std::optional<dem::rigs::ResidualMassSetup> residual_mass_rig; ///< as matched to the test
  /// The boxes of the last design (the result's), and of the designs before it, first first.
  std::vector<Parameter> boxes;
  std::vector<std::vector<Parameter>> first_boxes;
};

/// The wall shear test a stage uses: 300 spheres of the stage's radius R in a frame of
/// 16 R x 16 R on a coupon sliding at 10 mm/s, at the stage's normal stresses in turn.
dem::rigs::WallShearSetup stage_wall_shear(const WallPairStage& stage);

/// The plate rig a stage uses before matching: spheres of radius R dropped 0.1 m at 0.5 kg/s for
/// 0.3 s, drained for up to 2 s.
dem::rigs::ResidualMassSetup stage_plate(const WallPairStage& stage);

/// The confirmation runs' mean retained mass per area [kg/m²] at each residual-mass target on
/// `liner` (residual_mass_target_prefix), in the order of the test's angles; empty without them.
std::vector<double> retained_achieved(const CalibrationResult& result, const std::string& liner);

/// Builds the rigs and targets, runs the calibration and returns it with the calibrated
/// interaction. InputError naming `key`.<field> for a bad stage (before any rig runs).
/// `after_run`, when given, is called after every rig run (not for cached points), from the
/// thread that ran it: the caller's progress line, which must be safe to call concurrently.
WallPairOutcome calibrate_wall_pair(const WallPairStage& stage, const std::string& key,
                                    const std::function<void()>& after_run = {});

/// The sliding layer a stage reads its pair in flow with: spheres of the stage's radius, 600 per
/// 20 R x 10 R of a period of flow_layer_length x flow_layer_length / 2 [in R], the rig's
/// default procedure.
dem::rigs::SlidingLayerSetup stage_sliding_layer(const WallPairStage& stage);

/// The slope the sliding layer reads the stage's pair on at normal stress σ: tan θ twice the
/// locus's τ_w / σ there, capped at 75°, so the layer slides unless the pair drags twice the
/// locus (the slopes of the measurements in docs/calibration.md §2c).
double in_flow_slope(const WallPairStage& stage, double sigma);

/// The calibrated pair (`calibrated`, the particle-wall interaction) in the sliding layer at
/// each of the stage's normal stresses, one run each, on a slope of tan θ = 2 τ_w / p of the
/// locus there (capped at 75°), so the layer slides unless the pair drags twice the locus.
/// `after_run` after every run. With a `cache_file` the points are written to it, and a second
/// call for the same rig and values answers from it without a run (another rig or other values:
/// run afresh and rewritten).
std::vector<WallFlowPoint> wall_pair_in_flow(const WallPairStage& stage,
                                             const dem::Interaction& calibrated,
                                             const std::function<void()>& after_run = {},
                                             const std::filesystem::path& cache_file = {});

/// The calibrated pair in the slow wall shear test (§2a) at one of the stage's normal stresses:
/// after a calibration in flow, the laboratory's own procedure at the calibrated values.
struct WallShearCheck {
  double normal_stress = 0.0; ///< σ_w [Pa]
  double dem_angle = 0.0;     ///< the rig's secant angle atan(τ_w / σ_w) [rad]
  double locus_angle = 0.0;   ///< the wall yield locus's, atan(tan φ_w + τ_wa / σ_w) [rad]
};

/// The stage's wall shear test (stage_wall_shear) with `calibrated` as the particle-wall
/// interaction, one run through all the stage's stresses. With a `cache_file` as
/// wall_pair_in_flow.
std::vector<WallShearCheck> wall_pair_in_shear_test(const WallPairStage& stage,
                                                    const dem::Interaction& calibrated,
                                                    const std::filesystem::path& cache_file = {});

/// Everything calibrate_wall_pair checks before its first rig run, without running one (the
/// stage, the matched rigs, the plan, the rigs' checks over the box): a caller with several
/// stages checks them all before the first runs.
void check_wall_pair(const WallPairStage& stage, const std::string& key);

} // namespace chute::calibration
