# dem/parallel: the MPI layer of the DEM (issue 7; docs/dem/parallel.md): communicator wrapper,
# weighted RCB decomposition, ghost halo and particle migration with contact history. The only
# folder that includes <mpi.h>; its headers do not, so users need not link MPI themselves.
find_package(MPI REQUIRED COMPONENTS CXX)

add_library(chute_dem_parallel STATIC
  communicator.cpp
  decomposition.cpp
  halo.cpp
  migration.cpp)
target_link_libraries(chute_dem_parallel
  PUBLIC chute_dem_types
  PRIVATE MPI::MPI_CXX fmt::fmt)
chute_target_defaults(chute_dem_parallel)
