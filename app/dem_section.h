#pragma once
// The case file's `dem:` section -> dem::SimulationSetup (docs/case-file.md, "dem"). Species are
// named; interactions are given per named pair; mesh walls are imported here (STL/OFF).

#include "app/yaml_reader.h"
#include "dem/setup.h"

#include <string>

namespace chute::app {

/// Reads and checks the section's structure and units; value ranges of the contact properties
/// are checked by dem::Simulation (InputErrors with the same key paths).
dem::SimulationSetup read_dem_section(const YamlNode& node, const std::string& case_file);

/// A list of size classes (`radius` or `diameter`, `mass_fraction`).
std::vector<dem::SizeClass> read_size_classes(const YamlNode& node);

} // namespace chute::app
