#pragma once
// `chute calibrate`'s report: per ore-liner pair, the targets against what the confirmation runs
// achieved, the calibrated values in their boxes, the response surfaces' fit quality, the rigs'
// set-ups, and the plots (each response against each parameter; retained mass against plate
// angle, test beside rig).

#include "calibration/wall_pair.h"

#include "app/calibration_section.h"
#include "app/report/material_report.h"

#include <string>
#include <vector>

namespace chute::app {

struct CalibratedPair {
  std::string liner;
  calibration::WallPairOutcome outcome;
  calibration::WallPairStage stage;
};

Report calibration_report(const std::vector<CalibratedPair>& pairs, const CalibrationSection& cal,
                          double moisture_content);

} // namespace chute::app
