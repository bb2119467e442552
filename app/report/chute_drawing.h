#pragma once
// The engineering drawing of a designed head chute (docs/drawing.md):
// side elevation to scale with the head pulley and belts, the hood (or impact plate) and spoon
// with their liner bands, the side-wall section and skirts, the head box, the stream envelope,
// dimensions (entry and lip positions, heights, the drop, radii, lip angles), notes and a title
// block; one A3 sheet as SVG (drawing.svg) and DXF (chute.dxf).

#include "app/commands/design_input.h"
#include "app/report/drawing.h"

#include <string>

namespace chute::app {

/// The title block's provenance of a drawing.
struct DrawingInfo {
  std::string case_name, case_file;
  std::string version; ///< `chute --version`
  std::string date;    ///< UTC
};

/// Clearance of the head box round the head pulley's belt and over the burden [m] (a drawing
/// convention, DER: the design does not size the head box).
constexpr double head_box_clearance = 0.3;

/// The drawing of `d` (a designed chute). Its dimensions, in this order: x_1 (deflector entry,
/// horizontal), y_1 (its height), x_lip, y_lip, the drop to the receiving belt, the pulley
/// radius, the hood radius (no impact plate), the spoon radius, the hood lip or plate slope, the
/// spoon lip angle; each carries its value [mm, deg].
Drawing chute_drawing(const DesignContext& ctx, const design::HeadChuteDesign& d,
                      const DrawingInfo& info);

} // namespace chute::app
