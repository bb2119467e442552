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
  return fmt::format("{:>3}\n{:.6f}\n", code, value);
}
std::string group(int code, int value) {
  return fmt::format("{:>3}\n{:>6}\n", code, value);
}

} // namespace

void DxfWriter::extend(double x, double y) {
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

void DxfWriter::layer(std::string name, int colour) {
  layers_.emplace_back(std::move(name), colour);
}

void DxfWriter::line(const std::string& layer, double x0, double y0, double x1, double y1) {
  entities_ += group(0, "LINE") + group(8, layer) + group(10, x0) + group(20, y0) + group(30, 0.0) +
               group(11, x1) + group(21, y1) + group(31, 0.0);
  extend(x0, y0);
  extend(x1, y1);
}

void DxfWriter::polyline(const std::string& layer,
                         const std::vector<std::pair<double, double>>& points, bool closed) {
  entities_ += group(0, "POLYLINE") + group(8, layer) + group(66, 1) + group(10, 0.0) +
               group(20, 0.0) + group(30, 0.0) + group(70, closed ? 1 : 0);
  for (const auto& [x, y] : points) {
    entities_ +=
        group(0, "VERTEX") + group(8, layer) + group(10, x) + group(20, y) + group(30, 0.0);
    extend(x, y);
  }
  entities_ += group(0, "SEQEND") + group(8, layer);
}

void DxfWriter::arc(const std::string& layer, double cx, double cy, double r, double start_deg,
                    double end_deg) {
  entities_ += group(0, "ARC") + group(8, layer) + group(10, cx) + group(20, cy) + group(30, 0.0) +
               group(40, r) + group(50, start_deg) + group(51, end_deg);
  extend(cx - r, cy - r);
  extend(cx + r, cy + r);
}

void DxfWriter::circle(const std::string& layer, double cx, double cy, double r) {
  entities_ += group(0, "CIRCLE") + group(8, layer) + group(10, cx) + group(20, cy) +
               group(30, 0.0) + group(40, r);
  extend(cx - r, cy - r);
  extend(cx + r, cy + r);
}

void DxfWriter::text(const std::string& layer, double x, double y, double height,
                     const std::string& s) {
  entities_ += group(0, "TEXT") + group(8, layer) + group(10, x) + group(20, y) + group(30, 0.0) +
               group(40, height) + group(1, s);
  extend(x, y);
}

std::string DxfWriter::str() const {
  std::string out = group(0, "SECTION") + group(2, "HEADER") + group(9, "$ACADVER") +
                    group(1, "AC1009") + group(9, "$MEASUREMENT") + group(70, 1) +
                    group(9, "$EXTMIN") + group(10, x_min_) + group(20, y_min_) +
                    group(9, "$EXTMAX") + group(10, x_max_) + group(20, y_max_) +
                    group(0, "ENDSEC");
  out += group(0, "SECTION") + group(2, "TABLES") + group(0, "TABLE") + group(2, "LAYER") +
         group(70, static_cast<int>(layers_.size()));
  for (const auto& [name, colour] : layers_)
    out += group(0, "LAYER") + group(2, name) + group(70, 0) + group(62, colour) +
           group(6, "CONTINUOUS");
  out += group(0, "ENDTAB") + group(0, "ENDSEC");
  out += group(0, "SECTION") + group(2, "ENTITIES") + entities_ + group(0, "ENDSEC");
  out += group(0, "EOF");
  return out;
}

} // namespace chute::app
