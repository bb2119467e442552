# chute calibrate's draw-down stage end to end, small (docs/calibration.md §7-8): example 09's case
# with softer spheres (E = 10 MPa) and the particle-particle rolling friction calibrated in the
# slot-discharge rig against a lab draw-down test (B = 60 mm, W = 20 kg/s through L = 0.5 m,
# ε_D = 38°), 3 design points x 1 packing and 1 confirmation: 4 runs of 1100 spheres of 10 mm
# (the slot is 6 diameters, the rig's least). Checks the exit code, the report's draw-down rows
# and table (C of the lab test by hand), the plots, the run cache, the progress lines, the
# calibrated ore-ore interaction and the targets in the materials file, the resume from the
# cache, and chute verify reading the materials file (the coefficient's "-" unit).
include(${CMAKE_CURRENT_LIST_DIR}/example09_base.cmake)
example09_base(SOFT)
file(MAKE_DIRECTORY ${OUT})
set(case ${OUT}/draw_down_calibration.yaml)
file(WRITE ${case} "${base}
calibration:
  ore: LCID
  moisture_content: 12 %
  particle_diameter: 10 mm
  design: {levels: 3}
  confirmations: 1
  refinements: 0
  draw_down:
    vary: {rolling_friction: [0.1 -, 0.5 -]}
    slot_width: 60 mm
    mass_flow: 20 kg/s
    slot_length: 0.5 m
    drained_angle: 38 deg
    replicates: 1
")
calibrate_afresh(${case} ${OUT}/run)
foreach(f calibrate.json calibrate.txt calibrate.html calibrated_dem.yaml
          calibration_runs_LCID_draw_down.csv
          calibration_draw_down_flow_coefficient_rolling_friction.svg
          calibration_draw_down_drained_angle_rolling_friction.svg)
  if(NOT EXISTS ${OUT}/run/${f})
    message(FATAL_ERROR "missing output ${OUT}/run/${f}")
  endif()
endforeach()
# 3 points x 1 packing, then 1 confirmation (none when it falls on a design point).
string(REGEX MATCHALL "calibrate LCID draw-down: rig run [0-9]+ of" runs "${err}")
list(LENGTH runs run_count)
if(run_count LESS 3 OR run_count GREATER 4)
  message(FATAL_ERROR "expected 3 or 4 draw-down rig runs, got ${run_count}:\n${err}")
endif()
file(READ ${OUT}/run/calibrate.json json)
string(JSON stage GET "${json}" tables parameters rows 0 liner)
string(JSON mu_r GET "${json}" tables parameters rows 0 calibrated value)
string(JSON key GET "${json}" tables parameters rows 0 key)
string(JSON target GET "${json}" tables targets rows 0 target)
string(JSON angle_target GET "${json}" tables targets rows 1 measured value)
# C of the lab test by hand: 20 / (2190 · √9.81 · (0.5 − 1.5 · 0.0025) · (0.06 − 1.5 · 0.0025)^1.5)
# = 20 / 45.4112 = 0.44042.
string(JSON c_lab GET "${json}" tables draw_down rows 0 lab_flow_coefficient value)
string(JSON ratio GET "${json}" tables draw_down rows 0 slot_diameters value)
if(NOT stage STREQUAL "draw-down" OR NOT key STREQUAL "dem.interactions[LCID,LCID].rolling_friction"
   OR mu_r LESS 0.1 OR mu_r GREATER 0.5 OR NOT target MATCHES "flow coefficient"
   OR c_lab LESS 0.4403 OR c_lab GREATER 0.4405 OR NOT ratio EQUAL 6)
  message(FATAL_ERROR "the report's draw-down rows: stage '${stage}', key '${key}', mu_r ${mu_r}, "
                      "first target '${target}', C lab ${c_lab}, B/d ${ratio}")
endif()
# The drained angle target in the JSON is in rad: 38° = 0.66323 rad.
if(angle_target LESS 0.6632 OR angle_target GREATER 0.6633)
  message(FATAL_ERROR "the drained angle target is ${angle_target} rad, expected 0.66323")
endif()
file(READ ${OUT}/run/calibrated_dem.yaml materials)
string(REGEX MATCH "between: \\[LCID, LCID\\], restitution: [^,]*, friction: 0.6 -, rolling_friction: ([0-9.e-]+) -"
       line "${materials}")
set(written ${CMAKE_MATCH_1})
if(line STREQUAL "" OR written LESS 0.1 OR written GREATER 0.5
   OR NOT materials MATCHES "draw-down flow coefficient C \\(B = 60 mm\\)', measured: 0.44042 -"
   OR NOT materials MATCHES "drained angle \\(B = 60 mm\\)', measured: 38 deg")
  message(FATAL_ERROR "the materials file lacks the calibrated LCID-LCID rolling friction or the "
                      "draw-down targets:\n${materials}")
endif()
# The rig's W turned into C at the DEM's spheres: at μ_r,pp = 0.1 the rig's own test (§4a, 6 mm
# spheres, μ_r 0.1) measured C = 0.80-0.88 at k = 1.5, within ±25 % of Beverloo's 1.03; the
# same band here, at 10 mm spheres and ρ_p = 4000 kg/m³, checks the conversion (without the
# annulus C would read (4.5/6)^1.5 = 0.65 times as much, without ρ_b 2000 times as much).
file(STRINGS ${OUT}/run/calibration_runs_LCID_draw_down.csv low_point REGEX "^0\\.1,0,")
string(REPLACE "," ";" low_point "${low_point}")
list(GET low_point 2 c_low)
if(c_low LESS 0.77 OR c_low GREATER 1.29)
  message(FATAL_ERROR "C at mu_r 0.1 = ${c_low}, outside Beverloo's 1.03 +/- 25 %")
endif()
message(STATUS "draw-down: rolling friction ${mu_r} (file ${written}), C at mu_r 0.1 ${c_low}, "
               "exit ${rc}")
# Resumed: every point from the cache, no rig runs, the same answer.
execute_process(COMMAND ${CHUTE} calibrate ${case} -o ${OUT}/run RESULT_VARIABLE rc2
                OUTPUT_VARIABLE out2 ERROR_VARIABLE err2)
file(READ ${OUT}/run/calibrated_dem.yaml materials2)
if(NOT rc2 EQUAL rc OR err2 MATCHES "rig run" OR NOT materials2 STREQUAL materials)
  message(FATAL_ERROR "the second run re-ran rigs or changed the answer (exit ${rc2}):\n${err2}")
endif()
# Example 05 with these materials: chute verify reads the draw-down targets (-, deg).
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
  message(FATAL_ERROR "chute verify with the draw-down-calibrated materials: exit ${rc3}\n${err3}")
endif()
message(STATUS "ok: the draw-down stage, its materials, the resume and verify's reading of them")
