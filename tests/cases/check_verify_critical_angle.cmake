# A full (not --quick) `chute verify` of example 05, shortened to END_TIME, runs the critical
# angle by DEM with the calibrated ore (docs/verification.md "Critical angle by DEM"): the plate
# table and its line are in the report, and, since the case's calibration has no residual-mass
# target on ceramic, the rig's second run at the low wall restitution is there too, in the text
# and in the JSON. Run long enough for ore to fall from the hood and land on the receiving belt,
# the falling stream's acceleration and its line are there, and the landing table's rows are in
# order, each a share of the arriving flux at a positive speed beside the agreement's design value.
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
        "acceleration of the falling stream" "falling stream: between y = "
        "short of a ballistic fall" "by nothing but the ore's tensile strength (at most C / tan phi_t = "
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
string(JSON n_landing LENGTH "${json}" tables landing rows)
if(n_landing LESS 1)
  message(FATAL_ERROR "verify.json: no landing rows (did ore reach the receiving belt?)")
endif()
string(JSON n_agreement LENGTH "${json}" agreement quantities)
math(EXPR last_agreement "${n_agreement} - 1")
set(design_landing "")
foreach(k RANGE ${last_agreement})
  string(JSON quantity GET "${json}" agreement quantities ${k} key)
  if(quantity STREQUAL "landing_speed")
    string(JSON design_landing GET "${json}" agreement quantities ${k} predicted)
  endif()
endforeach()
math(EXPR last "${n_landing} - 1")
set(previous_to 0)
foreach(k RANGE ${last})
  string(JSON from GET "${json}" tables landing rows ${k} from value)
  string(JSON to GET "${json}" tables landing rows ${k} to value)
  string(JSON share GET "${json}" tables landing rows ${k} flux_share value)
  string(JSON along GET "${json}" tables landing rows ${k} along value)
  string(JSON design GET "${json}" tables landing rows ${k} design value)
  if(NOT share GREATER 0 OR share GREATER 1 OR NOT along GREATER 0 OR NOT to GREATER from
     OR from LESS previous_to OR NOT design EQUAL design_landing)
    message(FATAL_ERROR "landing row ${k}: from ${from} to ${to} m, share ${share}, along "
                        "${along} m/s, design ${design} (the agreement's: '${design_landing}')")
  endif()
  set(previous_to ${to})
endforeach()
# The landing's picture, with the design's line and the DEM's bins.
file(READ ${OUT}/out/verify_landing.svg svg)
foreach(needed "along-belt speed past the spoon lip" "design (its fall keeps v_x)"
        "DEM, flux-weighted per bin" "design landing point")
  string(FIND "${svg}" "${needed}" at)
  if(at LESS 0)
    message(FATAL_ERROR "verify_landing.svg has no '${needed}'")
  endif()
endforeach()
message(STATUS "ok: ${OUT}/out/verify.txt")
