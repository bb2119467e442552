#pragma once
// Liner-angle study -> tables, JSON and SVG plots (bond depth against liner angle; critical angle
// against moisture content).

#include "app/report/material_report.h"
#include "design/adhesion/liner_angle_study.h"

namespace chute::app {

Report liner_angle_report(const design::LinerAngleInput& input,
                          const design::LinerAngleStudy& study);

} // namespace chute::app
