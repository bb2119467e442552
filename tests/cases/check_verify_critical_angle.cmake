# A full (not --quick) `chute verify` of example 05, shortened to END_TIME, runs the critical
# angle by DEM with the calibrated ore (docs/verification.md "Critical angle by DEM"): the plate
# table and its line are in the report, and, since the case's calibration has no residual-mass
# target on ceramic, the rig's second run at the low wall restitution is there too, in the text
# and in the JSON.
file(READ ${CASE} base)
get_filename_component(example_dir ${CASE} DIRECTORY)
string(REPLACE "{include: ../" "{include: ${example_dir}/../" base "${base}")
string(REGEX REPLACE "\n  end_time: [^\n]*" "\n  end_time: ${END_TIME}" base "${base}")
file(MAKE_DIRECTORY ${OUT})
file(WRITE ${OUT}/case.yaml "${base}")
execute_process(COMMAND ${CHUTE} verify ${OUT}/case.yaml -o ${OUT}/out RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "chute verify: exit code ${rc}\n${err}")
endif()
file(READ ${OUT}/out/verify.txt text)
foreach(needed "The critical liner angle by DEM" "critical angle on ceramic: design 38.7 deg"
        "no residual-mass test fixed the pair's wall restitution (0.3)" "at 0.1 the DEM is"
        "at e_pw 0.1")
  string(FIND "${text}" "${needed}" at)
  if(at LESS 0)
    message(FATAL_ERROR "verify.txt has no '${needed}'\n${text}")
  endif()
endforeach()
file(READ ${OUT}/out/verify.json json)
string(JSON calibrated GET "${json}" dem_critical_angle wall_restitution_calibrated)
string(JSON low_e GET "${json}" dem_critical_angle at_low_wall_restitution wall_restitution)
string(JSON n_rows LENGTH "${json}" tables dem_critical_angle rows)
if(NOT calibrated STREQUAL "OFF" OR NOT low_e EQUAL 0.1 OR NOT n_rows EQUAL 7)
  message(FATAL_ERROR "dem_critical_angle: calibrated '${calibrated}', low e '${low_e}', "
                      "${n_rows} rows (expected OFF, 0.1, 7)")
endif()
message(STATUS "ok: ${OUT}/out/verify.txt")
