#pragma once
// YAML case file -> typed, validated inputs (docs/case-file.md). Only this file and yaml_reader
// know YAML; the modules receive plain structs in SI units.

#include "app/yaml_reader.h"
#include "design/adhesion/liner_angle_study.h"
#include "design/material/characterisation.h"

#include <string>

namespace chute::app {

struct CaseFile {
  std::string name;
  std::string description;
  design::MaterialInput material;
  /// The `liner_angle` section (with `conveyor` for carry-back); required by `chute liner-angle`.
  std::optional<design::LinerAngleSettings> liner_angle;
  std::vector<std::pair<std::string, double>> installed_angles;     ///< liners[j].installed_angle
  std::vector<std::vector<design::ResidualMassData>> residual_mass; ///< per ore
};

/// Reads and validates the whole case. Throws InputError naming the key path; `source` maps key
/// paths to lines for the message.
CaseFile read_case_file(const std::string& file, SourceMap& source);

} // namespace chute::app
