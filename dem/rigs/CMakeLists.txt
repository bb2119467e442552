# dem/rigs: virtual calibration test rigs (docs/calibration.md). Each rig is a set-up builder (a
# plain SimulationSetup from a plain, validated rig struct in SI) plus its measurement on the
# running Simulation. They depend on the solver and the geometry value types only: the calibration
# layer above (experiments, response surfaces, the inverse) and the CLI use them, not the reverse.
add_library(chute_dem_rigs STATIC
  rig_common.cpp
  tilting_coupon.cpp
  residual_mass.cpp
  angle_of_repose.cpp
  slot_discharge.cpp
  wall_shear.cpp
  sliding_layer.cpp
  shear_cell.cpp)
target_link_libraries(chute_dem_rigs PUBLIC chute_dem chute_geometry_types PRIVATE chute_dem_insertion fmt::fmt)
chute_target_defaults(chute_dem_rigs)
