#pragma once
// DXF R12 (AC1009) written directly: the oldest DXF every CAD package still opens, and simple
// enough that no library (and no GPL-2-only one) is needed. Units are metres (INSUNITS is not an
// R12 variable, so the header states $MEASUREMENT metric and drawings say "m" in a text note).

#include <string>
#include <utility>
#include <vector>

namespace chute::app {

class DxfWriter {
public:
  /// A named layer with an AutoCAD colour index (1 red, 2 yellow, 3 green, 4 cyan, 5 blue, 7
  /// white).
  void layer(std::string name, int colour);
  void line(const std::string& layer, double x0, double y0, double x1, double y1);
  void polyline(const std::string& layer, const std::vector<std::pair<double, double>>& points,
                bool closed = false);
  /// Arc about (cx, cy) from start to end angle, degrees counter-clockwise from +x.
  void arc(const std::string& layer, double cx, double cy, double r, double start_deg,
           double end_deg);
  void circle(const std::string& layer, double cx, double cy, double r);
  void text(const std::string& layer, double x, double y, double height, const std::string& s);

  /// The whole file (HEADER, TABLES with the layers, ENTITIES, EOF), CRLF-free ASCII.
  std::string str() const;

private:
  std::vector<std::pair<std::string, int>> layers_;
  std::string entities_;
  double x_min_ = 0, y_min_ = 0, x_max_ = 0, y_max_ = 0;
  bool has_extent_ = false;
  void extend(double x, double y);
};

} // namespace chute::app
