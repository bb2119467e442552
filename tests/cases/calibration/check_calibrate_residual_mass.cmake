# chute calibrate with a residual-mass test (docs/calibration.md §3, "Beside the design"): LCID at
# 8 % on ceramic, the particle-wall restitution varied over a 3-point design, one confirmation.
# The plate rig runs at the test's five angles beside the wall shear test; the report gives the
# residual_mass table (test, DEM, layers, against the design's angle), its plot, and a line with
# the design's critical liner angle, which must be the one chute liner-angle gives for the same
# case, and the test's one-layer angle, which must be the hand value: rho_b d50 = 2130 kg/m^3 x
# 2.5 mm = 5.325 kg/m^2 is crossed between 45 deg (6.2 kg/m^2) and 55 deg (3.1 kg/m^2), at
# 45 + 10 (6.2 - 5.325) / (6.2 - 3.1) = 47.8 deg. The wall yield locus plot holds the lab's wall
# shear points and the DEM's. Without a liner_angle section the report warns
# that the plot has no design beside it.
include(${CMAKE_CURRENT_LIST_DIR}/example09_base.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/../liner_angle_row.cmake)
example09_base(SOFT)
file(MAKE_DIRECTORY ${OUT})
set(calibration "calibration:
  ore: LCID
  moisture_content: 8 %
  particle_diameter: 10 mm
  design: {levels: 3}
  confirmations: 1
  refinements: 0
  pairs:
  - liner: ceramic
    vary: {restitution: [0.1 -, 0.5 -]}
")
set(case ${OUT}/residual_mass.yaml)
file(WRITE ${case} "${base}
liner_angle: {impact_velocity: 3.0 m/s, agglomerate_size: 6 mm, stream_thickness: 50 mm}
${calibration}")
calibrate_afresh(${case} ${OUT}/run)
if(NOT EXISTS ${OUT}/run/calibration_ceramic_residual_mass.svg)
  message(FATAL_ERROR "no residual-mass plot")
endif()
file(READ ${OUT}/run/calibration_ceramic_residual_mass.svg svg)
if(NOT svg MATCHES "critical liner" OR NOT svg MATCHES "one particle layer")
  message(FATAL_ERROR "the residual-mass plot lacks the design's angle or the one-layer line")
endif()
# The wall yield locus: the lab's 8 shear points (two tests on ceramic) and the DEM's.
file(READ ${OUT}/run/calibration_ceramic_wall_yield_locus.svg wyl)
if(NOT wyl MATCHES "wall shear tests \\(lab\\)" OR NOT wyl MATCHES "DEM wall shear test")
  message(FATAL_ERROR "the wall yield locus plot lacks the lab's or the DEM's points")
endif()
file(READ ${OUT}/run/calibrate.json json)
string(JSON rows ERROR_VARIABLE e LENGTH "${json}" tables residual_mass_ceramic rows)
if(e OR NOT rows EQUAL 5)
  message(FATAL_ERROR "the residual_mass_ceramic table has ${rows} rows (expected 5) ${e}")
endif()
string(JSON layers GET "${json}" tables residual_mass_ceramic rows 0 test_layers value)
# 6.2 kg/m^2 over 5.325 kg/m^2.
if(layers LESS 1.164 OR layers GREATER 1.165)
  message(FATAL_ERROR "the test's layers at 45 deg read ${layers} (expected 1.1643)")
endif()
set(beside tables design_beside_residual_mass_ceramic rows 0)
string(JSON one_layer GET "${json}" ${beside} one_layer value)
string(JSON test_angle GET "${json}" ${beside} test_angle value)
string(JSON test_status GET "${json}" ${beside} test_status)
# 5.325 kg/m^2; 47.82 deg = 0.83462 rad.
if(one_layer LESS 5.3249 OR one_layer GREATER 5.3251 OR test_angle LESS 0.8345
   OR test_angle GREATER 0.8347 OR NOT test_status STREQUAL "interpolated")
  message(FATAL_ERROR "the test's one-layer angle is ${test_angle} rad (${test_status}) at "
                      "${one_layer} kg/m^2 (expected 0.8346 rad at 5.325 kg/m^2)")
endif()
# The design's angle: chute liner-angle's for LCID 8 % on ceramic, to the bit.
execute_process(COMMAND ${CHUTE} liner-angle ${case} --json RESULT_VARIABLE rc_la
                OUTPUT_VARIABLE la ERROR_VARIABLE err_la)
if(NOT rc_la EQUAL 0)
  message(FATAL_ERROR "chute liner-angle on the same case: exit ${rc_la}\n${err_la}")
endif()
liner_angle_row("${la}" LCID ceramic 0.0799 0.0801)
string(JSON design_angle GET "${json}" ${beside} critical_angle value)
string(JSON design_kind GET "${json}" ${beside} kind)
string(JSON design_governs GET "${json}" ${beside} governs)
if(NOT design_angle STREQUAL row_angle OR NOT design_kind STREQUAL row_kind
   OR NOT design_governs STREQUAL row_governs)
  message(FATAL_ERROR "calibrate's design angle ${design_angle} rad (${design_kind}, "
                      "${design_governs}) is not chute liner-angle's ${row_angle} (${row_kind}, "
                      "${row_governs})")
endif()
message(STATUS "the design's ${row_kind} angle ${row_angle} rad (${row_governs}) in both commands")
# Without a liner_angle section: a warning, and still the table and plot.
file(WRITE ${OUT}/no_liner_angle.yaml "${base}
${calibration}")
execute_process(COMMAND ${CHUTE} calibrate ${OUT}/no_liner_angle.yaml -o ${OUT}/run
                RESULT_VARIABLE rc2 OUTPUT_VARIABLE out2 ERROR_VARIABLE err2)
file(READ ${OUT}/run/calibrate.txt report2)
if(NOT (rc2 EQUAL rc) OR NOT report2 MATCHES "has no design beside it: the case has no liner_angle")
  message(FATAL_ERROR "no warning without liner_angle (exit ${rc2}):\n${report2}")
endif()
