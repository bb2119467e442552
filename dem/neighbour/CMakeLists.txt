# dem/neighbour: linked cells and the Verlet pair list with a skin; contact history is carried
# across rebuilds by global id (docs/dem/neighbour-search.md). Tested without physics.
add_library(chute_dem_neighbour STATIC
  linked_cells.cpp
  pair_list.cpp)
target_link_libraries(chute_dem_neighbour PUBLIC chute_dem_types)
chute_target_defaults(chute_dem_neighbour)
