#include "geometry/head_chute_mesh.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace chute::geometry {
namespace {

using design::Point2;

/// Whether the normals of a polyline point to its left when they must point towards `centre`,
/// judged on segment `i`.
bool left_towards(const std::vector<Point2>& pts, std::size_t i, double cx, double cy) {
  const Point2 a = pts[i], b = pts[i + 1];
  const double mx = 0.5 * (a.x + b.x), my = 0.5 * (a.y + b.y);
  // Right normal of the tangent (b - a) is (t_y, -t_x).
  const double right = (b.y - a.y) * (cx - mx) - (b.x - a.x) * (cy - my);
  return right < 0.0;
}

/// The rectangle [x0, x1] x [y0, y1] in the plane z, a grid of squares of side <= h split in two;
/// normals +z if `plus_z`.
TriMesh rectangle(double x0, double x1, double y0, double y1, double z, bool plus_z, double h,
                  std::string part, std::string liner) {
  // A polyline along y at x0 extruded in "z" gives the grid; map its (x, y, z) to (z, y, x).
  TriMesh m =
      extrude_polyline(resample({{0.0, y0}, {0.0, y1}}, h), x0, x1, true, std::move(part),
                       std::move(liner), std::max(1, static_cast<int>(std::ceil((x1 - x0) / h))));
  for (Vec3& v : m.vertices)
    v = {v[2], v[1], z};
  // The swap of x and z reverses the orientation; keep +z normals when asked.
  for (auto& t : m.triangles)
    std::swap(t[1], t[2]);
  compute_normals(m);
  if ((m.normals.front()[2] > 0.0) != plus_z) {
    for (auto& t : m.triangles)
      std::swap(t[1], t[2]);
    compute_normals(m);
  }
  return m;
}

TriMesh finish(const TriMesh& coarse, const HeadChuteMeshOptions& o) {
  RemeshOptions r;
  r.target_edge_length = o.target_edge_length;
  r.iterations = o.remesh_iterations;
  r.flat_angle = o.flat_angle;
  TriMesh m = remesh(coarse, r);
  check(m, {coarse.closed, o.max_edge_factor * o.target_edge_length});
  return m;
}

} // namespace

MeshAssembly mesh_head_chute(const design::HeadChuteDesign& d, const design::HeadChuteInput& in,
                             const HeadChuteMeshOptions& o) {
  if (d.status == design::HeadChuteDesign::Status::no_discharge)
    throw chute::NoSolution("the burden does not leave the head pulley: no head chute to mesh");
  if (!(o.target_edge_length > 0.0) || !std::isfinite(o.target_edge_length))
    throw InvalidMesh("head_chute", "target edge length",
                      fmt::format("{} m is not a positive length", o.target_edge_length));
  const double w = in.chute_width, z0 = -0.5 * w, z1 = 0.5 * w;
  // The coarse input is already near the target size (arcs sampled every half target length,
  // strips one target wide): the remesher then only evens it out. Needle triangles across the
  // whole width made the short-edge collapses of the remesher superlinear.
  const double h = o.target_edge_length, step = 0.5 * h;
  const int nz = std::max(1, static_cast<int>(std::ceil(w / h)));
  const std::string& liner = in.liner.name;
  const std::string& wall_liner = o.side_wall_liner.empty() ? liner : o.side_wall_liner;
  const double R_s = in.pulley.R_h + in.pulley.t_belt;
  MeshAssembly a;

  // Hood and spoon: the stream side faces each arc's centre.
  const std::vector<Point2> hood = d.hood.points(step);
  CHUTE_REQUIRE(hood.size() >= 2, "the hood arc has fewer than two points");
  a.parts.push_back(
      finish(extrude_polyline(hood, z0, z1, left_towards(hood, 0, d.hood.centre_x, d.hood.centre_y),
                              "hood", liner, nz),
             o));

  std::vector<Point2> spoon = resample({d.spoon_lead_in_start, d.spoon_lead_in_end}, step);
  for (const Point2& p : d.spoon.points(step))
    if (std::hypot(p.x - spoon.back().x, p.y - spoon.back().y) > 1e-9)
      spoon.push_back(p);
  CHUTE_REQUIRE(spoon.size() >= 3, "the spoon arc has fewer than two points");
  a.parts.push_back(finish(
      extrude_polyline(spoon, z0, z1,
                       left_towards(spoon, spoon.size() - 2, d.spoon.centre_x, d.spoon.centre_y),
                       "spoon", liner, nz),
      o));

  // Side walls: the rectangle covering the hood and spoon outlines (and the lead-in), facing
  // inward, as a grid of the target size. (A fan triangulation of the outline's convex hull left
  // the remesher slivers at 10 mm.)
  double x_lo = d.spoon_lead_in_start.x, x_hi = x_lo;
  double y_lo = d.spoon_lead_in_start.y, y_hi = y_lo;
  for (const std::vector<Point2>* outline :
       {&hood, static_cast<const std::vector<Point2>*>(&spoon)})
    for (const Point2& p : *outline) {
      x_lo = std::min(x_lo, p.x);
      x_hi = std::max(x_hi, p.x);
      y_lo = std::min(y_lo, p.y);
      y_hi = std::max(y_hi, p.y);
    }
  a.parts.push_back(
      finish(rectangle(x_lo, x_hi, y_lo, y_hi, z0, true, h, "side_wall_left", wall_liner), o));
  a.parts.push_back(
      finish(rectangle(x_lo, x_hi, y_lo, y_hi, z1, false, h, "side_wall_right", wall_liner), o));

  // Receiving belt: flat, facing up, moving +x.
  const auto& rb = in.receiving;
  const double xr0 = std::min(rb.x_min, d.spoon.x_end) - o.receiving_belt_margin;
  const double xr1 = std::max(rb.x_max, d.spoon.x_end) + o.receiving_belt_margin;
  TriMesh receiving = extrude_polyline(resample({{xr0, rb.surface_y}, {xr1, rb.surface_y}}, h), z0,
                                       z1, true, "receiving_belt", o.belt_liner, nz);
  receiving.surface_velocity = SurfaceVelocity{{rb.speed, 0.0, 0.0}, {}, {}};
  a.parts.push_back(finish(receiving, o));

  // Feed belt up to the pulley's top, and the pulley wrapped by it (turning clockwise seen
  // from +z, so that its top moves +x at belt speed).
  TriMesh feed = extrude_polyline(resample({{-o.feed_belt_length, R_s}, {0.0, R_s}}, h), z0, z1,
                                  true, "feed_belt", o.belt_liner, nz);
  feed.surface_velocity = SurfaceVelocity{{in.load.V_b, 0.0, 0.0}, {}, {}};
  a.parts.push_back(finish(feed, o));

  const int segments = std::max(24, static_cast<int>(std::ceil(2.0 * std::numbers::pi * R_s / h)));
  TriMesh pulley =
      closed_cylinder(0.0, 0.0, R_s, z0, z1, segments, "head_pulley", o.belt_liner, nz);
  pulley.surface_velocity = SurfaceVelocity{{}, {0.0, 0.0, -in.load.V_b / R_s}, {}};
  a.parts.push_back(finish(pulley, o));
  return a;
}

std::vector<Vec3> sample_envelopes(const design::StreamTrajectories& e, double width, int across) {
  std::vector<Vec3> out;
  const int n = std::max(1, across);
  for (const auto* t : {&e.lower, &e.centroid, &e.upper}) {
    if (!t->has_value())
      continue;
    for (const auto& s : (*t)->stations)
      for (int k = 0; k < n; ++k) {
        const double z =
            n == 1 ? 0.0 : width * (static_cast<double>(k) / static_cast<double>(n - 1) - 0.5);
        out.push_back({s.x, s.y, z});
      }
  }
  return out;
}

} // namespace chute::geometry
