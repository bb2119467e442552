#pragma once
// Head-chute design -> summary, constraints and profile tables; a plot to scale and an engineering
// drawing (SVG and DXF R12, app/report/chute_drawing.h); velocity, thickness and pressure along the
// chute; CSV of the profile; one HTML page.

#include "app/commands/design_input.h"
#include "app/report/chute_drawing.h"
#include "app/report/material_report.h"

namespace chute::app {

/// A freely flown path up to where it meets a chute outline (the deflector it is designed to
/// strike), ending on the crossing point; clipped at x_max and y_min when it does not meet it.
std::vector<design::TrajectoryStation> flight_up_to(const design::Trajectory& t,
                                                    const std::vector<design::Point2>& outline,
                                                    double x_max, double y_min);

/// `extra` (the design under uncertainty) is merged in: its tables, files, warnings and JSON, its
/// summary lines at the top of the HTML page and its captioned pictures in it.
Report design_report(const DesignContext& ctx, const design::HeadChuteDesign& d,
                     const std::optional<design::RockBoxDesign>& rock_box, const Report& extra = {},
                     const DrawingInfo& info = {});

/// The trajectory alone: discharge, envelopes, a table of stations and the drawing.
Report trajectory_report(const DesignContext& ctx, const design::PulleyDischarge& discharge,
                         const design::StreamTrajectories& envelopes);

} // namespace chute::app
