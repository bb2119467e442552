# chute calibrate's bulk stage end to end, tiny (docs/calibration.md §7-8): example 09's case with
# softer spheres (E = 10 MPa: a ten times longer time step than 100 MPa's, the cell's runs take
# seconds) and a calibration of the particle-particle friction alone in the shear cell against
# LCID 12 %'s lowest Jenike level (2 kPa), 3 design points x 2 packings and 2 confirmation
# packings: 8 runs of a 150-sphere cell; the flow function at the calibrated friction, the cell
# at each of the sample's three Jenike levels with 2 packings (6 runs); then the ceramic pair's wall friction, 3 points and one
# confirmation of the wall shear test, which must run with the calibrated particle-particle
# friction. Checks the exit code, the report and plots, the run caches, the progress lines, the
# calibrated ore-ore interaction in the materials file (inside the box, with its targets), the
# pair's rigs described with that friction, the resume from the caches, and chute verify reading
# the materials file.
include(${CMAKE_CURRENT_LIST_DIR}/example09_base.cmake)
example09_base(SOFT)
file(MAKE_DIRECTORY ${OUT})
set(case ${OUT}/bulk_calibration.yaml)
file(WRITE ${case} "${base}
calibration:
  ore: LCID
  moisture_content: 12 %
  particle_diameter: 10 mm
  design: {levels: 3}
  confirmations: 1
  refinements: 0
  bulk:
    vary: {friction: [0.2 -, 0.9 -]}
    particles: 150
    replicates: 2
  pairs:
  - liner: ceramic
    vary: {friction: [0.3 -, 0.7 -]}
")
calibrate_afresh(${case} ${OUT}/run)
foreach(f calibrate.json calibrate.txt calibrate.html calibrated_dem.yaml
          calibration_runs_LCID_LCID.csv calibration_runs_ceramic.csv
          calibration_bulk_yield_locus.svg calibration_bulk_flow_function.svg
          calibration_runs_LCID_flow_function.csv
          calibration_bulk_pre_shear_friction.svg)
  if(NOT EXISTS ${OUT}/run/${f})
    message(FATAL_ERROR "missing output ${OUT}/run/${f}")
  endif()
endforeach()
# 3 points x 2 packings, then max(confirmations 1, replicates 2) = 2 confirmation runs; the
# pair's 3 points and 1 confirmation after them (3 runs when the confirmation falls on a design
# point: a bound of the box, answered from the cache).
string(REGEX MATCHALL "calibrate LCID on LCID \\(bulk\\): rig run [0-9]+ of" bulk_runs "${err}")
string(REGEX MATCHALL "calibrate LCID on ceramic: rig run [0-9]+ of" pair_runs "${err}")
list(LENGTH bulk_runs bulk_count)
list(LENGTH pair_runs pair_count)
string(FIND "${err}" "calibrate LCID on ceramic" first_pair)
string(FIND "${err}" "calibrate LCID on LCID (bulk): rig run 8 of" last_bulk)
if(NOT bulk_count EQUAL 8 OR pair_count LESS 3 OR pair_count GREATER 4 OR last_bulk EQUAL -1
   OR first_pair LESS last_bulk)
  message(FATAL_ERROR "expected 8 bulk then 4 pair rig runs, got ${bulk_count} and "
                      "${pair_count}:\n${err}")
endif()
file(READ ${OUT}/run/calibrate.json json)
string(JSON pair GET "${json}" tables parameters rows 0 liner)
string(JSON mu GET "${json}" tables parameters rows 0 calibrated value)
string(JSON key GET "${json}" tables parameters rows 0 key)
string(JSON scatter GET "${json}" tables surfaces rows 0 replicate_scatter value)
string(JSON target GET "${json}" tables targets rows 0 target)
if(NOT pair STREQUAL "bulk" OR NOT key STREQUAL "dem.interactions[LCID,LCID].friction"
   OR mu LESS 0.2 OR mu GREATER 0.9 OR NOT target MATCHES "pre-shear")
  message(FATAL_ERROR "the report's bulk rows: pair '${pair}', key '${key}', friction ${mu}, "
                      "first target '${target}'")
endif()
# The materials file: the ore-ore interaction at the calibrated friction, the targets it met.
file(READ ${OUT}/run/calibrated_dem.yaml materials)
string(REGEX MATCH "between: \\[LCID, LCID\\], restitution: [^,]*, friction: ([0-9.e-]+) -"
       line "${materials}")
set(written ${CMAKE_MATCH_1})
if(line STREQUAL "" OR NOT materials MATCHES "name: 'LCID 12 % pre-shear at 2.01 kPa'"
   OR NOT materials MATCHES "bulk density', measured: 2190 kg/m\\^3")
  message(FATAL_ERROR "the materials file lacks the calibrated LCID-LCID pair or its "
                      "targets:\n${materials}")
endif()
# The file's value lies inside the box.
if(written LESS 0.2 OR written GREATER 0.9)
  message(FATAL_ERROR "written friction ${written} is outside the box")
endif()
# The pair's wall shear test ran with the calibrated particle-particle friction: its cache's rig
# line describes the materials it ran with (pp ... mu <value>, the shortest exact decimal).
file(STRINGS ${OUT}/run/calibration_runs_ceramic.csv rig_line REGEX "^# rigs: ")
string(REGEX MATCH "; pp e [^ ]+ mu ([^ ]+) " pp "${rig_line}")
set(pair_pp ${CMAKE_MATCH_1})
if(pair_pp EQUAL 0.6 OR NOT pair_pp EQUAL mu)
  message(FATAL_ERROR "the pair ran with mu_pp ${pair_pp}, not the calibrated ${mu}:\n${rig_line}")
endif()
message(STATUS "bulk: friction ${mu} (file ${written}), pre-shear angle scatter between packings ${scatter} rad")
# The flow function: one row per Jenike level of LCID 12 % (2.01, 4.99, 9.92 kPa), 2 packings
# each after the bulk stage and before the pair, the lab's σ_1 above its pre-shear stress, the
# first level marked as the calibrated one.
string(REGEX MATCHALL "calibrate LCID on LCID \\(flow function\\): rig run [0-9]+ of" ff_runs
       "${err}")
list(LENGTH ff_runs ff_count)
string(FIND "${err}" "calibrate LCID on LCID (flow function): rig run 6 of" last_ff)
string(JSON ff_rows LENGTH "${json}" tables flow_function rows)
string(JSON ff_sigma_p GET "${json}" tables flow_function rows 2 pre_shear_stress value)
string(JSON ff_sigma_1 GET "${json}" tables flow_function rows 2 lab_sigma_1 value)
string(JSON ff_calibrated GET "${json}" tables flow_function rows 0 calibrated)
if(NOT ff_count EQUAL 6 OR last_ff EQUAL -1 OR first_pair LESS last_ff OR NOT ff_rows EQUAL 3
   OR NOT ff_sigma_1 GREATER ff_sigma_p OR NOT ff_calibrated STREQUAL "yes")
  message(FATAL_ERROR "the flow function: ${ff_count} runs, ${ff_rows} rows, level 3 sigma_P "
                      "${ff_sigma_p} sigma_1 ${ff_sigma_1}, first row '${ff_calibrated}':\n${err}")
endif()
# Resumed: every point from the cache, no rig runs, the same answer.
execute_process(COMMAND ${CHUTE} calibrate ${case} -o ${OUT}/run RESULT_VARIABLE rc2
                OUTPUT_VARIABLE out2 ERROR_VARIABLE err2)
file(READ ${OUT}/run/calibrated_dem.yaml materials2)
if(NOT rc2 EQUAL rc OR err2 MATCHES "rig run" OR NOT materials2 STREQUAL materials)
  message(FATAL_ERROR "the second run re-ran rigs or changed the answer (exit ${rc2}):\n${err2}")
endif()
# Example 05 with these materials: chute verify reads the bulk targets (deg, kg/m^3) beside the
# pair's (the set-up only).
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
  message(FATAL_ERROR "chute verify with the bulk-calibrated materials: exit ${rc3}\n${err3}")
endif()
message(STATUS "ok: the bulk stage, its materials, the resume and verify's reading of them")
