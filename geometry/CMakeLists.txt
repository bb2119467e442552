# geometry/ turns a designed head chute into triangle meshes with CGAL (issue 5; docs/geometry.md).
# Its plain value types are header-only in chute_geometry_types so that dem/ never compiles CGAL.
# CGAL is PRIVATE to chute_geometry and included by cgal_mesh.cpp, cgal_polygon.cpp and
# cgal_query.cpp (through internal/cgal_types.h) and by mesh_io.cpp (CGAL's OFF writer only).
find_package(CGAL REQUIRED)

add_library(chute_geometry_types INTERFACE)
target_link_libraries(chute_geometry_types INTERFACE chute_core)

add_library(chute_geometry
  mesh.cpp
  mesh_io.cpp
  mesh_read.cpp
  liner_regions.cpp
  head_chute_mesh.cpp
  rock_box_mesh.cpp
  cgal_mesh.cpp
  cgal_polygon.cpp
  cgal_query.cpp)
target_link_libraries(chute_geometry
  PUBLIC chute_geometry_types chute_design
  PRIVATE CGAL::CGAL fmt::fmt)
chute_target_defaults(chute_geometry)
