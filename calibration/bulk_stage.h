#pragma once
// The ore's particle-particle (bulk) properties calibrated (docs/calibration.md §7): the varied
// ore-ore values, the shear cell (dem/rigs/shear_cell.h) matched to one Jenike consolidation
// level of the ore sample, its targets (pre-shear angle, a secant angle per shear point, ρ_b)
// and replicate packings per design point, through the calibration of calibration.h. It runs
// before the wall pairs (wall_pair.h), whose wall shear test depends on the bed's internal
// friction. The caller (app/) maps case-file keys and lab data to these plain inputs.

#include "calibration/calibration.h"
#include "calibration/shear_cell_fit.h"

#include "dem/rigs/rig_common.h"
#include "dem/rigs/shear_cell.h"
#include "design/material/characterisation.h"

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace chute::calibration {

/// The bulk stage's name, among its fields, for the sphere density (the others are Interaction
/// fields), and the rig material field each of its fields sets.
inline constexpr std::string_view sphere_density_field = "density";
bool varies_sphere_density(const std::vector<std::string>& fields);
/// particle.density for the sphere density, particle_particle.<field> for the others.
std::string bulk_rig_field(const std::string& field);

struct BulkStage {
  /// Species 0 the ore's DEM species at the values before calibration; the wall species and the
  /// particle-wall pair are unused by the shear cell.
  dem::rigs::RigMaterials materials;
  /// The varied particle-particle properties: `fields[j]` an Interaction field name (friction,
  /// rolling_friction, restitution, cohesion_energy_density, unloading_stiffness_ratio,
  /// pull_off_force, surface_energy) or `density`, the sphere density (docs/calibration.md §8:
  /// bulk-calibrated against ρ_b, which then must be fitted); parameters[j] its box and
  /// case-file key.
  std::vector<std::string> fields;
  std::vector<Parameter> parameters;
  design::ShearTest level; ///< the Jenike level the cell is matched to, in SI
  /// Further Jenike levels of the sample fitted beside `level` (docs/calibration.md §7, "More
  /// levels"): each a cell of its own matched to it and run at every design point, its pre-shear
  /// and secant angles targets beside the first level's (responses prefixed
  /// more_level_prefix(k), names "<name> level <k + 2> ..."), so that the fit weighs the flow
  /// function's rise with consolidation too. Empty: the one level.
  std::vector<design::ShearTest> more_levels;
  double bulk_density = 0.0; ///< the sample's ρ_b [kg/m³]; 0: no density target
  /// Whether ρ_b is fitted (weight 1) or only reported (weight 0: a sphere packing's density is
  /// fixed mostly by the particle density and the size distribution, which are not varied).
  bool fit_bulk_density = false;
  std::string name;                   ///< prefixes the targets' names ("LCID 12 %")
  double particle_radius = 0.005;     ///< the cell's spheres [m]
  std::uint64_t particle_count = 500; ///< free spheres in the bed
  /// The cell's bed filled and consolidated without cohesion (ShearCellSetup's field).
  bool cohesionless_preparation = false;
  double angle_tolerance = 2.0;    ///< on each angle target [deg]
  double density_tolerance = 0.05; ///< relative, on ρ_b [-]
  /// Packings (seeds) per design point: the surfaces are fitted through every packing, which is
  /// the least-squares fit through their means, and their scatter is reported (1 to 10).
  std::size_t replicates = 2;
  DesignPlan design;
  std::size_t confirmations = 2; ///< runs at the solution, replicates 0, 1, ...
  std::size_t refinements = 1;   ///< as WallPairStage::refinements
  unsigned threads = 1;          ///< rig runs at once (0: one per core)
  std::filesystem::path cache_file;
};

struct BulkOutcome {
  CalibrationResult result;
  dem::Interaction calibrated;   ///< the particle-particle interaction at the solution
  double particle_density = 0.0; ///< the sphere density at the solution (the stage's if not varied)
  dem::rigs::ShearCellSetup rig; ///< as matched to the level
  std::vector<Parameter> boxes;  ///< of the last design
  std::vector<std::vector<Parameter>> first_boxes;
};

/// The shear cell a stage uses before matching: spheres of radius R in an annulus from 6 R to
/// 12 R (3 diameters across, the rig's minimum), `particle_count` of them, the rig's default
/// procedure.
dem::rigs::ShearCellSetup stage_shear_cell(const BulkStage& stage);

/// The stage's plan, rigs and matched cell, checked as far as they can be without the rigs' own
/// checks (InputError naming `key`.<field>).
struct BulkCalibration {
  CalibrationPlan plan;
  RigSet rigs;
  dem::rigs::ShearCellSetup rig;
  std::vector<dem::rigs::ShearCellSetup> more_rigs; ///< matched to stage.more_levels
  std::vector<std::string> rig_fields;              ///< particle_particle.<field>
};

/// The prefix of the responses of the cell matched to more_levels[k]: "level[<k + 2>]." (the
/// first level is level 1 and keeps its responses' names).
std::string more_level_prefix(std::size_t k);

/// `response` without a more_level_prefix: the shear cell's own response name.
std::string without_level_prefix(const std::string& response);
BulkCalibration bulk_calibration(const BulkStage& stage, const std::string& key);

/// Everything calibrate_bulk_stage checks before its first rig run, without running one.
void check_bulk_stage(const BulkStage& stage, const std::string& key);

/// Runs `built` (from bulk_calibration; its rigs may be replaced, e.g. by closed forms in a
/// test) and returns the calibrated interaction. `after_run` as in calibrate_wall_pair.
BulkOutcome run_bulk_calibration(const BulkStage& stage, BulkCalibration built,
                                 const std::function<void()>& after_run = {});

/// bulk_calibration then run_bulk_calibration with the DEM shear cell.
BulkOutcome calibrate_bulk_stage(const BulkStage& stage, const std::string& key,
                                 const std::function<void()>& after_run = {});

/// One consolidation level of the flow function σ_c(σ_1) (docs/calibration.md §7): the lab
/// level's and the DEM cell's, both through fit_level's linear-IYL construction.
struct FlowFunctionPoint {
  ShearCellFit lab;              ///< the Jenike level's σ_1, σ_c, C, φ_t
  std::vector<ShearCellFit> dem; ///< the cell matched to the level, one per packing fitted
  /// Packings whose DEM yield locus the linear-IYL fit refuses (a locus falling with stress),
  /// left out of the means, each with the fit's reason.
  std::vector<std::string> refused;
  double dem_sigma_1 = 0.0;        ///< mean over the packings [Pa]
  double dem_sigma_c = 0.0;        ///< mean over the packings [Pa]
  double dem_sigma_c_spread = 0.0; ///< sample standard deviation of σ_c (0 with one packing)
};

/// The DEM cell's strength against the test's at each level: σ_c,DEM over the test's σ_c at the
/// DEM's σ_1, the test's flow function read as the straight lines through its levels in σ_1
/// order (extended along the end segments). NaN where the test has fewer than two levels or that
/// σ_c is not positive: no trend to read.
std::vector<double> flow_function_strength_ratio(const std::vector<FlowFunctionPoint>& points);

/// Outside [1/k, k] with k = 1.25 a level's DEM strength is reported as off the test's: a
/// quarter, about twice the scatter of repeated Jenike levels and of the cell's packings.
inline constexpr double flow_function_strength_band = 1.25;

/// Everything flow_function checks before its first run (the levels' fits and the matched
/// cells at the stage's values), without running one.
void check_flow_function(const BulkStage& stage, const std::vector<design::ShearTest>& levels,
                         std::size_t packings, const std::string& key);

/// The shear cell of `stage` with the ore-ore interaction `calibrated`, matched to each of
/// `levels` in turn (the sample's Jenike levels), `packings` packings each (seeds base + 0 …),
/// the spheres of `particle_density` (the stage's own when 0),
/// `stage.threads` runs at once: σ_c against σ_1 beside the lab's at the same levels, the
/// consolidation trend a single-level calibration does not fit. `after_run` is called after every
/// run (from the run's thread). InputError naming `key`.levels[i] for a level the cell refuses.
/// With a `cache_file` every run's measured points are appended to it as they finish, and a
/// second call with the same cells answers from it (a file written for other cells, as after the
/// calibrated values changed, is started afresh: it is derived from the stage's result).
std::vector<FlowFunctionPoint>
flow_function(const BulkStage& stage, const dem::Interaction& calibrated,
              const std::vector<design::ShearTest>& levels, std::size_t packings,
              const std::string& key, const std::function<void()>& after_run = {},
              const std::filesystem::path& cache_file = {}, double particle_density = 0.0);

} // namespace chute::calibration
