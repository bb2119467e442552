#include "app/report/drawing.h"

#include "app/report/svg_plot.h"
#include "core/errors.h"
#include "core/xml_escape.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace chute::app {
namespace {

// The A3 sheet (ISO 5457, landscape) and its frame, title block and notes box [sheet mm, y down].
constexpr double sheet_w = 420.0, sheet_h = 297.0;
constexpr double frame_x0 = 20.0, frame_y0 = 10.0, frame_x1 = 410.0, frame_y1 = 287.0;
constexpr double block_w = 180.0, block_row = 10.0;
constexpr int block_rows = 6;
constexpr double block_x0 = frame_x1 - block_w, block_y0 = frame_y1 - block_rows * block_row;
constexpr double note_size = 2.5, note_pitch = 4.0;
// Dimensions (ISO 129-1): 3.5 mm text, 3 mm arrowheads, extension lines 1 mm clear of the part
// and 2 mm past the dimension line, the first dimension line 10 mm from the part, 8 mm between
// rows.
constexpr double dim_text = 3.5, arrow_length = 3.0, arrow_half_width = 0.6;
constexpr double ext_gap = 1.0, ext_over = 2.0, first_row = 10.0, row_pitch = 8.0;
constexpr double label_size = 3.0;

struct Box {
  double x0, x1, y0, y1;
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  bool inside(const Box& o) const { return x0 >= o.x0 && x1 <= o.x1 && y0 >= o.y0 && y1 <= o.y1; }
};

enum class Anchor { start, middle, end };

// A text on the sheet: (x, y) its anchor on the baseline; vertical texts run upward.
struct SheetText {
  std::string text;
  double x = 0, y = 0, size = dim_text;
  Anchor anchor = Anchor::middle;
  bool vertical = false, bold = false;
  std::string layer;
  // The extent the tests estimate (tests/app/test_html_report.cpp): text_width along the
  // baseline, 0.8 em above it and 0.2 em below.
  Box box() const {
    const double w = text_width(text, size, bold);
    const double shift = anchor == Anchor::middle ? -w / 2 : anchor == Anchor::end ? -w : 0.0;
    if (vertical)
      return {x - 0.8 * size, x + 0.2 * size, y - shift - w, y - shift};
    return {x + shift, x + shift + w, y - 0.8 * size, y + 0.2 * size};
  }
};

struct SheetPoint {
  double x = 0, y = 0;
};

// One dimension, drawn: its lines and arrowheads on the sheet, its text, and its DXF definition.
struct DrawnDimension {
  std::vector<std::vector<SheetPoint>> lines; ///< polylines
  std::vector<std::array<SheetPoint, 3>> arrows;
  SheetText text;
  DxfDimension definition;
};

std::string number(double v) {
  return fmt::format("{:.2f}", v == 0.0 ? 0.0 : v);
}

// DXF R12 text is code page text: degree and diameter signs as %%d and %%c, other non-ASCII
// characters as '?', and a control character (a line break in a case's name would end the
// group's value line) as a space.
std::string dxf_text(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.compare(i, 2, "°") == 0) {
      out += "%%d";
      ++i;
    } else if (s.compare(i, 2, "Ø") == 0) {
      out += "%%c";
      ++i;
    } else if (s.compare(i, 3, "—") == 0) {
      out += "-";
      i += 2;
    } else if (static_cast<unsigned char>(s[i]) < 0x20) {
      out += ' ';
    } else if (static_cast<unsigned char>(s[i]) < 0x80) {
      out += s[i];
    } else {
      out += '?';
    }
  }
  return out;
}

// The longest prefix of `s` (cut at a space where possible, an ellipsis added) no wider than
// `width` at `size`: a title-block cell keeps its text inside.
std::string fit(const std::string& s, double width, double size, bool bold = false) {
  if (text_width(s, size, bold) <= width)
    return s;
  std::string cut = s;
  while (!cut.empty() && text_width(cut + "…", size, bold) > width) {
    cut.pop_back();
    while (!cut.empty() && (static_cast<unsigned char>(cut.back()) & 0xC0) == 0x80)
      cut.pop_back(); // a UTF-8 continuation byte: drop the whole character
  }
  return cut + "…";
}

// Lines of at most `width` at `size`, broken at spaces.
std::vector<std::string> wrap(const std::string& s, double width, double size) {
  std::vector<std::string> out;
  std::string line, word;
  auto flush_word = [&] {
    if (word.empty())
      return;
    const std::string next = line.empty() ? word : line + " " + word;
    if (!line.empty() && text_width(next, size) > width) {
      out.push_back(line);
      line = word;
    } else {
      line = next;
    }
    word.clear();
  };
  for (char c : s) {
    if (c == ' ')
      flush_word();
    else
      word += c;
  }
  flush_word();
  if (!line.empty())
    out.push_back(fit(line, width, size));
  return out;
}

} // namespace

struct Drawing::Layout {
  double N = 1.0;        ///< scale 1:N
  double ox = 0, oy = 0; ///< sheet position of the model origin
  SheetPoint at(DrawPoint p) const { return {ox + p.x / N, oy - p.y / N}; }
  DxfPoint model(SheetPoint p) const { return {(p.x - ox) * N, (oy - p.y) * N}; }
  std::vector<DrawnDimension> dimensions;
  std::vector<SheetText> labels;
  std::vector<std::vector<SheetPoint>> label_lines;
  std::vector<SheetText> block_texts;
  std::vector<std::vector<SheetPoint>> block_lines;
};

bool Drawing::declared(const std::string& layer) const {
  return std::any_of(layers_.begin(), layers_.end(),
                     [&](const DrawingLayer& l) { return l.name == layer; });
}

void Drawing::path(std::string layer, std::vector<DrawPoint> points, bool closed) {
  // The SVG draws layer by layer: a part on an undeclared layer would be missing from it.
  CHUTE_REQUIRE(declared(layer), "drawing layer " + layer + " is not declared");
  if (points.size() >= 2)
    paths_.push_back({std::move(layer), std::move(points), closed});
}

void Drawing::circle(std::string layer, DrawPoint centre, double radius) {
  CHUTE_REQUIRE(declared(layer), "drawing layer " + layer + " is not declared");
  circles_.push_back({std::move(layer), centre, radius});
}

namespace {

struct Extent {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  void add(DrawPoint p) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
};

// The rows of linear dimensions on each side.
struct Rows {
  int right = 0, below = 0, above = 0, left = 0;
  double margin(DrawingDimension::Side s) const {
    const int n = s == DrawingDimension::Side::right   ? right
                  : s == DrawingDimension::Side::below ? below
                  : s == DrawingDimension::Side::above ? above
                                                       : left;
    // Labels and radius texts need a little room even where no dimension row is.
    return n == 0 ? 8.0 : first_row + row_pitch * (n - 1) + dim_text + 3.0;
  }
};

double notes_height(std::size_t lines) {
  return lines == 0 ? 0.0 : 5.0 + note_pitch * static_cast<double>(lines) + 1.5;
}

} // namespace

double Drawing::scale() const {
  return layout().N;
}

Drawing::Layout Drawing::layout() const {
  Layout L;
  Extent e;
  for (const auto& p : paths_)
    for (const auto& q : p.points)
      e.add(q);
  for (const auto& c : circles_) {
    e.add({c.centre.x - c.radius, c.centre.y - c.radius});
    e.add({c.centre.x + c.radius, c.centre.y + c.radius});
  }
  for (const auto& d : dimensions_)
    if (d.kind == DrawingDimension::Kind::radius)
      e.add(d.a); // the centre is drawn (a centre mark)
  CHUTE_REQUIRE(std::isfinite(e.x0) && e.x1 > e.x0 && e.y1 > e.y0, "an empty drawing");
  Rows rows;
  for (const auto& d : dimensions_) {
    if (d.kind != DrawingDimension::Kind::horizontal && d.kind != DrawingDimension::Kind::vertical)
      continue;
    int& n = d.side == DrawingDimension::Side::right   ? rows.right
             : d.side == DrawingDimension::Side::below ? rows.below
             : d.side == DrawingDimension::Side::above ? rows.above
                                                       : rows.left;
    n = std::max(n, d.row + 1);
  }
  using S = DrawingDimension::Side;
  const double mx = rows.margin(S::left) + rows.margin(S::right);
  const double my = rows.margin(S::above) + rows.margin(S::below);

  // The notes: numbered, wrapped to the notes box.
  std::vector<std::string> note_lines;
  for (std::size_t i = 0; i < notes_.size(); ++i) {
    const auto lines = wrap(notes_[i], block_w - 10.0, note_size);
    for (std::size_t k = 0; k < lines.size(); ++k)
      note_lines.push_back((k == 0 ? fmt::format("{}. ", i + 1) : std::string("   ")) + lines[k]);
  }
  const double notes_y0 = block_y0 - notes_height(note_lines.size());

  // Two places for the view: above the notes and title block (the frame's width), or left of
  // them (the frame's height); the one that takes the larger scale, then the one with more room.
  struct Area {
    double x0, y0, x1, y1;
  };
  const std::array<Area, 2> areas = {{{frame_x0, frame_y0, frame_x1, notes_y0 - 2.0},
                                      {frame_x0, frame_y0, block_x0 - 2.0, frame_y1}}};
  const std::array<double, 12> scales = {1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000};
  double best_N = std::numeric_limits<double>::infinity();
  const Area* best = areas.data();
  double best_room = -1.0;
  for (const auto& a : areas)
    for (double N : scales) {
      const double w = (e.x1 - e.x0) / N + mx, h = (e.y1 - e.y0) / N + my;
      if (w <= a.x1 - a.x0 && h <= a.y1 - a.y0) {
        const double room = (a.x1 - a.x0 - w) * (a.y1 - a.y0 - h);
        if (N < best_N || (N == best_N && room > best_room)) {
          best_N = N;
          best = &a;
          best_room = room;
        }
        break;
      }
    }
  CHUTE_REQUIRE(std::isfinite(best_N), "the drawing does not fit an A3 sheet at 1:5000");
  L.N = best_N;
  // Centred in its area, the dimension rows included.
  const double view_w = (e.x1 - e.x0) / L.N, view_h = (e.y1 - e.y0) / L.N;
  const double left = best->x0 + ((best->x1 - best->x0) - (view_w + mx)) / 2 + rows.margin(S::left);
  const double top = best->y0 + ((best->y1 - best->y0) - (view_h + my)) / 2 + rows.margin(S::above);
  L.ox = left - e.x0 / L.N;
  L.oy = top + e.y1 / L.N;

  // Where no text may go: outside the frame, the notes box and the title block.
  const Box frame{frame_x0 + 1.0, frame_x1 - 1.0, frame_y0 + 1.0, frame_y1 - 1.0};
  std::vector<Box> taken{{block_x0, frame_x1, notes_y0, frame_y1}};
  const auto free_at = [&](const SheetText& t) {
    const Box b = t.box();
    return b.inside(frame) &&
           std::ranges::none_of(taken, [&](const Box& o) { return b.overlaps(o); });
  };
  // Moves a text to the nearest free place (along its baseline first, for dimension texts),
  // and takes its box.
  const auto place = [&](SheetText& t, bool along_first) {
    if (!free_at(t)) {
      const double x = t.x, y = t.y;
      bool found = false;
      for (int k = 1; k <= 40 && !found; ++k) {
        const double s = 1.5 * k;
        std::vector<std::pair<double, double>> tries;
        const std::array<std::pair<double, double>, 2> along = {{{s, 0}, {-s, 0}}};
        const std::array<std::pair<double, double>, 2> across = {{{0, -s}, {0, s}}};
        for (auto [dx, dy] : along_first ? along : across)
          tries.emplace_back(t.vertical ? dy : dx, t.vertical ? -dx : dy);
        for (auto [dx, dy] : along_first ? across : along)
          tries.emplace_back(t.vertical ? dy : dx, t.vertical ? -dx : dy);
        for (auto [dx, dy] : {std::pair{s, s}, {-s, s}, {s, -s}, {-s, -s}})
          tries.emplace_back(dx, dy);
        for (auto [dx, dy] : tries) {
          t.x = x + dx;
          t.y = y + dy;
          if (free_at(t)) {
            found = true;
            break;
          }
        }
      }
      if (!found) {
        t.x = x;
        t.y = y;
      }
    }
    taken.push_back(t.box());
  };

  // Dimensions.
  const auto sheet_edge = [&](S side) {
    switch (side) {
    case S::right:
      return L.at({e.x1, 0}).x;
    case S::left:
      return L.at({e.x0, 0}).x;
    case S::above:
      return L.at({0, e.y1}).y;
    case S::below:
      return L.at({0, e.y0}).y;
    }
    return 0.0;
  };
  const auto arrow = [](SheetPoint tip, double dx, double dy) {
    // dx, dy: unit direction the arrow points in.
    const SheetPoint base{tip.x - arrow_length * dx, tip.y - arrow_length * dy};
    return std::array<SheetPoint, 3>{
        tip, SheetPoint{base.x - arrow_half_width * dy, base.y + arrow_half_width * dx},
        SheetPoint{base.x + arrow_half_width * dy, base.y - arrow_half_width * dx}};
  };
  for (const auto& d : dimensions_) {
    DrawnDimension out;
    out.text.text = d.text;
    out.text.layer = "DIMENSIONS";
    out.definition.layer = "DIMENSIONS";
    const SheetPoint a = L.at(d.a), b = L.at(d.b);
    if (d.kind == DrawingDimension::Kind::horizontal ||
        d.kind == DrawingDimension::Kind::vertical) {
      const bool vertical = d.kind == DrawingDimension::Kind::vertical;
      const double dir = d.side == S::right || d.side == S::below ? 1.0 : -1.0;
      const double line_at = sheet_edge(d.side) + dir * (first_row + row_pitch * d.row);
      // Extension lines from the feature points to past the dimension line.
      for (const SheetPoint& p : {a, b}) {
        if (vertical) {
          const double s = line_at > p.x ? 1.0 : -1.0;
          out.lines.push_back({{p.x + s * ext_gap, p.y}, {line_at + s * ext_over, p.y}});
        } else {
          const double s = line_at > p.y ? 1.0 : -1.0;
          out.lines.push_back({{p.x, p.y + s * ext_gap}, {p.x, line_at + s * ext_over}});
        }
      }
      const SheetPoint p0 = vertical ? SheetPoint{line_at, a.y} : SheetPoint{a.x, line_at};
      const SheetPoint p1 = vertical ? SheetPoint{line_at, b.y} : SheetPoint{b.x, line_at};
      out.lines.push_back({p0, p1});
      const double len = std::hypot(p1.x - p0.x, p1.y - p0.y);
      const double ux = len > 0 ? (p1.x - p0.x) / len : 1.0, uy = len > 0 ? (p1.y - p0.y) / len : 0;
      out.arrows.push_back(arrow(p1, ux, uy));
      out.arrows.push_back(arrow(p0, -ux, -uy));
      // Text above the line (left of a vertical one, which reads from the right), centred, or
      // beyond the second end when it does not fit between the arrowheads.
      out.text.vertical = vertical;
      const double w = text_width(d.text, dim_text);
      const bool fits = len >= w + 2 * arrow_length + 2.0;
      const double along = fits ? len / 2 : len + w / 2 + 2.0;
      out.text.x = p0.x + ux * along + (vertical ? -1.0 : 0.0);
      out.text.y = p0.y + uy * along + (vertical ? 0.0 : -1.0);
      if (!fits) {
        out.lines.push_back({p1, {p1.x + ux * (w + 4.0), p1.y + uy * (w + 4.0)}});
      }
      out.definition.kind = DxfDimension::Kind::linear;
      out.definition.p13 = {d.a.x, d.a.y};
      out.definition.p14 = {d.b.x, d.b.y};
      out.definition.p10 = L.model(p1);
      out.definition.angle_deg = vertical ? 90.0 : 0.0;
      place(out.text, true);
    } else if (d.kind == DrawingDimension::Kind::radius) {
      // Leader from the centre to the arc, arrowhead on the arc, a centre mark; the text beside
      // the leader's middle, clear of it.
      out.lines.push_back({a, b});
      const double len = std::hypot(b.x - a.x, b.y - a.y);
      const double ux = (b.x - a.x) / len, uy = (b.y - a.y) / len;
      out.lines.push_back({{a.x - 2.0, a.y}, {a.x + 2.0, a.y}});
      out.lines.push_back({{a.x, a.y - 2.0}, {a.x, a.y + 2.0}});
      const double w = text_width(d.text, dim_text);
      if (len < 25.0) {
        // A small arc has no room inside: the leader goes on through the arc to a shoulder
        // outside it, the arrowhead on the arc pointing to the centre.
        out.arrows.push_back(arrow(b, -ux, -uy));
        const SheetPoint elbow{b.x + 7.0 * ux, b.y + 7.0 * uy};
        const double side = ux >= 0 ? 1.0 : -1.0;
        const SheetPoint end{elbow.x + 4.0 * side, elbow.y};
        out.lines.push_back({b, elbow, end});
        out.text.anchor = side > 0 ? Anchor::start : Anchor::end;
        out.text.x = end.x + side;
        out.text.y = end.y + 0.35 * dim_text;
      } else {
        out.arrows.push_back(arrow(b, ux, uy));
        double nx = -uy, ny = ux; // normal to the leader, upward on the sheet
        if (ny > 0)
          nx = -nx, ny = -ny;
        const double clear = std::abs(nx) * w / 2 + std::abs(ny) * 0.5 * dim_text + 1.0;
        const double mid = std::max(0.6 * len, len - 8.0 - w / 2);
        out.text.x = a.x + ux * mid + nx * clear;
        out.text.y = a.y + uy * mid + ny * clear + 0.3 * dim_text;
      }
      out.definition.kind = DxfDimension::Kind::radius;
      out.definition.p10 = {d.a.x, d.a.y};
      out.definition.p15 = {d.b.x, d.b.y};
      place(out.text, false);
    } else {
      // The arc between the legs about the vertex, arrowheads at both ends, the legs drawn out
      // past it; the text outside the arc's middle.
      const double r = d.arc_radius;
      const double t1 = std::atan2(d.u1.y, d.u1.x);
      double t2 = std::atan2(d.u2.y, d.u2.x);
      while (t2 <= t1)
        t2 += 2 * std::numbers::pi;
      std::vector<SheetPoint> arc;
      const int n = 24;
      for (int k = 0; k <= n; ++k) {
        const double t = t1 + (t2 - t1) * k / n;
        arc.push_back({a.x + r * std::cos(t), a.y - r * std::sin(t)});
      }
      out.lines.push_back(arc);
      for (double t : {t1, t2})
        out.lines.push_back(
            {{a.x, a.y}, {a.x + (r + ext_over) * std::cos(t), a.y - (r + ext_over) * std::sin(t)}});
      // Tangents at the ends, pointing away from the arc's middle (sheet y down).
      out.arrows.push_back(arrow(arc.front(), std::sin(t1), std::cos(t1)));
      out.arrows.push_back(arrow(arc.back(), -std::sin(t2), -std::cos(t2)));
      const double tm = (t1 + t2) / 2;
      const double cx = std::cos(tm), cy = -std::sin(tm);
      const double w = text_width(d.text, dim_text);
      const double clear = std::abs(cx) * w / 2 + std::abs(cy) * 0.5 * dim_text + 1.5;
      out.text.x = a.x + (r + clear) * cx;
      out.text.y = a.y + (r + clear) * cy + 0.3 * dim_text;
      out.definition.kind = DxfDimension::Kind::angular_3p;
      const double rm = r * L.N;
      out.definition.p15 = {d.a.x, d.a.y};
      out.definition.p13 = {d.a.x + rm * std::cos(t1), d.a.y + rm * std::sin(t1)};
      out.definition.p14 = {d.a.x + rm * std::cos(t2), d.a.y + rm * std::sin(t2)};
      out.definition.p10 = {d.a.x + rm * std::cos(tm), d.a.y + rm * std::sin(tm)};
      place(out.text, false);
    }
    out.definition.p11 = L.model({out.text.x, out.text.y});
    L.dimensions.push_back(std::move(out));
  }
  for (const auto& l : labels_) {
    const SheetPoint p = L.at(l.at);
    SheetText t;
    t.text = l.text;
    t.size = label_size;
    t.layer = "LABELS";
    t.x = p.x + l.dx;
    t.y = p.y - l.dy;
    t.anchor = l.dx > 0 ? Anchor::start : l.dx < 0 ? Anchor::end : Anchor::middle;
    place(t, false);
    if (l.leader) {
      // To the nearest point of the text's box, stopping 1 mm short of it.
      const Box b = t.box();
      const SheetPoint to{std::clamp(p.x, b.x0 - 1.0, b.x1 + 1.0),
                          std::clamp(p.y, b.y0 - 1.0, b.y1 + 1.0)};
      L.label_lines.push_back({p, to});
    }
    L.labels.push_back(t);
  }

  // The notes box and the title block (ISO 7200: title, case, scale, units, sheet, revision,
  // date): a label in 2 mm capitals over each cell's value.
  auto rect = [&](double x0, double y0, double x1, double y1) {
    L.block_lines.push_back({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}});
  };
  if (!note_lines.empty()) {
    rect(block_x0, notes_y0, frame_x1, block_y0);
    L.block_texts.push_back(
        {"NOTES", block_x0 + 2.0, notes_y0 + 4.0, 2.5, Anchor::start, false, true, "TITLE"});
    for (std::size_t i = 0; i < note_lines.size(); ++i)
      L.block_texts.push_back({note_lines[i], block_x0 + 2.0,
                               notes_y0 + 5.0 + note_pitch * static_cast<double>(i + 1), note_size,
                               Anchor::start, false, false, "TITLE"});
  }
  rect(block_x0, block_y0, frame_x1, frame_y1);
  struct Cell {
    int row;
    double x0, x1;
    std::string label, value;
    double size;
    bool bold;
  };
  const double c1 = block_x0, c5 = frame_x1;
  const double q = block_w / 4;
  const std::vector<Cell> cells = {
      {0, c1, c5, "TITLE", title.title, 5.0, true},
      {1, c1, c5, "", title.subtitle, 3.5, false},
      {2, c1, c5, "CASE", title.case_name, 3.0, false},
      {3, c1, c1 + 3 * q, "CASE FILE", title.case_file, 3.0, false},
      {3, c1 + 3 * q, c5, "FILES", title.drawing_number, 2.5, false},
      {4, c1, c1 + q, "SCALE", fmt::format("1:{:g}", L.N), 3.5, false},
      {4, c1 + q, c1 + 2 * q, "UNITS", "mm, deg", 3.5, false},
      {4, c1 + 2 * q, c1 + 3 * q, "SHEET", "1 of 1 (A3)", 3.5, false},
      {4, c1 + 3 * q, c5, "DATE", title.date, 2.5, false},
      {5, c1, c5, "DRAWN BY", title.revision, 3.0, false},
  };
  for (int r = 1; r < block_rows; ++r)
    L.block_lines.push_back(
        {{block_x0, block_y0 + r * block_row}, {frame_x1, block_y0 + r * block_row}});
  for (const auto& c : cells) {
    const double y0 = block_y0 + c.row * block_row;
    if (c.x0 > block_x0)
      L.block_lines.push_back({{c.x0, y0}, {c.x0, y0 + block_row}});
    if (!c.label.empty())
      L.block_texts.push_back(
          {c.label, c.x0 + 1.5, y0 + 2.8, 2.0, Anchor::start, false, false, "TITLE"});
    const double room = c.x1 - c.x0 - 3.0;
    L.block_texts.push_back({fit(c.value, room, c.size, c.bold), c.x0 + 1.5,
                             y0 + block_row - (c.label.empty() ? 3.2 : 1.8), c.size, Anchor::start,
                             false, c.bold, "TITLE"});
  }
  return L;
}

std::string Drawing::svg() const {
  const Layout L = layout();
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}mm\" height=\"{}mm\" viewBox=\"0 0 {} "
      "{}\" font-family=\"DejaVu Sans, Arial, sans-serif\" data-scale=\"{:g}\">\n",
      sheet_w, sheet_h, sheet_w, sheet_h, L.N);
  s += fmt::format("<rect x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"#ffffff\"/>\n", sheet_w,
                   sheet_h);
  s += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" "
                   "stroke=\"#000\" stroke-width=\"0.7\"/>\n",
                   frame_x0, frame_y0, frame_x1 - frame_x0, frame_y1 - frame_y0);
  const auto stroke = [](const DrawingLayer& l) {
    return fmt::format(
        R"(fill="{}" stroke="{}" stroke-width="{}"{} stroke-linejoin="round")", l.fill, l.stroke,
        l.width, l.dash.empty() ? std::string() : fmt::format(" stroke-dasharray=\"{}\"", l.dash));
  };
  // Parts, layer by layer in the order declared (filled liner bands first, outlines over them).
  for (const auto& layer : layers_) {
    std::string body;
    for (const auto& p : paths_) {
      if (p.layer != layer.name)
        continue;
      std::string pts;
      for (const auto& q : p.points) {
        const SheetPoint sp = L.at(q);
        pts += number(sp.x) + "," + number(sp.y) + " ";
      }
      body += fmt::format("<{} points=\"{}\"/>\n", p.closed ? "polygon" : "polyline", pts);
    }
    for (const auto& c : circles_) {
      if (c.layer != layer.name)
        continue;
      const SheetPoint sp = L.at(c.centre);
      body += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\"/>\n", number(sp.x), number(sp.y),
                          number(c.radius / L.N));
    }
    if (!body.empty())
      s += fmt::format("<g data-layer=\"{}\" {}>\n{}</g>\n", layer.name, stroke(layer), body);
  }
  const auto text = [](const SheetText& t, const std::string& extra) {
    const char* anchor = t.anchor == Anchor::middle ? "middle"
                         : t.anchor == Anchor::end  ? "end"
                                                    : "start";
    const std::string place = t.vertical
                                  ? fmt::format(R"svg(transform="translate({},{}) rotate(-90)")svg",
                                                number(t.x), number(t.y))
                                  : fmt::format(R"(x="{}" y="{}")", number(t.x), number(t.y));
    return fmt::format("<text {} font-size=\"{}\" text-anchor=\"{}\"{}{}>{}</text>\n", place,
                       t.size, anchor, t.bold ? " font-weight=\"bold\"" : "", extra,
                       xml_escape(t.text));
  };
  s += "<g data-layer=\"DIMENSIONS\" stroke=\"#000\" stroke-width=\"0.18\" fill=\"none\">\n";
  for (const auto& d : L.dimensions) {
    for (const auto& line : d.lines) {
      std::string pts;
      for (const auto& p : line)
        pts += number(p.x) + "," + number(p.y) + " ";
      s += fmt::format("<polyline points=\"{}\"/>\n", pts);
    }
    for (const auto& a : d.arrows)
      s += fmt::format("<polygon points=\"{},{} {},{} {},{}\" fill=\"#000\" stroke=\"none\"/>\n",
                       number(a[0].x), number(a[0].y), number(a[1].x), number(a[1].y),
                       number(a[2].x), number(a[2].y));
  }
  for (const auto& line : L.label_lines)
    s += fmt::format("<polyline points=\"{},{} {},{}\"/>\n", number(line[0].x), number(line[0].y),
                     number(line[1].x), number(line[1].y));
  s += "</g>\n<g fill=\"#000\">\n";
  for (std::size_t i = 0; i < L.dimensions.size(); ++i)
    s += text(L.dimensions[i].text,
              fmt::format(R"( data-dimension="{}" data-value="{:.6g}")", i, dimensions_[i].value));
  for (const auto& t : L.labels)
    s += text(t, " data-label=\"1\"");
  s += "</g>\n<g data-layer=\"TITLE\" fill=\"none\" stroke=\"#000\" stroke-width=\"0.35\">\n";
  for (const auto& line : L.block_lines) {
    std::string pts;
    for (const auto& p : line)
      pts += number(p.x) + "," + number(p.y) + " ";
    s += fmt::format("<polyline points=\"{}\"/>\n", pts);
  }
  s += "</g>\n<g fill=\"#000\">\n";
  for (const auto& t : L.block_texts)
    s += text(t, " data-title=\"1\"");
  s += "</g>\n</svg>\n";
  return s;
}

std::string Drawing::dxf() const {
  const Layout L = layout();
  DxfWriter w;
  w.set_scale(L.N);
  for (const auto& l : layers_)
    w.layer(l.name, l.dxf_colour, l.dxf_linetype);
  w.layer("DIMENSIONS", 2);
  w.layer("LABELS", 7);
  w.layer("TITLE", 7);
  // Parts at full size.
  for (const auto& p : paths_) {
    std::vector<DxfPoint> pts;
    for (const auto& q : p.points)
      pts.emplace_back(q.x, q.y);
    w.polyline(p.layer, pts, p.closed);
  }
  for (const auto& c : circles_)
    w.circle(c.layer, c.centre.x, c.centre.y, c.radius);
  // Sheet items in model space at the drawing's scale, where the SVG puts them.
  const auto put_text = [&](DxfEntities& to, const SheetText& t) {
    const DxfPoint p = L.model({t.x, t.y});
    const DxfTextAlign align = t.anchor == Anchor::middle ? DxfTextAlign::centre
                               : t.anchor == Anchor::end  ? DxfTextAlign::right
                                                          : DxfTextAlign::left;
    to.text(t.layer, p.first, p.second, t.size * L.N, dxf_text(t.text), t.vertical ? 90.0 : 0.0,
            align);
  };
  const auto put_line = [&](DxfEntities& to, const std::string& layer,
                            const std::vector<SheetPoint>& line) {
    for (std::size_t k = 1; k < line.size(); ++k) {
      const DxfPoint a = L.model(line[k - 1]), b = L.model(line[k]);
      to.line(layer, a.first, a.second, b.first, b.second);
    }
  };
  for (const auto& d : L.dimensions) {
    DxfEntities block;
    for (const auto& line : d.lines)
      put_line(block, "DIMENSIONS", line);
    for (const auto& a : d.arrows)
      block.solid("DIMENSIONS", {L.model(a[0]), L.model(a[1]), L.model(a[2])});
    put_text(block, d.text);
    w.dimension(d.definition, block);
  }
  for (const auto& t : L.labels)
    put_text(w, t);
  for (const auto& line : L.label_lines)
    put_line(w, "LABELS", line);
  put_line(w, "TITLE",
           {{frame_x0, frame_y0},
            {frame_x1, frame_y0},
            {frame_x1, frame_y1},
            {frame_x0, frame_y1},
            {frame_x0, frame_y0}});
  for (const auto& line : L.block_lines)
    put_line(w, "TITLE", line);
  for (const auto& t : L.block_texts)
    put_text(w, t);
  return w.str();
}

} // namespace chute::app
