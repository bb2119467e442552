#pragma once
// The 3-D surfaces of a designed head chute (design/head_chute/head_chute.h): each 2-D outline
// extruded across the chute width z in [-w/2, w/2], remeshed and checked (docs/geometry.md).

#include "design/head_chute/head_chute.h"
#include "geometry/mesh.h"
#include "geometry/tri_mesh.h"

#include <string>
#include <vector>

namespace chute::geometry {

struct HeadChuteMeshOptions {
  double target_edge_length = 0.05; ///< [m]; the caller ties it to particle size (2 d50)
  int remesh_iterations = 3;
  double flat_angle = 1e-3;           ///< active-flag threshold [rad]
  double feed_belt_length = 2.0;      ///< of flat feed belt behind the pulley [m]
  double receiving_belt_margin = 1.0; ///< receiving belt beyond the loading zone each way [m]
  std::string belt_liner = "belt";    ///< liner of the belts and the pulley lagging
  std::string side_wall_liner;        ///< empty: the chute liner
  /// Max edge length allowed after remeshing, relative to the target (a check).
  double max_edge_factor = 3.0;
};

/// Parts, in this order: hood, spoon (with its lead-in back plate), side_wall_left (z = -w/2,
/// normal +z) and side_wall_right (z = +w/2, normal -z), both the rectangle covering the hood and
/// spoon outlines, receiving_belt, feed_belt, head_pulley
/// (closed). Liner surfaces face the stream; belts face up. Throws chute::NoSolution when the
/// design has no discharge, InvalidMesh when a part fails a check.
MeshAssembly mesh_head_chute(const design::HeadChuteDesign& design,
                             const design::HeadChuteInput& input,
                             const HeadChuteMeshOptions& options = {});

/// The stream envelopes (lower, centroid, upper) sampled at their stations and at `across` z
/// positions in [-w/2, w/2], for MeshDistance::min_clearance.
std::vector<Vec3> sample_envelopes(const design::StreamTrajectories& envelopes, double width,
                                   int across = 5);

} // namespace chute::geometry
