#include "app/report/chute_drawing.h"

#include "app/report/design_report.h"
#include "geometry/head_chute_mesh.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace chute::app {
namespace {

using design::Point2;
constexpr double mm = 1e3; // the drawing's unit per metre
constexpr double deg = std::numbers::pi / 180.0;

DrawPoint at(double x, double y) {
  return {mm * x, mm * y};
}
DrawPoint at(const Point2& p) {
  return at(p.x, p.y);
}
std::vector<DrawPoint> polyline(const std::vector<Point2>& pts) {
  std::vector<DrawPoint> out;
  out.reserve(pts.size());
  for (const auto& p : pts)
    out.push_back(at(p));
  return out;
}

// The band between a surface and its offset by `t` away from `stream_side` (a point on the
// stream's side of every segment): the liner between its wear face (the designed surface, which
// the stream sees) and the plate it is fixed to. Closed: the face forward, the back in reverse.
std::vector<DrawPoint> liner_band(const std::vector<Point2>& face, Point2 stream_side, double t) {
  const std::size_t n = face.size();
  std::vector<Point2> back(n);
  for (std::size_t i = 0; i < n; ++i) {
    // The vertex normal: the mean of its segments' normals, each turned away from the stream.
    double nx = 0, ny = 0;
    for (std::size_t k : {i == 0 ? 0 : i - 1, i + 1 < n ? i : n - 2}) {
      const double dx = face[k + 1].x - face[k].x, dy = face[k + 1].y - face[k].y;
      const double len = std::hypot(dx, dy);
      if (len <= 0)
        continue;
      double sx = -dy / len, sy = dx / len;
      if (sx * (stream_side.x - face[k].x) + sy * (stream_side.y - face[k].y) > 0)
        sx = -sx, sy = -sy;
      nx += sx, ny += sy;
    }
    const double len = std::hypot(nx, ny);
    back[i] = len > 0 ? Point2{face[i].x + t * nx / len, face[i].y + t * ny / len} : face[i];
  }
  std::vector<DrawPoint> out = polyline(face);
  for (std::size_t i = n; i-- > 0;)
    out.push_back(at(back[i]));
  return out;
}

// The stream's free surface over a surface: each flow station moved by the stream thickness
// towards the arc's centre (the stream side of hood and spoon).
std::vector<DrawPoint> free_surface(const design::ChuteFlowResult& flow, const Point2& centre) {
  std::vector<DrawPoint> out;
  for (const auto& st : flow.stations) {
    const double dx = centre.x - st.x, dy = centre.y - st.y, len = std::hypot(dx, dy);
    if (len > 0 && std::isfinite(st.h))
      out.push_back(at(st.x + st.h * dx / len, st.y + st.h * dy / len));
  }
  return out;
}

std::string millimetres(double metres) {
  return fmt::format("{:.0f}", std::abs(mm * metres));
}

} // namespace

Drawing chute_drawing(const DesignContext& ctx, const design::HeadChuteDesign& d,
                      const DrawingInfo& info) {
  const auto& in = ctx.input;
  const bool plate = d.impact_plate.has_value();
  const std::string deflector = plate ? "IMPACT_PLATE" : "HOOD";
  Drawing dw;
  // Layers: fills first (the SVG draws them in this order), outlines over them. Line widths on
  // the sheet after ISO 128-20: 0.5 mm the designed surfaces, pulley and belts, 0.35 mm
  // the side walls and head box, 0.25 mm the stream, 0.18 mm centre lines and the liner bands'
  // outlines (their grey fill shows the liner).
  const bool lined = ctx.liner_thickness.has_value();
  if (lined) {
    dw.layer({fmt::format("LINER_{}", deflector), 6, "CONTINUOUS", "#000", 0.18, "", "#8c8c8c"});
    dw.layer({"LINER_SPOON", 6, "CONTINUOUS", "#000", 0.18, "", "#8c8c8c"});
  }
  dw.layer({"SIDE_WALL", 8, "CONTINUOUS", "#555", 0.35, "", "none"});
  dw.layer({"HEAD_BOX", 30, "CONTINUOUS", "#000", 0.35, "", "none"});
  dw.layer({"CENTRE", 7, "CENTER", "#000", 0.18, "6 1.5 1 1.5", "none"});
  dw.layer({"PULLEY", 7, "CONTINUOUS", "#000", 0.5, "", "none"});
  dw.layer({"BELT", 4, "CONTINUOUS", "#000", 0.5, "", "none"});
  dw.layer({"STREAM", 5, "DASHED", "#1f5fbf", 0.25, "3 1.5", "none"});
  dw.layer({deflector, 1, "CONTINUOUS", "#000", 0.5, "", "none"});
  dw.layer({"SPOON", 3, "CONTINUOUS", "#000", 0.5, "", "none"});

  // Head pulley and belt: the belt's surface (radius R_s) from the tangent point, where the
  // inclined carrying run meets it, over the pulley's face to the horizontal return run.
  const double R_h = in.pulley.R_h, R_s = R_h + in.pulley.t_belt, a = in.pulley.alpha_b;
  const double back_x = -(R_s + head_box_clearance);
  dw.circle("PULLEY", {0, 0}, mm * R_h);
  std::vector<DrawPoint> belt;
  const double tangent = std::numbers::pi / 2 + a;
  const double run = R_s + head_box_clearance + 0.5; // past the head box's back wall
  belt.push_back(
      at(R_s * std::cos(tangent) - run * std::cos(a), R_s * std::sin(tangent) - run * std::sin(a)));
  for (int k = 0; k <= 90; ++k) {
    const double t = tangent - (tangent + std::numbers::pi / 2) * k / 90.0;
    belt.push_back(at(R_s * std::cos(t), R_s * std::sin(t)));
  }
  belt.push_back(at(-run, -R_s));
  dw.path("BELT", belt);
  dw.path("CENTRE", {at(-R_h - 0.1, 0), at(R_h + 0.1, 0)});
  dw.path("CENTRE", {at(0, -R_h - 0.1), at(0, R_h + 0.1)});

  // Receiving belt along its loading zone and half a metre beyond.
  const double y_belt = in.receiving.surface_y;
  const geometry::HeadChuteMeshOptions mesh_options;
  const auto skirt = geometry::skirt_outline(d, in, mesh_options);
  // Past the loading zone and the skirts.
  const double belt_end = std::max(in.receiving.x_max, skirt[1].x) + 0.5;
  dw.path("BELT", {at(in.receiving.x_min - 0.5, y_belt), at(belt_end, y_belt)});

  // The designed surfaces (the liners' wear faces) and the liner bands behind them.
  const auto hood = d.hood_outline(), spoon = d.spoon_outline();
  dw.path(deflector, polyline(hood));
  dw.path("SPOON", polyline(spoon));
  const Point2 spoon_centre{d.spoon.centre_x, d.spoon.centre_y};
  if (lined) {
    dw.path(fmt::format("LINER_{}", deflector),
            liner_band(hood, d.deflector_stream_side(), *ctx.liner_thickness), true);
    dw.path("LINER_SPOON", liner_band(spoon, spoon_centre, *ctx.liner_thickness), true);
  }

  // The side walls: the chute's vertical section as `chute mesh` builds it, and the skirts.
  const auto wall = geometry::side_wall_outline(d, in, mesh_options, 0.02);
  dw.path("SIDE_WALL", polyline(wall), true);
  dw.path("SIDE_WALL", polyline(skirt), true);

  // The head box round the pulley: a roof over the burden, a back wall behind the belt and a
  // floor below it, closed by the side wall's back edge and the pulley's face.
  {
    const Point2 top = wall.front();
    const double roof = std::max(top.y, R_s + d.discharge.burden.h_b + head_box_clearance);
    const double floor = -(R_s + head_box_clearance);
    std::vector<DrawPoint> box{at(top), at(top.x, roof), at(back_x, roof), at(back_x, floor)};
    // The side wall's back edge runs from the spoon's lead-in start up to the pulley.
    std::size_t k = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < wall.size(); ++i) {
      const double dist =
          std::hypot(wall[i].x - d.spoon_lead_in_start.x, wall[i].y - d.spoon_lead_in_start.y);
      if (dist < best)
        best = dist, k = i;
    }
    if (k + 1 < wall.size() && wall[k].y < floor && wall[k + 1].y > floor) {
      const double s = (floor - wall[k].y) / (wall[k + 1].y - wall[k].y);
      box.push_back(at(wall[k].x + s * (wall[k + 1].x - wall[k].x), floor));
      for (std::size_t i = k + 1; i < wall.size(); ++i)
        box.push_back(at(wall[i]));
    } else {
      box.push_back(at(top.x, floor));
    }
    dw.path("HEAD_BOX", box, true);
    dw.label({"HEAD BOX", at(back_x, floor), -4.0, -7.0, true});
  }

  // The stream: upper and lower boundaries flown to the deflector, its free surface on the
  // deflector (a hood) and the spoon, and the centroid's fall between them.
  const Point2 entry = d.deflector_entry();
  for (const auto* t : {&d.envelopes.lower, &d.envelopes.upper})
    if (*t) {
      std::vector<DrawPoint> st;
      for (const auto& s : flight_up_to(**t, hood, entry.x + 0.3, entry.y - 0.5))
        st.push_back(at(s.x, s.y));
      dw.path("STREAM", st);
    }
  if (!plate)
    dw.path("STREAM", free_surface(d.hood_flow, {d.hood.centre_x, d.hood.centre_y}));
  dw.path("STREAM", free_surface(d.spoon_flow, spoon_centre));
  {
    std::vector<DrawPoint> fall;
    for (const auto& s : d.fall.stations)
      fall.push_back(at(s.x, s.y));
    dw.path("STREAM", fall);
  }

  // Dimensions: positions from the pulley centre, the drop, radii and lip angles.
  using K = DrawingDimension::Kind;
  using S = DrawingDimension::Side;
  const Point2 lip{d.spoon.x_end, d.spoon.y_end};
  const auto linear = [&](K kind, Point2 b, S side, int row, double value) {
    DrawingDimension dim;
    dim.kind = kind;
    dim.a = {0, 0};
    dim.b = at(b);
    dim.side = side;
    dim.row = row;
    dim.value = mm * std::abs(value);
    dim.text = millimetres(value);
    dw.dimension(dim);
  };
  linear(K::horizontal, entry, S::above, 0, entry.x);
  linear(K::vertical, entry, S::right, 0, entry.y);
  linear(K::horizontal, lip, S::below, 0, lip.x);
  linear(K::vertical, lip, S::right, 1, lip.y);
  linear(K::vertical, {belt_end, y_belt}, S::right, 2, y_belt);
  const auto radius = [&](Point2 centre, Point2 on_arc, double r) {
    DrawingDimension dim;
    dim.kind = K::radius;
    dim.a = at(centre);
    dim.b = at(on_arc);
    dim.value = mm * r;
    dim.text = fmt::format("R{}", millimetres(r));
    dw.dimension(dim);
  };
  radius({0, 0}, {R_h * std::cos(225 * deg), R_h * std::sin(225 * deg)}, R_h);
  const auto mid_point = [](const design::ChuteArc& arc) {
    const auto pts = arc.points();
    return pts[pts.size() / 2];
  };
  if (!plate)
    radius({d.hood.centre_x, d.hood.centre_y}, mid_point(d.hood), d.hood.radius);
  radius(spoon_centre, mid_point(d.spoon), d.spoon.radius);
  // Lip angles: from the surface's downstream tangent at its lower end up to the horizontal.
  const auto angle = [&](Point2 vertex, double slope) {
    DrawingDimension dim;
    dim.kind = K::angle;
    dim.a = at(vertex);
    dim.u1 = {std::cos(slope), -std::sin(slope)};
    dim.u2 = {1.0, 0.0};
    dim.value = slope / deg;
    dim.text = fmt::format("{:.1f}°", slope / deg);
    dw.dimension(dim);
  };
  if (plate)
    angle(d.impact_plate->lip, d.impact_plate->slope);
  else
    angle({d.hood.x_end, d.hood.y_end}, d.hood.psi_end);
  angle(lip, d.exit_angle);

  // Part names.
  dw.label({fmt::format("HEAD PULLEY Ø{}", millimetres(2 * R_h)),
            at(R_h * std::cos(135 * deg), R_h * std::sin(135 * deg)), -14.0, 20.0, true});
  dw.label({plate ? "IMPACT PLATE" : "HOOD", at(hood[hood.size() / 2]), 7.0, 5.0, true});
  dw.label({"SPOON", at(mid_point(d.spoon)), -16.0, 6.0, true});
  dw.label({"RECEIVING BELT", at(in.receiving.x_min - 0.3, y_belt), 2.0, 2.0});

  // Notes.
  dw.note("Dimensions in mm, angles in degrees below the horizontal; x forward along the feed "
          "belt, y up, from the head-pulley centre.");
  dw.note(lined ? fmt::format("Liner {} {:.0f} mm thick (liners: thickness), drawn behind the "
                              "designed surface, which is its wear face.",
                              ctx.liner, mm * *ctx.liner_thickness)
                : fmt::format("Liner {}: the case gives no thickness (liners: thickness), so no "
                              "liner band is drawn; the surfaces drawn are the wear faces.",
                              ctx.liner));
  dw.note(fmt::format("Stream (dashed): the burden's upper and lower boundaries in free flight to "
                      "the {}, {}the centroid's fall to the spoon and its surface on the spoon.",
                      d.deflector_name(), plate ? "" : "its surface on the hood, "));
  dw.note(fmt::format("Side walls: the chute section as chute mesh builds it ({:.0f} mm "
                      "freeboard), skirts along the receiving belt; head box {:.0f} mm clear of "
                      "the belt and the burden (a drawing convention, not designed).",
                      mm * mesh_options.side_wall_freeboard, mm * head_box_clearance));
  dw.note(fmt::format("Receiving belt at {:.2f} m/s; loading zone x = {:.0f} to {:.0f} mm. Chute "
                      "width {:.0f} mm between the side walls.",
                      in.receiving.speed, mm * in.receiving.x_min, mm * in.receiving.x_max,
                      mm * in.chute_width));
  dw.note("Design geometry only: plate thicknesses, stiffeners, supports, wear-liner fixing and "
          "access doors are to be detailed. Values: design.html, design.json.");

  dw.title.title = "HEAD CHUTE: SIDE ELEVATION";
  dw.title.subtitle =
      fmt::format("{} and spoon for {} on {} at {:.3g} % moisture", plate ? "Impact plate" : "Hood",
                  ctx.ore, ctx.liner, 100 * ctx.moisture_content);
  dw.title.case_name = info.case_name.empty() ? std::string("-") : info.case_name;
  dw.title.case_file = info.case_file.empty() ? std::string("-") : info.case_file;
  dw.title.revision = info.version.empty() ? std::string("chute") : info.version;
  dw.title.date = info.date.empty() ? std::string("-") : info.date;
  dw.title.drawing_number = "drawing.svg, chute.dxf";
  return dw;
}

} // namespace chute::app
