# dem/wall: particle-wall contact on triangle-mesh and plane walls (docs/dem/mesh-walls.md,
# docs/dem/mesh-walls.md). WallSet holds the walls with precomputed triangle data and the rules that
# count every geometric face, edge or corner once; WallContacts the candidate lists and history.
add_library(chute_dem_wall STATIC
  wall_set.cpp
  triangle_grid.cpp
  wall_contacts.cpp)
target_link_libraries(chute_dem_wall PUBLIC chute_dem_types PRIVATE fmt::fmt)
chute_target_defaults(chute_dem_wall)
