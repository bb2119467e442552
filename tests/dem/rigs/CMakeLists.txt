# tests/dem/rigs: the calibration rigs against their oracles (docs/calibration.md). Each case is a
# small DEM run (a few hundred spheres, seconds in Release).
set(CHUTE_TEST_LIBS chute_dem_rigs)
chute_add_test_executable(test_dem_rigs
  test_tilting_coupon.cpp
  test_residual_mass.cpp
  test_angle_of_repose.cpp
  test_wall_shear.cpp)
