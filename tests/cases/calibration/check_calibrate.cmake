# chute calibrate end to end on a small calibration (one pair, the wall friction only, a 3-point
# design and one confirmation: 4 runs of the wall shear test, then 2 of the sliding layer for the
# calibrated pair in flow): exit 0 or 3 with the report, the plots,
# the run cache and the materials file; a second run answers every point from the cache; the
# materials file, included as example 05's dem.materials, is read by chute verify; spheres not
# at the ore's particle_density are warned of. The friction box [0.1, 0.5] keeps the solution inside
# it for example 09's DMT wall pair (at a bound the confirmation repeats a cached design point).
include(${CMAKE_CURRENT_LIST_DIR}/example09_base.cmake)
example09_base()
file(MAKE_DIRECTORY ${OUT})
set(case ${OUT}/small_calibration.yaml)
set(small_case "${base}
calibration:
  ore: LCID
  moisture_content: 12 %
  particle_diameter: 10 mm
  design: {levels: 3}
  confirmations: 1
  refinements: 0
  pairs:
  - liner: ceramic
    vary: {friction: [0.1 -, 0.5 -]}
")
file(WRITE ${case} "${small_case}")
calibrate_afresh(${case} ${OUT}/run)
foreach(f calibrate.json calibrate.txt calibrate.html calibrated_dem.yaml
          calibration_runs_ceramic.csv calibration_ceramic_wall_friction_1kPa_friction.svg
          calibration_runs_ceramic_in_flow.csv)
  if(NOT EXISTS ${OUT}/run/${f})
    message(FATAL_ERROR "missing output ${OUT}/run/${f}")
  endif()
endforeach()
string(REGEX MATCHALL "rig run [0-9]+ of" runs "${err}")
list(LENGTH runs run_count)
# 3 design points and a confirmation, then the calibrated pair in flow at the 2 normal stresses.
if(NOT run_count EQUAL 6)
  message(FATAL_ERROR "expected 6 rig runs with progress lines, got ${run_count}:\n${err}")
endif()
string(REGEX MATCHALL "LCID on ceramic \\(in flow\\): rig run [0-9]+ of" flow_runs "${err}")
list(LENGTH flow_runs flow_count)
if(NOT flow_count EQUAL 2)
  message(FATAL_ERROR "expected the pair in flow at 2 stresses, got ${flow_count}:\n${err}")
endif()
file(READ ${OUT}/run/calibrated_dem.yaml materials)
if(NOT materials MATCHES "provenance: calibrated" OR NOT materials MATCHES "between: \\[LCID, ceramic\\]")
  message(FATAL_ERROR "the materials file lacks its provenance or the pair:\n${materials}")
endif()
file(READ ${OUT}/run/calibrate.json json)
string(JSON n_flow ERROR_VARIABLE e LENGTH "${json}" tables wall_pairs_in_flow rows)
if(e OR NOT n_flow EQUAL 2)
  message(FATAL_ERROR "the pairs-in-flow table has ${n_flow} rows (expected 2) ${e}")
endif()
string(JSON status GET "${json}" tables targets rows 0 status)
string(JSON mu GET "${json}" tables parameters rows 0 calibrated)
message(STATUS "first target ${status}; calibrated friction ${mu}")
# Resumed: every point from the cache, no rig runs.
execute_process(COMMAND ${CHUTE} calibrate ${case} -o ${OUT}/run RESULT_VARIABLE rc2
                OUTPUT_VARIABLE out2 ERROR_VARIABLE err2)
if(NOT rc2 EQUAL rc OR err2 MATCHES "rig run")
  message(FATAL_ERROR "the second run re-ran rigs (exit ${rc2}):\n${err2}")
endif()
# One rig run at a time gives the same calibrated values as one per core.
string(REPLACE "  refinements: 0\n" "  refinements: 0\n  threads: 1\n" serial_case "${small_case}")
file(WRITE ${OUT}/serial_calibration.yaml "${serial_case}")
file(REMOVE_RECURSE ${OUT}/serial)
execute_process(COMMAND ${CHUTE} calibrate ${OUT}/serial_calibration.yaml -o ${OUT}/serial
                RESULT_VARIABLE rc4 OUTPUT_VARIABLE out4 ERROR_VARIABLE err4)
file(STRINGS ${OUT}/run/calibrated_dem.yaml parallel_pair REGEX "between: \\[LCID, ceramic\\]")
file(STRINGS ${OUT}/serial/calibrated_dem.yaml serial_pair REGEX "between: \\[LCID, ceramic\\]")
if(NOT rc4 EQUAL rc OR NOT parallel_pair STREQUAL serial_pair OR parallel_pair STREQUAL "")
  message(FATAL_ERROR "threads: 1 gives another answer (exit ${rc4}):\n${parallel_pair}\n${serial_pair}")
endif()
# The spheres' density against the ore's particle_density (docs/calibration.md §8): no warning
# for example 09's 4000 kg/m^3 (lcid.yaml's 4.00 t/m^3); with 3500 kg/m^3 a warning naming both.
file(READ ${OUT}/run/calibrate.txt report)
if(report MATCHES "particle_density")
  message(FATAL_ERROR "a density warning for the ore's own density:\n${report}")
endif()
string(REPLACE "density: 4000 kg/m^3}" "density: 3500 kg/m^3}" light_case "${small_case}")
if(light_case STREQUAL small_case)
  message(FATAL_ERROR "example 09's LCID species is not 4000 kg/m^3")
endif()
file(WRITE ${OUT}/light_calibration.yaml "${light_case}")
file(REMOVE_RECURSE ${OUT}/light)
execute_process(COMMAND ${CHUTE} calibrate ${OUT}/light_calibration.yaml -o ${OUT}/light
                RESULT_VARIABLE rc5 OUTPUT_VARIABLE out5 ERROR_VARIABLE err5)
file(READ ${OUT}/light/calibrate.txt light_report)
set(expected "dem\\.species\\[LCID\\]\\.density = 3500 kg/m\\^3 is not the ore's ")
string(APPEND expected "particle_density of 4000 kg/m\\^3")
if(NOT (rc5 EQUAL 0 OR rc5 EQUAL 3) OR NOT light_report MATCHES "${expected}")
  message(FATAL_ERROR "no density warning for 3500 kg/m^3 spheres (exit ${rc5}):\n${light_report}")
endif()
# Example 05 with the calibrated materials: chute verify reads them (the set-up only).
file(READ ${EXAMPLE05} e05)
get_filename_component(e05_dir ${EXAMPLE05} DIRECTORY)
string(REPLACE "{include: ../" "{include: ${e05_dir}/../" e05 "${e05}")
string(REGEX REPLACE "materials: {include: [^}]*}" "materials: {include: ${OUT}/run/calibrated_dem.yaml}"
       e05 "${e05}")
file(WRITE ${OUT}/verify_case.yaml "${e05}")
file(REMOVE_RECURSE ${OUT}/liggghts)
execute_process(COMMAND ${CHUTE} verify ${OUT}/verify_case.yaml --export-liggghts ${OUT}/liggghts
                RESULT_VARIABLE rc3 OUTPUT_VARIABLE out3 ERROR_VARIABLE err3)
if(NOT rc3 EQUAL 0)
  message(FATAL_ERROR "chute verify with the calibrated materials: exit ${rc3}\n${err3}")
endif()
message(STATUS "ok: calibrate, resume and verify's reading of the materials")
