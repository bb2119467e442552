#include "geometry/rock_box_mesh.h"

#include "core/errors.h"
#include "geometry/internal/transfer_parts.h"
#include "geometry/mesh.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace chute::geometry {

std::vector<design::Point2> rock_box_side_outline(const design::RockBoxDesign& box,
                                                  const design::RockBoxDesignInput& box_in,
                                                  double freeboard) {
  const double x0 = box.lip_x, y0 = box_in.floor_y, W = box.width;
  const double H = box_in.ceiling_y - box_in.floor_y;
  const double h_s = box.result.zone.h_s;
  // The edge from the lip crest (raised by the freeboard) rises at gamma_s until the ceiling.
  const double rise = std::max(0.0, H - h_s - std::max(0.0, freeboard));
  const double x_f = rise / std::tan(box.result.zone.gamma_s);
  std::vector<design::Point2> out{{x0, y0}, {x0 + W, y0}, {x0 + W, y0 + H}};
  if (x_f < W && x_f > 0.0)
    out.push_back({x0 + x_f, y0 + H});
  if (rise > 0.0)
    out.push_back({x0, y0 + H - rise});
  else
    out.push_back({x0, y0 + H});
  return out;
}

MeshAssembly mesh_rock_box(const design::RockBoxDesign& box,
                           const design::RockBoxDesignInput& box_in,
                           const design::HeadChuteInput& input, const RockBoxMeshOptions& options) {
  if (box.recommendation == design::RockBoxRecommendation::trajectory_misses_static_zone)
    throw chute::NoSolution("the stream does not land on the rock box's static zone "
                            "(trajectory_misses_static_zone): no rock box to mesh");
  const HeadChuteMeshOptions& o = options.mesh;
  if (!(o.target_edge_length > 0.0) || !std::isfinite(o.target_edge_length))
    throw InvalidMesh("rock_box", "target edge length",
                      fmt::format("{} m is not a positive length", o.target_edge_length));
  const double x0 = box.lip_x, y0 = box_in.floor_y, W = box.width;
  const double h_s = box.result.zone.h_s, y_top = box_in.ceiling_y;
  if (!(W > 0.0) || !(h_s > 0.0) || !(y_top > y0 + h_s) || !std::isfinite(W + h_s + y_top + x0))
    throw InvalidMesh("rock_box", "box size",
                      fmt::format("width {} m, lip {} m and floor {} m to ceiling {} m do not "
                                  "make a box (expected W_rb > 0, h_s > 0, ceiling above the lip)",
                                  W, h_s, y0, y_top));
  if (!(options.side_freeboard >= 0.0) || !std::isfinite(options.side_freeboard))
    throw InvalidMesh("rock_box_side_left", "outline",
                      fmt::format("side freeboard {} m is not >= 0", options.side_freeboard));
  const double w = input.chute_width, z0 = -0.5 * w, z1 = 0.5 * w;
  const double h = o.target_edge_length;
  const int nz = std::max(1, static_cast<int>(std::ceil(w / h)));
  const std::string& liner = options.box_liner.empty() ? input.liner.name : options.box_liner;
  MeshAssembly a;

  // Floor (+y), lip (+x, toward the retained ore), back wall (-x): flat plates across the width.
  a.parts.push_back(internal::finish(extrude_polyline(resample({{x0, y0}, {x0 + W, y0}}, h), z0, z1,
                                                      true, "rock_box_floor", liner, nz),
                                     o));
  a.parts.push_back(internal::finish(extrude_polyline(resample({{x0, y0}, {x0, y0 + h_s}}, h), z0,
                                                      z1, false, "rock_box_lip", liner, nz),
                                     o));
  a.parts.push_back(
      internal::finish(extrude_polyline(resample({{x0 + W, y0}, {x0 + W, y_top}}, h), z0, z1, true,
                                        "rock_box_back_wall", liner, nz),
                       o));

  // Side plates: the box's vertical section, facing inward.
  const std::vector<design::Point2> outline =
      rock_box_side_outline(box, box_in, options.side_freeboard);
  a.parts.push_back(internal::checked(
      planar_polygon(outline, z0, true, h, "rock_box_side_left", liner, o.flat_angle), o));
  a.parts.push_back(internal::checked(
      planar_polygon(outline, z1, false, h, "rock_box_side_right", liner, o.flat_angle), o));

  // The ore drains over the lip onto the receiving belt: the belt covers the loading zone and the
  // box.
  internal::append_belts_and_pulley(a, input, std::min(input.receiving.x_min, x0),
                                    std::max(input.receiving.x_max, x0 + W), o);
  return a;
}

} // namespace chute::geometry
