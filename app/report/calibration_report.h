#pragma once
// `chute calibrate`'s report: for the bulk stage (ore on ore) and per ore-liner pair, the targets
// against what the confirmation runs achieved, the calibrated values in their boxes, the response
// surfaces' fit quality, the rigs' set-ups, and the plots (each response against each parameter;
// retained mass against plate angle, test beside rig).

#include "calibration/bulk_stage.h"
#include "calibration/draw_down_stage.h"
#include "calibration/wall_pair.h"

#include "app/calibration_section.h"
#include "app/report/material_report.h"
#include "design/adhesion/calibration.h"
#include "design/material/yield_locus.h"

#include <optional>
#include <string>
#include <vector>

namespace chute::app {

/// The design beside a pair's residual-mass test (docs/calibration.md §3, "Beside the design"):
/// the critical liner angle the case's liner_angle study gives the calibrated sample on the
/// liner, and where the retained mass per area falls below one particle layer, ρ_b d50, in the
/// test and in the calibrated DEM (design::effective_angle_from_tests on both).
struct DesignBesideTest {
  /// β_c [rad]: the row's critical angle, else its running critical angle (the flattest liner the
  /// running stream keeps clean, when no angle sheds the shut-down layer); none: see the reason.
  std::optional<double> critical_angle;
  bool running_only = false; ///< β_c is the running critical angle
  std::string governs;       ///< its criterion (sliding, impact, no_flow)
  std::string no_angle_reason;
  double impact_velocity = 0.0; ///< the study's [m/s]
  double one_layer = 0.0;       ///< ρ_b d50 [kg/m²]
  design::EffectiveAngleFromTests test_angle, dem_angle;
};

struct CalibratedPair {
  std::string liner;
  calibration::WallPairOutcome outcome;
  calibration::WallPairStage stage;
  /// The calibrated pair in the sliding layer at the stage's normal stresses (§2c).
  std::vector<calibration::WallFlowPoint> in_flow;
  /// Calibrated in flow: the pair in the slow wall shear test at the same stresses (§2a).
  std::vector<calibration::WallShearCheck> in_shear_test;
  /// With a residual-mass test, the case's liner_angle section and the ore's d50.
  std::optional<DesignBesideTest> design;
  /// The sample's wall shear points on the liner, every test's (σ_w, τ_w) [Pa], for the plot of
  /// the DEM's wall yield locus against the laboratory's.
  std::vector<design::StressPoint> lab_wall_points;
};

/// The ore's particle-particle stage (the shear cell against a Jenike level).
struct CalibratedBulk {
  calibration::BulkOutcome outcome;
  calibration::BulkStage stage;
  /// σ_c against σ_1 at every Jenike level of the sample, the cell at the calibrated values
  /// (empty with one level: a single point is no trend).
  std::vector<calibration::FlowFunctionPoint> flow_function;
};

/// The ore's draw-down stage (the slot-discharge rig against a lab draw-down test).
struct CalibratedDrawDown {
  calibration::DrawDownOutcome outcome;
  calibration::DrawDownStage stage;
};

/// The unit a response is reported in: deg (wall shear and shear cell angles), kg/m^3 (the
/// shear cell's and the draw-down fill's bulk density), - (the draw-down flow coefficient), kg/m^2
/// (retained mass per plate area). A further Jenike level's response (`level[k].` prefix) is in
/// its first level's unit.
std::string response_unit(const std::string& named);

Report calibration_report(const std::optional<CalibratedBulk>& bulk,
                          const std::optional<CalibratedDrawDown>& draw_down,
                          const std::vector<CalibratedPair>& pairs, const CalibrationSection& cal,
                          double moisture_content);

} // namespace chute::app
