# Example 05 designed for LCID at 8 % (design.moisture_content, the only change), the sample with
# residual-mass tests on ceramic: `chute design` must take tau_wa calibrated from them, as
# `chute liner-angle` does (docs/models.md §2.10), and so give the same liner-study angle for the
# sample on the design's liner, to the bit.
include(${CMAKE_CURRENT_LIST_DIR}/example_copy.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/../liner_angle_row.cmake)
example_copy("design: {ore: LCID, liner: ceramic,"
             "design: {ore: LCID, liner: ceramic, moisture_content: 8 %,")
string(FIND "${out}" "calibrated from the residual-mass tests of LCID on ceramic" at)
if(at LESS 0)
  message(FATAL_ERROR "chute design does not take the residual-mass tests' tau_wa:\n${out}")
endif()
execute_process(COMMAND ${CHUTE} design ${OUT}/case.yaml --json OUTPUT_VARIABLE design_json)
execute_process(COMMAND ${CHUTE} liner-angle ${OUT}/case.yaml --json RESULT_VARIABLE rc_la
                OUTPUT_VARIABLE la)
if(NOT rc_la EQUAL 0)
  message(FATAL_ERROR "chute liner-angle: exit code ${rc_la}")
endif()
set(design_angle "")
string(JSON n LENGTH "${design_json}" tables summary rows)
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  string(JSON symbol ERROR_VARIABLE no_symbol GET "${design_json}" tables summary rows ${i} symbol)
  if(symbol STREQUAL "beta_crit")
    string(JSON design_angle GET "${design_json}" tables summary rows ${i} value)
  endif()
endforeach()
liner_angle_row("${la}" LCID ceramic 0.0799 0.0801)
set(study_angle "${row_angle}")
if(design_angle STREQUAL "" OR NOT design_angle STREQUAL study_angle)
  message(FATAL_ERROR "the design's liner-study angle '${design_angle}' is not chute liner-angle's "
                      "'${study_angle}' for LCID 8 % on ceramic")
endif()
message(STATUS "design and liner-angle: ${design_angle} rad")
