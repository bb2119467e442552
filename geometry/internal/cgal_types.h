#pragma once
// The only header that names CGAL types (style-anchors §3.7). Included by geometry/*.cpp only,
// never by a public header.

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

} // namespace chute::geometry::internal
