#pragma once
// STL writers for geometry::TriMesh, without CGAL: ASCII (what LIGGGHTS' fix mesh/surface reads)
// and binary (80-byte header, float32 little endian). The facet normal is the mesh's own normal
// where it has one per triangle, else the right-hand normal of the corner order.

#include "geometry/tri_mesh.h"

#include <filesystem>
#include <string>

namespace chute::dem {

/// Writes `mesh` as an ASCII STL solid named `solid` (the mesh's part if empty). Coordinates are
/// written with the shortest decimal form that reads back to the same double.
void write_stl_ascii(const std::filesystem::path& file, const geometry::TriMesh& mesh,
                     const std::string& solid = {});

/// Writes `mesh` as a binary STL (coordinates rounded to float).
void write_stl_binary(const std::filesystem::path& file, const geometry::TriMesh& mesh);

/// The unit normal of triangle t of `mesh`: mesh.normals[t] if the mesh carries one per triangle,
/// else (b - a) x (c - a) normalised; zero for a degenerate triangle without a stored normal.
geometry::Vec3 facet_normal(const geometry::TriMesh& mesh, std::size_t t);

} // namespace chute::dem
