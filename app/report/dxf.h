#pragma once
// DXF R12 (AC1009) written directly: the oldest DXF every CAD package still opens, and simple
// enough to write by hand (Debian 12's dxflib is GPL; dime is unmaintained since 2011). Group codes
// follow the Autodesk DXF Reference (AutoCAD R12 "DXF Reference", and the 2012 edition's
// HEADER, TABLES, BLOCKS and ENTITIES sections, which keep the R12 codes).
//
// Units: the drawing is written in millimetres. $INSUNITS (4 = mm) is an R2000 header variable;
// it is written as well because current readers (ezdxf, LibreCAD, AutoCAD 2000 and later) take the
// drawing's units from it, and an R12 reader skips a header variable it does not know.
//
// DIMENSION entities carry their definition points (what a CAD package measures and regenerates
// from) and reference an anonymous block *D<n> holding the drawn dimension (lines, arrowheads,
// text): R12 readers display the block, not the definition points.

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace chute::app {

using DxfPoint = std::pair<double, double>;

/// Where a TEXT's alignment point sits on it (group 72; left is the baseline's start).
enum class DxfTextAlign { left = 0, centre = 1, right = 2 };

/// Entities in model space or in a block.
class DxfEntities {
public:
  void line(const std::string& layer, double x0, double y0, double x1, double y1);
  void polyline(const std::string& layer, const std::vector<DxfPoint>& points, bool closed = false);
  /// Arc about (cx, cy) from start to end angle, degrees counter-clockwise from +x.
  void arc(const std::string& layer, double cx, double cy, double r, double start_deg,
           double end_deg);
  void circle(const std::string& layer, double cx, double cy, double r);
  /// A filled triangle (an arrowhead): a SOLID with its third corner repeated.
  void solid(const std::string& layer, const std::array<DxfPoint, 3>& corners);
  /// Text of `height` at (x, y), turned `rotation_deg` counter-clockwise, `align` on the point.
  void text(const std::string& layer, double x, double y, double height, const std::string& s,
            double rotation_deg = 0.0, DxfTextAlign align = DxfTextAlign::left);

  const std::string& data() const { return data_; }
  bool has_extent() const { return has_extent_; }
  std::array<double, 4> extent() const { return {x_min_, y_min_, x_max_, y_max_}; }

protected:
  std::string data_;
  double x_min_ = 0, y_min_ = 0, x_max_ = 0, y_max_ = 0;
  bool has_extent_ = false;
  void extend(double x, double y);
};

/// A DIMENSION's definition points (DXF Reference, "DIMENSION"; WCS, drawing units).
struct DxfDimension {
  enum class Kind {
    linear = 0,     ///< rotated linear: 13, 14 the extension lines' origins; 10 on the dimension
                    ///< line; 50 its direction (0 horizontal, 90 vertical)
    aligned = 1,    ///< as linear, measured along 13-14
    angular_3p = 5, ///< 15 the vertex, 13 and 14 on the legs (counter-clockwise from 13 to 14),
                    ///< 10 on the dimension arc
    radius = 4,     ///< 10 the centre, 15 the point on the arc
  };
  Kind kind = Kind::linear;
  std::string layer;
  DxfPoint p10, p11, p13, p14, p15; ///< 11: the middle of the text
  double angle_deg = 0.0;           ///< group 50, linear only
};

class DxfWriter : public DxfEntities {
public:
  /// A named layer with an AutoCAD colour index (1 red, 2 yellow, 3 green, 4 cyan, 5 blue, 6
  /// magenta, 7 white/black, 8 grey) and a linetype: CONTINUOUS, DASHED or CENTER.
  void layer(std::string name, int colour, std::string linetype = "CONTINUOUS");
  /// The drawing's scale 1:`scale`: linetype patterns ($LTSCALE) and a regenerated dimension's
  /// arrows and text ($DIMSCALE) are sized for the plotted sheet.
  void set_scale(double scale) { scale_ = scale; }
  /// A DIMENSION and its block *D<n>, which draws `picture` (its entities' layers are kept).
  void dimension(const DxfDimension& dim, const DxfEntities& picture);

  /// The whole file (HEADER, TABLES, BLOCKS, ENTITIES, EOF), ASCII with LF line ends.
  std::string str() const;

private:
  struct Layer {
    std::string name;
    int colour;
    std::string linetype;
  };
  std::vector<Layer> layers_;
  std::string blocks_;
  int dimension_blocks_ = 0;
  double scale_ = 1.0;
};

} // namespace chute::app
