# tests/calibration: the calibration layer (docs/calibration.md §5) against closed forms (exact
# and noisy quadratics, synthetic targets from a known parameter set, unreachable targets, refused
# plans, the resumable cache) and one small real calibration of the tilting coupon.
set(CHUTE_TEST_LIBS chute_calibration)
chute_add_test_executable(test_calibration
  test_response_surface.cpp
  test_inverse.cpp
  test_calibration_driver.cpp
  test_coupon_calibration.cpp
  test_lab_targets.cpp
  test_bulk_stage.cpp
  test_draw_down_stage.cpp)
