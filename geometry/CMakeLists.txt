# geometry/ turns a design's ChuteProfile into triangle meshes with CGAL (issue 5). Its plain value
# types are header-only in chute_geometry_types so that dem/ never compiles CGAL. Nothing is built
# here yet: the module arrives with the geometry issue.
