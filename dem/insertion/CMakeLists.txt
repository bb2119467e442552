# dem/insertion: set-up code that runs before and between time steps, not in the force pass: size
# distributions, loose random packs, mass-rate streams through a rectangle and the time-step choice
# (docs/dem/insertion-and-time-step.md).
add_library(chute_dem_insertion STATIC
  size_distribution.cpp
  pack.cpp
  stream.cpp
  time_step.cpp)
target_link_libraries(chute_dem_insertion PUBLIC chute_dem_types PRIVATE fmt::fmt)
chute_target_defaults(chute_dem_insertion)
