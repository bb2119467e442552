#pragma once
// The only header that names CGAL types (docs/ARCHITECTURE.md, `geometry/`). Included by
// geometry/*.cpp only, never by a public header. CHUTE_CGAL_PMP and CHUTE_CGAL_MESH_2 select the
// heavy parts.

#include "geometry/tri_mesh.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wnull-dereference"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#pragma GCC diagnostic ignored "-Wuseless-cast"
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/version.h>
#if CGAL_VERSION_NR >= 1060000000
#include <CGAL/AABB_traits_3.h>
#endif
// Polygon Mesh Processing, for the translation unit that defines CHUTE_CGAL_PMP (cgal_mesh.cpp).
// Inside the pragmas because flow warnings (-Wnull-dereference) of inlined CGAL code are reported
// in our translation unit, system header or not.
#ifdef CHUTE_CGAL_PMP
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/boost/graph/helpers.h>
#endif
// 2-D constrained Delaunay meshing of planar outlines, for the translation unit that defines
// CHUTE_CGAL_MESH_2 (cgal_polygon.cpp).
#ifdef CHUTE_CGAL_MESH_2
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Polygon_2_algorithms.h>
#endif
#pragma GCC diagnostic pop

#include <vector>

namespace chute::geometry::internal {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;
using Triangle3 = Kernel::Triangle_3;
using Mesh = CGAL::Surface_mesh<Point3>;

using TriangleIterator = std::vector<Triangle3>::const_iterator;
using AabbPrimitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
#if CGAL_VERSION_NR >= 1060000000
using AabbTraits = CGAL::AABB_traits_3<Kernel, AabbPrimitive>;
#else
using AabbTraits = CGAL::AABB_traits<Kernel, AabbPrimitive>;
#endif
using AabbTree = CGAL::AABB_tree<AabbTraits>;

#ifdef CHUTE_CGAL_MESH_2
using Point2 = Kernel::Point_2;
using MeshVertexBase2 = CGAL::Delaunay_mesh_vertex_base_2<Kernel>;
using MeshFaceBase2 = CGAL::Delaunay_mesh_face_base_2<Kernel>;
using Tds2 = CGAL::Triangulation_data_structure_2<MeshVertexBase2, MeshFaceBase2>;
using Cdt2 = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds2>;
using MeshCriteria2 = CGAL::Delaunay_mesh_size_criteria_2<Cdt2>;
#endif

} // namespace chute::geometry::internal
