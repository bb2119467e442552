# calibration/: the DEM calibration layer above the rigs (docs/calibration.md §5, issue 21): the
# design of experiments over contact parameters, the calibration matrix, quadratic response
# surfaces (Eigen), the inverse against measured targets (NLopt SLSQP) and confirmation runs.
# Data flows one way: dem/rigs -> calibration. The evaluation of a point is a callable, so the
# layer itself does not run DEM; chute_dem_rigs is linked for the rig wrappers that will.
add_library(chute_calibration STATIC
  parameters.cpp
  design_of_experiments.cpp
  response_surface.cpp
  inverse.cpp
  calibration.cpp
  dem_rigs.cpp
  lab_targets.cpp
  wall_pair.cpp
  bulk_stage.cpp
  draw_down_stage.cpp
  shear_cell_fit.cpp)
find_package(PkgConfig REQUIRED)
pkg_check_modules(NLOPT_CXX REQUIRED IMPORTED_TARGET nlopt_cxx)
target_link_libraries(chute_calibration
  PUBLIC chute_core chute_dem_rigs chute_design Eigen3::Eigen
  PRIVATE fmt::fmt PkgConfig::NLOPT_CXX)
chute_target_defaults(chute_calibration)
