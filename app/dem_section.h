#pragma once
// The case file's `dem:` section -> dem::SimulationSetup (docs/case-file.md, "dem"). Species are
// named; interactions are given per named pair; mesh walls are imported here (STL/OFF).

#include "app/yaml_reader.h"
#include "dem/contact/coarse_graining.h"
#include "dem/setup.h"

#include <optional>
#include <string>

namespace chute::app {

/// Reads and checks the section's structure and units; value ranges of the contact properties
/// are checked by dem::Simulation (InputErrors with the same key paths).
dem::SimulationSetup read_dem_section(const YamlNode& node, const std::string& case_file);

/// Where a case's DEM materials came from when `chute calibrate` wrote them
/// (`dem.materials.calibration`, docs/calibration.md §8).
struct CalibratedMaterials {
  std::string file;        ///< the file the block was read from (the included materials file)
  std::string source_case; ///< the case the calibration ran on
  std::string ore;
  std::optional<double> moisture_content;
  double particle_diameter = 0.0; ///< the rigs' spheres [m]
  dem::CoarseGrainRule rule = dem::CoarseGrainRule::cohesive_stress;
  bool all_targets_met = false;
  struct TargetRow {
    std::string name, measured, achieved, tolerance, status; ///< as written, with units
  };
  std::vector<TargetRow> targets;
};

/// `dem.materials.calibration`, when the materials came from chute calibrate.
std::optional<CalibratedMaterials> read_dem_calibration(const YamlNode& dem_node);

/// A list of size classes (`radius` or `diameter`, `mass_fraction`).
std::vector<dem::SizeClass> read_size_classes(const YamlNode& node);

} // namespace chute::app
