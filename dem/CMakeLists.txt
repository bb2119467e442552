# dem/: the DEM solver (issue 6; docs/ARCHITECTURE.md "dem/", docs/models.md §6). Physics sees
# local particles and ghosts in structure-of-arrays and never calls MPI (issue 7 adds
# dem/parallel/). Each sub-folder is one library with one job:
#   contact/   contact laws (header-only slot models, composed at compile time, picked at run time)
#   neighbour/ linked cells, Verlet pair list with a skin, contact history kept across rebuilds
#   wall/      triangle-mesh walls: sphere-triangle contact by face, edge or corner, active flags
#   io/        VTK (.vtu/.pvd/.vtp) and CSV output, the LIGGGHTS export
#   rigs/      virtual calibration rigs on top of the solver (docs/calibration.md)
#   (this folder) time integration, insertion, the force pass and the simulation loop
add_library(chute_dem_types INTERFACE)
target_link_libraries(chute_dem_types INTERFACE chute_core chute_geometry_types)

add_subdirectory(contact)
add_subdirectory(neighbour)
add_subdirectory(wall)
add_subdirectory(io)
add_subdirectory(insertion)
add_subdirectory(parallel)

add_library(chute_dem simulation.cpp checkpoint.cpp run.cpp)
target_link_libraries(chute_dem
  PUBLIC chute_dem_types chute_dem_contact chute_dem_io
  PRIVATE chute_dem_neighbour chute_dem_wall chute_dem_insertion chute_dem_parallel fmt::fmt)
chute_target_defaults(chute_dem)
# The batched pair pass (force_pass.h) computes both outcomes of each of the law's choices and
# selects one; under the default -ftrapping-math GCC may not execute a floating-point operation
# that the scalar code would have skipped, so it would keep the branches and not vectorise. The
# flag changes no result: no code of ours enables or reads floating-point exceptions.
# PUBLIC: whatever includes force_pass.h (the force-pass tests) compiles the same pass.
target_compile_options(chute_dem PUBLIC -fno-trapping-math)

add_subdirectory(rigs) # uses chute_dem
