#pragma once
// The 3-D surfaces of a designed head chute (design/head_chute/head_chute.h): each 2-D outline
// extruded across the chute width z in [-w/2, w/2], remeshed and checked (docs/geometry.md).

#include "design/head_chute/head_chute.h"
#include "geometry/mesh.h"
#include "geometry/tri_mesh.h"

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace chute::geometry {

struct HeadChuteMeshOptions {
  double target_edge_length = 0.05; ///< [m]; the caller ties it to particle size (2 d50)
  int remesh_iterations = 3;
  double flat_angle = default_flat_angle; ///< active-flag threshold [rad]
  double feed_belt_length = 2.0;          ///< of flat feed belt behind the pulley [m]
  double receiving_belt_margin = 1.0;     ///< receiving belt beyond the loading zone each way [m]
  std::string belt_liner = "belt";        ///< liner of the belts and the pulley lagging
  std::string side_wall_liner;            ///< empty: the chute liner (side walls and skirts)
  /// Max edge length allowed after remeshing, relative to the target (a check).
  double max_edge_factor = 3.0;
  /// The side walls' closing edges clear the stream by this: above the upper envelope at the
  /// discharge, above the stream's top at the spoon lip [m, DER].
  double side_wall_freeboard = 0.1;
  /// Skirts along the receiving belt, measured from the spoon lip [m]; empty: the rule
  /// skirt_time x V_receiving.
  std::optional<double> skirt_length;
  /// Skirt length per unit belt speed [s]: 0.6 m of skirt per 0.5 m/s (PUB vendor guideline for
  /// less than 0.5 m^3/s of air; 0.9 m per 0.5 m/s, i.e. 1.8 s, above it).
  double skirt_time = 1.2;
  double skirt_height = 0.6;     ///< top of the skirts above the receiving belt [m, DER]
  double skirt_seal_gap = 0.025; ///< bottom of the skirts above the belt (a rubber seal) [m]
  double skirt_overlap = 0.1;    ///< skirts start this far behind the spoon lip [m]
  /// The housing's back plate: the section's back edge (from the spoon's lead-in start towards
  /// the pulley) closed, so that ore spread off the stream's inner face or thrown off the hood
  /// lands in the spoon and not behind it (docs/geometry.md "Back plate").
  bool back_plate = true;
  /// The back plate stops where it clears the pulley's belt surface by this [m, DER].
  double back_plate_pulley_gap = 0.1;
  /// Called with each part once it is meshed and checked, for a progress line (may be empty).
  std::function<void(const TriMesh& part)> on_part;
};

/// Parts, in this order: hood, spoon (with its lead-in back plate), side_wall_left (z = -w/2,
/// normal +z) and side_wall_right (z = +w/2, normal -z), both the chute's vertical section
/// (side_wall_outline), skirt_left and skirt_right (the same planes, along the receiving belt from
/// the spoon lip), with options.back_plate the back_plate (when there is room for it),
/// receiving_belt, feed_belt, head_pulley (closed). Liner surfaces, side walls and
/// skirts face the stream; belts face up. Throws chute::NoSolution when the design has no
/// discharge, InvalidMesh when a part fails a check (a side wall whose outline is not simple:
/// InvalidMesh("side_wall_left", "outline", ...)).
MeshAssembly mesh_head_chute(const design::HeadChuteDesign& design,
                             const design::HeadChuteInput& input,
                             const HeadChuteMeshOptions& options = {});

/// The chute's vertical section (x-y, clockwise): the top edge above the upper envelope's launch
/// (freeboard), its intersection with the hood's entry tangent, the hood, a front edge from the
/// hood lip to a point above the spoon lip (exit thickness + freeboard along the lip normal), the
/// spoon back to its lead-in start, a back edge tangent to the pulley (radius R_h + t_belt), the
/// pulley's face up to the lower layer's discharge point. Arcs are sampled every `step` [m].
/// The outline is not checked here (mesh_head_chute checks it is simple).
std::vector<design::Point2> side_wall_outline(const design::HeadChuteDesign& design,
                                              const design::HeadChuteInput& input,
                                              const HeadChuteMeshOptions& options, double step);

/// The back plate's end points in x-y (docs/geometry.md "Back plate"): from the spoon's lead-in
/// start along the section's back edge to where it clears the pulley by back_plate_pulley_gap;
/// nothing when the back edge is shorter than that.
std::optional<std::pair<design::Point2, design::Point2>>
back_plate_line(const design::HeadChuteDesign& design, const design::HeadChuteInput& input,
                const HeadChuteMeshOptions& options);

/// The skirt rectangle in x-y: x from the spoon lip - overlap to the lip + length, y from the belt
/// + seal gap to the belt + height (counter-clockwise).
std::vector<design::Point2> skirt_outline(const design::HeadChuteDesign& design,
                                          const design::HeadChuteInput& input,
                                          const HeadChuteMeshOptions& options);

/// The stream envelopes (lower, centroid, upper) sampled at their stations and at `across` z
/// positions in [-w/2, w/2], for MeshDistance::min_clearance.
std::vector<Vec3> sample_envelopes(const design::StreamTrajectories& envelopes, double width,
                                   int across = 5);

} // namespace chute::geometry
