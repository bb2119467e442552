# tests/dem/rigs: the calibration rigs against their oracles (docs/calibration.md). Each case is a
# small DEM run (a few hundred spheres, seconds in Release).
set(CHUTE_TEST_LIBS chute_dem_rigs)
chute_add_test_executable(test_dem_rigs
  test_tilting_coupon.cpp
  test_residual_mass.cpp
  test_angle_of_repose.cpp
  test_slot_discharge.cpp
  test_wall_shear.cpp
  test_sliding_layer.cpp
  test_shear_cell.cpp)
# The shear cell's points meet the IYL fit of `chute material` through calibration/shear_cell_fit.h.
target_link_libraries(test_dem_rigs PRIVATE chute_calibration)
