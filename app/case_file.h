#pragma once
// YAML case file -> typed, validated inputs (docs/case-file.md). Only this file and yaml_reader
// know YAML; the modules receive plain structs in SI units.

#include "verification/verify_settings.h"

#include "app/calibration_section.h"
#include "app/dem_section.h"
#include "app/yaml_reader.h"
#include "dem/setup.h"
#include "design/adhesion/liner_angle_study.h"
#include "design/head_chute/head_chute.h"
#include "design/material/characterisation.h"
#include "design/uncertainty/liner_angle_uncertainty.h"
#include "geometry/liner_regions.h"

#include <string>

namespace chute::app {

/// The `design` section: which ore, sample and liner the chute is designed for, and the search.
struct DesignSection {
  std::string ore;                        ///< default: the only ore
  std::optional<double> moisture_content; ///< default: the wettest sample (the stickiest case)
  std::string liner;
  double chute_width = 0.0;
  std::optional<double> stream_width; ///< on hood and spoon; default the flattened burden
  std::optional<double> stream_density;
  design::HeadChuteLimits limits;
  /// `impact_plate`: a flat impact plate instead of the hood (docs/models.md §4.8a).
  std::optional<design::ImpactPlateLimits> impact_plate;
  double K_v = 0.4;
  design::AirDrag drag;
  bool rock_box = false; ///< a `rock_box` section is present: the user wants the alternative
  std::optional<double> rock_box_static_angle; ///< gamma_s; default atan(mu_int) + 5 deg
  double rock_box_lip_height = 0.3;            ///< h_s [m]
  double rock_box_floor_above_belt = 1.0;      ///< box floor above the receiving belt [m]
  bool rock_box_floor_given = false;           ///< floor_above_belt written in the case
  bool rock_box_allow_cohesive = false;        ///< the cohesive-ore gate warns, not rejects
};

/// A user's chute surface to import (`mesh.import[i]`).
struct MeshImport {
  std::string file; ///< resolved against the case file's folder
  std::string part, liner;
  bool closed = false;
  /// `regions`: parts of the surface with their own liners (geometry/liner_regions.h); checked.
  std::vector<geometry::LinerRegion> regions;
};

/// The `mesh` section (for `chute mesh`).
struct MeshSection {
  std::optional<double> target_edge_length; ///< default 2 d50, clamped to [10 mm, 100 mm]
  std::vector<MeshImport> imports;
};

/// The `verify` section (for `chute verify`): the DEM stream that checks the design.
using VerifySection = verification::VerifySettings;

struct CaseFile {
  std::string name;
  std::string description;
  design::MaterialInput material;
  /// The `liner_angle` section (with `conveyor` for carry-back); required by `chute liner-angle`.
  std::optional<design::LinerAngleSettings> liner_angle;
  std::vector<std::pair<std::string, double>> installed_angles;     ///< liners[j].installed_angle
  std::vector<std::pair<std::string, double>> liner_thicknesses;    ///< liners[j].thickness [m]
  std::vector<std::vector<design::ResidualMassData>> residual_mass; ///< per ore
  std::optional<design::BeltSettings> conveyor;   ///< `conveyor`; belt_liner may be empty
  std::optional<design::TroughedBelt> trough;     ///< `conveyor.trough`: CEMA troughed burden
  std::optional<design::ReceivingBelt> receiving; ///< `receiving_belt`
  std::optional<DesignSection> design;            ///< `design`
  std::optional<MeshSection> mesh;                ///< `mesh`
  std::optional<dem::SimulationSetup> dem;        ///< `dem` (for `chute simulate`)
  /// `dem.materials.calibration`: the materials came from chute calibrate.
  std::optional<CalibratedMaterials> dem_calibration;
  std::optional<CalibrationSection> calibration; ///< `calibration` (for `chute calibrate`)
  std::optional<VerifySection> verify;           ///< `verify` (for `chute verify`)
  /// `uncertainty`: what varies and how it is sampled (liner-angle and design, §7).
  std::optional<design::uncertainty::UncertaintySettings> uncertainty;
};

/// Throws the "ore is missing" InputError for commands that need ore data when the case (a pure
/// DEM case) has none.
void require_material(const CaseFile& c);

/// Reads and validates the whole case. Throws InputError naming the key path; `source` maps key
/// paths to lines for the message.
CaseFile read_case_file(const std::string& file, SourceMap& source);

} // namespace chute::app
