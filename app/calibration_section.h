#pragma once
// The case file's `calibration` section (docs/case-file.md, "calibration"): which ore sample's lab
// tests the DEM ore is calibrated against, the rigs' sphere size, and per liner the particle-wall
// properties `chute calibrate` varies over a box.

#include "calibration/design_of_experiments.h"
#include "calibration/parameters.h"
#include "calibration/wall_pair.h"

#include "app/yaml_reader.h"
#include "dem/contact/coarse_graining.h"

#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace chute::app {

/// One ore-liner pair: the DEM interaction between the ore's species and the liner's wall species.
struct CalibrationPair {
  std::string liner;               ///< a case liner and a dem wall species of the same name
  std::vector<std::string> fields; ///< Interaction field names, in the order given
  std::vector<calibration::Parameter> parameters; ///< their boxes, keys dem.interactions[A,B].f
  std::string key;                                ///< calibration.pairs[i]
};

/// The ore's particle-particle stage (`calibration.bulk`): the ore-ore interaction varied against
/// one Jenike consolidation level of the sample in the DEM shear cell (docs/calibration.md §7).
struct CalibrationBulk {
  /// Interaction field names, or `density` (the ore species' own), in the order given.
  std::vector<std::string> fields;
  /// Keys dem.interactions[ore,ore].f, dem.species[ore].density.
  std::vector<calibration::Parameter> parameters;
  /// The level: the one whose pre-shear normal stress is nearest (within 20 %); none: the
  /// sample's lowest (a chute's stresses are a few kPa).
  std::optional<double> consolidation;
  std::string consolidation_key;
  /// Further levels fitted beside it (`more_consolidations`), each matched the same way: a cell
  /// of its own per level and design point (docs/calibration.md §7, "More levels") [Pa].
  std::vector<double> more_consolidations;
  std::vector<std::string> more_consolidation_keys;
  std::size_t particles = 500;                             ///< free spheres in the cell
  std::size_t replicates = 2;                              ///< packings per design point
  double angle_tolerance = 2.0 * std::numbers::pi / 180.0; ///< [rad]
  double density_tolerance = 0.05;                         ///< relative
  bool fit_bulk_density = false; ///< else reported only; always fitted when density is varied
  bool cohesionless_preparation = false; ///< `preparation`: the cell's bed formed without cohesion
  std::string key;                       ///< calibration.bulk
};

/// The ore's draw-down / slot-discharge stage (`calibration.draw_down`): the ore-ore interaction
/// varied against a lab slot-discharge test's rate and drained angle (docs/calibration.md §7).
struct CalibrationDrawDown {
  std::vector<std::string> fields;                ///< Interaction field names, in the order given
  std::vector<calibration::Parameter> parameters; ///< keys dem.interactions[ore,ore].f
  double slot_width = 0.0;                        ///< B of the lab test [m]
  std::optional<double> mass_flow;                ///< W through the lab slot [kg/s]
  double slot_length = 0.0;                       ///< L of the lab slot [m], with mass_flow
  std::optional<double> drained_angle;            ///< ε_D [rad]
  std::size_t particles = 0;                      ///< 0: the stage's default fill
  std::size_t replicates = 2;
  double flow_tolerance = 0.10;                            ///< relative
  double angle_tolerance = 3.0 * std::numbers::pi / 180.0; ///< [rad]
  double flow_weight = 1.0;
  double angle_weight = 1.0;
  std::string key; ///< calibration.draw_down
};

struct CalibrationSection {
  std::string ore;                        ///< the case ore whose tests are the targets
  std::string species;                    ///< its DEM particle species
  std::optional<double> moisture_content; ///< the sample; default the wettest
  double particle_diameter = 0.0;         ///< the rigs' spheres [m]
  dem::CoarseGrainRule rule = dem::CoarseGrainRule::cohesive_stress;
  calibration::DesignPlan design;
  std::size_t confirmations = 2;
  std::size_t refinements = 1;             ///< designs in narrowed boxes while a target is missed
  unsigned threads = 0;                    ///< rig runs at once; 0: one per core
  double slip_angle_tolerance = 0.0174533; ///< [rad]
  std::vector<double> normal_stresses = {1000.0, 4000.0};           ///< of the wall pairs' rig [Pa]
  calibration::WallRig wall_rig = calibration::WallRig::wall_shear; ///< the wall pairs' rig
  /// Packings per design point of the wall pairs' rig (`wall_replicates`, 1 to 10); default 1
  /// in the wall shear test (it scatters little), 2 in the sliding layer.
  std::size_t wall_replicates = 1;
  double retained_mass_tolerance = 0.3;         ///< relative [-]
  std::optional<CalibrationBulk> bulk;          ///< runs first: the pairs use its values
  std::optional<CalibrationDrawDown> draw_down; ///< after the bulk, before the pairs
  std::vector<CalibrationPair> pairs;           ///< may be empty when there is a bulk stage
  std::string output = "calibrated_dem.yaml";   ///< the materials file written into -o
};

/// Reads the section; `ore` falls back on `only_ore` (the case's only ore, else empty: then the
/// section must name it) and `species` on the ore's name.
CalibrationSection read_calibration_section(const YamlNode& node, const std::string& only_ore);

} // namespace chute::app
