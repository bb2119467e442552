#pragma once
// An engineering drawing on one A3 sheet: part outlines on named layers, dimensions, notes and a
// title block, written as SVG (the sheet at 1:1 in millimetres) and as DXF R12 (the parts at full
// size in millimetres, one layer per part, DIMENSION entities, the sheet frame and title block in
// model space at the drawing's scale). The layout follows ISO 5457 (A3 landscape, a 20 mm filing
// margin on the left and 10 mm elsewhere), ISO 7200 (the title block in the lower right corner,
// 180 mm wide), ISO 5455 (scales 1:1, 1:2, 1:5 and their tenfold multiples) and ISO 129-1
// (dimension lines with filled arrowheads, 3.5 mm text above the line, vertical dimensions read
// from the right).
//
// Every text's extent is estimated with text_width (svg_plot.h); dimension texts and labels that
// would overprint one another or leave the frame are moved until they do not.

#include "app/report/dxf.h"

#include <string>
#include <vector>

namespace chute::app {

struct DrawPoint {
  double x = 0.0, y = 0.0; ///< model space [mm], y up
};

/// How a layer is drawn on the sheet (SVG) and in CAD (DXF).
struct DrawingLayer {
  std::string name;
  int dxf_colour = 7;
  std::string dxf_linetype = "CONTINUOUS"; ///< CONTINUOUS, DASHED or CENTER
  std::string stroke = "#000000";
  double width = 0.35; ///< line width on the sheet [mm] (ISO 128: 0.7, 0.5, 0.35, 0.25, 0.18)
  std::string dash;    ///< SVG dash pattern on the sheet [mm], empty: solid
  std::string fill = "none";
};

struct DrawingPath {
  std::string layer;
  std::vector<DrawPoint> points;
  bool closed = false;
};

struct DrawingCircle {
  std::string layer;
  DrawPoint centre;
  double radius = 0.0;
};

/// A part's name written beside it: `at` is a point of the part, the text goes `offset` [sheet
/// mm] away from it.
struct DrawingLabel {
  std::string text;
  DrawPoint at;
  double dx = 0.0, dy = 0.0; ///< [sheet mm, y up]
  bool leader = false;       ///< a thin line from `at` to the text
};

struct DrawingDimension {
  enum class Kind {
    horizontal, ///< the x distance from a to b
    vertical,   ///< the y distance from a to b
    radius,     ///< a: the centre, b: a point on the arc
    angle,      ///< a: the vertex; from direction u1 counter-clockwise to direction u2
  };
  Kind kind = Kind::horizontal;
  DrawPoint a, b;
  DrawPoint u1, u2; ///< angle: unit directions of the legs
  /// Linear: the row of dimension lines beyond the parts (0 nearest) on `side`; angle: the arc's
  /// radius on the sheet [mm].
  int row = 0;
  enum class Side { right, below, above, left } side = Side::right;
  double arc_radius = 18.0; ///< angle [sheet mm]
  std::string text;         ///< as written ("2600", "R 2600", "34.0°")
  double value = 0.0;       ///< what it measures [mm or deg], for the DXF reader's check
};

/// The title block's fields (ISO 7200).
struct TitleBlock {
  std::string title;          ///< "Head chute: side elevation"
  std::string subtitle;       ///< "LCID on ceramic, hood and spoon"
  std::string case_name;      ///< the case file's `name`
  std::string case_file;      ///< its path as given
  std::string revision;       ///< `chute --version`
  std::string date;           ///< UTC
  std::string drawing_number; ///< here: the drawing's files
};

class Drawing {
public:
  void layer(DrawingLayer l) { layers_.push_back(std::move(l)); }
  void path(std::string layer, std::vector<DrawPoint> points, bool closed = false);
  void circle(std::string layer, DrawPoint centre, double radius);
  void label(DrawingLabel l) { labels_.push_back(std::move(l)); }
  void dimension(DrawingDimension d) { dimensions_.push_back(std::move(d)); }
  /// A numbered note in the notes box above the title block.
  void note(std::string text) { notes_.push_back(std::move(text)); }
  TitleBlock title;

  /// The smallest ISO 5455 reduction 1:N at which the parts and their dimensions fit the sheet.
  double scale() const;
  std::string svg() const;
  std::string dxf() const;

  const std::vector<DrawingDimension>& dimensions() const { return dimensions_; }
  const std::vector<DrawingPath>& paths() const { return paths_; }
  const std::vector<std::string>& notes() const { return notes_; }

private:
  std::vector<DrawingLayer> layers_;
  std::vector<DrawingPath> paths_;
  std::vector<DrawingCircle> circles_;
  std::vector<DrawingLabel> labels_;
  std::vector<DrawingDimension> dimensions_;
  std::vector<std::string> notes_;
  struct Layout;
  Layout layout() const;
  bool declared(const std::string& layer) const;
};

} // namespace chute::app
