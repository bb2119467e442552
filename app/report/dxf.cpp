#include "app/report/dxf.h"

#include <fmt/format.h>

#include <algorithm>

namespace chute::app {
namespace {

// One group: code line, value line.
std::string group(int code, const std::string& value) {
  return fmt::format("{:>3}\n{}\n", code, value);
}
std::string group(int code, double value) {
  return fmt::format("{:>3}\n{:.6f}\n", code, value == 0.0 ? 0.0 : value);
}
std::string group(int code, int value) {
  return fmt::format("{:>3}\n{:>6}\n", code, value);
}
// A 2-D point as groups code, code + 10, code + 20 (x, y, z = 0).
std::string point(int code, const DxfPoint& p) {
  return group(code, p.first) + group(code + 10, p.second) + group(code + 20, 0.0);
}

// A linetype: its pattern in drawing units on the plotted sheet (dashes > 0, gaps < 0).
std::string linetype(const std::string& name, const std::string& description,
                     const std::vector<double>& pattern) {
  double total = 0.0;
  for (double d : pattern)
    total += std::abs(d);
  std::string s = group(0, "LTYPE") + group(2, name) + group(70, 0) + group(3, description) +
                  group(72, 65) + group(73, static_cast<int>(pattern.size())) + group(40, total);
  for (double d : pattern)
    s += group(49, d);
  return s;
}

std::string table(const std::string& name, int entries, const std::string& body) {
  return group(0, "TABLE") + group(2, name) + group(70, entries) + body + group(0, "ENDTAB");
}

} // namespace

void DxfEntities::extend(double x, double y) {
  if (!has_extent_) {
    x_min_ = x_max_ = x;
    y_min_ = y_max_ = y;
    has_extent_ = true;
  }
  x_min_ = std::min(x_min_, x);
  x_max_ = std::max(x_max_, x);
  y_min_ = std::min(y_min_, y);
  y_max_ = std::max(y_max_, y);
}

void DxfEntities::line(const std::string& layer, double x0, double y0, double x1, double y1) {
  data_ += group(0, "LINE") + group(8, layer) + point(10, {x0, y0}) + point(11, {x1, y1});
  extend(x0, y0);
  extend(x1, y1);
}

void DxfEntities::polyline(const std::string& layer, const std::vector<DxfPoint>& points,
                           bool closed) {
  data_ += group(0, "POLYLINE") + group(8, layer) + group(66, 1) + point(10, {0.0, 0.0}) +
           group(70, closed ? 1 : 0);
  for (const auto& p : points) {
    data_ += group(0, "VERTEX") + group(8, layer) + point(10, p);
    extend(p.first, p.second);
  }
  data_ += group(0, "SEQEND") + group(8, layer);
}

void DxfEntities::arc(const std::string& layer, double cx, double cy, double r, double start_deg,
                      double end_deg) {
  data_ += group(0, "ARC") + group(8, layer) + point(10, {cx, cy}) + group(40, r) +
           group(50, start_deg) + group(51, end_deg);
  extend(cx - r, cy - r);
  extend(cx + r, cy + r);
}

void DxfEntities::circle(const std::string& layer, double cx, double cy, double r) {
  data_ += group(0, "CIRCLE") + group(8, layer) + point(10, {cx, cy}) + group(40, r);
  extend(cx - r, cy - r);
  extend(cx + r, cy + r);
}

void DxfEntities::solid(const std::string& layer, const std::array<DxfPoint, 3>& c) {
  data_ += group(0, "SOLID") + group(8, layer) + point(10, c[0]) + point(11, c[1]) +
           point(12, c[2]) + point(13, c[2]);
  for (const auto& p : c)
    extend(p.first, p.second);
}

void DxfEntities::text(const std::string& layer, double x, double y, double height,
                       const std::string& s, double rotation_deg, DxfTextAlign align) {
  data_ += group(0, "TEXT") + group(8, layer) + point(10, {x, y}) + group(40, height) + group(1, s);
  if (rotation_deg != 0.0)
    data_ += group(50, rotation_deg);
  // Any alignment but left puts the text on the alignment point (11), not on 10.
  if (align != DxfTextAlign::left)
    data_ += group(72, static_cast<int>(align)) + point(11, {x, y});
  extend(x, y);
}

void DxfWriter::layer(std::string name, int colour, std::string linetype_name) {
  layers_.push_back({std::move(name), colour, std::move(linetype_name)});
}

void DxfWriter::dimension(const DxfDimension& dim, const DxfEntities& picture) {
  const std::string name = fmt::format("*D{}", ++dimension_blocks_);
  // Anonymous block (flag 1), base point at the origin; its entities are in drawing units.
  blocks_ += group(0, "BLOCK") + group(8, "0") + group(2, name) + group(70, 1) +
             point(10, {0.0, 0.0}) + group(3, name) + picture.data() + group(0, "ENDBLK") +
             group(8, "0");
  data_ += group(0, "DIMENSION") + group(8, dim.layer) + group(2, name) + group(3, "STANDARD") +
           point(10, dim.p10) + point(11, dim.p11) + group(70, static_cast<int>(dim.kind));
  switch (dim.kind) {
  case DxfDimension::Kind::linear:
    data_ += point(13, dim.p13) + point(14, dim.p14) + group(50, dim.angle_deg);
    break;
  case DxfDimension::Kind::aligned:
    data_ += point(13, dim.p13) + point(14, dim.p14);
    break;
  case DxfDimension::Kind::angular_3p:
    data_ += point(13, dim.p13) + point(14, dim.p14) + point(15, dim.p15);
    break;
  case DxfDimension::Kind::radius:
    data_ += point(15, dim.p15) + group(40, 0.0);
    break;
  }
  if (picture.has_extent()) {
    const auto e = picture.extent();
    extend(e[0], e[1]);
    extend(e[2], e[3]);
  }
}

std::string DxfWriter::str() const {
  // Header: version, extents and limits, metric units in millimetres, decimal lengths to 1 mm,
  // degrees to 0.1, and the sheet scale for linetypes and regenerated dimensions (3.5 mm text and
  // 3 mm arrows on the sheet, ISO 129-1 practice).
  std::string out =
      group(0, "SECTION") + group(2, "HEADER") + group(9, "$ACADVER") + group(1, "AC1009") +
      group(9, "$INSBASE") + point(10, {0.0, 0.0}) + group(9, "$EXTMIN") +
      point(10, {x_min_, y_min_}) + group(9, "$EXTMAX") + point(10, {x_max_, y_max_}) +
      group(9, "$LIMMIN") + group(10, x_min_) + group(20, y_min_) + group(9, "$LIMMAX") +
      group(10, x_max_) + group(20, y_max_) + group(9, "$MEASUREMENT") + group(70, 1) +
      group(9, "$INSUNITS") + group(70, 4) + group(9, "$LUNITS") + group(70, 2) +
      group(9, "$LUPREC") + group(70, 0) + group(9, "$AUNITS") + group(70, 0) +
      group(9, "$AUPREC") + group(70, 1) + group(9, "$LTSCALE") + group(40, scale_) +
      group(9, "$DIMSCALE") + group(40, scale_) + group(9, "$DIMTXT") + group(40, 3.5) +
      group(9, "$DIMASZ") + group(40, 3.0) + group(9, "$DIMEXO") + group(40, 1.0) +
      group(9, "$DIMEXE") + group(40, 2.0) + group(9, "$DIMTAD") + group(70, 1) +
      group(9, "$DIMTIH") + group(70, 0) + group(9, "$DIMTOH") + group(70, 0) + group(0, "ENDSEC");

  std::string ltypes = linetype("CONTINUOUS", "Solid line", {}) +
                       linetype("DASHED", "Dashed __ __ __", {6.0, -3.0}) +
                       linetype("CENTER", "Centre ____ _ ____ _", {12.0, -3.0, 2.0, -3.0});
  std::string layers =
      group(0, "LAYER") + group(2, "0") + group(70, 0) + group(62, 7) + group(6, "CONTINUOUS");
  for (const auto& l : layers_)
    layers += group(0, "LAYER") + group(2, l.name) + group(70, 0) + group(62, l.colour) +
              group(6, l.linetype);
  const std::string style = group(0, "STYLE") + group(2, "STANDARD") + group(70, 0) +
                            group(40, 0.0) + group(41, 1.0) + group(50, 0.0) + group(71, 0) +
                            group(42, 3.5) + group(3, "txt") + group(4, "");
  const std::string appid = group(0, "APPID") + group(2, "ACAD") + group(70, 0);
  const std::string dimstyle = group(0, "DIMSTYLE") + group(2, "STANDARD") + group(70, 0) +
                               group(40, scale_) + group(41, 3.0) + group(42, 1.0) +
                               group(44, 2.0) + group(140, 3.5) + group(77, 1);
  out += group(0, "SECTION") + group(2, "TABLES") + table("LTYPE", 3, ltypes) +
         table("LAYER", static_cast<int>(layers_.size()) + 1, layers) + table("STYLE", 1, style) +
         table("APPID", 1, appid) + table("DIMSTYLE", 1, dimstyle) + group(0, "ENDSEC");
  out += group(0, "SECTION") + group(2, "BLOCKS") + blocks_ + group(0, "ENDSEC");
  out += group(0, "SECTION") + group(2, "ENTITIES") + data_ + group(0, "ENDSEC");
  out += group(0, "EOF");
  return out;
}

} // namespace chute::app
