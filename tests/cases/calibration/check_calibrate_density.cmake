# chute calibrate's bulk stage with the sphere density varied (docs/calibration.md §8, bulk
# calibration of the particle density), end to end and tiny: example 09's case with E = 10 MPa
# spheres, the density alone in [3000, 8000] kg/m^3 against LCID 12 %'s 2 kPa level and its bulk
# density (2190 kg/m^3, fitted: the default when density is varied), a 150-sphere cell, 3 points
# x 2 packings and 2 confirmation packings, the flow function at the three levels (6 runs), then
# the ceramic pair (3 points, 1 confirmation). Checks that the density lies in its box in the
# report and in the materials file (with the comment that it is bulk-calibrated), that the
# flow function's cells and the pair's wall shear test ran with it, and the summary line.
include(${CMAKE_CURRENT_LIST_DIR}/example09_base.cmake)
example09_base(SOFT)
file(MAKE_DIRECTORY ${OUT})
set(case ${OUT}/density_calibration.yaml)
file(WRITE ${case} "${base}
calibration:
  ore: LCID
  moisture_content: 12 %
  particle_diameter: 10 mm
  design: {levels: 3}
  confirmations: 1
  refinements: 0
  bulk:
    vary: {density: [3000 kg/m^3, 8000 kg/m^3]}
    particles: 150
    replicates: 2
  pairs:
  - liner: ceramic
    vary: {friction: [0.3 -, 0.7 -]}
")
calibrate_afresh(${case} ${OUT}/run)
file(READ ${OUT}/run/calibrate.json json)
string(JSON key GET "${json}" tables parameters rows 0 key)
string(JSON rho GET "${json}" tables parameters rows 0 calibrated value)
string(JSON unit GET "${json}" tables parameters rows 0 unit)
string(JSON before GET "${json}" tables parameters rows 0 before value)
if(NOT key STREQUAL "dem.species[LCID].density" OR NOT unit STREQUAL "kg/m^3" OR rho LESS 3000
   OR rho GREATER 8000 OR NOT before EQUAL 4000)
  message(FATAL_ERROR "the report's density row: key '${key}', ${rho} ${unit}, before ${before}")
endif()
# The bulk density is a fitted target (weight 1), its row in the targets table.
string(JSON t5 GET "${json}" tables targets rows 5 target)
if(NOT t5 MATCHES "bulk density")
  message(FATAL_ERROR "the sixth bulk target is '${t5}', not the bulk density")
endif()
string(JSON remark GET "${json}" tables parameters rows 0 remark)
if(NOT remark MATCHES "bulk-calibrated")
  message(FATAL_ERROR "the density row's remark '${remark}' does not say it is bulk-calibrated")
endif()
file(READ ${OUT}/run/calibrate.html html)
if(NOT html MATCHES "bulk-calibrated to [0-9]+ kg/m\\^3")
  message(FATAL_ERROR "no summary line in calibrate.html naming the bulk-calibrated density")
endif()
file(READ ${OUT}/run/calibrated_dem.yaml materials)
string(REGEX MATCH "name: LCID, youngs_modulus: 10 MPa, poisson_ratio: 0.3 -, density: ([0-9.]+) kg"
       line "${materials}")
set(written ${CMAKE_MATCH_1})
if(line STREQUAL "" OR written LESS 3000 OR written GREATER 8000
   OR NOT materials MATCHES "LCID's density is bulk-calibrated")
  message(FATAL_ERROR "the materials file's LCID species:\n${materials}")
endif()
# The flow function's cache and the pair's cache describe the spheres they ran with: the
# calibrated density, not the case's 4000 kg/m^3.
file(STRINGS ${OUT}/run/calibration_runs_LCID_flow_function.csv ff_cells REGEX "^# cell: ")
list(GET ff_cells 0 ff_cell)
string(REGEX MATCH " rho ([^ ]+) " ff_match "${ff_cell}")
set(ff_rho ${CMAKE_MATCH_1})
file(STRINGS ${OUT}/run/calibration_runs_ceramic.csv rig_line REGEX "^# rigs: ")
string(REGEX MATCH "particle E [^ ]+ nu [^ ]+ rho ([^;]+);" pair "${rig_line}")
set(pair_rho ${CMAKE_MATCH_1})
if(NOT ff_rho EQUAL rho OR NOT pair_rho EQUAL rho)
  message(FATAL_ERROR "the flow function ran at rho ${ff_rho}, the pair at ${pair_rho}, not the "
                      "calibrated ${rho}:\n${ff_cell}\n${rig_line}")
endif()
message(STATUS "density calibrated to ${rho} kg/m^3 (file ${written})")
